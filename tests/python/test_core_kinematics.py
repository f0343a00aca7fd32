"""Robots, fk/ik on the presets: FK → IK → FK round trips over seeded random joints, the vectorised
forms against the single ones, CONFIG, limits, singularities, DH chains, motion checks."""
import numpy as np
import pytest

import cellframe as cf

PRESETS = cf.Robot.preset_names()


def random_joints(rng, robot, n, margin=5.0):
    lo = np.array(robot.model.limits.min_deg) + margin
    hi = np.array(robot.model.limits.max_deg) - margin
    q = rng.uniform(lo, hi, (n, 6))
    q[:, 4] = np.where(np.abs(q[:, 4]) < 5, 5.0, q[:, 4])  # away from the wrist singularity
    return q


def test_presets_by_name_and_factory():
    assert PRESETS == ["lrmate200id", "m10ia", "r2000ic165f"]
    r = cf.Robot.preset("lrmate200id")
    assert r.name == cf.robots.fanuc_lrmate_200id().name
    # the documented all-zero flange of the LR Mate 200iD: X 465, Z 365, flange z along +X
    T = r.forward([0, 0, 0, 0, 0, 0])
    np.testing.assert_allclose(T.translation, [465, 0, 365], atol=1e-9)
    np.testing.assert_allclose(T.rotation[:, 2], [1, 0, 0], atol=1e-12)
    assert cf.Robot.preset("m10ia").forward(np.zeros(6)).translation[0] == pytest.approx(890)
    assert cf.Robot.preset("r2000ic165f").forward(np.zeros(6)).translation[0] == pytest.approx(1807)


@pytest.mark.parametrize("name", PRESETS)
def test_fk_ik_fk_round_trip(name, rng):
    robot = cf.Robot.preset(name)
    for q in random_joints(rng, robot, 60):
        T = cf.fk(robot, q)
        sols = cf.ik(robot, T)
        assert 1 <= len(sols) <= 8
        for s in sols:
            assert robot.forward(s.joints_deg).is_near(T, 1e-8, 1e-8)
            assert s.config == robot.config_of(s.joints_deg)
            assert s.within_limits == robot.within_limits(s.joints_deg)
        # the original joints are among the solutions (joints wrapped per turn number)
        d = [np.max(np.abs((s.joints_deg - q + 180) % 360 - 180)) for s in sols]
        assert min(d) < 1e-8
        # solve in the original CONFIG gives the original joints
        # (modulo 360 for a joint whose range exceeds 360: IK gives it in the window of its limits)
        for solved in (robot.solve(T, robot.config_of(q)), cf.ik(robot, T, config=robot.config_of(q))):
            assert robot.forward(solved).is_near(T, 1e-8, 1e-8)
            assert np.max(np.abs((solved - q + 180) % 360 - 180)) < 1e-8


@pytest.mark.parametrize("name", PRESETS)
def test_vectorised_fk_and_ik_match_single_calls(name, rng):
    robot = cf.Robot.preset(name)
    q = random_joints(rng, robot, 100)
    M = robot.forward(q)
    assert M.shape == (100, 4, 4)
    np.testing.assert_array_equal(M, cf.fk(robot, q))
    for i in range(0, 100, 13):
        np.testing.assert_array_equal(M[i], robot.forward(q[i]).matrix())
    tool = cf.Pose.from_xyzwpr(0, 0, 185, 0, 0, 0)
    np.testing.assert_allclose(robot.forward(q, tool)[7], (robot.forward(q[7]) @ tool).matrix(), atol=1e-12)
    batch = robot.inverse_batch(M)
    assert batch.joints.shape == (100, 8, 6) and batch.count.shape == (100,) and len(batch) == 100
    assert np.all(np.isfinite(batch.joints))
    for i in range(100):  # the batch (Robot::inverse_batch) is exactly inverse() pose by pose
        sols = robot.inverse(cf.Pose(M[i]))
        assert batch.count[i] == len(sols)
        for k, s in enumerate(sols):
            np.testing.assert_array_equal(batch.joints[i, k], s.joints_deg)
            assert batch.configs[i][k] == s.config and batch.within_limits[i, k] == s.within_limits
        assert np.all(batch.joints[i, len(sols):] == 0)
    # solve over N poses in each pose's CONFIG
    configs = {robot.config_of(x).to_string() for x in q[:1]}
    c = cf.Config(configs.pop())
    np.testing.assert_allclose(robot.solve(M[:1], c), q[:1], atol=1e-8)
    # a list of Pose works too
    assert robot.inverse_batch([cf.Pose(M[0]), cf.Pose(M[1])]).count.shape == (2,)
    assert isinstance(cf.ik(robot, M[:3]), cf.IkBatch)


def test_solve_nearest_follows_a_path():
    robot = cf.Robot.preset("lrmate200id")
    q0 = np.array([10.0, 20, -30, 40, -50, 60])
    path = np.array([q0 + [i * 0.5, 0, 0, 0, 0, i * 0.5] for i in range(20)])
    poses = robot.forward(path)
    joints = robot.solve_nearest(poses, q0)
    np.testing.assert_allclose(joints, path, atol=1e-8)
    one = robot.solve_nearest(cf.Pose(poses[3]), q0)
    assert isinstance(one, cf.IkSolution)


def test_unreachable_pose_gives_no_solution_and_solve_says_why():
    robot = cf.Robot.preset("lrmate200id")
    far = cf.Pose.from_xyzwpr(5000, 0, 0, 0, 0, 0)
    assert cf.ik(robot, far) == []
    with pytest.raises(cf.Error) as e:
        robot.solve(far, cf.Config("N U T, 0, 0, 0"))
    assert e.value.code == "Unreachable"
    batch = robot.inverse_batch(np.stack([far.matrix(), robot.forward(np.zeros(6)).matrix()]))
    assert list(batch.count)[0] == 0 and batch.count[1] > 0


def test_limits_and_singularities():
    robot = cf.Robot.preset("lrmate200id")
    q = [0, 0, 0, 0, 0.5, 0]
    d = robot.singularity_distances(q)
    assert d.wrist_deg == pytest.approx(0.5)
    with pytest.raises(cf.Error) as e:
        robot.check_singularity(q)
    assert e.value.code == "Singular" and "wrist" in str(e.value)
    robot.check_singularity(q, cf.SingularityThresholds(wrist_deg=0.1))
    beyond = [0, 0, 0, 0, 0, 10000]
    assert not robot.within_limits(beyond)
    with pytest.raises(cf.Error) as e:
        robot.check_limits(beyond)
    assert e.value.code == "JointLimit" and "J6" in str(e.value)
    np.testing.assert_allclose(robot.joints_from_model_rad(robot.model_angles_rad(q)), q, atol=1e-12)
    assert robot.wrist_center(np.zeros(6)).shape == (3,)


def test_config_of_and_parse_forms():
    for text in ["N U T, 0, 0, 0", "NUT, 0, 0, 0", "NUT 000", "N U T 0 0 0", "'F D B, 1, 0, -1'"]:
        c = cf.Config.parse(text)
        assert cf.Config(c.to_string()) == c
    c = cf.Config("F D B, 1, 0, -1")
    assert (c.wrist, c.elbow, c.arm, c.turns) == (cf.Wrist.Flip, cf.Elbow.Down, cf.Arm.Back, [1, 0, -1])
    assert cf.Config(cf.Wrist.NoFlip, cf.Elbow.Up, cf.Arm.Front) == cf.Config()
    robot = cf.Robot.preset("lrmate200id")
    assert robot.config_of([0, 0, 0, 0, 30, 200]).to_string() == "F U T, 0, 0, 1"


@pytest.mark.parametrize("convention", [cf.DhConvention.Modified, cf.DhConvention.Standard])
def test_dh_chain_agrees_with_the_opw_model(convention, rng):
    robot = cf.Robot.preset("m10ia")
    chain = cf.dh_chain_of(robot, convention)
    for q in random_joints(rng, robot, 20):
        assert chain.forward(q).is_near(robot.forward(q), 1e-9, 1e-9)
        frames = chain.link_frames(q)
        assert len(frames) == 7 and frames[-1].is_near(robot.forward(q), 1e-9, 1e-9)


def test_joint_cartesian_representation_round_trip():
    robot = cf.Robot.preset("lrmate200id")
    frames = cf.FrameTable(uframes={1: cf.Pose.from_xyzwpr(300, -100, 0, 0, 0, 30)},
                           utools={1: cf.Pose.from_xyzwpr(0, 0, 100, 0, 0, 0)})
    jp = cf.JointPoint([10, 20, -30, 40, -50, 60], comment="pick")
    cp = cf.to_cartesian(robot, jp, 1, 1, frames)
    assert (cp.uframe, cp.utool, cp.comment) == (1, 1, "pick")
    expected = frames.uframe(1).inverse() @ robot.forward(jp.joints) @ frames.utool(1)
    assert cp.uf_T_tool.is_near(expected, 1e-9, 1e-9)
    back = cf.to_joint(robot, cp, frames)
    np.testing.assert_allclose(back.joints, jp.joints, atol=1e-8)
    near = cf.to_joint_nearest(robot, cp, frames, [0, 0, 0, 0, -45, 0])
    np.testing.assert_allclose(near.joints, jp.joints, atol=1e-8)


def test_motion_checks():
    robot = cf.Robot.preset("lrmate200id")
    start = [0, 0, 0, 0, -45, 0]
    move = cf.plan_joint_move(robot, start, [30, 10, -10, 0, -45, 30], 50)
    assert move.duration_s > 0
    samples = move.sample(0.05)
    np.testing.assert_allclose(samples[-1].q_deg, [30, 10, -10, 0, -45, 30])
    path = cf.plan_joint_path(robot, start, [cf.JointSegment([10, 0, 0, 0, -45, 0], 100, 50),
                                               cf.JointSegment([20, 0, 0, 0, -45, 0])])
    assert len(path.moves) == 2 and path.duration_s > 0
    end = robot.forward(start) @ cf.Pose.from_xyzwpr(0, 0, 50, 0, 0, 0)
    lin = cf.plan_linear_move(robot, start, end, cf.CartesianMoveOptions(speed_mm_s=200))
    assert lin.ok and lin.problem is None
    lin.require_ok()
    assert lin.joints.shape == (len(lin.samples), 6) and lin.times.shape == (len(lin.samples),)
    assert lin.samples[-1].base_T_tool.is_near(end, 1e-6, 1e-6)
    far = cf.plan_linear_move(robot, start, cf.Pose.from_xyzwpr(3000, 0, 300, 0, -90, 180))
    assert not far.ok and far.problem.code == "Unreachable"
    with pytest.raises(cf.Error) as e:
        far.require_ok()
    assert e.value.code == "Unreachable"
    arc = cf.circle_through([0, 0, 0], [10, 10, 0], [20, 0, 0])
    assert arc.radius_mm == pytest.approx(10) and arc.centre == pytest.approx([10, 0, 0])
    with pytest.raises(cf.Error) as e:
        cf.circle_through([0, 0, 0], [1, 0, 0], [2, 0, 0])
    assert e.value.code == "CollinearPoints"
    p = cf.LspbProfile.plan(1.0, 4.0)
    assert p.position(0) == 0 and p.position(p.duration_s) == 1


def test_batch_loops_release_the_gil_and_still_raise(rng):
    """transform_points, Robot.forward and inverse_batch run without the GIL: threads give the same
    results, and an error inside the loop still arrives as cellframe.Error."""
    import threading

    robot = cf.Robot.preset("lrmate200id")
    q = random_joints(rng, robot, 2000)
    pts = rng.uniform(-100, 100, (200_000, 3))
    T = cf.Pose.from_xyzwpr(1, 2, 3, 4, 5, 6)
    expected = (T @ pts, robot.forward(q), robot.inverse_batch(robot.forward(q)).joints)
    results = []

    def work():
        results.append((cf.transform_points(T, pts), robot.forward(q), robot.inverse_batch(robot.forward(q)).joints))

    threads = [threading.Thread(target=work) for _ in range(3)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert len(results) == 3
    for r in results:
        for a, b in zip(r, expected):
            np.testing.assert_array_equal(a, b)
    bad = q.copy()
    bad[1500, 2] = float("nan")
    with pytest.raises(cf.Error, match="row 1500"):
        robot.forward(bad)
