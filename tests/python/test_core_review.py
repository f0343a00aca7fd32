"""Bad input found by review: a refused in-place transform leaves its array as it was, overlapping
outputs are refused, wrap_deg refuses what it cannot wrap, a DH chain with a NaN parameter and NaN
singularity thresholds are errors (never NaN results or a check switched off), a tiny time step is
a ResourceLimit instead of exhausting the memory."""

import numpy as np
import pytest

import cellframe as cf


def code_of(fn, *args, **kwargs):
    with pytest.raises(cf.Error) as e:
        fn(*args, **kwargs)
    return e.value.code


def test_a_refused_in_place_transform_leaves_the_input_as_it_was():
    T = cf.Pose.from_xyzwpr(10, 20, 30, 0, 90, 45)
    pts = np.arange(12, dtype=float).reshape(4, 3)
    pts[2, 1] = np.nan
    before = pts.copy()
    assert code_of(cf.transform_points, T, pts, out=pts) == "NonFinite"
    assert np.array_equal(pts, before, equal_nan=True)
    pts[2, 1] = 2e6
    before = pts.copy()
    assert code_of(cf.transform_points, T, pts, out=pts) == "OutOfRange"
    assert np.array_equal(pts, before)


def test_in_place_is_right_and_a_shifted_overlap_is_refused():
    T = cf.Pose.from_xyzwpr(10, 20, 30, 0, 90, 45)
    pts = np.random.default_rng(3).uniform(-500, 500, size=(50, 3))
    expected = pts @ T.rotation.T + T.translation
    out = cf.transform_points(T, pts, out=pts)
    assert out is pts and np.allclose(pts, expected, atol=1e-12)
    buf = np.zeros((4, 3))
    assert code_of(cf.transform_points, T, buf[:3], out=buf[1:]) == "InvalidArgument"


def test_wrap_deg_refuses_what_it_cannot_wrap():
    assert cf.wrap_deg(190.0) == pytest.approx(-170.0)
    assert cf.wrap_deg(-180.0) == 180.0
    assert code_of(cf.wrap_deg, float("nan")) == "NonFinite"
    assert code_of(cf.wrap_deg, float("inf")) == "NonFinite"
    assert code_of(cf.wrap_deg, 1e300) == "OutOfRange"


def test_a_dh_chain_with_a_nan_parameter_is_refused():
    chain = cf.dh_chain_of(cf.Robot.preset("lrmate200id"))
    joints = chain.joints
    joints[0].a_mm = float("nan")
    chain.joints = joints
    assert code_of(chain.forward, [0] * 6) == "NonFinite"


def test_nan_singularity_thresholds_are_refused():
    robot = cf.Robot.preset("lrmate200id")
    assert code_of(robot.check_singularity, [0, 0, 0, 0, 0.5, 0], cf.SingularityThresholds(1.0, 10.0, 1.0)) == "Singular"
    nan = float("nan")
    assert code_of(robot.check_singularity, [0, 0, 0, 0, 0.5, 0], cf.SingularityThresholds(nan, nan, nan)) == "NonFinite"


def test_a_tiny_time_step_is_a_resource_limit():
    robot = cf.Robot.preset("lrmate200id")
    start = [0, 0, 0, 0, -45, 0]
    end = robot.forward([10, 10, -10, 0, -60, 0])
    assert code_of(cf.plan_linear_move, robot, start, end, cf.CartesianMoveOptions(dt_s=1e-9)) == "ResourceLimit"


def test_times_angles_and_options_that_would_give_nan_are_refused():
    robot = cf.Robot.preset("lrmate200id")
    nan = float("nan")
    assert code_of(cf.LspbProfile.plan(1, 1).position, nan) == "NonFinite"
    move = cf.plan_joint_move(robot, [0, 0, 0, 0, -45, 0], [10, 0, 0, 0, -45, 0], 50)
    assert code_of(move.at, nan) == "NonFinite"
    assert code_of(move.at, float("inf")) == "NonFinite"
    arc = cf.circle_through([0, 0, 0], [1, 1, 0], [2, 0, 0])
    assert code_of(arc.point, nan) == "NonFinite"
    assert code_of(cf.circle_through, [0, 0, 0], [1, 1, 0], [2, 0, 0], nan) == "NonFinite"
    assert code_of(cf.circle_through, [0, 0, 0], [1, 1, 0], [2, 0, 0], -1.0) == "InvalidArgument"
    assert code_of(robot.joints_from_model_rad, [1e308] * 6) == "OutOfRange"
    assert code_of(cf.format_number, 1.5, -1) == "InvalidArgument"


@pytest.mark.parametrize("numbers", [10**12, [("a", "b")], [None], 1.5])
def test_point_numbers_of_the_wrong_kind_are_a_cellframe_error(numbers):
    assert code_of(cf.fanuc.PointSelection, numbers=numbers) == "InvalidArgument"
