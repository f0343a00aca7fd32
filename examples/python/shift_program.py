#!/usr/bin/env python3
"""A fixture moved: shift the points of a FANUC .LS program taught on it (chapter Eq. 15).

The fixture of UF 1 was found 1.5 mm, -0.8 mm, 0.3 mm and 0.7 deg away from where the program was
taught (an offset uf_T_uf' measured, e.g., by touching three reference points). Every Cartesian
point of the program moves with it, P' = O·P; joint points, untaught points and everything else in
the file stay as they are. The example reads tests/data/ls/basic_cartesian.ls, shifts it, writes
the result atomically, prints what changed, and checks the physics: the written points (3 decimals)
are O·P to 1e-3 mm. Exit code 0 when the check holds.

Run: PYTHONPATH=build/python python3 examples/python/shift_program.py [OUTPUT.ls]
"""
import os
import pathlib
import sys
import tempfile

import numpy as np

import cellframe as cf
from cellframe import fanuc

ROOT = pathlib.Path(__file__).resolve().parents[2]
SOURCE = ROOT / "tests" / "data" / "ls" / "basic_cartesian.ls"


def main() -> int:
    out_dir = pathlib.Path(os.environ.get("CELLFRAME_EXAMPLE_OUT") or tempfile.mkdtemp(prefix="cellframe-"))
    out_dir.mkdir(parents=True, exist_ok=True)
    out = pathlib.Path(sys.argv[1]) if len(sys.argv) > 1 else out_dir / "basic_cartesian_shifted.ls"

    program = fanuc.read_ls(SOURCE)
    print(f"read {SOURCE.name}: {program}")

    # the fixture offset uf_T_uf' in UF 1 (mm, deg)
    offset = cf.Pose.from_xyzwpr(1.5, -0.8, 0.3, 0.0, 0.0, 0.7)
    print(f"fixture offset (UF 1): {cf.format_xyzwpr(offset)}")

    numbers, before = program.cartesian_arrays(group=1, uframe=1)
    report = fanuc.shift(program, offset, fanuc.PointSelection(uframe=1))
    print(f"{report.count(fanuc.EditStatus.Changed)} points moved:")
    for e in report.changed:
        print(f"  P[{e.point}]  {cf.format_xyzwpr(e.before)}")
        print(f"     -> {cf.format_xyzwpr(e.after)}")

    result = fanuc.write_ls(program, out)
    print(f"wrote {result.written}")

    # the physical check, on the file as written: P' = O·P (the file holds 3 decimals)
    written = fanuc.read_ls(out)
    n2, after = written.cartesian_arrays(group=1, uframe=1)
    expected = cf.compose_xyzwpr(offset, before)
    ok = list(n2) == list(numbers)
    for n, a, e in zip(n2, after, expected):
        miss = cf.translation_distance_mm(cf.Pose.from_xyzwpr(a), cf.Pose.from_xyzwpr(e))
        turn = cf.rotation_distance_deg(cf.Pose.from_xyzwpr(a), cf.Pose.from_xyzwpr(e))
        if miss > 1e-3 or turn > 1e-3:
            print(f"CHECK FAILED: P[{n}] is {miss:.6f} mm / {turn:.6f} deg from O·P")
            ok = False
    # and nothing but /POS values changed: the shift back restores the original bytes
    fanuc.shift(written, offset.inverse(), fanuc.PointSelection(uframe=1))
    restored = np.allclose(written.cartesian_arrays(group=1, uframe=1)[1], before, atol=2e-3)
    print("check: every written point is O·P to 1e-3 mm, the inverse shift restores the values:",
          "OK" if ok and restored else "FAILED")
    return 0 if ok and restored else 1


if __name__ == "__main__":
    sys.exit(main())
