"""Value types pickle and copy (multiprocessing, caching): every field comes back exactly, and a
tampered state is refused with cellframe.Error instead of giving a half-built object."""
import copy
import pickle

import numpy as np
import pytest

import cellframe as cf


def roundtrips(obj):
    """pickle (every protocol), copy and deepcopy of obj."""
    out = [pickle.loads(pickle.dumps(obj, protocol=p)) for p in range(2, pickle.HIGHEST_PROTOCOL + 1)]
    return out + [copy.copy(obj), copy.deepcopy(obj)]


def test_cartesian_point():
    T = cf.Pose.from_xyzwpr(cf.Xyzwpr(12.5, -3.25, 900.125, 179.999, -89.5, 45.0))
    p = cf.CartesianPoint(T, 3, 7, cf.Config.parse("F D B, 1, 0, -1"), [1250.5, -3.0], "pick")
    for r in roundtrips(p):
        assert np.array_equal(r.uf_T_tool.matrix(), T.matrix())
        assert (r.uframe, r.utool, r.config.to_string(), r.extended_axes, r.comment) == (
            3, 7, "F D B, 1, 0, -1", [1250.5, -3.0], "pick")


def test_joint_point_and_registers():
    j = cf.JointPoint([10.0, -20.0, 30.5, 0.0, -90.0, 360.0], [100.0], "home")
    for r in roundtrips(j):
        assert (r.joints, r.extended_axes, r.comment) == (j.joints, [100.0], "home")
    T = cf.Pose.from_xyzwpr(cf.Xyzwpr(1, 2, 3, 4, 5, 6))
    pr = cf.PositionRegister.cartesian(T, cf.Config.parse("N U T, 0, 1, 0"), [7.5])
    for r in roundtrips(pr):
        assert r.is_cartesian and np.array_equal(r.pose.matrix(), T.matrix())
        assert r.config.to_string() == "N U T, 0, 1, 0" and r.extended_axes == [7.5]
    prj = cf.PositionRegister.joint(j)
    for r in roundtrips(prj):
        assert not r.is_cartesian and r.joints.joints == j.joints


def test_frame_table_keeps_every_frame():
    rng = np.random.default_rng(11)
    t = cf.FrameTable()
    frames = {}
    for i in range(1, 10):
        frames[("uf", i)] = cf.Pose.from_xyzwpr(cf.Xyzwpr(*rng.uniform(-1000, 1000, 3), *rng.uniform(-180, 180, 3)))
        t.set_uframe(i, frames[("uf", i)])
    for k in range(1, 11):
        frames[("ut", k)] = cf.Pose.from_xyzwpr(cf.Xyzwpr(*rng.uniform(-300, 300, 3), *rng.uniform(-180, 180, 3)))
        t.set_utool(k, frames[("ut", k)])
    for r in roundtrips(t):
        for (kind, n), T in frames.items():
            got = r.uframe(n) if kind == "uf" else r.utool(n)
            assert np.array_equal(got.matrix(), T.matrix()), (kind, n)


def test_robot_pickles_through_its_model_file():
    for name in cf.Robot.preset_names():
        robot = cf.Robot.preset(name)
        q = [10.0, 20.0, -30.0, 40.0, -50.0, 60.0]
        for r in roundtrips(robot):
            assert r.name == robot.name
            assert np.allclose(r.forward(q).matrix(), robot.forward(q).matrix(), atol=1e-9, rtol=0)


def test_program_pickles_as_its_text(ls_dir):
    prog = cf.fanuc.read_ls(ls_dir / "basic_cartesian.ls")
    g = prog.position(3).group(1)
    v = g.xyzwpr
    v.x += 1.5
    g.xyzwpr = v
    text = cf.fanuc.to_ls_bytes(prog)
    for r in roundtrips(prog):
        assert cf.fanuc.to_ls_bytes(r) == text
        assert r.source_name == prog.source_name
    # unchanged: byte for byte the file
    orig = cf.fanuc.read_ls(ls_dir / "german_latin1.ls")
    for r in roundtrips(orig):
        assert cf.fanuc.to_ls_bytes(r) == (ls_dir / "german_latin1.ls").read_bytes()


@pytest.mark.parametrize("cls, state", [
    (cf.CartesianPoint, (cf.Pose(), 0, 0, cf.Config())),
    (cf.CartesianPoint, (cf.Pose(), 0, 0, cf.Config(), [float("nan")], "")),
    (cf.JointPoint, ([1.0, 2.0],)),
    (cf.JointPoint, ([float("nan")], [], "")),
    (cf.PositionRegister, (True, cf.Pose())),
    (cf.FrameTable, ([cf.Pose()] * 3, [cf.Pose()] * 10)),
])
def test_tampered_states_are_refused(cls, state):
    obj = cls.__new__(cls)
    with pytest.raises(cf.Error):
        obj.__setstate__(state)
