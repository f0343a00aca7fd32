# `cellframe ls shift`: the worked example of docs/cli.md against values computed independently
# (make_fixtures.py), byte-identical zero shift, shift then inverse shift, the output policy.
include(${CMAKE_CURRENT_LIST_DIR}/cli_lib.cmake)
file(COPY ${DATA}/pick_place.ls DESTINATION ${WORK})
set(P ${WORK}/pick_place.ls)
file(SHA256 ${P} original)

# -- the worked example: fixture 1 moved by (1.2, -0.8, 0, 0, 0, 0.3)
cf_run(r ls shift ${P} --offset 1.2,-0.8,0,0,0,0.3 --uframe 1 -o moved.ls)
cf_expect(r RC 0 EMPTY_ERR OUT
  "P' = O * P in each point's own UF"
  "P[2:\"approach\"]    GP1  changed"
  "after   X   300.410  Y   150.769  Z   100.000  W  180.000  P    0.000  R    0.300"
  "P[1:\"home\"]        GP1  left as is (joint)"
  "P[6:\"spare\"]       GP1  not selected"
  "P[7:\"fixture 2\"]   GP1  not selected"
  "Points: 4 changed, 0 unchanged (the shifted values print as before), 1 joint (left as is), 2 not selected"
  "Written to moved.ls.")
cf_same_file(${WORK}/moved.ls ${EXPECTED}/pick_place_moved.ls "shift by the worked example's offset")
# ... loaded back: the changed P values
cf_run(r ls info moved.ls --points 2-5)
cf_expect(r RC 0 OUT "X   300.410  Y   150.769  Z     0.000  W  180.000  P    0.000  R    0.300"
                     "X   501.717  Y   -98.181  Z    20.000  W -179.500  P    1.250  R   90.300")
# the same offset from the frame before and after the move: O = old^-1 * new
cf_run(r ls shift ${P} --old-frame 1000,0,0,0,0,0 --new-frame 1001.2,-0.8,0,0,0,0.3 --uframe 1 -o moved_frames.ls)
cf_expect(r RC 0 OUT "from the old and new frame")
cf_same_file(${WORK}/moved_frames.ls ${EXPECTED}/pick_place_moved.ls "shift from --old-frame/--new-frame")
# without --uframe the points of UF 1 and UF 2 are refused: a moved fixture is one UF
cf_run(r ls shift ${P} --offset 1.2,-0.8,0,0,0,0.3 --dry-run --brief)
cf_expect(r RC 2 EMPTY_OUT)
if(NOT r_err STREQUAL "cellframe: error (Ambiguous): the selected points lie in 2 user frames: UF 1 (4 points), UF 2 (1); a moved fixture is one UF: give --uframe N, or --all-frames to apply the same offset in each\n")
  cf_fail(r "the refusal of points in several UFs")
endif()
# ... and with --all-frames the same offset is applied in each, as the note says
cf_run(r ls shift ${P} --offset 1.2,-0.8,0,0,0,0.3 --all-frames --dry-run --brief)
cf_expect(r RC 0 OUT "Points: 5 changed" "Dry run: nothing written."
          ERR "cellframe: note: --all-frames: the same offset was applied in UF 1 and UF 2")

# -- shift, then the inverse shift: back to the original values within the printed 0.001
cf_run(r ls shift ${P} --offset 35.5,-12.25,4,1.5,-2,7.25 --all-frames -o shifted.ls --brief)
cf_expect(r RC 0 OUT "Points: 5 changed")
cf_run(r ls shift shifted.ls --offset 35.5,-12.25,4,1.5,-2,7.25 --all-frames --inverse -o back.ls --brief)
cf_expect(r RC 0 OUT "inverted")
cf_same_points(${WORK}/back.ls ${P} 0.001)
cf_run(r ls shift ${P} --offset 200,-150,30,5,-3,25 --all-frames -o shifted2.ls --brief)
cf_run(r ls shift shifted2.ls --offset 200,-150,30,5,-3,25 --all-frames --inverse -o back2.ls --brief)
cf_same_points(${WORK}/back2.ls ${P} 0.001)

# -- zero offset: byte for byte, for this program and for every fixture of the reader's tests
cf_run(r ls shift ${P} --offset 0,0,0,0,0,0 --all-frames -o zero.ls)
cf_expect(r RC 0 OUT "Points: 0 changed, 5 unchanged")
cf_same_file(${WORK}/zero.ls ${P} "zero offset")
file(GLOB fixtures ${SOURCE_DIR}/tests/data/ls/*.ls)
list(FILTER fixtures EXCLUDE REGEX "(bad|malformed|invalid|error)[^/]*$")  # reader error cases, if any
foreach(f IN LISTS fixtures)
  get_filename_component(n ${f} NAME)
  cf_run(r ls shift ${f} --offset 0,0,0,0,0,0 --include-incremental --include-rx-names --all-frames -o zero_${n})
  cf_expect(r RC 0)
  cf_same_file(${WORK}/zero_${n} ${f} "zero offset of ${n}")
endforeach()

# -- selection
cf_run(r ls shift ${P} --offset 1,0,0,0,0,0 --points 3,5 --dry-run)
cf_expect(r RC 0 OUT "Points: 2 changed" "P[2:\"approach\"]    GP1  not selected")
# a selection that matches nothing is refused with what the program holds, not an unchanged copy
cf_run(r ls shift ${P} --offset 1,0,0,0,0,0 --group 2 -o none.ls)
cf_expect(r RC 2 EMPTY_OUT ERR "cellframe: error (NotFound): --group 2 matches no point of PICK_PLACE: the program holds 7 positions, P[1] to P[7], in UF 1, 2 with UT 1, groups GP1; 'cellframe ls info FILE' lists them")
cf_not_exists(${WORK}/none.ls "a selection that matches nothing")
cf_run(r ls shift ${P} --offset 1,0,0,0,0,0 --points 8-20 --uframe 1 -o none.ls)
cf_expect(r RC 2 ERR "(NotFound): --points 8-20 --uframe 1 matches no point of PICK_PLACE")
cf_run(r ls shift ${P} --offset 1,0,0,0,0,0 --uframe 1 --points 7 -o none.ls)
cf_expect(r RC 2 ERR "(NotFound): --points 7 --uframe 1 matches no point")
cf_not_exists(${WORK}/none.ls "a selection that matches nothing")
# ... but one that matches only points an edit leaves is not: the report says why
cf_run(r ls shift ${P} --offset 1,0,0,0,0,0 --points 1,6 --dry-run)
cf_expect(r RC 0 OUT "left as is (joint)" "left as is (untaught)" "Points: 0 changed" ERR "no point was selected")

# -- the frame numbers real programs use: 12 points in UF 0 (the base), 40 in UF 1, 2 in UF 3,
# one with UT 24 (beyond UTOOL[10]); refused without a choice, with the count per frame
set(mn "")
set(pos "")
set(in_uf0 1 3 4 10 19 21 22 28 31 32 37 46)
foreach(i RANGE 1 54)
  set(uf 1)
  if(i IN_LIST in_uf0)
    set(uf 0)
  elseif(i GREATER 52)
    set(uf 3)
  endif()
  set(ut 1)
  if(i EQUAL 5)
    set(ut 24)
  endif()
  string(APPEND mn "  ${i}:L P[${i}] 100mm/sec FINE    ;\n")
  string(APPEND pos "P[${i}]{\n   GP1:\n\tUF : ${uf}, UT : ${ut},\t\tCONFIG : 'N U T, 0, 0, 0',\n"
         "\tX =   ${i}00.000  mm,\tY =     0.000  mm,\tZ =   100.000  mm,\n"
         "\tW =   180.000 deg,\tP =     0.000 deg,\tR =     0.000 deg\n};\n")
endforeach()
file(WRITE ${WORK}/frames.ls "/PROG  FRAMES\n/ATTR\n/MN\n${mn}/POS\n${pos}/END\n")
cf_run(r ls shift frames.ls --offset 1,0,0,0,0,0 -o frames_out.ls)
cf_expect(r RC 2 EMPTY_OUT ERR
  "cellframe: error (Ambiguous): the selected points lie in 3 user frames: UF 0 (12 points), UF 1 (40), UF 3 (2); a moved fixture is one UF: give --uframe N, or --all-frames to apply the same offset in each")
cf_not_exists(${WORK}/frames_out.ls "a refused shift")
cf_run(r ls shift frames.ls --offset 1,0,0,0,0,0 --uframe 1 --dry-run --brief)
cf_expect(r RC 0 EMPTY_ERR OUT "Points: 40 changed, 0 unchanged (the shifted values print as before), 14 not selected")
cf_run(r ls shift frames.ls --offset 1,0,0,0,0,0 --uframe 0 --utool 24 -o none.ls)
cf_expect(r RC 2 ERR "--uframe 0 --utool 24 matches no point of FRAMES: the program holds 54 positions, P[1] to P[54], in UF 0, 1, 3 with UT 1, 24, groups GP1")
cf_run(r ls shift frames.ls --offset 1,0,0,0,0,0 --utool 24 --dry-run --brief)
cf_expect(r RC 0 EMPTY_ERR OUT "Points: 1 changed, 0 unchanged (the shifted values print as before), 53 not selected")
cf_run(r ls shift frames.ls --offset 1,0,0,0,0,0 --all-frames --dry-run --brief)
cf_expect(r RC 0 OUT "Points: 54 changed" ERR "applied in UF 0 and UF 1 and UF 3")
cf_run(r ls shift ${SOURCE_DIR}/tests/data/ls/crlf_joint.ls --offset 1,0,0,0,0,0 --dry-run)
cf_expect(r RC 0 OUT "left as is (joint)" "Points: 0 changed")

# -- JSON report
cf_run(j ls shift ${P} --offset 1.2,-0.8,0,0,0,0.3 --uframe 1 --dry-run --json)
cf_expect(j RC 0 EMPTY_ERR)
cf_json_equal("${j_out}" "ls shift" command)
cf_json_type("${j_out}" NULL output)
cf_json_equal("${j_out}" 4 summary Changed)
cf_json_equal("${j_out}" 1 summary Joint)
cf_json_equal("${j_out}" 2 summary NotSelected)
cf_json_near("${j_out}" 1.2 0.000001 offset xyzwpr x)
cf_json_near("${j_out}" 0.3 0.000001 offset xyzwpr r)
cf_json_equal("${j_out}" Changed entries 1 status)
cf_json_near("${j_out}" 300.0 0.000001 entries 1 before x)
cf_json_near("${j_out}" 300.410 0.0006 entries 1 after x)
cf_json_equal("${j_out}" Joint entries 0 status)
cf_json(reason "${j_out}" entries 0 reason)

# -- output policy: never over the input unless --in-place; existing files need --force
cf_run(r ls shift ${P} --offset 1,0,0,0,0,0 -o ${P})
cf_expect(r RC 1 EMPTY_OUT ERR "refusing to overwrite the input file" "--in-place")
cf_run(r ls shift ${P} --offset 1,0,0,0,0,0 -o ./sub/../pick_place.ls)
cf_expect(r RC 1 ERR "refusing to overwrite the input file")
file(MAKE_DIRECTORY ${WORK}/sub)
cf_run(r ls shift ${P} --offset 1,0,0,0,0,0 -o ${WORK}/sub/../pick_place.ls)
cf_expect(r RC 1 ERR "refusing to overwrite the input file")
file(SHA256 ${P} now)
if(NOT now STREQUAL original)
  message(FATAL_ERROR "FAILED: the input was modified")
endif()
file(SHA256 ${WORK}/moved.ls moved_hash)
cf_run(r ls shift ${P} --offset 1,0,0,0,0,0 -o moved.ls)
cf_expect(r RC 1 ERR "moved.ls already exists" "--force")
file(SHA256 ${WORK}/moved.ls moved_now)
if(NOT moved_now STREQUAL moved_hash)
  message(FATAL_ERROR "FAILED: an existing output was replaced without --force")
endif()
cf_run(r ls shift ${P} --offset 1.2,-0.8,0,0,0,0.3 --uframe 1 -o zero.ls --force)
cf_expect(r RC 0)
cf_same_file(${WORK}/zero.ls ${EXPECTED}/pick_place_moved.ls "--force replaces the output")
# a killed write left its temporary (".<name>.tmp-<host>-<pid>-<hex>", fanuc::write_ls): the next
# write to the same output removes it; another output's temporary stays
cmake_host_system_information(RESULT host QUERY HOSTNAME)
string(REGEX REPLACE "[^A-Za-z0-9_]" "" host "${host}")
string(SUBSTRING "${host}" 0 32 host)
if(host STREQUAL "")
  set(host host)
endif()
file(MAKE_DIRECTORY ${WORK}/stale)
file(WRITE ${WORK}/stale/.out.ls.tmp-${host}-2147483647-9f3a2c "partial")
file(WRITE ${WORK}/stale/.other.ls.tmp-${host}-2147483647-9f3a2c "partial")
cf_run(r ls shift ${P} --offset 1.2,-0.8,0,0,0,0.3 --uframe 1 -o stale/out.ls)
cf_expect(r RC 0)
cf_not_exists(${WORK}/stale/.out.ls.tmp-${host}-2147483647-9f3a2c "the temporary of a killed write")
if(NOT EXISTS ${WORK}/stale/.other.ls.tmp-${host}-2147483647-9f3a2c)
  message(FATAL_ERROR "FAILED: another output's temporary was removed")
endif()
cf_same_file(${WORK}/stale/out.ls ${EXPECTED}/pick_place_moved.ls "the write after a killed one")
file(COPY ${DATA}/pick_place.ls DESTINATION ${WORK}/inplace)
cf_run(r ls shift inplace/pick_place.ls --offset 1.2,-0.8,0,0,0,0.3 --uframe 1 --in-place)
cf_expect(r RC 0 OUT "(in place)")
cf_same_file(${WORK}/inplace/pick_place.ls ${EXPECTED}/pick_place_moved.ls "--in-place")
file(GLOB leftovers ${WORK}/inplace/*)
list(LENGTH leftovers n)
if(NOT n EQUAL 1)
  message(FATAL_ERROR "FAILED: the atomic write left files behind: ${leftovers}")
endif()

# -- input errors: exit 2, nothing written
cf_run(r ls shift ${DATA}/malformed.ls --offset 1,0,0,0,0,0 -o from_malformed.ls)
cf_expect(r RC 2 EMPTY_OUT ERR "error (ParseError)" "malformed.ls:55:29:")
cf_not_exists(${WORK}/from_malformed.ls "shift of a malformed program")
cf_run(r ls shift ${WORK}/missing.ls --offset 1,0,0,0,0,0 -o from_missing.ls)
cf_expect(r RC 2 ERR "error (IoError)")
cf_not_exists(${WORK}/from_missing.ls "shift of a missing file")
cf_run(r ls shift ${P} --offset 1,0,0,0,0,0 --uframe 1 -o ${WORK}/no_such_dir/out.ls)
cf_expect(r RC 2 ERR "error (IoError)")
cf_not_exists(${WORK}/no_such_dir "writing into a missing directory")

# -- the help names the selection rule and gives an example
cf_run(r ls shift --help)
cf_expect(r RC 0 OUT "--all-frames" "--uframe N" "a moved fixture is one UF" "matches no point is an error"
          "Example: cellframe ls shift PICK.LS --offset 1.2,-0.8,0,0,0,0.3 --uframe 1 -o PICK_MOVED.LS")

# -- issue 12: other number formats. A pure translation changes only the lines of X Y Z (in their
# tokens' decimals), W P R, joints and zeros keep their text; the inverse gives the file back.
foreach(name six_decimals two_decimals exponents zero_styles)
  set(F ${SOURCE_DIR}/tests/data/ls/${name}.ls)
  cf_run(r ls shift ${F} --offset 1,2,3,0,0,0 --all-frames -o ${name}_t.ls --brief)
  cf_expect(r RC 0)
  cf_changed_lines(changed ${F} ${WORK}/${name}_t.ls)
  file(STRINGS ${WORK}/${name}_t.ls out_lines)
  foreach(n ${changed})
    math(EXPR i "${n} - 1")
    list(GET out_lines ${i} line)
    if(NOT line MATCHES "^\tX = .*\tY = .*\tZ = ")
      cf_fail(r "${name}: a translation changed the line '${line}', which holds no X Y Z")
    endif()
  endforeach()
  if(NOT name STREQUAL "zero_styles")  # its ".000" of Y comes back as an exact 0, "0.000"
    cf_run(r ls shift ${name}_t.ls --offset 1,2,3,0,0,0 --inverse --all-frames -o ${name}_back.ls --brief)
    cf_same_file(${WORK}/${name}_back.ls ${F} "${name}: a translation and its inverse")
  endif()
endforeach()
file(READ ${WORK}/six_decimals_t.ls six)
if(NOT six MATCHES "\tX =  -108\\.314148  mm,\tY =   992\\.000000  mm,\tZ =   683\\.000000  mm,\n\tW =  -180\\.000000 deg")
  cf_fail(r "six decimals stay six, W kept")
endif()
file(READ ${WORK}/zero_styles_t.ls zeros)
if(NOT zeros MATCHES "P =     -\\.000 deg,\tR =    -\\.000 deg" OR NOT zeros MATCHES "J3=     -\\.000 deg")
  cf_fail(r "-.000 kept by a translation")
endif()
# exponents are read (an offline tool's file) and a rotation writes P in its notation
cf_run(r ls shift ${SOURCE_DIR}/tests/data/ls/exponents.ls --offset 0,0,0,5,-3,10 --all-frames -o exp_r.ls --brief)
cf_expect(r RC 0)
file(READ ${WORK}/exp_r.ls expr)
if(NOT expr MATCHES "P =-5\\.618391e\\+00 deg" OR NOT expr MATCHES "J1= 0\\.000000e\\+00  mm")
  cf_fail(r "a rotation writes P in exponent notation, the joint group is kept")
endif()

# ---- a write that fails after the edit prints no report: the program is written on a second thread
# while the report is formatted into memory, and the report is printed only once the file is written
# (/proc/self takes no new file, also for root)
cf_run(wf ls shift ${P} --offset 1,0,0,0,0,0 --all-frames -o /proc/self/x.ls)
cf_expect(wf RC 2 EMPTY_OUT ERR "error (IoError)" "cannot create a temporary file in")
cf_run(wfj ls shift ${P} --offset 1,0,0,0,0,0 --all-frames -o /proc/self/x.ls --json)
cf_expect(wfj RC 2 EMPTY_OUT ERR "error (IoError)")
