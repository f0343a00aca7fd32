#!/usr/bin/env python3
"""Fixtures of tests/cli/calibrate.cmake from simulated truth, with their own math (no cellframe).

A simulated LR Mate 200iD differs from its nominal model by known errors (a, d ±1 mm, alpha and
the joint zero offsets ±0.1 deg, Hayati's beta of the parallel J3 ±0.1 deg; none in J1 and in J6's
d and theta, which define the base and flange frames); a tracker stands at a
known pose and measures a reflector on the flange with 0.01 mm of Gaussian noise per coordinate;
a DynaCal cable from a fixed point reads lengths with 0.01 mm of noise. Written to
tests/cli/data/calib/: tracker.csv, cable.csv, too_few.csv, truth.json (the true parameters, by the
names the calibration reports), program.ls (Cartesian points that the TRUE robot reaches at the
joints listed in truth.json "program_joints"); and for three targets measured at each pose
tracker3.csv (with a target column), program_tool.ls (points of a tool UT 1) and truth3.json; and
validation poses not used by any calibration: validation.csv (tracker), validation_cable.csv (cable).
Run: python3 tests/cli/make_calib_fixtures.py
"""
import json, math, os, random

OUT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "data", "calib")
rng = random.Random(2007)

from sim_lrmate import NOMINAL as nominal, apply, fk, mul, perturb, rad, rx, ry, rz, to_xyzwpr, tr, xyzwpr  # noqa: F401

truth = perturb(lambda a: rng.uniform(-a, a))

device_T_base = xyzwpr(2400.0, -350.0, 150.0, 2.0, -1.5, 160.0)
flange_p_target = [18.0, -12.0, 95.0]
anchor, length_offset = [650.0, 250.0, -320.0], -123.4
noise = 0.01

def poses(n):
    out = []
    for _ in range(n):
        j5 = rng.uniform(10, 110) * (1 if rng.random() < 0.5 else -1)
        out.append([rng.uniform(-150, 150), rng.uniform(-40, 80), rng.uniform(-60, 60), rng.uniform(-180, 180), j5, rng.uniform(-180, 180)])
    return out

def f6(v): return "%.6f" % v

def write_tracker(name, qs, prefix="M"):
    with open(os.path.join(OUT, name), "w") as f:
        f.write("# simulated tracker measurements (tests/cli/make_calib_fixtures.py): joints deg, target in the tracker frame mm\n")
        f.write("name,j1,j2,j3,j4,j5,j6,mx,my,mz\n")
        for k, q in enumerate(qs):
            m = apply(device_T_base, apply(fk(truth, q), flange_p_target))
            m = [x + rng.gauss(0, noise) for x in m]
            f.write(",".join([prefix + str(k + 1)] + [f6(x) for x in q] + [f6(x) for x in m]) + "\n")

qs = poses(50)
write_tracker("tracker.csv", qs)
write_tracker("too_few.csv", poses(12))
with open(os.path.join(OUT, "cable.csv"), "w") as f:
    f.write("# simulated DynaCal cable lengths (tests/cli/make_calib_fixtures.py): joints deg, length mm\n")
    f.write("name,j1,j2,j3,j4,j5,j6,length\n")
    for k, q in enumerate(poses(60)):
        p = apply(fk(truth, q), flange_p_target)
        L = math.dist(p, anchor) + length_offset + rng.gauss(0, noise)
        f.write(",".join(["L%d" % (k + 1)] + [f6(x) for x in q] + [f6(L)]) + "\n")

# the true parameters by the calibration's names ("J2 a", "J3 beta", ...)
params = {}
for i, t in enumerate(truth):
    params["J%d a" % (i + 1)] = t["a"]; params["J%d alpha" % (i + 1)] = t["alpha"]
    params["J%d d" % (i + 1)] = t["d"]; params["J%d theta" % (i + 1)] = t["theta"]; params["J%d beta" % (i + 1)] = t["beta"]

# program points the true robot reaches at known joints (flange, UF 0, UT 0)
prog_q = [[10, 20, -10, 30, -60, 40], [-25, 35, 5, -40, -45, 10], [40, 10, 15, 60, -70, -30], [0, 25, -20, 0, -90, 0]]
lines = ["/PROG  CALIB_PROG", "/ATTR", "COMMENT = \"compensation test\";", "/MN"]
for k in range(len(prog_q)):
    lines.append("   %d:L P[%d] 100mm/sec FINE    ;" % (k + 1, k + 1))
lines.append("/POS")
for k, q in enumerate(prog_q):
    v = to_xyzwpr(fk(truth, q))
    lines += ["P[%d]{" % (k + 1), "   GP1:", "\tUF : 0, UT : 0,\t\tCONFIG : 'N U T, 0, 0, 0',",
              "\tX = %.3f  mm,\tY = %.3f  mm,\tZ = %.3f  mm," % tuple(v[:3]),
              "\tW = %.3f deg,\tP = %.3f deg,\tR = %.3f deg" % tuple(v[3:]), "};"]
lines.append("/END")
with open(os.path.join(OUT, "program.ls"), "w") as f:
    f.write("\n".join(lines) + "\n")
with open(os.path.join(OUT, "truth.json"), "w") as f:
    json.dump({"parameters": params, "noise_mm": noise, "program_joints": prog_q,
               "nominal_flange_at_zero": to_xyzwpr(fk(nominal, [0] * 6))}, f, indent=1)

# ---- several targets (its own random generator: the files above stay as they were). The same
# true robot and tracker measure three reflectors on an end-effector plate at each of 45 poses, one
# row per target with the target's number (1, 2, 3) in a column; a second program is taught with a
# tool UT 1 whose TCP is none of the targets (tracker3.csv, program_tool.ls, truth3.json).
rng = random.Random(2612)
targets3 = [[40.0, 0.0, 60.0], [-20.0, 35.0, 60.0], [-20.0, -35.0, 90.0]]
tool3 = [5.0, -10.0, 180.0, 0.0, 30.0, 0.0]
with open(os.path.join(OUT, "tracker3.csv"), "w") as f:
    f.write("# simulated tracker measurements of 3 targets (tests/cli/make_calib_fixtures.py): joints deg, "
            "target number, the target in the tracker frame mm\n")
    f.write("name,j1,j2,j3,j4,j5,j6,target,mx,my,mz\n")
    for k, q in enumerate(poses(45)):
        for t, tp in enumerate(targets3):
            m = apply(device_T_base, apply(fk(truth, q), tp))
            m = [x + rng.gauss(0, noise) for x in m]
            f.write(",".join(["M%d-%d" % (k + 1, t + 1)] + [f6(x) for x in q] + [str(t + 1)] + [f6(x) for x in m]) + "\n")
prog3_q = [[15, 25, -5, 20, -50, 30], [-30, 30, 10, -35, -40, 15], [35, 5, 20, 50, -65, -25]]
lines = ["/PROG  CALIB_TOOL", "/ATTR", "COMMENT = \"compensation, UT 1\";", "/MN", "   1:  UTOOL_NUM=1 ;"]
for k in range(len(prog3_q)):
    lines.append("   %d:L P[%d] 100mm/sec FINE    ;" % (k + 2, k + 1))
lines.append("/POS")
for k, q in enumerate(prog3_q):
    v = to_xyzwpr(mul(fk(truth, q), xyzwpr(*tool3)))
    lines += ["P[%d]{" % (k + 1), "   GP1:", "\tUF : 0, UT : 1,\t\tCONFIG : 'N U T, 0, 0, 0',",
              "\tX = %.3f  mm,\tY = %.3f  mm,\tZ = %.3f  mm," % tuple(v[:3]),
              "\tW = %.3f deg,\tP = %.3f deg,\tR = %.3f deg" % tuple(v[3:]), "};"]
lines.append("/END")
with open(os.path.join(OUT, "program_tool.ls"), "w") as f:
    f.write("\n".join(lines) + "\n")
with open(os.path.join(OUT, "truth3.json"), "w") as f:
    json.dump({"targets": targets3, "utool": tool3, "program_joints": prog3_q}, f, indent=1)
print("nominal flange at zero joints", to_xyzwpr(fk(nominal, [0] * 6)))
# a DynaCal cable to the same three targets in turn (cable3.csv, after the files above)
with open(os.path.join(OUT, "cable3.csv"), "w") as f:
    f.write("# simulated DynaCal cable lengths to 3 targets (tests/cli/make_calib_fixtures.py): joints deg, "
            "target number, length mm\n")
    f.write("name,j1,j2,j3,j4,j5,j6,target,length\n")
    for k, q in enumerate(poses(60)):
        t = k % 3
        p = apply(fk(truth, q), targets3[t])
        L = math.dist(p, anchor) + length_offset + rng.gauss(0, noise)
        f.write(",".join(["L%d" % (k + 1)] + [f6(x) for x in q] + [str(t + 1), f6(L)]) + "\n")
# ---- validation poses (`calibrate --validate`; after the files above, its own generator): the same
# true robot, tracker and reflector at 20 poses not used by any calibration (validation.csv), and
# the same cable at 15 (validation_cable.csv)
rng = random.Random(1512)
write_tracker("validation.csv", poses(20), "V")
with open(os.path.join(OUT, "validation_cable.csv"), "w") as f:
    f.write("# simulated DynaCal cable lengths at validation poses (tests/cli/make_calib_fixtures.py): joints deg, "
            "length mm\n")
    f.write("name,j1,j2,j3,j4,j5,j6,length\n")
    for k, q in enumerate(poses(15)):
        p = apply(fk(truth, q), flange_p_target)
        L = math.dist(p, anchor) + length_offset + rng.gauss(0, noise)
        f.write(",".join(["V%d" % (k + 1)] + [f6(x) for x in q] + [f6(L)]) + "\n")
