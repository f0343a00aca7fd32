# CLI tests: each runs the `cellframe` executable from a cmake -P script in tests/cli/ and checks
# exit codes, messages, output files and JSON (tests/cli/cli_lib.cmake). Labelled "cli".
if(TARGET cellframe_cli)
  set(CELLFRAME_CLI_TEST_DIR ${CMAKE_CURRENT_SOURCE_DIR}/cli)

  function(cellframe_add_cli_test name script)
    add_test(NAME cli_${name}
             COMMAND ${CMAKE_COMMAND} -DCLI=$<TARGET_FILE:cellframe_cli> -DCLI_DIR=${CELLFRAME_CLI_TEST_DIR}
                     -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DVERSION=${PROJECT_VERSION} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/cli/${name} ${ARGN}
                     -P ${CELLFRAME_CLI_TEST_DIR}/${script})
    set_tests_properties(cli_${name} PROPERTIES LABELS cli TIMEOUT 300)
  endfunction()

  # --help on every command and subcommand (name | fragments its help must show)
  set(help_cases
    "cellframe=-=ls|convert|teach|robot|fk|ik|vision|calibrate|cell|workcell|help|Exit codes: 0 done, 1 usage error, 2 input error"
    "ls=ls=info|shift|tool-shift|transfer"
    "ls_info=ls|info=FILE|--json|--points|--brief|--csv|Example: cellframe ls info"
    "ls_shift=ls|shift=--offset|--old-frame|--new-frame|--inverse|--uframe|--points|--in-place|--dry-run|--force|byte for byte"
    "ls_tool_shift=ls|tool-shift=--old-tool|--new-tool|keeps the OLD values|NEW tool's|tip reaches exactly where the old tool's"
    "ls_transfer=ls|transfer=--fixture-a|--fixture-b|--points-a|--points-b|--uframe-a|--tool-b|Eq. 22-24|name,fx,fy,fz,mx,my,mz|--calibration-a|--calibration-b|Example: cellframe ls transfer"
    "convert=convert=--from|--to|--invert|--project|--json|kuka|abb|yaskawa|staubli|ur|kawasaki|mitsubishi|doosan|matrix"
    "teach=teach=tool|frame"
    "teach_tool=teach|tool=--method|six-xz|six-xy|residuals|--json|name,x,y,z,w,p,r|decimal commas"
    "teach_frame=teach|frame=--method|four|fit|--tool|--json|name,fx,fy,fz,mx,my,mz|decimal commas"
    "robot=robot=list|show"
    "robot_show=robot|show=NAME|--json|Example"
    "fk=fk=--robot|--utool|--uframe|--json|Example: cellframe fk"
    "ik=ik=--robot|--config|--near|--utool|--uframe|--csv|Example: cellframe ik")
  foreach(case IN LISTS help_cases)
    string(REPLACE "=" ";" parts "${case}")
    list(GET parts 0 name)
    list(GET parts 1 command)
    list(GET parts 2 expect)
    cellframe_add_cli_test(help_${name} help.cmake "-DWORDS=${command}" "-DEXPECT=${expect}")
  endforeach()

  foreach(script usage ls_info ls_shift ls_tool_shift ls_transfer convert teach_tool teach_frame kinematics help_topics)
    cellframe_add_cli_test(${script} ${script}.cmake)
  endforeach()
  # the CSV reader of every command: dialects, headers and kinds, limits, 300,000 touches (issue 13)
  cellframe_add_cli_test(csv csv.cmake)
  # motions to palletizing points and position registers: counted by ls info, named by the edits
  cellframe_add_cli_test(ls_not_edited ls_not_edited.cmake)
  # joint points and extended axes of the editing commands (--robot, --axis-offset, ...)
  cellframe_add_cli_test(ls_joint ls_joint.cmake)
  # vision offsets against simulated cells, and the help of `vision` and `vision offset`
  cellframe_add_cli_test(vision vision.cmake)
  cellframe_add_cli_test(help_vision help.cmake "-DWORDS=vision" "-DEXPECT=offset|grid")
  cellframe_add_cli_test(help_vision_offset help.cmake "-DWORDS=vision|offset"
                         "-DEXPECT=--mode|--reference|--found|--calibration|--ufcal|--offset-frame|--reference-snap|--tool|--apply|Example: cellframe vision offset")
  # grid calibration against simulated cameras, and the help of `vision grid`
  cellframe_add_cli_test(vision_grid vision_grid.cmake)
  cellframe_add_cli_test(help_vision_grid help.cmake "-DWORDS=vision|grid"
                         "-DEXPECT=DOTS|--find|--touches|--ufcal|--json|--csv|u,v,vx,vy|Example: cellframe vision grid")
  # where the editing commands write: links, devices, read-only and hard-linked files, races
  cellframe_add_cli_test(ls_write_safety ls_write_safety.cmake)
  # terminal safety and input limits (issue 13)
  cellframe_add_cli_test(terminal_and_limits terminal_and_limits.cmake)
  cellframe_add_cli_test(help_ls_shift_robot help.cmake "-DWORDS=ls|shift"
                         "-DEXPECT=--robot|--robot-group|--axis-offset|--uframe-value|--skip-unsolved|--arm-base-fixed")
  # joint <-> Cartesian representation of a whole program (ls to-joint, ls to-cartesian)
  cellframe_add_cli_test(ls_repr ls_repr.cmake)
  cellframe_add_cli_test(help_ls_to_joint help.cmake "-DWORDS=ls|to-joint"
                         "-DEXPECT=--robot|--uframe-value|--utool-value|--skip-unsolved|--points|--dry-run|--json|Example: cellframe ls to-joint")
  cellframe_add_cli_test(help_ls_to_cartesian help.cmake "-DWORDS=ls|to-cartesian"
                         "-DEXPECT=--robot|--uframe-value|--utool-value|--skip-unsolved|--points|--dry-run|--json|Example: cellframe ls to-cartesian")
  # robot calibration and compensation against a simulated robot (calibrate plan, calibrate, ls compensate)
  cellframe_add_cli_test(calibrate calibrate.cmake)
  cellframe_add_cli_test(help_calibrate help.cmake "-DWORDS=calibrate"
                         "-DEXPECT=--robot|--device|--force|--json|name,j1,j2,j3,j4,j5,j6,mx,my,mz|Example:")
  cellframe_add_cli_test(help_calibrate_plan help.cmake "-DWORDS=calibrate|plan"
                         "-DEXPECT=--robot|--count|--ls|--force|--json|Example: cellframe calibrate plan")
  cellframe_add_cli_test(help_ls_compensate help.cmake "-DWORDS=ls|compensate"
                         "-DEXPECT=--robot|--calibration|--uframe|--utool|--dry-run|Example: cellframe ls compensate")
  # robot A -> robot B (ls transfer --calibration-a/-b) against simulated robots (checked by the simulation's own FK)
  find_package(Python3 COMPONENTS Interpreter QUIET)
  if(Python3_Interpreter_FOUND)
    cellframe_add_cli_test(ls_transfer_robot ls_transfer_robot.cmake -DPYTHON=${Python3_EXECUTABLE})
    # every command's --json has exactly the top-level keys of docs/cli.md "JSON results"
    add_test(NAME cli_json_schema
             COMMAND ${Python3_EXECUTABLE} ${CELLFRAME_CLI_TEST_DIR}/json_schema.py $<TARGET_FILE:cellframe_cli>
                     ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/cli/json_schema)
    set_tests_properties(cli_json_schema PROPERTIES LABELS cli TIMEOUT 300)
  endif()
  # --csv output of ls info, ik, vision grid
  cellframe_add_cli_test(csv_out csv_out.cmake)
  # cell align and workcell against simulated truth, and their help
  cellframe_add_cli_test(cell cell.cmake)
  cellframe_add_cli_test(help_cell_align help.cmake "-DWORDS=cell|align"
                         "-DEXPECT=--points-a|--points-b|--json|name,fx,fy,fz,mx,my,mz|Example: cellframe cell align")
  cellframe_add_cli_test(help_workcell_calibrate help.cmake "-DWORDS=workcell|calibrate"
                         "-DEXPECT=--tags|--touches|--touch-uframe|--sim-device|--json|name,x,y,z,w,p,r|Example: cellframe workcell calibrate")
  cellframe_add_cli_test(help_workcell_export help.cmake "-DWORDS=workcell|export"
                         "-DEXPECT=--tags|--device-base|--touches|--uframe|--utool|--csv|--ls|--force|Example: cellframe workcell export")
endif()
