# `cellframe robot list|show`, `fk` and `ik`: known poses worked out by hand from the presets'
# geometry (kinematics/robots.hpp), fk then ik returning the joints on three arms, the tool and user
# frame options, model files written by `robot show --json` and read back, and every refusal.
include(${CMAKE_CURRENT_LIST_DIR}/cli_lib.cmake)

# presets by short and long name
cf_run(r robot list)
cf_expect(r RC 0 EMPTY_ERR OUT "lrmate200id" "fanuc_lrmate_200id" "m10ia" "r2000ic165f" "FANUC R-2000iC/165F")
cf_run(r robot show fanuc_m10ia)
cf_expect(r RC 0 OUT "Robot FANUC M-10iA" "a1 150.000" "J2/J3 coupled (FANUC J3 from the horizontal): yes")

# all-zero joints of the LR Mate 200iD: flange centre at X 465, Z 365, its z axis along +X
# (a1 50 + c3 335 + c4 80 = 465; c2 330 + 35 = 365 above the base at J2 height)
cf_run(r fk --robot lrmate200id 0,0,0,0,0,0)
cf_expect(r RC 0 EMPTY_ERR OUT "X   465.000  Y     0.000  Z   365.000  W    0.000  P  -90.000  R  180.000"
                               "CONFIG 'N U T, 0, 0, 0'" "every joint within its limits" "wrist 0.000 deg")
# a 100 mm tool along the flange z is 100 mm further along +X; the UF at (100, 0, 0) turned 90 deg
# about Z sees it at (0, -465, 365)
cf_run(r fk --robot lrmate200id --utool 0,0,100,0,0,0 --uframe 100,0,0,0,0,90 0,0,0,0,0,0)
cf_expect(r RC 0 OUT "X     0.000  Y  -465.000  Z   365.000" "Flange in the base R: X   465.000")
# J1 = 90: the flange at Y 465
cf_run(r fk --robot lrmate200id --json 90,0,0,0,0,0)
cf_expect(r RC 0)
cf_json_near("${r_out}" 0 0.000001 pose xyzwpr x)
cf_json_near("${r_out}" 465 0.000001 pose xyzwpr y)
cf_json_near("${r_out}" 365 0.000001 pose xyzwpr z)
cf_json_equal("${r_out}" "N U T, 0, 0, 0" config)
# beyond a limit: reported, exit 0 (fk of any joints is defined)
cf_run(r fk --robot lrmate200id 0,0,0,0,-126,0)
cf_expect(r RC 0 OUT "J5 = -126.000 deg is beyond its lower limit -125.000")

# fk then ik --config returns the joints, then ik lists them among every solution, then --near finds
# them (joint sets in several configurations, turn numbers and arms, through a tool and a user frame)
set(cases
  "lrmate200id|10,20,-30,40,-50,60"
  "lrmate200id|-35,-40,25,-120,70,200"
  "m10ia|150,30,10,20,-60,-45"
  "r2000ic165f|-10,5,-5,170,30,-270")
foreach(c IN LISTS cases)
  string(REPLACE "|" ";" parts "${c}")
  list(GET parts 0 robot)
  list(GET parts 1 joints)
  string(REPLACE "," ";" q "${joints}")
  cf_run(f fk --robot ${robot} --utool 5,-10,150,0,30,0 --uframe 800,-200,50,0,0,45 --json ${joints})
  cf_expect(f RC 0)
  cf_json(config "${f_out}" config)
  set(pose "")
  foreach(k x y z w p r)
    cf_json(v "${f_out}" pose xyzwpr ${k})
    list(APPEND pose "${v}")
  endforeach()
  string(REPLACE ";" "," pose "${pose}")
  cf_run(i ik --robot ${robot} --utool 5,-10,150,0,30,0 --uframe 800,-200,50,0,0,45 --config "${config}" --json ${pose})
  cf_expect(i RC 0)
  cf_json_equal("${i_out}" "${config}" solutions 0 config)
  foreach(k RANGE 5)
    list(GET q ${k} expected)
    cf_json_near("${i_out}" ${expected} 0.000001 solutions 0 joints_deg ${k})
  endforeach()
  cf_run(a ik --robot ${robot} --utool 5,-10,150,0,30,0 --uframe 800,-200,50,0,0,45 ${pose})
  string(SUBSTRING "${config}" 0 5 letters)  # every solution is listed with turn numbers 0
  cf_expect(a RC 0 OUT "'${letters}, " "every solution")
  cf_run(n ik --robot ${robot} --utool 5,-10,150,0,30,0 --uframe 800,-200,50,0,0,45 --near ${joints} --json ${pose})
  cf_expect(n RC 0)
  cf_json_equal("${n_out}" near chosen_by)
  foreach(k RANGE 5)
    list(GET q ${k} expected)
    cf_json_near("${n_out}" ${expected} 0.000001 solutions 0 joints_deg ${k})
  endforeach()
endforeach()

# a model file written by robot show --json reads back as the same robot; an edited limit is used
cf_run(r robot show r2000ic165f --json)
cf_expect(r RC 0)
file(WRITE ${WORK}/r2000.json "${r_out}")
cf_run(a fk --robot r2000.json 1,2,3,4,5,6)
cf_run(b fk --robot r2000ic165f 1,2,3,4,5,6)
if(NOT a_out STREQUAL b_out)
  message(FATAL_ERROR "FAILED: the model file of robot show --json is not the preset:\n${a_out}\n${b_out}")
endif()
string(JSON narrowed SET "${r_out}" limits max_deg 0 "0.5")
file(WRITE ${WORK}/narrow.json "${narrowed}")
cf_run(r fk --robot narrow.json 1,2,3,4,5,6)
cf_expect(r RC 0 OUT "J1 = 1.000 deg is beyond its upper limit 0.500")
# a bad field is named
file(WRITE ${WORK}/bad.json "{\"preset\": \"m10ia\", \"config\": {\"turn_joints\": [1, 4, 7]}}")
cf_run(r fk --robot bad.json 0,0,0,0,0,0)
cf_expect(r RC 2 ERR "bad.json:1:54: config.turn_joints[2] is 7: the joints whose turns CONFIG holds are numbered 1 to 6")
file(WRITE ${WORK}/typo.json "{\"preset\": \"m10ia\", \"limit\": {}}")
cf_run(r fk --robot typo.json 0,0,0,0,0,0)
cf_expect(r RC 2 ERR "has the key \"limit\", which is not one of")

# refusals
cf_run(r fk --robot lrmate200id 0,0,0,0,0)
cf_expect(r RC 1 ERR "cellframe: usage error: fk expects 6 joint values J1,...,J6" "got 5")
cf_run(r fk --robot lr200 0,0,0,0,0,0)
cf_expect(r RC 1 ERR "--robot: 'lr200' is neither a robot preset (lrmate200id, m10ia, r2000ic165f)")
cf_run(r fk --robot lrmate200id 0,0,2e6,0,0,0)
cf_expect(r RC 1 ERR "J3 = 2e+06 is beyond")
cf_run(r fk --robot lrmate200id --tool 0,0,1,0,0,0 0,0,0,0,0,0)
cf_expect(r RC 1 ERR "usage error")
cf_run(r ik --robot lrmate200id 2000,0,300,180,0,0)
cf_expect(r RC 2 ERR "cellframe: error (Unreachable)" "move the target")
cf_run(r ik --robot lrmate200id --config "N U T, 0, 0, 0" --near 0,0,0,0,0,0 400,0,300,180,0,0)
cf_expect(r RC 1 ERR "give one")
cf_run(r ik --robot lrmate200id --config "X U T, 0, 0, 0" 400,0,300,180,0,0)
cf_expect(r RC 1 ERR "--config:")
cf_run(r ik --robot lrmate200id --config "N U T, 2, 0, 0" 400,0,300,180,0,0)
cf_expect(r RC 2 ERR "error (JointLimit)" "J1")
cf_run(r ik --robot lrmate200id 400,0,300)
cf_expect(r RC 1 ERR "ik expects the pose as 6 numbers")
