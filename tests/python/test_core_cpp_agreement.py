"""The C++ library and the Python module agree to 1e-12 on shared cases: the C++ executable
tests/python/cpp_reference.cpp prints its results at full precision; the same cases computed
through the bindings (including the vectorised paths) must match."""
import os
import subprocess

import numpy as np
import pytest

import cellframe as cf

# the same list as cpp_reference.cpp
CASES = [
    (550, 0, 300, 180, 0, 90), (0, 0, 0, 0, 0, 0), (12.5, -7.25, 1000, 10, 20, 30),
    (-300, 250, 80, 0, 90, 0), (100, 200, 300, 45, -90, 30), (1, 2, 3, 180, 0, 180),
    (1, 2, 3, -180, 0, -180), (-1e5, 2e5, 3e3, 179.999, 89.999, -0.001),
    (800, -250, -120, 0, 0, 30), (0, 0, 185, 0, 0, 0),
]
JOINTS = [[0, 0, 0, 0, 0, 0], [10, 20, -30, 40, -50, 60], [-45, 35, 15, -120, 30, 170]]


@pytest.fixture(scope="module")
def reference(request):
    exe = os.environ.get("CELLFRAME_CPP_REFERENCE")
    if not exe or not os.path.exists(exe):
        pytest.skip("CELLFRAME_CPP_REFERENCE (build/tests/python_cpp_reference) not given: run through ctest")
    data = os.path.join(os.environ.get("CELLFRAME_TEST_DATA_DIR", "tests/data"), "ls")
    out = subprocess.run([exe, data], check=True, capture_output=True, text=True).stdout
    ref = {}
    for line in out.splitlines():
        parts = line.split(" ")
        # keys have 2 words, ik keys 5 (ik NAME J S CONFIG-LETTERS), shift keys 2
        n = 6 if parts[0] == "ik" else (3 if parts[0] == "fk" else 2)
        if parts[0] == "ik":
            key = " ".join(parts[:4]) + " " + " ".join(parts[4:7])
            vals = parts[7:]
        else:
            key, vals = " ".join(parts[:n]), parts[n:]
        ref[key] = np.array([float(v) for v in vals])
    return ref


def close(a, b):
    a, b = np.asarray(a, dtype=float).ravel(), np.asarray(b, dtype=float).ravel()
    assert a.shape == b.shape
    np.testing.assert_allclose(a, b, rtol=1e-12, atol=1e-12)


def test_poses_and_conversions(reference):
    mats = cf.matrices_from_xyzwpr(np.array(CASES, dtype=float))
    back = cf.xyzwpr_from_matrices(mats)
    for i, v in enumerate(CASES):
        T = cf.Pose.from_xyzwpr(*v)
        close(T.matrix(), reference[f"matrix {i}"])
        close(mats[i], reference[f"matrix {i}"])
        close(list(T.xyzwpr()), reference[f"xyzwpr {i}"])
        close(back[i], reference[f"xyzwpr {i}"])
        close(T.quaternion(), reference[f"quaternion {i}"])
        close(list(cf.to_kuka(T)), reference[f"kuka {i}"])
        close(list(cf.to_ur(T)), reference[f"ur {i}"])
        close(T @ np.array([10.0, -20.0, 30.5]), reference[f"point {i}"])
        close((T @ np.array([[10.0, -20.0, 30.5]] * 4))[2], reference[f"point {i}"])
        close(T.inverse().matrix(), reference[f"inverse {i}"])


@pytest.mark.parametrize("name", ["lrmate200id", "m10ia", "r2000ic165f"])
def test_kinematics(reference, name):
    robot = cf.Robot.preset(name)
    batch_fk = robot.forward(np.array(JOINTS, dtype=float))
    batch_ik = robot.inverse_batch(batch_fk)
    for j, q in enumerate(JOINTS):
        T = robot.forward(q)
        close(T.matrix(), reference[f"fk {name} {j}"])
        close(batch_fk[j], reference[f"fk {name} {j}"])
        sols = robot.inverse(T)
        keys = sorted(k for k in reference if k.startswith(f"ik {name} {j} "))
        assert len(keys) == len(sols) == batch_ik.count[j]
        for s, sol in enumerate(sols):
            key = f"ik {name} {j} {s} {sol.config.to_string()[:5]}"
            close(sol.joints_deg, reference[key])
            close(batch_ik.joints[j, s], reference[key])


def test_shifted_program(reference, ls_dir):
    prog = cf.fanuc.read_ls(ls_dir / "basic_cartesian.ls")
    cf.fanuc.shift(prog, cf.Pose.from_xyzwpr(1.5, -0.8, 0.3, 0.2, -0.1, 0.7))
    numbers, values = prog.cartesian_arrays()
    assert len(numbers) == len([k for k in reference if k.startswith("shift ")])
    for n, v in zip(numbers, values):
        close(v, reference[f"shift P{n}"])
