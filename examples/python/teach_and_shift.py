#!/usr/bin/env python3
"""Teach a bent tool's TCP from touches, then shift a program's points so the bent tool still
reaches them (chapter §2.1, Eq. 7-10, Table 3).

The tool in UTOOL[1] was taught as 200 mm straight out of the flange. It got bent. The robot touches
one fixed reference point with the bent tool from five approaches (simulated here, with 0.02 mm of
noise on the reported flange poses); teach_tool_points finds the new TCP with its uncertainty. The
program keeps the old UTOOL values; each point is shifted in the tool frame by
tool_offset_in_tool_frame(old, new) (what Tool_Offset,PR[x] would do), so the bent tool's tip lands
on every taught target.

Run: PYTHONPATH=build/python python3 examples/python/teach_and_shift.py [program.ls [out.ls]]
The script checks the physics on a list of cellframe.CartesianPoint (the bent tip lands on every
target), then applies the same shift to the UT 2 points of an .LS program (default:
tests/data/ls/basic_cartesian.ls, written to a temporary directory) with cellframe.fanuc."""

import os
import sys
import tempfile

import numpy as np

import cellframe

rng = np.random.default_rng(7)


def rot(axis, deg):
    k = np.asarray(axis, float) / np.linalg.norm(axis)
    a = np.radians(deg)
    K = np.array([[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]])
    return np.eye(3) + np.sin(a) * K + (1 - np.cos(a)) * K @ K


def matrix(R, t):
    M = np.eye(4)
    M[:3, :3], M[:3, 3] = R, t
    return M


# ---- the cell (simulated truth) ----------------------------------------------------------------
old_tool = cellframe.Pose.from_xyzwpr(0, 0, 200, 0, 0, 0)  # UTOOL[1] as the controller holds it
bent_tool = cellframe.Pose.from_xyzwpr(1.6, -2.3, 198.4, 0, 0, 0)  # the real tool now (unknown)
reference = np.array([1050.0, -120.0, 240.0])  # a fixed pointer tip on the table, in R

# five touches: flange z down, then rotated about the flange x and y axes and two more ways
down = rot([1, 0, 0], 180)
orientations = [down, down @ rot([1, 0, 0], 95), down @ rot([0, 1, 0], -70), down @ rot([1, 1, 0], 60), down @ rot([0, 1, 1], -55)]
touches = []
for R in orientations:
    base_T_tip = matrix(R @ bent_tool.matrix()[:3, :3], reference)
    base_T_flange = base_T_tip @ np.linalg.inv(bent_tool.matrix())
    base_T_flange[:3, 3] += rng.normal(0.0, 0.02, 3)  # controller repeatability
    touches.append(base_T_flange)
touches = np.array(touches)  # (5, 4, 4): flange poses as the controller reports them

# ---- teach ---------------------------------------------------------------------------------------
fit = cellframe.teach_tool_points(touches)
print("taught TCP (mm):        ", np.round(fit.tcp_mm, 3))
print("1-sigma of the TCP (mm):", np.round(fit.tcp_sigma_mm, 3))
print("residual per touch (mm):", np.round(fit.residual_mm, 3), " rms", round(fit.rms_mm, 3))
print("sigma per coordinate:    %.3f mm, condition number %.2f" % (fit.sigma_mm, fit.condition_number))
for w in fit.warnings:
    print("warning:", w.kind.name, "-", w.message)
assert np.linalg.norm(fit.tcp_mm - bent_tool.translation) < 0.1

# the new tool keeps the old tool's orientation (the TCP methods give the origin only)
new_tool = cellframe.Pose.from_matrix(matrix(old_tool.matrix()[:3, :3], fit.tcp_mm))
shift = cellframe.tool_offset_in_tool_frame(old_tool, new_tool)
print("shift in the tool frame: ", shift)

# ---- the shifted points reach the targets with the bent tool ---------------------------------------
frames = cellframe.FrameTable()
frames.set_utool(1, old_tool)
program = [
    cellframe.CartesianPoint(cellframe.Pose.from_xyzwpr(900, 100 * i, 300, 180, 0, 30 * i), uframe=0, utool=1, comment="P[%d]" % (i + 1))
    for i in range(4)
]
register = cellframe.PositionRegister.cartesian(shift)
shifted = [cellframe.apply_tool_offset(p, register) for p in program]
for before, after in zip(program, shifted):
    # executed with the OLD UTOOL values, the flange goes to P' · old⁻¹; the bent tool's tip is
    # then at P' · old⁻¹ · new, which must be the taught target P (up to the teaching error)
    tip = after.uf_T_tool.matrix() @ np.linalg.inv(old_tool.matrix()) @ bent_tool.matrix()
    miss = np.linalg.norm(tip[:3, 3] - before.uf_T_tool.translation)
    print("%-5s %s -> %s  (bent tip misses the target by %.3f mm)" % (before.comment, before.uf_T_tool, after.uf_T_tool, miss))
    assert miss < 0.1

# ---- the same shift on a FANUC program (its points taught with UT 2) -------------------------------
from cellframe import fanuc  # noqa: E402

here = os.path.dirname(os.path.abspath(__file__))
src = sys.argv[1] if len(sys.argv) > 1 else os.path.join(here, "..", "..", "tests", "data", "ls", "basic_cartesian.ls")
out = sys.argv[2] if len(sys.argv) > 2 else os.path.join(tempfile.mkdtemp(), os.path.basename(src))
program = fanuc.read_ls(src)
report = fanuc.tool_shift(program, shift, fanuc.PointSelection(utool=2))
fanuc.write_ls(program, out)
print("shifted", report.count(fanuc.EditStatus.Changed), "points of", src, "->", out)
for e in report.changed:
    print("  P[%d] %s -> %s" % (e.point, cellframe.format_xyzwpr(e.before), cellframe.format_xyzwpr(e.after)))
    # the tool shift is P' = P @ shift, as written (3 decimals)
    expected = cellframe.Pose.from_xyzwpr(e.before) @ shift
    assert cellframe.translation_distance_mm(cellframe.Pose.from_xyzwpr(e.after), expected) < 2e-3
print("ok")
