#!/usr/bin/env bash
# Robot calibration and compensation as a robot programmer runs them (docs/cli.md, "Robot
# calibration and compensation"): propose the poses, identify the robot from the tracker's
# measurements, then compensate an offline program with the calibration file. The measurements
# are the simulated ones of the CLI tests (tests/cli/data/calib/). CELLFRAME: the executable
# (default: cellframe); CALIB_DATA: the measurements' directory.
set -euo pipefail
cf="${CELLFRAME:-cellframe}"
data="${CALIB_DATA:-$(dirname "$0")/../../tests/cli/data/calib}"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT

# 1. the poses to run and measure (a joint list; the same every time for one --seed)
"$cf" calibrate plan --robot lrmate200id --count 40 -o "$work/poses.csv" --ls "$work/CAL_POSES.ls" | tail -4
# 2. identify the robot from the tracker positions measured at such poses
"$cf" calibrate --robot lrmate200id "$data/tracker.csv" -o "$work/cal.json"
# 2b. check it at 20 poses that were not measured for the fit: the honest accuracy figure
"$cf" calibrate --robot lrmate200id "$data/tracker.csv" --validate "$data/validation.csv" | sed -n 5,7p
# 3. compensate an offline program: its Cartesian points become what the controller needs
"$cf" ls compensate "$data/program.ls" --robot lrmate200id --calibration "$work/cal.json" -o "$work/PROG_C.LS"
# 4. three targets on the end effector (a column "target"), and a program taught with a tool UT 1:
#    the targets serve the identification, the tool is the TCP of the compensation
"$cf" calibrate --robot lrmate200id "$data/tracker3.csv" -o "$work/cal3.json" | tail -5
"$cf" ls compensate "$data/program_tool.ls" --robot lrmate200id --calibration "$work/cal3.json" \
  --utool 1=5,-10,180,0,30,0 -o "$work/TOOL_C.LS" | tail -2
