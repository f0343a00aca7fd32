# Motions whose targets an edit of /POS cannot move: to palletizing points PAL_n[...] (taught in
# /APPL Palletizing[n], kept verbatim) and to position registers PR[x] (their values are on the
# controller). `ls info` counts them; the editing commands name them in one note each on stderr and
# in "motions_not_edited" of --json, exit code unchanged; a program without them gets no note.
include(${CMAKE_CURRENT_LIST_DIR}/cli_lib.cmake)
set(PAL ${SOURCE_DIR}/tests/data/ls/pallet_stack.ls)
set(PICK ${DATA}/pick_place.ls)
set(pal_note "cellframe: note: 2 motions go to palletizing points (PAL_1[A_1], PAL_1[BTM]) whose positions are in /APPL Palletizing[1]: they were not shifted; change the pallet's points on the controller or re-teach them\n")

# -- ls info: the motions to palletizing points are motions, counted and listed
cf_run(r ls info ${PAL})
cf_expect(r RC 0 EMPTY_ERR OUT
  "  /MN           8 instructions, 4 motions (J 3, L 1, C 0, A 0), 2 to a palletizing point\n"
  "     5:J PAL_1[A_1]                                UF 1 UT 2\n"
  "     6:L PAL_1[BTM]                                UF 1 UT 2\n"
  "  /POS          1 positions, P[1] to P[1]\n")
cf_run(j ls info --json ${PAL})
cf_expect(j RC 0 EMPTY_ERR)
cf_json_equal("${j_out}" 4 motions total)
cf_json_equal("${j_out}" 2 motions to_palletizing)
cf_json_equal("${j_out}" 0 motions to_register)
cf_json_equal("${j_out}" PAL motion_lines 1 targets 0 kind)
cf_json_equal("${j_out}" 1 motion_lines 1 targets 0 index)
cf_json_equal("${j_out}" "PAL_1[BTM]" motion_lines 2 targets 0 position)
cf_json_equal("${j_out}" P motion_lines 0 targets 0 kind)
cf_json_equal("${j_out}" "[]" undefined_points)  # PAL_1[...] is no P[1] of /POS

# -- ls shift of the pallet program (a moved fixture in UF 1): P[1] moves, the note names the pallet points
cf_run(r ls shift ${PAL} --offset 10,0,0,0,0,0 --uframe 1 -o moved.ls --brief)
cf_expect(r RC 0 OUT "Points: 1 changed" "Written to moved.ls.")
if(NOT r_err STREQUAL pal_note)
  cf_fail(r "the note on the palletizing points")
endif()
# ... the /APPL block with its pallet points is written as it was
file(READ ${PAL} before)
file(READ ${WORK}/moved.ls after)
string(FIND "${before}" "/MN" at_before)
string(FIND "${after}" "/MN" at_after)
string(SUBSTRING "${before}" 0 ${at_before} appl_before)
string(SUBSTRING "${after}" 0 ${at_after} appl_after)
if(NOT appl_before STREQUAL appl_after)
  message(FATAL_ERROR "FAILED: the shift changed /APPL")
endif()
string(FIND "${after}" "X =   260.000  mm" at)
if(at EQUAL -1)
  message(FATAL_ERROR "FAILED: P[1] was not shifted:\n${after}")
endif()
# ... the same in --json (the note still on stderr)
cf_run(j ls shift ${PAL} --offset 10,0,0,0,0,0 --uframe 1 --dry-run --json)
cf_expect(j RC 0 ERR "2 motions go to palletizing points")
cf_json_equal("${j_out}" 2 motions_not_edited to_palletizing motions)
cf_json_equal("${j_out}" "PAL_1[A_1]" motions_not_edited to_palletizing targets 0)
cf_json_equal("${j_out}" "PAL_1[BTM]" motions_not_edited to_palletizing targets 1)
cf_json_equal("${j_out}" 1 motions_not_edited to_palletizing palletizing 0)
cf_json_equal("${j_out}" 0 motions_not_edited to_register motions)
cf_json_equal("${j_out}" "[]" motions_not_edited to_register targets)
# ... a selection that leaves P[1] out still names them (what the program does is unchanged)
cf_run(r ls shift ${PAL} --offset 10,0,0,0,0,0 --uframe 1 --group 1 --dry-run --brief)
cf_expect(r RC 0 ERR "2 motions go to palletizing points")
# ... and the other editing commands say what they did not do
cf_run(r ls tool-shift ${PAL} --old-tool 0,0,200,0,0,0 --new-tool 1,0,199,0,0,0 --dry-run --brief)
cf_expect(r RC 0 OUT "Points: 1 changed" ERR "whose positions are in /APPL Palletizing[1]: they were not rewritten for the new tool")
cf_run(r ls transfer ${PAL} --base-b-t-base-a 10,0,0,0,0,0 --uframe-a 1=1500,-300,200,0,0,15 --dry-run --brief)
cf_expect(r RC 0 OUT "Points: 1 changed" ERR "they were not transferred")
cf_run(r vision offset --mode fixed --reference 100,50,0 --found 103.2,48.9,1.5 --apply ${PAL} --uframe 1 --dry-run --brief)
cf_expect(r RC 0 ERR "2 motions go to palletizing points (PAL_1[A_1], PAL_1[BTM])")

# -- motions to position registers: their values are on the controller
set(mn "")
set(i 1)
foreach(pr 1 5 1 2 3 9)
  string(APPEND mn "  ${i}:L PR[${pr}] 100mm/sec FINE    ;\n")
  math(EXPR i "${i} + 1")
endforeach()
string(APPEND mn "  ${i}:L P[1] 100mm/sec FINE    ;\n")
file(WRITE ${WORK}/regs.ls "/PROG  REGS\n/ATTR\n/MN\n${mn}/POS\nP[1]{\n   GP1:\n\tUF : 0, UT : 1,\t\tCONFIG : 'N U T, 0, 0, 0',\n\tX =   100.000  mm,\tY =   200.000  mm,\tZ =   300.000  mm,\n\tW =   180.000 deg,\tP =     0.000 deg,\tR =    90.000 deg\n};\n/END\n")
cf_run(r ls shift regs.ls --offset 1,0,0,0,0,0 --dry-run --brief)
cf_expect(r RC 0 OUT "Points: 1 changed")
if(NOT r_err STREQUAL "cellframe: note: 6 motions go to position registers (PR[1], PR[5], PR[2], PR[3], ...): their values are on the controller, not in the program, and were not shifted\n")
  cf_fail(r "the note on the position registers")
endif()
cf_run(j ls shift regs.ls --offset 1,0,0,0,0,0 --dry-run --json)
cf_json_equal("${j_out}" 6 motions_not_edited to_register motions)
cf_json_equal("${j_out}" "PR[9]" motions_not_edited to_register targets 4)  # every one in --json
cf_json_equal("${j_out}" 0 motions_not_edited to_palletizing motions)
cf_run(r ls info regs.ls)
cf_expect(r RC 0 OUT "7 motions (J 0, L 7, C 0, A 0), 6 to a PR\n")
# ... one register: singular
file(WRITE ${WORK}/one_reg.ls "/PROG  ONE\n/MN\n  1:J PR[7:pounce] 50% FINE    ;\n/POS\n/END\n")
cf_run(r ls shift one_reg.ls --offset 1,0,0,0,0,0 --dry-run --brief)
cf_expect(r RC 0 ERR "cellframe: note: 1 motion goes to a position register (PR[7:pounce]): its value is on the controller, not in the program, and was not shifted\n")

# -- neither: no note, and the JSON key says so with zeros
cf_run(r ls shift ${PICK} --offset 1,0,0,0,0,0 --uframe 1 --dry-run)
cf_expect(r RC 0 EMPTY_ERR)
cf_run(j ls shift ${PICK} --offset 1,0,0,0,0,0 --uframe 1 --dry-run --json)
cf_expect(j RC 0 EMPTY_ERR)
cf_json_equal("${j_out}" 0 motions_not_edited to_register motions)
cf_json_equal("${j_out}" 0 motions_not_edited to_palletizing motions)
cf_json_equal("${j_out}" "[]" motions_not_edited to_palletizing palletizing)
