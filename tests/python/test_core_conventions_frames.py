"""Vendor conventions against scipy (independent Euler/quaternion/rotation-vector code) and the
frame table's chains (Eq. 5, 6, 11, 12) against numpy products."""
import numpy as np
import pytest
from conftest import random_xyzwpr

import cellframe as cf

Rotation = pytest.importorskip("scipy.spatial.transform").Rotation

VENDORS = ["kuka", "abb", "yaskawa", "staubli", "ur", "kawasaki", "mitsubishi", "doosan"]


@pytest.mark.parametrize("vendor", VENDORS)
def test_vendor_round_trips(vendor, rng):
    to, frm = getattr(cf, "to_" + vendor), getattr(cf, "from_" + vendor)
    for v in random_xyzwpr(rng, 200):
        T = cf.Pose.from_xyzwpr(v)
        assert frm(to(T)).is_near(T, 1e-9, 1e-9)


def test_vendor_values_against_scipy(rng):
    for v in random_xyzwpr(rng, 100):
        T = cf.Pose.from_xyzwpr(v)
        R = Rotation.from_matrix(T.rotation)
        k = cf.to_kuka(T)  # Rz(A)·Ry(B)·Rx(C): intrinsic ZYX
        np.testing.assert_allclose(Rotation.from_euler("ZYX", [k.a, k.b, k.c], degrees=True).as_matrix(), T.rotation,
                                   atol=1e-12)
        assert (k.a, k.b, k.c) == pytest.approx((T.xyzwpr().r, T.xyzwpr().p, T.xyzwpr().w), abs=1e-12)
        s = cf.to_staubli(T)  # Rx·Ry·Rz: intrinsic XYZ
        np.testing.assert_allclose(Rotation.from_euler("XYZ", [s.rx, s.ry, s.rz], degrees=True).as_matrix(),
                                   T.rotation, atol=1e-12)
        kw = cf.to_kawasaki(T)  # Rz·Ry·Rz: intrinsic ZYZ
        assert 0 <= kw.a <= 180
        np.testing.assert_allclose(Rotation.from_euler("ZYZ", [kw.o, kw.a, kw.t], degrees=True).as_matrix(),
                                   T.rotation, atol=1e-12)
        u = cf.to_ur(T)
        np.testing.assert_allclose([u.x_m, u.y_m, u.z_m], T.translation / 1000, atol=1e-15)
        np.testing.assert_allclose(Rotation.from_rotvec([u.rx_rad, u.ry_rad, u.rz_rad]).as_matrix(), T.rotation,
                                   atol=1e-12)
        a = cf.to_abb(T)
        assert a.q1 >= 0
        np.testing.assert_allclose(Rotation.from_quat([a.q2, a.q3, a.q4, a.q1]).as_matrix(), T.rotation, atol=1e-12)
        assert list(cf.to_mitsubishi(T))[3:] == pytest.approx([T.xyzwpr().w, T.xyzwpr().p, T.xyzwpr().r], abs=1e-12)
    assert cf.KukaXyzabc(1, 2, 3, a=90) == cf.KukaXyzabc(x=1, y=2, z=3, a=90, b=0, c=0)
    assert repr(cf.UrPose(x_m=1)).startswith("UrPose(x_m=1.000000")


def test_frame_chains_against_numpy(rng):
    uf, ut, flange = (cf.Pose.from_xyzwpr(v) for v in random_xyzwpr(rng, 3))
    frames = cf.FrameTable()
    frames.set_uframe(3, uf)
    frames.set_utool(2, ut)
    p = cf.point_at(flange, 3, 2, frames, cf.Config("F U T, 0, 0, 1"))
    np.testing.assert_allclose(p.uf_T_tool.matrix(), np.linalg.inv(uf.matrix()) @ flange.matrix() @ ut.matrix(),
                               atol=1e-9)
    assert (p.uframe, p.utool, str(p.config)) == (3, 2, "F U T, 0, 0, 1")
    assert cf.tool_in_base(p, frames).is_near(flange @ ut, 1e-9, 1e-9)
    assert cf.flange_in_base(p, frames).is_near(flange, 1e-9, 1e-9)
    q = cf.reexpress(p, 0, 0, frames)
    assert q.uf_T_tool.is_near(flange, 1e-9, 1e-9) and q.config == p.config
    pr = cf.lpos(flange, 3, 2, frames)
    assert pr.is_cartesian and pr.pose.is_near(p.uf_T_tool, 1e-12, 1e-12)
    read = pr.read_in(3, 2)
    assert read.uframe == 3 and read.uf_T_tool == pr.pose
    t2 = cf.FrameTable(uframes={3: uf}, utools={2: ut.matrix()})
    assert t2.uframe(3) == uf and t2.utool(2).is_near(ut, 1e-12, 1e-12)
    assert t2.uframe(0) == cf.Pose() and "UF3" in repr(t2)
    t2.set_uframe(1, cf.PositionRegister.cartesian(uf))
    assert t2.uframe(1) == uf
    assert cf.max_uframe == 9 and cf.max_utool == 10
