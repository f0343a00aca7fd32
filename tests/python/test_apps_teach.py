"""Teaching through the Python bindings: fit_frame, TCP from touches, user frames, against simulated
truth and independent numpy computations (seeded), and every error path."""

import numpy as np
import pytest

import cellframe
from apps_support import (
    SEED,
    chapter_orientations,
    inv,
    matrix,
    pose,
    random_pose_matrix,
    random_rotation,
    random_tool,
    rot,
    touches_for,
)


def kabsch(frame, measured):
    """Independent Kabsch/Umeyama: measured ~ R frame + t."""
    mx, my = frame.mean(axis=0), measured.mean(axis=0)
    S = (measured - my).T @ (frame - mx) / len(frame)
    U, _, Vt = np.linalg.svd(S)
    D = np.diag([1.0, 1.0, np.linalg.det(U) * np.linalg.det(Vt)])
    R = U @ D @ Vt
    return R, my - R @ mx


# ---- fit_frame ------------------------------------------------------------------------------------


@pytest.mark.parametrize("case", range(50))
def test_fit_frame_recovers_a_random_frame_and_agrees_with_numpy_kabsch(case):
    rng = np.random.default_rng(SEED + case)
    T = random_pose_matrix(rng, 1000.0)
    n = int(rng.integers(3, 12))
    frame = rng.uniform(-300, 300, (n, 3))
    measured = (T[:3, :3] @ frame.T).T + T[:3, 3]
    noisy = measured + rng.normal(0, 0.05, measured.shape)
    fit = cellframe.fit_frame(frame, noisy)
    R, t = kabsch(frame, noisy)
    np.testing.assert_allclose(fit.pose.matrix()[:3, :3], R, atol=1e-12)
    np.testing.assert_allclose(fit.pose.matrix()[:3, 3], t, atol=1e-9)
    # residuals: measured − pose·frame, per point
    r = noisy - ((R @ frame.T).T + t)
    np.testing.assert_allclose(fit.residuals, r, atol=1e-9)
    np.testing.assert_allclose(fit.residual_mm, np.linalg.norm(r, axis=1), atol=1e-9)
    assert fit.rms_mm == pytest.approx(np.sqrt(np.mean(np.sum(r * r, axis=1))), abs=1e-9)
    assert fit.max_mm == pytest.approx(np.max(np.linalg.norm(r, axis=1)), abs=1e-9)
    # exact data: the truth to 1e-9 mm
    exact = cellframe.fit_frame(frame, measured)
    np.testing.assert_allclose(exact.pose.matrix(), T, atol=1e-9)


def test_fit_frame_accepts_lists_and_reports_large_residuals():
    frame = [[0, 0, 0], [100, 0, 0], [0, 100, 0], [100, 100, 0]]
    measured = [[0, 0, 0], [100, 0, 0], [0, 100, 0], [100, 100, 3.0]]
    fit = cellframe.fit_frame(frame, measured)
    assert fit.residuals.shape == (4, 3)
    assert [w.kind for w in fit.warnings] == [cellframe.WarningKind.LargeResidual] * len(fit.warnings)
    assert len(fit.warnings) >= 1
    assert "mm" in fit.warnings[0].message
    quiet = cellframe.fit_frame(frame, measured, cellframe.FitFrameOptions(residual_warn_mm=10.0))
    assert quiet.warnings == []


@pytest.mark.parametrize(
    "frame, measured, code",
    [
        (np.zeros((3, 2)), np.zeros((3, 3)), "SizeMismatch"),
        (np.zeros((3, 3, 1)), np.zeros((3, 3)), "SizeMismatch"),
        (np.eye(3), np.eye(4)[:, :3], "SizeMismatch"),
        (np.eye(3)[:2] * 100, np.eye(3)[:2] * 100, "TooFewInputs"),
        ([[0, 0, 0], [1e-3, 0, 0], [0, 1e-3, 0]], [[0, 0, 0], [1e-3, 0, 0], [0, 1e-3, 0]], "CoincidentPoints"),
        ([[0, 0, 0], [100, 0, 0], [200, 0, 0]], [[0, 0, 0], [100, 0, 0], [200, 0, 0]], "CollinearPoints"),
        ([[0, 0, float("nan")], [100, 0, 0], [0, 100, 0]], np.eye(3), "NonFinite"),
        ([[0, 0, float("inf")], [100, 0, 0], [0, 100, 0]], np.eye(3), "NonFinite"),
        ([[0, 0, 2e6], [100, 0, 0], [0, 100, 0]], [[0, 0, 0], [100, 0, 0], [0, 100, 0]], "OutOfRange"),
        (np.array([["a", "b", "c"]] * 3), np.eye(3), "InvalidArgument"),
        ("text", np.eye(3), "InvalidArgument"),
        (np.eye(3, dtype=complex), np.eye(3), "InvalidArgument"),
    ],
)
def test_fit_frame_refuses_bad_input(frame, measured, code):
    with pytest.raises(cellframe.Error) as e:
        cellframe.fit_frame(frame, measured)
    assert e.value.code == code
    assert str(e.value)


def test_options_refuse_unknown_and_bad_fields():
    with pytest.raises(cellframe.Error) as e:
        cellframe.FitFrameOptions(min_spred_mm=1.0)
    assert e.value.code == "InvalidArgument"
    assert "min_spread_mm" in str(e.value)  # the message lists the fields
    pts = np.array([[0, 0, 0], [100, 0, 0], [0, 100, 0.0]])
    with pytest.raises(cellframe.Error) as e:
        cellframe.fit_frame(pts, pts, cellframe.FitFrameOptions(min_spread_mm=-1.0))
    assert e.value.code == "InvalidArgument"
    with pytest.raises(cellframe.Error) as e:
        cellframe.fit_frame(pts, pts, cellframe.FitFrameOptions(min_spread_mm=float("nan")))
    assert e.value.code == "NonFinite"


# ---- TCP from touches --------------------------------------------------------------------------------


@pytest.mark.parametrize("case", range(40))
def test_teach_tool_points_recovers_a_known_tcp_from_simulated_touches(case):
    rng = np.random.default_rng(SEED + 100 + case)
    tool = random_tool(rng)
    ref = np.array([rng.uniform(600, 1400), rng.uniform(-600, 600), rng.uniform(-200, 600)])
    n = 3 + case % 6
    touches = touches_for(tool, ref, chapter_orientations(rng, n))
    # the three input forms: (N, 4, 4), (N, 6) xyzwpr, list of Pose
    as_poses = [cellframe.Pose.from_matrix(T) for T in touches]
    as_xyzwpr = np.array([list(P.xyzwpr()) for P in as_poses])
    for touches_in in (touches, as_xyzwpr, as_poses):
        fit = cellframe.teach_tool_points(touches_in)
        np.testing.assert_allclose(fit.tcp_mm, tool[:3, 3], atol=1e-9)
        np.testing.assert_allclose(fit.flange_T_tool.matrix()[:3, :3], np.eye(3), atol=1e-15)
        np.testing.assert_allclose(fit.base_p_reference, ref, atol=1e-9)
        assert fit.rms_mm < 1e-9 and fit.max_mm < 1e-9
        assert len(fit.touches) == n and fit.residuals.shape == (n, 3) and fit.dof == 3 * n - 6
    if n == 3:
        three = cellframe.teach_tool_three_point(*as_poses)
        np.testing.assert_allclose(three.tcp_mm, tool[:3, 3], atol=1e-9)


@pytest.mark.parametrize("case", range(30))
def test_teach_tool_points_agrees_with_numpy_least_squares_on_noisy_touches(case):
    rng = np.random.default_rng(SEED + 200 + case)
    tool = random_tool(rng)
    ref = np.array([900.0, 100.0, 200.0])
    n = 4 + case % 5
    touches = touches_for(tool, ref, chapter_orientations(rng, n))
    touches[:, :3, 3] += rng.normal(0, 0.05, (n, 3))
    fit = cellframe.teach_tool_points(touches)
    # independent: stack [R_i  -I] [tcp; p] = -t_i and solve by lstsq
    A = np.vstack([np.hstack([T[:3, :3], -np.eye(3)]) for T in touches])
    b = np.concatenate([-T[:3, 3] for T in touches])
    x, *_ = np.linalg.lstsq(A, b, rcond=None)
    np.testing.assert_allclose(fit.tcp_mm, x[:3], atol=1e-9)
    np.testing.assert_allclose(fit.base_p_reference, x[3:], atol=1e-9)
    r = (A @ x - b).reshape(n, 3)  # tip minus reference per touch: R tcp + t − p
    np.testing.assert_allclose(fit.residuals, r, atol=1e-9)
    sigma = np.sqrt(np.sum(r * r) / (3 * n - 6))
    assert fit.sigma_mm == pytest.approx(sigma, rel=1e-9)
    cov = sigma**2 * np.linalg.inv(A.T @ A)
    np.testing.assert_allclose(fit.tcp_covariance_mm2, cov[:3, :3], rtol=1e-6, atol=1e-12)
    np.testing.assert_allclose(fit.tcp_sigma_mm, np.sqrt(np.diag(cov[:3, :3])), rtol=1e-6)
    np.testing.assert_allclose(fit.reference_sigma_mm, np.sqrt(np.diag(cov[3:, 3:])), rtol=1e-6)
    assert all(t.deleted_residual_mm is not None for t in fit.touches)


def test_teach_tool_points_flags_an_outlier():
    rng = np.random.default_rng(SEED + 300)
    tool = random_tool(rng)
    touches = touches_for(tool, np.array([1000.0, 0, 300]), chapter_orientations(rng, 8))
    touches[:, :3, 3] += rng.normal(0, 0.02, (8, 3))
    touches[5, :3, 3] += [3.0, -2.0, 1.0]
    fit = cellframe.teach_tool_points(touches)
    assert [t.outlier for t in fit.touches].index(True) == 5
    assert cellframe.WarningKind.Outlier in [w.kind for w in fit.warnings]


def test_teach_tool_six_point_recovers_tcp_and_orientation():
    rng = np.random.default_rng(SEED + 400)
    tool = random_tool(rng)
    ref = np.array([1000.0, 50.0, 100.0])
    touches = touches_for(tool, ref, chapter_orientations(rng, 4))
    # orientation poses: the tool frame's axes at the orient origin, then pure translations along
    # the tool's +X and +Z by 100 mm
    origin = touches[0]
    base_R_tool = origin[:3, :3] @ tool[:3, :3]
    x_pose = origin.copy()
    x_pose[:3, 3] += 100 * base_R_tool[:, 0]
    z_pose = origin.copy()
    z_pose[:3, 3] += 80 * base_R_tool[:, 2]
    P = cellframe.Pose.from_matrix
    fit = cellframe.teach_tool_six_point(touches, P(origin), P(x_pose), P(z_pose), cellframe.SixPointMethod.XZ)
    np.testing.assert_allclose(fit.flange_T_tool.matrix(), tool, atol=1e-9)
    assert fit.orientation.method == cellframe.SixPointMethod.XZ
    assert fit.orientation.direction_angle_deg == pytest.approx(90.0, abs=1e-9)
    assert fit.orientation.x_move_mm == pytest.approx(100.0, abs=1e-9)
    y_pose = origin.copy()
    y_pose[:3, 3] += 80 * base_R_tool[:, 1]
    fit_xy = cellframe.teach_tool_six_point(touches, P(origin), P(x_pose), P(y_pose), cellframe.SixPointMethod.XY)
    np.testing.assert_allclose(fit_xy.flange_T_tool.matrix(), tool, atol=1e-9)
    assert cellframe.teach_tool_points(touches).orientation is None


def test_teach_tool_refuses_bad_touches():
    rng = np.random.default_rng(SEED + 500)
    tool = random_tool(rng)
    ref = np.array([1000.0, 0, 0])
    good = touches_for(tool, ref, chapter_orientations(rng, 3))

    def code(touches, **kw):
        with pytest.raises(cellframe.Error) as e:
            cellframe.teach_tool_points(touches, **kw)
        assert str(e.value)
        return e.value.code

    assert code(good[:2]) == "TooFewInputs"
    R0 = good[0][:3, :3]
    small = touches_for(tool, ref, [R0, R0 @ rot([1, 0, 0], 10), R0 @ rot([0, 1, 0], 10)])
    assert code(small) == "InsufficientRotation"
    one_axis = touches_for(tool, ref, [R0, R0 @ rot([1, 0, 0], 60), R0 @ rot([1, 0, 0], 120)])
    assert code(one_axis) == "Unobservable"
    bad = good.copy()
    bad[1, 0, 3] = np.nan
    assert code(bad) == "NonFinite"
    bad = good.copy()
    bad[1, 0, 0] = 2.0  # not a rotation
    assert code(bad) == "NotRigid"
    assert code(np.zeros((3, 5))) == "SizeMismatch"
    assert code(np.zeros((3, 3, 3))) == "SizeMismatch"
    assert code([1, 2, 3]) == "SizeMismatch"
    assert code(good, tolerances=cellframe.TeachTolerances(min_rotation_deg=-1.0)) == "InvalidArgument"
    assert code(good, tolerances=cellframe.TeachTolerances(min_rotation_deg=float("inf"))) == "NonFinite"
    with pytest.raises(cellframe.Error) as e:
        cellframe.TeachTolerances(min_rotation=5)
    assert e.value.code == "InvalidArgument"


# ---- user frames ---------------------------------------------------------------------------------


@pytest.mark.parametrize("case", range(40))
def test_user_frames_from_three_and_four_points_recover_the_frame(case):
    rng = np.random.default_rng(SEED + 600 + case)
    T = matrix(random_rotation(rng), rng.uniform(-800, 800, 3))
    R, o = T[:3, :3], T[:3, 3]
    on = lambda x, y: o + R @ np.array([x, y, 0.0])  # noqa: E731 - a point of the frame's XY plane
    three = cellframe.teach_user_frame_three_point(on(0, 0), on(250, 0), on(rng.uniform(-100, 300), 200))
    np.testing.assert_allclose(three.base_T_uf.matrix(), T, atol=1e-9)
    assert three.x_distance_mm == pytest.approx(250.0, abs=1e-9)
    # four-point: orient origin on the X axis, system origin = the frame's origin
    four = cellframe.teach_user_frame_four_point(on(300, 0), on(60, 220), on(60, 0), on(0, 0))
    np.testing.assert_allclose(four.base_T_uf.matrix(), T, atol=1e-9)
    assert four.xy_angle_deg == pytest.approx(90.0, abs=1e-9)
    assert four.origin_shift_mm == pytest.approx(60.0, abs=1e-9)
    assert four.origin_height_mm == pytest.approx(0.0, abs=1e-9)


def test_user_frame_errors_and_warnings():
    o, x = [0, 0, 0], [200, 0, 0]
    skew = cellframe.teach_user_frame_three_point(o, x, [150, 100, 0])
    assert [w.kind for w in skew.warnings] == [cellframe.WarningKind.NotPerpendicular]

    def code(*args):
        with pytest.raises(cellframe.Error) as e:
            cellframe.teach_user_frame_three_point(*args)
        assert str(e.value)
        return e.value.code

    assert code(o, [5, 0, 0], [0, 100, 0]) == "CoincidentPoints"
    assert code(o, x, [400, 1, 0]) == "CollinearPoints"
    assert code(o, x, [0, float("nan"), 0]) == "NonFinite"
    assert code(o, x, [0, 100]) == "SizeMismatch"
    assert code(o, x, "abc") == "InvalidArgument"
    with pytest.raises(cellframe.Error) as e:
        cellframe.teach_user_frame_four_point(x, [0, 100, 0], o, [0, 0, float("inf")])
    assert e.value.code == "NonFinite"
