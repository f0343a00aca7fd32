"""Calibration through the Python bindings: a simulated robot with known kinematic errors (modified DH
forward kinematics in numpy, tests/python/apps_support.py) measured by a tracker; the library
identifies it from numpy arrays and must recover the errors; compensation must put the true robot on
the targets; every error path of the numpy boundary."""

import numpy as np
import pytest

import cellframe
from apps_support import SEED, SimRobot, inv, matrix, random_poses, robot, singularity_distances

P = cellframe.Pose.from_matrix


@pytest.fixture(scope="module")
def lrmate():
    return robot("lrmate200id")


@pytest.fixture(scope="module")
def sim(lrmate):
    rng = np.random.default_rng(SEED + 2000)
    cell = SimRobot(lrmate, rng)
    poses = random_poses(rng, 40)
    cal = cellframe.calibrate(lrmate, poses, device_p=cell.device_p(poses))
    return cell, cal, rng


def test_numpy_dh_model_agrees_with_the_robot_and_the_library_chain(lrmate):
    rng = np.random.default_rng(SEED + 2001)
    cell = SimRobot(lrmate, rng)
    chain = cellframe.dh_chain_of(lrmate)
    for q in random_poses(rng, 20):
        np.testing.assert_allclose(cell.base_T_flange(q, truth=False), lrmate.forward(q).matrix(), atol=1e-9)
        np.testing.assert_allclose(chain.forward(q).matrix(), lrmate.forward(q).matrix(), atol=1e-9)


def test_noise_free_tracker_data_recover_the_kinematic_errors(sim):
    cell, cal, rng = sim
    assert cal.kind == cellframe.MeasurementKind.Position
    assert cal.rms_mm < 1e-7 and cal.max_mm < 1e-7
    assert cal.nominal.stats.rms_mm > 0.3  # the errors were there before calibration
    assert cal.residuals.shape == (40, 3) and cal.residual_mm.shape == (40,)
    # the identifiable joint parameters of J2..J6 are gauge-free: they must equal the truth
    column = {
        cellframe.ParameterKind.LinkLength: 0,
        cellframe.ParameterKind.LinkTwist: 1,
        cellframe.ParameterKind.JointDistance: 2,
        cellframe.ParameterKind.JointOffset: 3,
        cellframe.ParameterKind.ParallelTwist: 4,
    }
    checked = 0
    for p in cal.parameters:
        if p.identified and p.joint >= 2 and p.kind in column:
            assert p.value == pytest.approx(cell.truth[p.joint - 1, column[p.kind]], abs=1e-7), p.name
            checked += 1
    assert checked >= 15
    unidentifiable = {p.name for p in cal.parameters if not p.identifiable}
    assert unidentifiable == {"J1 a", "J1 alpha", "J1 d", "J1 theta", "J6 d", "J6 theta"}
    for p in cal.parameters:
        if not p.identified:
            assert p.value == p.nominal and p.std_dev == 0.0 and p.reason
    assert len(cal.estimated) == 27
    assert cal.parameter("J1 theta").status == cellframe.ParameterStatus.Unidentifiable
    assert cal.parameter("no such parameter") is None
    # the model predicts validation poses: vectorised (N, 6) -> (N, 3) and single (6,) -> (3,)
    validation = random_poses(rng, 50)
    truth = cell.device_p(validation)
    np.testing.assert_allclose(cal.predict(validation), truth, atol=1e-6)
    np.testing.assert_allclose(cal.predict(validation[0]), truth[0], atol=1e-6)
    stats = cellframe.evaluate(cal, validation, device_p=truth)
    assert stats.max_mm < 1e-6 and stats.error_mm.shape == (50,)
    before = cellframe.evaluate(cal, validation, device_p=truth, model=cellframe.ModelChoice.Nominal)
    assert before.rms_mm > 0.3
    # the model's queries agree with each other: predict = device_T_base · base_T_flange(q) · target
    q = validation[7]
    base_p = cal.base_T_flange(q).matrix() @ np.append(cal.flange_p_targets[0], 1.0)
    np.testing.assert_allclose(cal.base_p_target(q), base_p[:3], atol=1e-9)
    np.testing.assert_allclose(cal.predict(q), (cal.device_T_base.matrix() @ base_p)[:3], atol=1e-9)
    np.testing.assert_allclose(cal.base_p_target(validation)[7], base_p[:3], atol=1e-9)
    # covariance and correlation consistent
    L = len(cal.estimated)
    assert cal.covariance.shape == (L, L) and cal.correlation.shape == (L, L)
    np.testing.assert_allclose(np.diag(cal.correlation), 1.0, atol=1e-12)


def test_noisy_data_predict_within_the_noise_and_sigma_matches(lrmate):
    rng = np.random.default_rng(SEED + 2002)
    cell = SimRobot(lrmate, rng)
    poses = random_poses(rng, 60)
    cal = cellframe.calibrate(lrmate, poses, device_p=cell.device_p(poses, rng, 0.02))
    assert cal.sigma_mm == pytest.approx(0.02, rel=0.35)
    validation = random_poses(rng, 50)
    err = np.linalg.norm(cal.predict(validation) - cell.device_p(validation), axis=1)
    assert np.sqrt(np.mean(err**2)) < 0.05
    for p in cal.parameters:
        if p.identified:
            assert p.std_dev > 0


def test_cable_lengths_identify_the_model(lrmate):
    rng = np.random.default_rng(SEED + 2003)
    cell = SimRobot(lrmate, rng)
    anchor, offset = np.array([650.0, 250.0, -320.0]), -123.4
    poses = random_poses(rng, 60)

    def lengths(qs):
        return np.array(
            [np.linalg.norm((cell.base_T_flange(q) @ np.append(cell.flange_p_target, 1))[:3] - anchor) + offset for q in qs]
        )

    cal = cellframe.calibrate(lrmate, poses, lengths_mm=lengths(poses))
    assert cal.kind == cellframe.MeasurementKind.CableLength
    assert cal.rms_mm < 1e-6
    validation = random_poses(rng, 30)
    np.testing.assert_allclose(cal.predict_length(validation), lengths(validation), atol=1e-5)
    assert cal.predict_length(validation[0]) == pytest.approx(lengths(validation[:1])[0], abs=1e-5)
    with pytest.raises(cellframe.Error) as e:
        cellframe.evaluate(cal, validation, device_p=np.zeros((30, 3)))
    assert e.value.code == "WrongKind"


def test_compensation_puts_the_true_robot_on_the_targets(lrmate, sim):
    cell, cal, rng = sim
    flange_R_tool = cellframe.Pose.from_xyzwpr(0, 0, 0, 10, -20, 30).matrix()[:3, :3]
    true_tool = matrix(flange_R_tool, cell.flange_p_target)
    tool = cellframe.tool_from_target(cal, flange_R_tool)
    np.testing.assert_allclose(tool.matrix()[:3, :3], flange_R_tool, atol=1e-12)
    base_T_device = cal.base_T_device().matrix()
    checked = 0
    for q in random_poses(rng, 60):
        wrist, shoulder, elbow = singularity_distances(lrmate, q)
        if wrist < 15 or elbow < 15 or shoulder < 100:
            continue
        device_T_goal = cell.device_T_base @ cell.base_T_flange(q) @ true_tool  # a target the true robot reaches
        base_T_flange = base_T_device @ device_T_goal @ inv(tool.matrix())
        c = cellframe.compensate(cal, lrmate, P(base_T_flange), lrmate.config_of(q))
        reached = cell.device_T_base @ cell.base_T_flange(c.joints_deg) @ true_tool
        np.testing.assert_allclose(reached[:3, 3], device_T_goal[:3, 3], atol=1e-6)
        np.testing.assert_allclose(c.base_T_flange_filtered.matrix(), lrmate.forward(c.joints_deg).matrix(), atol=1e-9)
        assert c.residual_mm < 1e-6 and c.within_limits
        checked += 1
    assert checked >= 20


def test_compensate_program_points(lrmate, sim):
    cell, cal, rng = sim
    frames = cellframe.FrameTable()
    frames.set_uframe(1, cellframe.Pose.from_xyzwpr(300, -100, -50, 0, 0, 20))
    frames.set_utool(1, cellframe.Pose.from_xyzwpr(0, 0, 120, 0, 0, 0))
    pts = []
    for q in ([10, 20, -10, 30, -60, 40], [-20, 10, 5, -40, 70, 10]):
        base_T_flange = lrmate.forward(np.array(q, dtype=float)).matrix()
        uf_T_tool = inv(frames.uframe(1).matrix()) @ base_T_flange @ frames.utool(1).matrix()
        pts.append(cellframe.CartesianPoint(P(uf_T_tool), uframe=1, utool=1, config=lrmate.config_of(np.array(q, float))))
    comp = cellframe.compensate_points(cal, lrmate, pts, frames)
    prog = cellframe.compensate_program(cal, lrmate, pts, frames)
    joints = cellframe.compensate_program_joints(cal, lrmate, pts, frames)
    assert len(comp) == len(prog) == len(joints) == 2
    for c, p, j, orig in zip(comp, prog, joints, pts):
        # the identified robot at q* puts the flange where the point asks for it
        target = frames.uframe(1).matrix() @ orig.uf_T_tool.matrix() @ inv(frames.utool(1).matrix())
        np.testing.assert_allclose(cal.base_T_flange(c.joints_deg).matrix()[:3, 3], target[:3, 3], atol=1e-6)
        np.testing.assert_allclose(list(j.joints), c.joints_deg, atol=1e-12)
        assert (p.uframe, p.utool) == (1, 1)


def test_pose_planning_and_observability(lrmate):
    rng = np.random.default_rng(SEED + 2004)
    candidates = random_poses(rng, 120)
    plan = cellframe.plan_calibration_poses(lrmate, candidates, 35)
    assert len(plan.selected) == 35 and len(set(plan.selected)) == 35
    assert plan.indices.o1 > 0 and plan.not_excited == []
    obs = cellframe.observability(lrmate, candidates[plan.selected])
    assert obs.o1 == pytest.approx(plan.indices.o1, rel=1e-9)
    assert obs.singular_values.shape[0] > 0
    with pytest.raises(cellframe.Error) as e:
        cellframe.plan_calibration_poses(lrmate, candidates[:10], 20)
    assert e.value.code == "InvalidArgument"
    opts = cellframe.PoseSelectionOptions(kind=cellframe.MeasurementKind.CableLength)
    with pytest.raises(cellframe.Error) as e:
        cellframe.observability(lrmate, candidates, opts)
    assert e.value.code == "InvalidArgument"
    opts.base_p_anchor = [650, 250, -320]
    assert cellframe.observability(lrmate, candidates, opts).o1 > 0


def test_tool_and_fixture_from_the_calibration(lrmate):
    rng = np.random.default_rng(SEED + 2005)
    cell = SimRobot(lrmate, rng)
    true_tool = cellframe.Pose.from_xyzwpr(12, -8, 140, 5, -15, 20).matrix()
    markers = np.array([[0, 0, 0], [45, 0, -25], [0, 40, -30.0]])
    poses = random_poses(rng, 40)
    joints, device_p, targets = [], [], []
    for t, m in enumerate(markers):
        cell.flange_p_target = (true_tool @ np.append(m, 1))[:3]
        joints.append(poses)
        device_p.append(cell.device_p(poses))
        targets.append(np.full(len(poses), t))
    cal = cellframe.calibrate(
        lrmate, np.vstack(joints), device_p=np.vstack(device_p), targets=np.concatenate(targets)
    )
    assert cal.flange_p_targets.shape == (3, 3)
    fit = cellframe.tool_from_targets(cal, markers)
    # flange_T_tool is gauge-free only up to J6's θ offset and d: compare the marker positions it implies
    implied = (fit.pose.matrix()[:3, :3] @ markers.T).T + fit.pose.matrix()[:3, 3]
    np.testing.assert_allclose(implied, cal.flange_p_targets, atol=1e-9)
    assert fit.rms_mm < 1e-6
    fixture = np.array([[0, 0, 0], [300, 0, 0], [0, 250, 0], [300, 250, 40.0]])
    base_T_fixture = cellframe.Pose.from_xyzwpr(380, -160, -280, 0.4, -0.7, 15).matrix()
    base_p = (base_T_fixture[:3, :3] @ fixture.T).T + base_T_fixture[:3, 3]
    uf = cellframe.locate_fixture(fixture, base_p)
    np.testing.assert_allclose(uf.pose.matrix(), base_T_fixture, atol=1e-9)


@pytest.mark.parametrize(
    "kwargs, code",
    [
        (dict(), "Ambiguous"),
        (dict(device_p=np.zeros((40, 3)), lengths_mm=np.zeros(40)), "Ambiguous"),
        (dict(device_p=np.zeros((39, 3))), "SizeMismatch"),
        (dict(device_p=np.zeros((40, 2))), "SizeMismatch"),
        (dict(lengths_mm=np.zeros((40, 1))), "SizeMismatch"),
        (dict(device_p=np.full((40, 3), np.nan)), "NonFinite"),
        (dict(device_p=np.zeros((40, 3)), targets=np.zeros(39)), "SizeMismatch"),
        (dict(device_p=np.zeros((40, 3)), targets=np.full(40, -1.0)), "InvalidArgument"),
        (dict(device_p=np.zeros((40, 3)), targets=np.full(40, 0.5)), "InvalidArgument"),
        (dict(device_p=np.zeros((40, 3)), targets=np.full(40, 2)), "InvalidArgument"),
        (dict(device_p=np.array([["x"] * 3] * 40)), "InvalidArgument"),
    ],
)
def test_calibrate_refuses_bad_measurements(lrmate, kwargs, code):
    poses = random_poses(np.random.default_rng(SEED + 2006), 40)
    with pytest.raises(cellframe.Error) as e:
        cellframe.calibrate(lrmate, poses, **kwargs)
    assert e.value.code == code
    assert str(e.value)


def test_calibrate_refuses_too_few_poses_and_bad_joints(lrmate):
    rng = np.random.default_rng(SEED + 2007)
    cell = SimRobot(lrmate, rng)
    poses = random_poses(rng, 20)
    with pytest.raises(cellframe.Error) as e:
        cellframe.calibrate(lrmate, poses, device_p=cell.device_p(poses))
    assert e.value.code == "TooFewInputs"
    bad = random_poses(rng, 40)
    good_p = cell.device_p(bad)
    bad[3, 2] = np.inf
    with pytest.raises(cellframe.Error) as e:
        cellframe.calibrate(lrmate, bad, device_p=good_p)
    assert e.value.code == "NonFinite"
    with pytest.raises(cellframe.Error) as e:
        cellframe.calibrate(lrmate, np.zeros((40, 5)), device_p=good_p)
    assert e.value.code == "SizeMismatch"
    same = np.tile(random_poses(rng, 1), (40, 1))
    with pytest.raises(cellframe.Error) as e:
        cellframe.calibrate(lrmate, same, device_p=cell.device_p(same))
    assert e.value.code == "NotIdentifiable"
    with pytest.raises(cellframe.Error) as e:
        cellframe.CalibrationOptions(min_pose=3)
    assert e.value.code == "InvalidArgument"


def test_model_queries_refuse_wrong_use(sim):
    cell, cal, rng = sim
    with pytest.raises(cellframe.Error) as e:
        cal.predict([0, 0, 0, 0, 0])
    assert e.value.code == "SizeMismatch"
    with pytest.raises(cellframe.Error) as e:
        cal.predict([0, 0, np.nan, 0, 0, 0])
    assert e.value.code == "NonFinite"
    with pytest.raises(cellframe.Error) as e:
        cal.predict(np.zeros(6), target=3)
    assert e.value.code == "NotFound"
    with pytest.raises(cellframe.Error) as e:
        cal.predict_length(np.zeros(6))
    assert e.value.code == "WrongKind"
    with pytest.raises(cellframe.Error) as e:
        cellframe.tool_from_target(cal, np.eye(3), target=2)
    assert e.value.code == "NotFound"
    with pytest.raises(cellframe.Error) as e:
        cellframe.tool_from_target(cal, np.eye(2))
    assert e.value.code == "SizeMismatch"


def test_locate_anchor_finds_the_cable_device_with_the_calibrated_robot(sim):
    cell, cal, rng = sim
    # the identified R differs from the true R by what J1's unidentifiable parameters leave to the
    # device frame: identified_T_true = cal.device_T_base⁻¹ · true device_T_base
    identified_T_true = inv(cal.device_T_base.matrix()) @ cell.device_T_base
    anchor_true, offset = np.array([650.0, 250.0, -320.0]), -55.0
    poses = random_poses(rng, 30)
    lengths = np.array(
        [np.linalg.norm((cell.base_T_flange(q) @ np.append(cell.flange_p_target, 1))[:3] - anchor_true) + offset for q in poses]
    )
    fit = cellframe.locate_anchor(cal, poses, lengths)
    np.testing.assert_allclose(fit.base_p_anchor, (identified_T_true @ np.append(anchor_true, 1))[:3], atol=1e-5)
    assert fit.length_offset_mm == pytest.approx(offset, abs=1e-5)
    given = cellframe.locate_anchor(cal, poses, lengths, length_offset_mm=offset)
    assert given.length_offset_std_mm == 0.0 and given.residual_mm.shape == (30,)
    with pytest.raises(cellframe.Error) as e:
        cellframe.locate_anchor(cal, poses[:3], lengths[:3])
    assert e.value.code == "TooFewInputs"


def test_robot_transfer_between_the_same_calibrated_robot_is_the_identity(lrmate, sim):
    cell, cal, rng = sim
    a = cellframe.CalibratedRobot(lrmate, cal)
    qs = np.array([[10, 20, -10, 30, -60, 40], [-20, 10, 5, -40, 70, 10.0]])
    tool = cellframe.Pose.from_xyzwpr(0, 0, 100, 0, 0, 0)
    out = cellframe.transfer_joints_to_robot(a, a, qs, cellframe.Pose(), tool, tool)
    for c, q in zip(out, qs):
        np.testing.assert_allclose(c.joints_deg, q, atol=1e-6)
    frames = cellframe.FrameTable()
    frames.set_utool(1, tool)
    pts = []
    for q in qs:
        base_T_tool = lrmate.forward(q).matrix() @ tool.matrix()
        pts.append(cellframe.CartesianPoint(P(base_T_tool), uframe=0, utool=1, config=lrmate.config_of(q)))
    realized = cellframe.realized_point(a, pts[0], frames)
    np.testing.assert_allclose(
        realized.uf_T_tool.matrix(), cal.base_T_flange(qs[0]).matrix() @ tool.matrix(), atol=1e-9
    )
    tr = cellframe.transfer_to_robot(a, a, pts, frames, cellframe.Pose())
    assert len(tr.points) == len(tr.joints) == 2
    for j, q in zip(tr.joints, qs):
        np.testing.assert_allclose(list(j.joints), q, atol=1e-6)
