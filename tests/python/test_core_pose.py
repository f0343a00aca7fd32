"""cellframe.Pose and Xyzwpr against independent references: scipy.spatial.transform.Rotation
('xyz' extrinsic = FANUC W, P, R: R = Rz(r)·Ry(p)·Rx(w)) and plain numpy products."""
import copy
import pickle

import numpy as np
import pytest
from conftest import random_xyzwpr

import cellframe as cf

Rotation = pytest.importorskip("scipy.spatial.transform").Rotation


def scipy_matrix(v):
    M = np.eye(4)
    M[:3, :3] = Rotation.from_euler("xyz", v[3:6], degrees=True).as_matrix()
    M[:3, 3] = v[:3]
    return M


def test_acceptance_line():
    assert str(cf.Pose.from_xyzwpr(550, 0, 300, 180, 0, 90)) == (
        "Pose(x=550.000, y=0.000, z=300.000, w=180.000, p=0.000, r=90.000)"
    )


def test_from_xyzwpr_matches_scipy_extrinsic_xyz(rng):
    for v in random_xyzwpr(rng, 500):
        M = cf.Pose.from_xyzwpr(*v).matrix()
        np.testing.assert_allclose(M, scipy_matrix(v), atol=1e-12 * 1000)
        np.testing.assert_allclose(M[:3, :3], scipy_matrix(v)[:3, :3], atol=1e-14)


def test_xyzwpr_round_trip_reproduces_the_matrix(rng):
    for v in random_xyzwpr(rng, 500):
        T = cf.Pose.from_xyzwpr(v)
        back = T.xyzwpr()
        assert -180 < back.w <= 180 and -90 <= back.p <= 90 and -180 < back.r <= 180
        np.testing.assert_allclose(cf.Pose.from_xyzwpr(back).matrix(), T.matrix(), atol=1e-12)
        # the same angles as scipy's extraction away from the gimbal
        e = Rotation.from_matrix(T.rotation).as_euler("xyz", degrees=True)
        np.testing.assert_allclose(scipy_matrix(np.r_[v[:3], e]), T.matrix(), atol=1e-9)


@pytest.mark.parametrize("p", [90.0, -90.0])
def test_gimbal_lock_puts_everything_into_r(p):
    T = cf.Pose.from_xyzwpr(10, 20, 30, 25, p, -40)
    v = T.xyzwpr()
    assert v.p == p and v.w == 0.0
    np.testing.assert_allclose(cf.Pose.from_xyzwpr(v).matrix(), T.matrix(), atol=1e-12)
    # 1e-8 degrees away from the gimbal the extraction is still exact to rounding
    T2 = cf.Pose.from_xyzwpr(10, 20, 30, 25, p - np.sign(p) * 1e-8, -40)
    np.testing.assert_allclose(cf.Pose.from_xyzwpr(T2.xyzwpr()).matrix(), T2.matrix(), atol=1e-9)


@pytest.mark.parametrize("w, r", [(180, 180), (-180, -180), (180, -180), (-180, 180)])
def test_plus_minus_180_is_canonical(w, r):
    v = cf.Pose.from_xyzwpr(1, 2, 3, w, 0, r).xyzwpr()
    assert -180 < v.w <= 180 and -180 < v.r <= 180
    np.testing.assert_allclose(
        cf.Pose.from_xyzwpr(v).matrix(), cf.Pose.from_xyzwpr(1, 2, 3, w, 0, r).matrix(), atol=1e-12
    )


def test_xyzwpr_near_keeps_the_reference_branch():
    T = cf.Pose.from_xyzwpr(0, 0, 0, 180, 0, 90)
    near = T.xyzwpr_near(cf.Xyzwpr(0, 0, 0, -180, 0, 90))
    assert near.w == pytest.approx(-180)
    near2 = T.xyzwpr_near([0, 0, 0, 0, 180, -90])
    assert near2.p == pytest.approx(180)
    np.testing.assert_allclose(cf.Pose.from_xyzwpr(near2).matrix(), T.matrix(), atol=1e-12)


def test_quaternion_matches_scipy(rng):
    for v in random_xyzwpr(rng, 200):
        T = cf.Pose.from_xyzwpr(v)
        q = T.quaternion()  # (w, x, y, z), w >= 0
        assert q[0] >= 0
        s = Rotation.from_euler("xyz", v[3:], degrees=True).as_quat()  # (x, y, z, w)
        s = s if s[3] >= 0 else -s
        np.testing.assert_allclose(q, [s[3], s[0], s[1], s[2]], atol=1e-12)
        back = cf.Pose.from_quaternion(q, v[:3])
        assert back.is_near(T, 1e-9, 1e-9)
        # not of norm 1: normalised
        assert cf.Pose.from_quaternion(q * 1e3, v[:3]).is_near(T, 1e-9, 1e-9)


def test_composition_inverse_and_points_against_numpy(rng):
    a, b = random_xyzwpr(rng, 2)
    A, B = cf.Pose.from_xyzwpr(a), cf.Pose.from_xyzwpr(b)
    np.testing.assert_allclose((A @ B).matrix(), A.matrix() @ B.matrix(), atol=1e-9)
    np.testing.assert_allclose((A @ A.inverse()).matrix(), np.eye(4), atol=1e-12)
    np.testing.assert_allclose(A.inverse().matrix(), np.linalg.inv(A.matrix()), atol=1e-9)
    pts = rng.uniform(-500, 500, (1000, 3))
    expected = pts @ A.rotation.T + A.translation
    np.testing.assert_allclose(A @ pts, expected, atol=1e-9)
    np.testing.assert_allclose(cf.transform_points(A, pts), expected, atol=1e-9)
    out = np.empty_like(pts)
    assert cf.transform_points(A, pts, out=out) is out
    np.testing.assert_array_equal(out, A @ pts)
    inplace = pts.copy()
    cf.transform_points(A, inplace, out=inplace)  # in place: each row is read before it is written
    np.testing.assert_array_equal(inplace, A @ pts)
    for bad in (np.empty((len(pts), 4)), np.empty(len(pts) * 3), np.empty_like(pts, dtype=np.float32),
                np.asfortranarray(np.empty_like(pts)), [0.0] * 3):
        with pytest.raises(cf.Error):
            cf.transform_points(A, pts, out=bad)
    np.testing.assert_allclose(A @ pts[0], expected[0], atol=1e-9)
    np.testing.assert_allclose(A.rotate(pts), pts @ A.rotation.T, atol=1e-9)
    # a_T_b @ b_T_c == a_T_c on points too
    np.testing.assert_allclose((A @ B) @ pts, A @ (B @ pts), atol=1e-9)


def test_point_arrays_of_any_layout_and_numeric_dtype(rng):
    T = cf.Pose.from_xyzwpr(100, -50, 20, 10, 20, 30)
    pts = rng.uniform(-10, 10, (50, 3))
    expected = T @ pts
    np.testing.assert_allclose(T @ np.asfortranarray(pts), expected)
    np.testing.assert_allclose(T @ np.ascontiguousarray(np.hstack([pts, pts])[:, 1:4]), T @ np.hstack([pts, pts])[:, 1:4])
    np.testing.assert_allclose(T @ pts.astype(np.float32), T @ pts.astype(np.float32).astype(np.float64))
    ints = np.arange(30).reshape(10, 3)
    np.testing.assert_allclose(T @ ints, T @ ints.astype(float))
    assert (T @ np.zeros((0, 3))).shape == (0, 3)
    np.testing.assert_allclose(T @ [1, 2, 3], T @ np.array([1.0, 2.0, 3.0]))


def test_batch_conversions_match_single_poses(rng):
    v = random_xyzwpr(rng, 300)
    M = cf.matrices_from_xyzwpr(v)
    assert M.shape == (300, 4, 4)
    for i in range(0, 300, 37):
        np.testing.assert_array_equal(M[i], cf.Pose.from_xyzwpr(v[i]).matrix())
    back = cf.xyzwpr_from_matrices(M)
    np.testing.assert_allclose(cf.matrices_from_xyzwpr(back), M, atol=1e-12)
    assert cf.matrices_from_xyzwpr(v[0]).shape == (4, 4)
    assert cf.xyzwpr_from_matrices(M[0]).shape == (6,)
    O = cf.Pose.from_xyzwpr(1.5, -0.8, 0.3, 0.2, -0.1, 0.7)
    R = cf.Pose.from_xyzwpr(0, 0, 5, 0, 0, 1)
    moved = cf.compose_xyzwpr(O, v, R)
    for i in range(0, 300, 41):
        assert cf.Pose.from_xyzwpr(moved[i]).is_near(O @ cf.Pose.from_xyzwpr(v[i]) @ R, 1e-9, 1e-9)


def test_factories_and_checks():
    T = cf.Pose.from_xyzwpr(1, 2, 3, 4, 5, 6)
    assert cf.Pose.from_matrix(T.matrix()) == T
    assert cf.Pose(T.matrix()) == T
    assert cf.Pose.from_rotation_translation(T.rotation, T.translation) == T
    np.testing.assert_array_equal(cf.Pose.from_translation([1, 2, 3]).translation, [1, 2, 3])
    noisy = T.matrix() + 1e-4
    noisy[3] = [0, 0, 0, 1]
    P = cf.Pose.project_from_matrix(noisy)
    assert P.is_near(T, 1e-3, 0.1)
    assert cf.Pose() == cf.Pose.identity()


def test_equality_hash_copy_pickle_repr():
    T = cf.Pose.from_xyzwpr(550, 0, 300, 180, 0, 90)
    U = cf.Pose.from_xyzwpr(550, 0, 300, 180, 0, 90)
    assert T == U and not (T != U) and hash(T) == hash(U)
    assert T != cf.Pose() and T != "a pose"
    assert copy.copy(T) == T and copy.deepcopy(T) == T
    assert pickle.loads(pickle.dumps(T)) == T
    v = cf.Xyzwpr(1, 2, 3, 4, 5, 6)
    assert pickle.loads(pickle.dumps(v)) == v
    assert list(v) == [1, 2, 3, 4, 5, 6] and v[-1] == 6 and len(v) == 6
    np.testing.assert_array_equal(np.array(v), [1, 2, 3, 4, 5, 6])
    np.testing.assert_array_equal(v.to_array(), [1, 2, 3, 4, 5, 6])
    assert repr(v) == "Xyzwpr(x=1.000, y=2.000, z=3.000, w=4.000, p=5.000, r=6.000)"
    assert str(v) == "X 1.000 Y 2.000 Z 3.000 W 4.000 P 5.000 R 6.000"
    assert cf.format_xyzwpr(T) == "X 550.000 Y 0.000 Z 300.000 W 180.000 P 0.000 R 90.000"
    assert cf.Xyzwpr.from_array(np.arange(6)) == cf.Xyzwpr(0, 1, 2, 3, 4, 5)


def test_distances_and_interpolation():
    a = cf.Pose.from_xyzwpr(0, 0, 0, 0, 0, 0)
    b = cf.Pose.from_xyzwpr(3, 4, 0, 0, 0, 90)
    assert cf.translation_distance_mm(a, b) == pytest.approx(5)
    assert cf.rotation_distance_deg(a, b) == pytest.approx(90)
    mid = cf.interpolate(a, b, 0.5)
    assert mid.is_near(cf.Pose.from_xyzwpr(1.5, 2, 0, 0, 0, 45), 1e-12, 1e-9)
    assert cf.rotation_distance_deg(a, cf.Pose.from_xyzwpr(0, 0, 0, 1e-7, 0, 0)) == pytest.approx(1e-7, rel=1e-6)
    assert cf.wrap_deg(190) == -170 and cf.wrap_deg(-180) == 180
