# Terminal safety and input limits (issue 13, items 5 and 6): control bytes from a program's
# comments, names and file names never reach the terminal raw (docs/cli.md, "Terminal safety");
# `ls info` of a device without end is refused at the size limit, not read until memory runs out.
include(${CMAKE_CURRENT_LIST_DIR}/cli_lib.cmake)

# ---- input size limit ---------------------------------------------------------------------------
if(EXISTS /dev/zero)
  cf_run(r ls info /dev/zero)
  cf_expect(r RC 2 EMPTY_OUT ERR
    "cellframe: error (ResourceLimit): cannot read '/dev/zero': it is not a regular file (a device or a pipe)"
    "reads at most 268435456 bytes (256 MiB)"
    "check that this is the .LS program you mean")
endif()
cf_run(r ls info ${WORK})
cf_expect(r RC 2 EMPTY_OUT ERR "cellframe: error (IoError): cannot read '" "it is a directory, not an .LS file")

# ---- control bytes ------------------------------------------------------------------------------
string(ASCII 27 esc)
string(ASCII 7 bel)
string(ASCII 127 del)
string(ASCII 155 csi)       # C1 CSI as one ISO-8859-1 byte: some terminals obey it as ESC [
string(ASCII 228 a_latin1)  # ä in ISO-8859-1
file(READ ${DATA}/pick_place.ls text)
foreach(pair
    "COMMENT\t\t= \"pick and place\";|COMMENT\t\t= \"pick${esc}[2J and${bel} place${del}\";"
    "P[3:\"pick\"]|P[3:\"pi${esc}]2:owned${bel}ck\"]"
    "P[2:\"approach\"]|P[2:\"appr${csi}31moach\"]"
    "P[5:\"place\"]|P[5:\"pl${a_latin1}ce\"]"
    "L P[3:pick]|L P[3:pi${esc}7${bel}ck]")
  string(FIND "${pair}" "|" bar)
  string(SUBSTRING "${pair}" 0 ${bar} from)
  math(EXPR after "${bar} + 1")
  string(SUBSTRING "${pair}" ${after} -1 to)
  string(FIND "${text}" "${from}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "FAILED: pick_place.ls lacks '${from}'")
  endif()
  string(REPLACE "${from}" "${to}" text "${text}")
endforeach()
set(HOSTILE "${WORK}/hostile${esc}(0.ls")
file(WRITE "${HOSTILE}" "${text}")

# stdout (stream out) or stderr (err) of `var` holds `fragment` (one fragment per call: the
# escapes hold '[', inside which CMake does not split a list at ';')
function(expect_in var stream fragment)
  string(FIND "${${var}_${stream}}" "${fragment}" pos)
  if(pos EQUAL -1)
    cf_fail(${var} "std${stream} lacks \"${fragment}\"")
  endif()
endfunction()

# no raw control byte (ESC, BEL, DEL, the C1 byte; or those named after `var`) in stdout or
# stderr of `var`
function(expect_no_control var)
  set(bytes esc bel del csi)
  if(ARGN)
    set(bytes ${ARGN})
  endif()
  foreach(stream out err)
    foreach(byte IN LISTS bytes)
      string(FIND "${${var}_${stream}}" "${${byte}}" pos)
      if(NOT pos EQUAL -1)
        cf_fail(${var} "std${stream} holds a raw ${byte} byte at ${pos}")
      endif()
    endforeach()
  endforeach()
endfunction()

cf_run(r ls info "${HOSTILE}")
cf_expect(r RC 0 EMPTY_ERR)
expect_in(r out "Program PICK_PLACE   file ${WORK}/hostile\\x1B(0.ls")
expect_in(r out "comment       \"pick\\x1B[2J and\\x07 place\\x7F\"")
expect_in(r out "P[3:\"pi\\x1B]2:owned\\x07ck\"]")
expect_in(r out "P[2:\"appr\\u009B31moach\"]")
expect_in(r out "P[5:\"pläce\"]")
expect_in(r out "L P[3:pi\\x1B7\\x07ck]")
expect_no_control(r)

# JSON escapes C0 controls by itself (and keeps the text: a program reads it back exactly); DEL
# and U+0080-U+009F are valid JSON characters and stay as they are (docs/cli.md)
cf_run(j ls info "${HOSTILE}" --json)
cf_expect(j RC 0 EMPTY_ERR)
expect_no_control(j esc bel)
cf_json_equal("${j_out}" "pick${esc}[2J and${bel} place${del}" comment)

# the edit report of `ls shift` and its header line with the file name
cf_run(r ls shift "${HOSTILE}" --offset 1,0,0,0,0,0 --uframe 1 --dry-run)
cf_expect(r RC 0 EMPTY_ERR OUT "Dry run: nothing written.")
expect_in(r out "Shift PICK_PLACE (${WORK}/hostile\\x1B(0.ls)")
expect_in(r out "P[3:\"pi\\x1B]2:owned\\x07ck\"]")
expect_in(r out "P[2:\"appr\\u009B31moach\"]")
expect_no_control(r)

# error messages quote file names and arguments escaped too
cf_run(r ls info "${WORK}/missing${esc}[2J.ls")
cf_expect(r RC 2 EMPTY_OUT)
expect_in(r err "cellframe: error (IoError): cannot open '${WORK}/missing\\x1B[2J.ls'")
expect_no_control(r)
cf_run(r ls info "${HOSTILE}" "--${esc}[2J")
cf_expect(r RC 1 EMPTY_OUT ERR "cellframe: usage error: ")
expect_in(r err "\\x1B[2J")
expect_no_control(r)

# ---- number options beyond the plausibility limits (issue 13, item 3) ---------------------------
cf_run(r teach tool ${DATA}/touches_three.csv --residual-warn 1e300)
cf_expect(r RC 1 EMPTY_OUT ERR
  "cellframe: usage error: --residual-warn: 1e300 mm is beyond the plausibility limit of ±1e+06 mm (tol::max_length_mm): check the value and its unit (mm)")
cf_run(r teach tool ${DATA}/touches_three.csv --min-rotation 2e6)
cf_expect(r RC 1 EMPTY_OUT ERR "--min-rotation: 2e6 deg is beyond the plausibility limit of ±1e+06 deg (tol::max_angle_deg)")
cf_run(r teach tool ${DATA}/touches_three.csv --min-rotation inf)
cf_expect(r RC 1 EMPTY_OUT ERR "--min-rotation: 'inf' is not a finite number")
cf_run(r teach frame ${DATA}/uf_three.csv --min-move -1)
cf_expect(r RC 1 EMPTY_OUT ERR "--min-move: -1 mm: it must not be negative" NOT_ERR "1797693")
cf_run(r teach frame ${DATA}/uf_three.csv --min-move 1e6)
cf_expect(r RC 2 EMPTY_OUT ERR "cellframe: error (")  # at the limit: accepted, then no direction point moves 1 km

# bidirectional controls (valid UTF-8, U+202E right-to-left override) are escaped as C1 controls
# are: a name cannot show as another
string(ASCII 226 128 174 rlo)
file(READ ${DATA}/pick_place.ls text)
string(REPLACE "P[3:\"pick\"]" "P[3:\"pi${rlo}kc\"]" text "${text}")
file(WRITE ${WORK}/bidi.ls "${text}")
cf_run(r ls info ${WORK}/bidi.ls)
cf_expect(r RC 0 EMPTY_ERR)
expect_in(r out "P[3:\"pi\\u202Ekc\"]")
string(FIND "${r_out}" "${rlo}" pos)
if(NOT pos EQUAL -1)
  cf_fail(r "stdout holds a raw U+202E")
endif()
