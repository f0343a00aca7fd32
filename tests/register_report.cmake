# The HTML reports (docs/reports.md): --report of the CLI commands (tests/cli/report.cmake, label
# cli) and the pages rendered in headless Chromium (tests/browser/check_reports.py, label browser;
# skipped with the reason when Chromium is not installed).
if(COMMAND cellframe_add_cli_test)
  cellframe_add_cli_test(report report.cmake)
  # --report in the help of every command that has it
  foreach(words "ls|shift" "ls|tool-shift" "ls|transfer" "ls|compensate" "teach|tool" "teach|frame" "calibrate"
                "vision|offset" "cell|align")
    string(REPLACE "|" "_" name "${words}")
    string(REPLACE "-" "_" name "${name}")
    cellframe_add_cli_test(help_report_${name} help.cmake "-DWORDS=${words}" "-DEXPECT=--report|FILE.html|self-contained HTML")
  endforeach()
endif()
find_package(Python3 COMPONENTS Interpreter QUIET)
if(TARGET report_gallery AND Python3_Interpreter_FOUND)
  add_test(NAME report_browser
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/browser/check_reports.py
                   $<TARGET_FILE:report_gallery> ${CMAKE_CURRENT_BINARY_DIR}/browser)
  set_tests_properties(report_browser PROPERTIES LABELS browser SKIP_RETURN_CODE 77 TIMEOUT 600)
endif()
