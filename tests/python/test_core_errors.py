"""Every error path of the core bindings: cellframe.Error with .code and a message that says the
value found and what is expected; never a crash, never NaN."""
import numpy as np
import pytest

import cellframe as cf

fanuc = cf.fanuc
NAN, INF = float("nan"), float("inf")


def raises(code, fn, *args, match=None, **kwargs):
    with pytest.raises(cf.Error) as e:
        fn(*args, **kwargs)
    assert e.value.code == code, str(e.value)
    if match:
        assert match in str(e.value), str(e.value)
    return e.value


def test_error_is_an_exception_with_a_code():
    assert issubclass(cf.Error, Exception)
    e = raises("NonFinite", cf.Pose.from_xyzwpr, NAN, 0, 0, 0, 0, 0)
    assert "NaN" in str(e)


@pytest.mark.parametrize("bad", [NAN, INF, -INF])
@pytest.mark.parametrize("index", range(6))
def test_non_finite_xyzwpr(bad, index):
    v = [0.0] * 6
    v[index] = bad
    raises("NonFinite", cf.Pose.from_xyzwpr, *v)
    raises("NonFinite", cf.Pose.from_xyzwpr, v)
    raises("NonFinite", cf.matrices_from_xyzwpr, np.array([[0.0] * 6, v]), match="row 1")


def test_out_of_range():
    raises("OutOfRange", cf.Pose.from_xyzwpr, 2e6, 0, 0, 0, 0, 0, match="mm")
    raises("OutOfRange", cf.Pose.from_xyzwpr, 0, 0, 0, 0, 0, 2e6, match="deg")
    raises("OutOfRange", cf.Pose.from_translation, [0, 0, 1e7])


def test_point_arrays():
    T = cf.Pose.from_xyzwpr(1, 2, 3, 4, 5, 6)
    pts = np.zeros((5, 3))
    pts[3, 1] = NAN
    raises("NonFinite", T.__matmul__, pts, match="row 3, y is NaN")
    pts[3, 1] = -INF
    raises("NonFinite", cf.transform_points, T, pts, match="-infinity")
    pts[3, 1] = 1e308  # finite, but the product could overflow: refused as the library refuses such lengths
    raises("OutOfRange", T.__matmul__, pts, match="row 3, y is")
    raises("SizeMismatch", T.__matmul__, np.zeros((5, 4)), match="(N, 3)")
    raises("SizeMismatch", T.__matmul__, np.zeros(()))
    raises("InvalidArgument", T.__matmul__, [[1, 2, 3], [1, 2]])
    raises("InvalidArgument", T.__matmul__, None)
    raises("SizeMismatch", T.__matmul__, np.zeros((2, 5, 3)))
    raises("SizeMismatch", T.__matmul__, [1, 2])
    raises("InvalidArgument", T.__matmul__, np.array([["a", "b", "c"]]), match="dtype")
    raises("InvalidArgument", T.__matmul__, np.array([1 + 1j, 2, 3]), match="dtype")
    raises("InvalidArgument", T.__matmul__, np.array([object(), 1, 2], dtype=object))
    raises("InvalidArgument", T.__matmul__, "xyz")
    raises("InvalidArgument", T.__matmul__, {"x": 1})
    raises("SizeMismatch", T.rotate, np.zeros(4))


def test_matrices():
    raises("SizeMismatch", cf.Pose.from_matrix, np.eye(3), match="4x4")
    M = np.eye(4)
    M[0, 0] = 2
    raises("NotRigid", cf.Pose.from_matrix, M)
    raises("NotRigid", cf.xyzwpr_from_matrices, np.stack([np.eye(4), M]), match="row 1")
    M = np.eye(4)
    M[1, 2] = NAN
    raises("NonFinite", cf.Pose.from_matrix, M)
    raises("NonFinite", cf.xyzwpr_from_matrices, M[None])
    raises("NotRigid", cf.Pose.project_from_matrix, np.zeros((4, 4)))
    raises("NotRigid", cf.Pose.from_rotation_translation, np.diag([1, 1, -1]), [0, 0, 0])
    raises("SizeMismatch", cf.Pose.from_rotation_translation, np.eye(4), [0, 0, 0])
    raises("InvalidArgument", cf.Pose.from_quaternion, [0, 0, 0, 0], [0, 0, 0], match="zero")
    raises("SizeMismatch", cf.Pose.from_quaternion, [1, 0, 0], [0, 0, 0], match="w, x, y, z")
    raises("SizeMismatch", cf.Pose.from_xyzwpr, [1, 2, 3])


def test_vendor_values():
    raises("NonFinite", cf.from_kuka, cf.KukaXyzabc(NAN))
    raises("InvalidArgument", cf.from_abb, cf.AbbPose(0, 0, 0, 2, 0, 0, 0), match="norm")
    raises("InvalidArgument", cf.KukaXyzabc, q=1)
    raises("SizeMismatch", cf.KukaXyzabc, 1, 2, 3, 4, 5, 6, 7)


def test_frames_and_points():
    raises("MalformedConfig", cf.Config.parse, "N X T, 0, 0, 0")
    raises("MalformedConfig", cf.Config, "")
    t = cf.FrameTable()
    raises("OutOfRange", t.uframe, 10, match="UFRAME")
    raises("OutOfRange", t.set_utool, 0, cf.Pose())
    raises("OutOfRange", t.set_utool, 11, cf.Pose())
    raises("WrongKind", t.set_uframe, 1, cf.PositionRegister.joint(cf.JointPoint([0] * 6)))
    raises("WrongKind", lambda: cf.PositionRegister.joint(cf.JointPoint([0] * 6)).pose)
    raises("InvalidArgument", cf.JointPoint, [0] * 10)
    raises("NonFinite", cf.JointPoint, [0, NAN])
    raises("NonFinite", cf.CartesianPoint, cf.Pose(), extended_axes=[INF])


def test_robots():
    raises("NotFound", cf.Robot.preset, "lrmate", match="lrmate200id (fanuc_lrmate_200id), m10ia")
    r = cf.Robot.preset("lrmate200id")
    raises("SizeMismatch", r.forward, [0, 0, 0, 0, 0], match="J1..J6")
    raises("SizeMismatch", r.forward, np.zeros((3, 5)))
    raises("NonFinite", r.forward, [0, 0, NAN, 0, 0, 0])
    q = np.zeros((4, 6))
    q[2, 5] = INF
    raises("NonFinite", r.forward, q, match="row 2")
    raises("OutOfRange", r.forward, [0, 0, 0, 0, 0, 2e6])
    raises("InvalidArgument", r.forward, ["a"] * 6)
    raises("SizeMismatch", r.inverse_batch, np.zeros((2, 3, 3)))
    raises("NotRigid", r.inverse_batch, np.zeros((2, 4, 4)), match="row 0")
    raises("Unreachable", r.solve, np.stack([r.forward(np.zeros(6)).matrix(), cf.Pose.from_translation([9000, 0, 0]).matrix()]),
           cf.Config("N U T, 0, 0, 0"), match="row 1")
    raises("InvalidArgument", cf.plan_joint_move, r, np.zeros(6), np.ones(6), 150)
    model = r.model
    model.geometry.c2 = 0
    raises("InvalidArgument", cf.Robot, model)


def test_ls_errors(ls_dir, tmp_path):
    raises("ParseError", fanuc.parse_ls, "not a program", "bad.ls", match="bad.ls:1")
    raises("InvalidArgument", fanuc.parse_ls, 12)
    raises("IoError", fanuc.read_ls, tmp_path / "missing.ls")
    prog = fanuc.read_ls(ls_dir / "basic_cartesian.ls")
    raises("NotFound", prog.position, 99)
    raises("NotFound", fanuc.shift, prog, cf.Pose(), fanuc.PointSelection(uframe=7), match="UF")
    raises("InvalidArgument", fanuc.parse_point_numbers, "3-1")
    raises("InvalidArgument", fanuc.PointSelection, numbers=[(5, 2)])
    raises("SizeMismatch", fanuc.shift, prog, np.eye(3))
    multi = fanuc.read_ls(ls_dir / "multigroup.ls")
    s = fanuc.PointSelection()
    try:
        fanuc.check_selection(multi, s, fanuc.FrameScope.OneUframe)
    except cf.Error as e:
        assert e.code == "Ambiguous"
    raises("OutOfRange", fanuc.reexpress, prog, 12, 0, cf.FrameTable())
    raises("WrongKind", fanuc.read_ls(ls_dir / "crlf_joint.ls").cartesian_point,
           fanuc.read_ls(ls_dir / "crlf_joint.ls").point_numbers[0])


BAD_INPUTS = [None, "x", 1.5, [], [[]], [1, 2], [[1, 2, 3], [1, 2]], np.zeros(()), np.zeros((0,)),
              np.full(3, NAN), np.full((2, 3), INF), np.full(6, NAN), np.full((4, 4), NAN), np.zeros((4, 4)),
              np.full((2, 6), 1e300), np.array(["a"] * 6), np.zeros(6, dtype=complex), {"a": 1}, object()]


def test_no_bad_input_crashes_or_returns_nan():
    """Every array-taking entry point, every bad input: cellframe.Error (or TypeError for an object of
    an unrelated type), never a crash, never a result holding NaN."""
    robot = cf.Robot.preset("lrmate200id")
    T = cf.Pose.from_xyzwpr(1, 2, 3, 4, 5, 6)
    calls = [
        lambda a: T @ a, lambda a: T.rotate(a), lambda a: cf.transform_points(T, a), lambda a: cf.Pose(a),
        lambda a: cf.Pose.from_xyzwpr(a), lambda a: cf.Pose.from_matrix(a), lambda a: cf.Pose.from_translation(a),
        lambda a: cf.Pose.project_from_matrix(a), lambda a: cf.Pose.from_quaternion(a, [0, 0, 0]),
        lambda a: cf.matrices_from_xyzwpr(a), lambda a: cf.xyzwpr_from_matrices(a), lambda a: cf.compose_xyzwpr(T, a),
        lambda a: robot.forward(a), lambda a: cf.fk(robot, a), lambda a: robot.inverse_batch(a),
        lambda a: cf.ik(robot, a), lambda a: robot.config_of(a), lambda a: robot.solve(a, cf.Config()),
        lambda a: robot.solve_nearest(T, a), lambda a: robot.singularity_distances(a),
        lambda a: cf.JointPoint(a), lambda a: cf.Xyzwpr.from_array(a), lambda a: cf.circle_through(a, [0, 0, 1], [1, 0, 0]),
        lambda a: cf.fanuc.parse_ls(a), lambda a: cf.fanuc.PointSelection(numbers=a),
    ]
    for call in calls:
        for a in BAD_INPUTS:
            try:
                out = call(a)
            except (cf.Error, TypeError):
                continue
            values = out.matrix() if isinstance(out, cf.Pose) else out
            if isinstance(values, np.ndarray) and values.dtype.kind == "f":
                assert np.all(np.isfinite(values)), (call, a)
