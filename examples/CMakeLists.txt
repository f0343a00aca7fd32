# One executable per examples/*.cpp, named after the file.
file(GLOB CELLFRAME_EXAMPLE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(src ${CELLFRAME_EXAMPLE_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE cellframe::cellframe cellframe_warnings)
  if(CELLFRAME_BUILD_TESTS)
    # every example must run to completion (exit 0); the walkthrough's output is checked too
    add_test(NAME example_${name} COMMAND ${name})
    set_tests_properties(example_${name} PROPERTIES LABELS example)
  endif()
endforeach()

# The command-line examples (examples/cli/*.sh): each runs the built `cellframe` and must exit 0.
if(TARGET cellframe_cli AND CELLFRAME_BUILD_TESTS)
  file(GLOB CELLFRAME_CLI_EXAMPLES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.sh)
  foreach(script ${CELLFRAME_CLI_EXAMPLES})
    get_filename_component(name ${script} NAME_WE)
    add_test(NAME example_cli_${name} COMMAND ${script})
    set_tests_properties(example_cli_${name} PROPERTIES LABELS example
                         ENVIRONMENT "CELLFRAME=$<TARGET_FILE:cellframe_cli>")
  endforeach()
endif()

# The Python examples (examples/python/*.py): each runs with the built module on PYTHONPATH and must
# exit 0.
if(CELLFRAME_PYTHON_BUILT AND CELLFRAME_BUILD_TESTS)
  file(GLOB CELLFRAME_PYTHON_EXAMPLES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/python/*.py)
  foreach(script ${CELLFRAME_PYTHON_EXAMPLES})
    get_filename_component(name ${script} NAME_WE)
    add_test(NAME example_python_${name} COMMAND ${Python3_EXECUTABLE} ${script})
    set_tests_properties(example_python_${name} PROPERTIES LABELS "example;python"
                         ENVIRONMENT "PYTHONPATH=$<TARGET_FILE_DIR:cellframe_python>")
  endforeach()
endif()
