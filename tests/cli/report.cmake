# --report FILE.html of every command that has it (docs/cli.md, "Reports"): a self-contained page
# with the expected plots and tables is written, atomically, with the command's own output
# unchanged; an existing file is refused without --force, the command's input or output as the
# report always, a directory always; nothing is written when the command fails.
include(${CMAKE_CURRENT_LIST_DIR}/cli_lib.cmake)
include(${DATA}/vision_cases.cmake)

# cf_report(<file> <fragment>...): the page exists, is self-contained and holds every fragment
function(cf_report file)
  if(NOT EXISTS "${WORK}/${file}")
    message(FATAL_ERROR "FAILED: no report ${WORK}/${file}")
  endif()
  file(READ "${WORK}/${file}" html)
  string(FIND "${html}" "<!DOCTYPE html>" pos)
  if(NOT pos EQUAL 0)
    message(FATAL_ERROR "FAILED: ${file} does not start with <!DOCTYPE html>")
  endif()
  foreach(bad "<script" "http:" "https:" "url(" "src=" "href=" "@import" "<link")
    string(FIND "${html}" "${bad}" pos)
    if(NOT pos EQUAL -1)
      message(FATAL_ERROR "FAILED: ${file} contains \"${bad}\": a report must not fetch or run anything")
    endif()
  endforeach()
  foreach(f IN LISTS ARGN)
    string(FIND "${html}" "${f}" pos)
    if(pos EQUAL -1)
      message(FATAL_ERROR "FAILED: ${file} lacks \"${f}\"")
    endif()
  endforeach()
endfunction()

set(P ${DATA}/pick_place.ls)

# ---- ls shift: the program's stdout as without --report; the page; refusals ------------------------
cf_run(plain ls shift ${P} --offset 1,2,3,0,0,5 --uframe 1 --dry-run)
cf_expect(plain RC 0)
cf_run(r ls shift ${P} --offset 1,2,3,0,0,5 --uframe 1 --dry-run --report shift.html)
cf_expect(r RC 0 ERR "Report written to shift.html")
if(NOT r_out STREQUAL plain_out)
  message(FATAL_ERROR "FAILED: --report changed the standard output of ls shift")
endif()
cf_report(shift.html "id=\"edit-top\"" "id=\"edit-side\"" "id=\"changes\"" "id=\"not-moved\"" "X 1.000  Y 2.000  Z 3.000"
          "cellframe ls shift")
# an existing report: refused without --force, before anything is read or written
cf_run(r ls shift ${P} --offset 1,2,3,0,0,5 --uframe 1 -o moved.ls --report shift.html)
cf_expect(r RC 1 ERR "--report shift.html exists: give --force")
cf_not_exists(${WORK}/moved.ls "ls shift with a refused --report")
cf_run(r ls shift ${P} --offset 1,2,3,0,0,5 --uframe 1 -o moved.ls --report shift.html --force --json)
cf_expect(r RC 0)
cf_json_equal("${r_out}" shift.html report)
if(NOT EXISTS ${WORK}/moved.ls)
  message(FATAL_ERROR "FAILED: ls shift --report --force did not write the program")
endif()
# the report may not be the program's input or output
cf_run(r ls shift ${P} --offset 1,2,3,0,0,5 --uframe 1 -o out.ls --report out.ls)
cf_expect(r RC 1 ERR "is also the command's input or output file")
cf_not_exists(${WORK}/out.ls "--report naming -o")
file(MAKE_DIRECTORY ${WORK}/dir.html)
cf_run(r ls shift ${P} --offset 1,2,3,0,0,5 --uframe 1 --dry-run --report dir.html)
cf_expect(r RC 1 ERR "it is a directory")
# the command fails: nothing written
cf_run(r ls shift ${P} --offset 1,2,3,0,0,5 --uframe 7 --dry-run --report failed.html)
cf_expect(r RC 2)
cf_not_exists(${WORK}/failed.html "a failed ls shift")

# ---- ls tool-shift, ls transfer ---------------------------------------------------------------------
cf_run(r ls tool-shift ${P} --old-tool 0,0,200,0,0,0 --new-tool 1.5,-0.7,198.2,0,0,0.5 --utool 1 --dry-run
       --report tool_shift.html)
cf_expect(r RC 0 ERR "Report written to tool_shift.html")
cf_report(tool_shift.html "id=\"changes\"" "tool shift P&#39; = P * new^-1 * old")
cf_run(r ls transfer ${P} --fixture-a 1500,-300,200,0,0,15 --fixture-b 1496.5,-310.2,201,0.2,-0.1,16.1
       --uframe-a 1=1500,-300,200,0,0,15 --uframe-a 2=1500,400,200,0,0,-20 -o b.ls --report transfer.html)
cf_expect(r RC 0 ERR "Report written to transfer.html")
cf_report(transfer.html "id=\"changes\"" "transfer to cell B")

# ---- teach tool, teach frame ------------------------------------------------------------------------
cf_run(plain teach tool ${DATA}/touches_outlier.csv)
cf_run(r teach tool ${DATA}/touches_outlier.csv --report tool.html)
cf_expect(r RC 0 ERR "Report written to tool.html")
if(NOT r_out STREQUAL plain_out)
  message(FATAL_ERROR "FAILED: --report changed the standard output of teach tool")
endif()
cf_report(tool.html "id=\"touches-top\"" "id=\"touches-side\"" "id=\"residuals\"" "id=\"touch-table\""
          "class=\"warnings\"")
cf_run(r teach tool ${DATA}/touches_outlier.csv --report tool.html)
cf_expect(r RC 1 ERR "exists: give --force")
cf_run(r teach tool ${DATA}/touches_outlier.csv --report tool.html --force)
cf_expect(r RC 0)
cf_run(r teach tool ${DATA}/bad_number.csv --report bad.html)
cf_expect(r RC 2)
cf_not_exists(${WORK}/bad.html "a failed teach tool")
cf_run(r teach frame ${DATA}/uf_three.csv --report frame.html)
cf_expect(r RC 0)
cf_report(frame.html "id=\"frame-top\"" "id=\"point-table\"" "+X point")
cf_run(r teach frame ${DATA}/uf_fit.csv --method fit --report fit.html)
cf_expect(r RC 0)
cf_report(fit.html "id=\"residuals\"" "id=\"point-table\"")

# ---- calibrate, ls compensate -----------------------------------------------------------------------
set(CAL ${DATA}/calib)
cf_run(r calibrate --robot lrmate200id ${CAL}/tracker.csv -o cal.json --report calibration.html)
cf_expect(r RC 0 ERR "Report written to calibration.html")
cf_report(calibration.html "id=\"pose-errors\"" "id=\"error-histogram\"" "id=\"parameters\"" "id=\"correlation\""
          "id=\"observability\"")
cf_run(r calibrate --robot lrmate200id ${CAL}/tracker.csv -o cal2.json --report calibration.html)
cf_expect(r RC 1 ERR "exists: give --force")
cf_not_exists(${WORK}/cal2.json "calibrate with a refused --report")
cf_run(r ls compensate ${CAL}/program.ls --robot lrmate200id --calibration cal.json -o comp.ls --report comp.html)
cf_expect(r RC 0 ERR "Report written to comp.html")
cf_report(comp.html "id=\"changes\"" "compensation for the identified robot")

# ---- vision offset, cell align ----------------------------------------------------------------------
cf_run(r vision offset ${fixed_ARGS} --report vision.html)
cf_expect(r RC 0 ERR "Report written to vision.html")
cf_report(vision.html "id=\"frames-top\"" "found part" "X 3.200  Y -1.100  Z 0.000  W 0.000  P 0.000  R 1.500")
cf_run(r vision offset ${fixed_ARGS} --report vision.html --force)
cf_expect(r RC 0)
file(COPY ${DATA}/vision_part.ls DESTINATION ${WORK})
cf_run(r vision offset ${fixed_ARGS} --apply ${WORK}/vision_part.ls --uframe 1 --dry-run --report vision_apply.html)
cf_expect(r RC 0)
cf_report(vision_apply.html "id=\"changes\"" "vision frame offset")
cf_run(r cell align --points-a ${DATA}/align_a_measured.csv --points-b ${DATA}/align_b_measured.csv --report align.html)
cf_expect(r RC 0 ERR "Report written to align.html")
cf_report(align.html "id=\"frames-top\"" "base A (origin)" "id=\"residuals-1\"")
