# --csv output (docs/cli.md, "CSV output"): ls info (the points), ik (the solutions), teach tool (the
# touches), calibrate (the parameters), calibrate plan (the poses), vision grid (the
# dots with their residuals): the header, one row per item, full-precision numbers that agree with
# --json, quoted text fields, and --csv with --json refused.
include(${CMAKE_CURRENT_LIST_DIR}/cli_lib.cmake)

# ls info: a row per group of every position, the values as read; --points selects
cf_run(i ls info ${SOURCE_DIR}/tests/data/ls/multigroup.ls --csv)
cf_expect(i RC 0 EMPTY_ERR
          OUT "point,comment,group,representation,taught,uf,ut,config,x,y,z,w,p,r,j1,j2,j3,j4,j5,j6,j7,j8,j9,e1,e2,e3\n"
              "1,,1,cartesian,yes,1,1,\"F U T, 0, 0, 0\",580.048,1641.357,1648.9,179.999,0.001,79.998,,,,,,,,,,999.998,10,-5.5\n"
              "1,,2,joint,yes,1,1,,,,,,,,1008.634,,,,,,,,,,,\n")
string(REGEX MATCHALL "\n" lines "${i_out}")
list(LENGTH lines n)
if(NOT n EQUAL 13)
  message(FATAL_ERROR "FAILED: ls info --csv of multigroup.ls has ${n} lines, expected a header and 12 groups")
endif()
cf_run(i ls info ${SOURCE_DIR}/tests/data/ls/untaught.ls --csv --points 1)
cf_expect(i RC 0 OUT "1,,1,cartesian,no,F,F,\"N D B, 0, 0, 0\",,,,,,,,,,,,,,,,,,\n" NOT_OUT "\n2,")
cf_run(i ls info ${DATA}/pick_place.ls --csv --points 2)
cf_expect(i RC 0 OUT "2,approach,1,cartesian,yes,1,1,")
cf_run(r ls info ${DATA}/pick_place.ls --csv --json)
cf_expect(r RC 1 ERR "give only one of --csv and --json")

# ik: every solution, the joints as --json gives them (full precision)
cf_run(k ik --robot lrmate200id --csv 400,100,300,180,0,0)
cf_expect(k RC 0 EMPTY_ERR OUT "config,j1,j2,j3,j4,j5,j6,within_limits,limit_problem,wrist_deg,shoulder_mm,elbow_deg\n"
                               "\"N U T, 0, 0, 0\",")
cf_run(kj ik --robot lrmate200id --json 400,100,300,180,0,0)
string(REGEX MATCHALL "\n" lines "${k_out}")
list(LENGTH lines n)
string(JSON ns LENGTH "${kj_out}" solutions)
math(EXPR want "${ns} + 1")
if(NOT n EQUAL want)
  message(FATAL_ERROR "FAILED: ik --csv has ${n} lines, --json ${ns} solutions")
endif()
string(REPLACE "\n" ";" rows "${k_out}")
list(GET rows 1 first)
cf_json(j1 "${kj_out}" solutions 0 joints_deg 0)
string(REGEX REPLACE "^\"[^\"]*\",([^,]*),.*$" "\\1" csv_j1 "${first}")
cf_near("${csv_j1}" "${j1}" 0.000001 "ik --csv J1 of the first solution vs --json")
cf_run(k ik --robot lrmate200id --csv --config "N U T, 0, 0, 0" 400,100,300,180,0,0)
cf_expect(k RC 0 NOT_OUT "F U T")
cf_run(r ik --robot lrmate200id --csv --json 400,100,300,180,0,0)
cf_expect(r RC 1 ERR "give only one of --csv and --json")

# vision grid: a row per dot with the residuals of --json
cf_run(g vision grid ${DATA}/vision_grid_noisy.csv --csv)
cf_expect(g RC 0 EMPTY_ERR OUT "name,u,v,vx,vy,residual_mm,residual_px\nD1,")
cf_run(gj vision grid ${DATA}/vision_grid_noisy.csv --json)
cf_json(res "${gj_out}" dots 0 residual_mm)
string(REPLACE "\n" ";" rows "${g_out}")
list(GET rows 1 first)
string(REPLACE "," ";" fields "${first}")
list(GET fields 5 csv_res)
cf_near("${csv_res}" "${res}" 0.000001 "vision grid --csv residual of D1 vs --json")
cf_run(r vision grid ${DATA}/vision_grid_noisy.csv --csv --json)
cf_expect(r RC 1 ERR "give only one of --csv and --json")

# teach tool: the residual of every touch, agreeing with --json; the outlier flagged
cf_run(t teach tool ${DATA}/touches_outlier.csv --csv)
cf_expect(t RC 0 EMPTY_ERR OUT "name,rx,ry,rz,residual_mm,deleted_residual_mm,outlier\n" "\nP5," ",yes\n")
cf_run(tj teach tool ${DATA}/touches_outlier.csv --json)
cf_json(r5 "${tj_out}" touches 4 residual_mm)
string(REGEX MATCH "\nP5,[^,]*,[^,]*,[^,]*,([^,]*)," m "${t_out}")
cf_near("${CMAKE_MATCH_1}" "${r5}" 0.000000001 "teach tool --csv residual of P5 vs --json")
cf_run(r teach tool ${DATA}/touches_outlier.csv --csv --json)
cf_expect(r RC 1 ERR "give only one of --csv and --json")

# calibrate plan: the poses in the layout of -o (name,j1..j6), the same poses as the file
cf_run(p calibrate plan --robot lrmate200id --count 30 -o plan30.csv)
cf_run(pc calibrate plan --robot lrmate200id --count 30 --csv)
cf_expect(pc RC 0 EMPTY_ERR OUT "name,j1,j2,j3,j4,j5,j6\nC1,")
string(REGEX MATCHALL "\n" lines "${pc_out}")
list(LENGTH lines n)
if(NOT n EQUAL 31)
  cf_fail(pc "calibrate plan --count 30 --csv has ${n} lines, expected a header and 30 poses")
endif()
file(STRINGS ${WORK}/plan30.csv first_file REGEX "^C1,")
string(REGEX REPLACE "^C1,([^,]*),.*$" "\\1" j1_file "${first_file}")
string(REGEX REPLACE "^.*\nC1,([^,]*),.*$" "\\1" j1_csv "${pc_out}")
cf_near("${j1_csv}" "${j1_file}" 0.01 "calibrate plan --csv J1 of C1 vs the -o file")

# calibrate: the parameters as a table, agreeing with --json
cf_run(c calibrate --robot lrmate200id ${DATA}/calib/tracker.csv --csv)
cf_expect(c RC 0 EMPTY_ERR OUT "name,unit,nominal,value,sigma,status,reason\n" ",Identified,")
cf_run(cj calibrate --robot lrmate200id ${DATA}/calib/tracker.csv --json)
cf_json(name0 "${cj_out}" parameters 0 name)
cf_json(value0 "${cj_out}" parameters 0 value)
string(REPLACE "\n" ";" crow "${c_out}")
list(GET crow 1 row1)
string(REGEX REPLACE "^[^,]*,[^,]*,[^,]*,([^,]*),.*$" "\\1" v_csv "${row1}")
if(NOT row1 MATCHES "^${name0},")
  cf_fail(c "the first parameter row '${row1}' does not name ${name0}")
endif()
cf_near("${v_csv}" "${value0}" 0.000000001 "calibrate --csv value of the first parameter vs --json")
cf_run(r calibrate --robot lrmate200id ${DATA}/calib/tracker.csv --csv --json)
cf_expect(r RC 1 ERR "give only one of --csv and --json")
