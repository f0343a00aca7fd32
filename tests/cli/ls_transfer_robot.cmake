# `cellframe ls transfer --calibration-a/--calibration-b` (robot A -> robot B) against simulated truth
# (tests/cli/robot_transfer_sim.py, its own math): two LR Mate 200iD with different known errors, a
# program jogged on A (Cartesian points in UF 0 and UF 1 with UT 1, a joint point). Transferred,
# every point puts robot B's true tool where robot A's true tool was (1e-6 mm, 1e-9 rad, checked
# by the simulation's FK of B at the joints in the full-precision JSON), with B where A stood and
# with B's base moved; the written values give those joints through B's controller (ls to-joint);
# and every refusal writes nothing.
include(${CMAKE_CURRENT_LIST_DIR}/cli_lib.cmake)
if(NOT DEFINED PYTHON)
  message(FATAL_ERROR "cli test: -DPYTHON=... is required (the simulation's check)")
endif()
set(RT ${DATA}/robot_transfer)
set(SIM ${CLI_DIR}/robot_transfer_sim.py)
set(FRAMES --tool-a 1=12.5,-4,140,0,0,30 --uframe-a 1=600,-100,150,0,0,15)
set(CALS --calibration-a ${RT}/calA.json --calibration-b ${RT}/calB.json)

function(check_truth json_file base)
  execute_process(COMMAND ${PYTHON} ${SIM} check ${json_file} ${base}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "FAILED: robot B does not reach robot A's true positions (base_B_T_base_A ${base}):\n${out}${err}")
  endif()
  message(STATUS "${out}")
endfunction()

# ---- robot B where robot A stood (no alignment given)
cf_run(t ls transfer ${RT}/prog_a.ls ${CALS} ${FRAMES} -o b.ls --json)
cf_expect(t RC 0 EMPTY_ERR)
file(WRITE ${WORK}/t.json "${t_out}")
check_truth(${WORK}/t.json 0,0,0,0,0,0)
cf_json_equal("${t_out}" "5" summary Changed)
cf_json_equal("${t_out}" "joint" robot_b_points 4 representation)
cf_json_equal("${t_out}" "FANUC LR Mate 200iD" robot)
# the written values through robot B's controller (its nominal model) give B's joints (the file prints 1e-3)
cf_run(j ls to-joint b.ls --robot lrmate200id --utool-value 1=12.5,-4,140,0,0,30 --uframe-value 1=600,-100,150,0,0,15 -o b_joint.ls)
cf_expect(j RC 0)
cf_run(ji ls info --json b_joint.ls)
foreach(p RANGE 4)
  foreach(k RANGE 5)
    cf_json(want "${t_out}" robot_b_points ${p} joints_b_deg ${k})
    cf_json(got "${ji_out}" positions ${p} groups 0 joints ${k} value)
    cf_near("${got}" "${want}" 0.003 "P[${p}] J${k} on robot B's controller vs the transfer's joints")
  endforeach()
endforeach()
# the text report
cf_run(tt ls transfer ${RT}/prog_a.ls ${CALS} ${FRAMES} -o b_text.ls)
cf_expect(tt RC 0 EMPTY_ERR OUT "from robot A" "robot B stands where robot A stood" "Robot B: 5 points solved"
                                "CONFIG 'N U T, 0, 0, 0'" "Written to b_text.ls")
cf_same_file(${WORK}/b.ls ${WORK}/b_text.ls "text and JSON runs write the same program")

# ---- robot B's base moved: the alignment as for the cell transfer
cf_run(m ls transfer ${RT}/prog_a.ls ${CALS} ${FRAMES} --base-b-t-base-a 5,-3,2,0.1,-0.2,0.3 -o m.ls --json)
cf_expect(m RC 0 EMPTY_ERR)
file(WRITE ${WORK}/m.json "${m_out}")
check_truth(${WORK}/m.json 5,-3,2,0.1,-0.2,0.3)

# ---- refusals: nothing written
cf_run(r ls transfer ${RT}/prog_a.ls --calibration-a ${RT}/calA.json ${FRAMES} -o r.ls)
cf_expect(r RC 1 ERR "--calibration-a and --calibration-b go together")
cf_run(r ls transfer ${RT}/prog_a.ls ${CALS} --uframe-a 1=600,-100,150,0,0,15 -o r.ls)
cf_expect(r RC 1 ERR "UT 1 (P[1])" "--tool-a N=X,Y,Z,W,P,R")
cf_run(r ls transfer ${RT}/prog_a.ls ${CALS} --tool-a 1=12.5,-4,140,0,0,30 -o r.ls)
cf_expect(r RC 1 ERR "UF 1 (P[3]" "--uframe-a")
cf_run(r ls transfer ${RT}/prog_a.ls ${CALS} ${FRAMES} --robot m10ia -o r.ls)
cf_expect(r RC 2 ERR "WrongKind" "the calibration is of a FANUC LR Mate 200iD")
cf_run(r ls transfer ${RT}/prog_a.ls ${CALS} ${FRAMES} --axis-offset E1=10 -o r.ls)
cf_expect(r RC 1 ERR "--axis-offset")
file(READ ${RT}/calB.json calb)
string(REPLACE "\"d_mm\"" "\"d_nm\"" bad "${calb}")
file(WRITE ${WORK}/bad.json "${bad}")
cf_run(r ls transfer ${RT}/prog_a.ls --calibration-a ${RT}/calA.json --calibration-b bad.json ${FRAMES} -o r.ls)
cf_expect(r RC 2 ERR "bad.json: field 'chain.joints[0].d_mm' is missing")
cf_run(r ls transfer ${RT}/prog_a.ls ${CALS} ${FRAMES} --report r.html -o r.ls)
cf_expect(r RC 1 ERR "--report is not available for the robot A -> robot B transfer")
cf_not_exists(${WORK}/r.html "refused report")
cf_not_exists(${WORK}/r.ls "refused report")
# robot B 2 m away: no point can be reached; refused with each point named, nothing written
cf_run(r ls transfer ${RT}/prog_a.ls ${CALS} ${FRAMES} --base-b-t-base-a 2500,0,0,0,0,0 -o r.ls)
cf_expect(r RC 2 ERR "Unreachable" "5 points cannot be transferred to robot B, nothing was written" "P[1] GP1"
                     "--skip-unsolved")
cf_not_exists(${WORK}/r.ls "refused transfer")
# --skip-unsolved: the points robot B cannot reach are kept as they were and listed (here: all of them)
cf_run(s ls transfer ${RT}/prog_a.ls ${CALS} ${FRAMES} --base-b-t-base-a 2500,0,0,0,0,0 --skip-unsolved -o s.ls --json)
cf_expect(s RC 0)
cf_json_equal("${s_out}" "5" summary Unreachable)
cf_json_equal("${s_out}" "Unreachable" robot_b_points 0 status)
string(JSON type TYPE "${s_out}" robot_b_points 0 joints_b_deg)
if(NOT type STREQUAL "NULL")
  message(FATAL_ERROR "FAILED: an unreached point has joints_b_deg of type ${type}, expected null")
endif()
cf_same_file(${WORK}/s.ls ${RT}/prog_a.ls "every point left as it was")
