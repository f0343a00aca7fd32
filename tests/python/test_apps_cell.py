"""Offsets, vision and cell transfer through the Python bindings: each offset checked by what it does
physically on simulated cells (seeded), against independent numpy matrix products, and the error paths."""

import numpy as np
import pytest

import cellframe
from apps_support import SEED, inv, matrix, random_pose_matrix, rx, ry, rz

P = cellframe.Pose.from_matrix
M = lambda pose: pose.matrix()  # noqa: E731


def point(T, uframe=0, utool=0, comment=""):
    return cellframe.CartesianPoint(P(T), uframe=uframe, utool=utool, comment=comment)


def frames_with(uframes=(), utools=()):
    f = cellframe.FrameTable()
    for i, T in uframes:
        f.set_uframe(i, P(T))
    for k, T in utools:
        f.set_utool(k, P(T))
    return f


# ---- offsets ---------------------------------------------------------------------------------------


@pytest.mark.parametrize("case", range(30))
def test_tool_and_frame_offsets_do_what_they_promise(case):
    rng = np.random.default_rng(SEED + 1000 + case)
    flange, old, new = (random_pose_matrix(rng, 300) for _ in range(3))
    D = M(cellframe.tool_offset(P(old), P(new)))
    np.testing.assert_allclose(flange @ D @ new, flange @ old, atol=1e-9)
    np.testing.assert_allclose(D, old @ inv(new), atol=1e-12)
    S = M(cellframe.tool_offset_in_tool_frame(P(old), P(new)))
    np.testing.assert_allclose(S, inv(new) @ old, atol=1e-12)
    uf_old, uf_new, p = (random_pose_matrix(rng, 800) for _ in range(3))
    O = M(cellframe.frame_offset(P(uf_old), P(uf_new)))
    np.testing.assert_allclose(uf_old @ O @ p, uf_new @ p, atol=1e-9)
    a, b = random_pose_matrix(rng), random_pose_matrix(rng)
    E = M(cellframe.express_offset(P(O), P(a), P(b)))
    np.testing.assert_allclose(b @ E @ inv(b), a @ O @ inv(a), atol=1e-9)  # the same motion in R


def test_shift_point_convert_frame_and_convert_tool_on_points():
    rng = np.random.default_rng(SEED + 1100)
    uf_old, uf_new = random_pose_matrix(rng, 600), random_pose_matrix(rng, 600)
    tool_old, tool_new = random_pose_matrix(rng, 100), random_pose_matrix(rng, 100)
    frames = frames_with([(1, uf_old), (2, uf_new)], [(1, tool_old), (2, tool_new)])
    p = point(random_pose_matrix(rng, 400), uframe=1, utool=1, comment="P1")
    O = cellframe.frame_offset(P(uf_old), P(uf_new))
    shifted = cellframe.shift_point(p, O)
    np.testing.assert_allclose(M(shifted.uf_T_tool), M(O) @ M(p.uf_T_tool), atol=1e-9)
    assert (shifted.uframe, shifted.utool, shifted.comment) == (1, 1, "P1")
    many = cellframe.shift_points([p, p], O)
    assert len(many) == 2 and np.allclose(M(many[1].uf_T_tool), M(shifted.uf_T_tool))
    # Eq. 14: re-expressed in the re-taught frame, the point keeps its numbers
    conv = cellframe.convert_frame(p, O, 2, frames)
    assert conv.uframe == 2
    np.testing.assert_allclose(M(conv.uf_T_tool), M(p.uf_T_tool), atol=1e-9)
    # Eq. 10: rewritten for the re-taught tool, the point keeps its tool-tip pose in R
    D = cellframe.tool_offset(P(tool_old), P(tool_new))
    tconv = cellframe.convert_tool(p, D, 2, frames)
    assert tconv.utool == 2
    np.testing.assert_allclose(M(tconv.uf_T_tool), M(p.uf_T_tool), atol=1e-9)
    with pytest.raises(cellframe.Error) as e:
        cellframe.convert_frame(p, O, 12, frames)
    assert e.value.code == "OutOfRange"


def test_offset_registers_frame_and_componentwise():
    p = point(cellframe.Pose.from_xyzwpr(500, 20, 300, 180, 0, 90).matrix(), uframe=1, utool=1)
    shift = cellframe.Pose.from_xyzwpr(10, -5, 2, 0, 0, 0)
    pr = cellframe.PositionRegister.cartesian(shift)
    for mode in (cellframe.CartesianOffsetMode.Frame, cellframe.CartesianOffsetMode.Componentwise):
        out = cellframe.apply_offset(p, pr, mode)
        np.testing.assert_allclose(M(out.uf_T_tool)[:3, 3], [510, 15, 302], atol=1e-9)  # pure translations agree
    out = cellframe.apply_tool_offset(p, pr)
    np.testing.assert_allclose(M(out.uf_T_tool), M(p.uf_T_tool) @ M(shift), atol=1e-12)
    jr = cellframe.PositionRegister.joint(cellframe.JointPoint([1, 2, 3, 4, 5, 6]))
    with pytest.raises(cellframe.Error) as e:
        cellframe.apply_offset(p, jr, cellframe.CartesianOffsetMode.Frame)
    assert e.value.code == "WrongKind"
    with pytest.raises(cellframe.Error) as e:
        cellframe.apply_tool_offset(p, jr)
    assert e.value.code == "WrongKind"
    jp = cellframe.apply_offset(cellframe.JointPoint([0, 0, 0, 0, 0, 0]), jr)
    assert list(jp.joints) == [1, 2, 3, 4, 5, 6]


# ---- vision --------------------------------------------------------------------------------------


@pytest.mark.parametrize("case", range(30))
def test_fixed_camera_offset_puts_taught_points_on_the_moved_part(case):
    rng = np.random.default_rng(SEED + 1200 + case)
    ref = cellframe.vision_pose(cellframe.Vision2d(rng.uniform(-200, 200), rng.uniform(-200, 200), rng.uniform(-180, 180)))
    motion = matrix(rz(rng.uniform(-60, 60)), [rng.uniform(-50, 50), rng.uniform(-50, 50), 0])
    found = P(motion @ M(ref))
    Ov = M(cellframe.fixed_camera_offset(ref, found))
    np.testing.assert_allclose(Ov, motion, atol=1e-9)
    obj_T_tool = random_pose_matrix(rng, 100)
    taught = M(ref) @ obj_T_tool  # a point on the reference part, in UF_cal = Vis
    np.testing.assert_allclose(Ov @ taught, M(found) @ obj_T_tool, atol=1e-9)
    # points taught in another UF: the same motion in R
    ufcal, uf = random_pose_matrix(rng, 800), random_pose_matrix(rng, 800)
    Ouf = M(cellframe.fixed_camera_offset(ref, found, P(ufcal), P(uf)))
    np.testing.assert_allclose(uf @ Ouf @ inv(uf), ufcal @ motion @ inv(ufcal), atol=1e-9)
    # Table 6 as a whole: apply_vision_offset on points of UF 1 with UF_cal = UF 2
    frames = frames_with([(1, uf), (2, ufcal)])
    pts = [point(inv(uf) @ ufcal @ taught, uframe=1)]
    out = cellframe.apply_vision_offset(ref, cellframe.FindResult.found(found, 95.0), 2, pts, frames)
    np.testing.assert_allclose(uf @ M(out[0].uf_T_tool), ufcal @ M(found) @ obj_T_tool, atol=1e-8)


def test_vision_pose_is_xyzwpr_with_roll_as_r():
    v = cellframe.vision_pose(cellframe.Vision2d(10, 20, 30), z_mm=5, w_deg=1, p_deg=2)
    np.testing.assert_allclose(M(v), M(cellframe.Pose.from_xyzwpr(10, 20, 5, 1, 2, 30)), atol=1e-15)
    with pytest.raises(cellframe.Error) as e:
        cellframe.vision_pose(cellframe.Vision2d(float("nan"), 0, 0))
    assert e.value.code == "NonFinite"


def test_mobile_and_gripper_camera_offsets():
    rng = np.random.default_rng(SEED + 1300)
    flange_T_vis = random_pose_matrix(rng, 100)
    obj_ref = random_pose_matrix(rng, 800)
    motion = random_pose_matrix(rng, 50)
    obj_found = motion @ obj_ref
    snaps = []
    for obj in (obj_ref, obj_found):
        flange = random_pose_matrix(rng, 600)  # each snap from its own robot pose
        snaps.append(cellframe.CameraSnap(P(flange), P(inv(flange @ flange_T_vis) @ obj)))
    np.testing.assert_allclose(M(cellframe.object_in_base(P(flange_T_vis), snaps[0])), obj_ref, atol=1e-9)
    uf = random_pose_matrix(rng, 500)
    Om = M(cellframe.mobile_camera_offset(P(flange_T_vis), snaps[0], snaps[1], P(uf)))
    taught = inv(uf) @ obj_ref @ random_pose_matrix(rng, 50)  # a point on the reference part, in the UF
    np.testing.assert_allclose(uf @ Om @ taught, motion @ uf @ taught, atol=1e-8)
    # part in the gripper seen by a fixed camera
    base_T_vis = random_pose_matrix(rng, 800)
    tool = random_pose_matrix(rng, 150)
    f_obj_ref, f_obj_found = random_pose_matrix(rng, 100), random_pose_matrix(rng, 100)
    gs = []
    for f_obj in (f_obj_ref, f_obj_found):
        flange = random_pose_matrix(rng, 600)
        gs.append(cellframe.CameraSnap(P(flange), P(inv(base_T_vis) @ flange @ f_obj)))
    S = M(cellframe.gripper_camera_offset(P(base_T_vis), gs[0], gs[1], P(tool)))
    place = random_pose_matrix(rng, 500)  # a taught point (tool pose in R)
    flange_now = place @ S @ inv(tool)
    np.testing.assert_allclose(flange_now @ f_obj_found, place @ inv(tool) @ f_obj_ref, atol=1e-8)


def test_find_results_never_give_a_stale_offset():
    ref = cellframe.Pose.from_xyzwpr(1, 2, 0, 0, 0, 3)
    ok = cellframe.FindResult.found(ref, 90.0)
    assert ok.is_found and ok.score == 90.0 and ok.register_value == 1 and ok.status == cellframe.FindStatus.Found
    bad = cellframe.FindResult.failed(cellframe.FindStatus.LowScore, "score 41 below 70")
    assert not bad.is_found and bad.register_value == 3 and bad.reason == "score 41 below 70"
    for call in (
        lambda: bad.vis_T_obj,
        lambda: cellframe.vision_offset(ref, bad),
        lambda: cellframe.snap_from(ref, bad),
        lambda: cellframe.apply_vision_offset(ref, bad, 1, [], cellframe.FrameTable()),
    ):
        with pytest.raises(cellframe.Error) as e:
            call()
        assert e.value.code == "FindFailed"
        assert "LowScore" in str(e.value) or "score 41" in str(e.value)
    for call, code in (
        (lambda: cellframe.FindResult.found(ref, 101.0), "InvalidArgument"),
        (lambda: cellframe.FindResult.found(ref, float("nan")), "NonFinite"),
        (lambda: cellframe.FindResult.failed(cellframe.FindStatus.Found, "x"), "InvalidArgument"),
    ):
        with pytest.raises(cellframe.Error) as e:
            call()
        assert e.value.code == code


def homography_apply(H, pts):
    h = (H @ np.column_stack([pts, np.ones(len(pts))]).T).T
    return h[:, :2] / h[:, 2:]


@pytest.mark.parametrize("case", range(20))
def test_grid_calibration_recovers_a_simulated_camera(case):
    rng = np.random.default_rng(SEED + 1400 + case)
    # a camera looking down: pixel = K [r1 r2 t] (x, y, 1), v axis down
    vis = np.array([[x, y] for x in range(0, 201, 50) for y in range(0, 151, 50)], dtype=float)
    # looking down (camera z into the sheet), turned about the view axis and tilted up to 20°: projective
    R = rx(rng.uniform(-20, 20)) @ ry(rng.uniform(-20, 20)) @ rz(rng.uniform(-180, 180)) @ np.diag([1.0, -1.0, -1.0])
    K = np.array([[2000.0, 0, 640], [0, 2000.0, 480], [0, 0, 1]])
    cam_T_vis = matrix(R, [rng.uniform(-100, 0), rng.uniform(-80, 0), 800 + rng.uniform(0, 200)])
    H_pix_vis = K @ cam_T_vis[:3, [0, 1, 3]]
    pixels = homography_apply(H_pix_vis, vis)
    g = cellframe.calibrate_grid(pixels, vis)
    assert g.rms_mm < 1e-9 and g.residual_mm.shape == (len(vis),)
    np.testing.assert_allclose(g.to_vis(pixels), vis, atol=1e-8)
    np.testing.assert_allclose(g.to_vis(pixels[3]), vis[3], atol=1e-8)
    Hn = g.vis_H_pixel / g.vis_H_pixel[2, 2]
    Ht = np.linalg.inv(H_pix_vis)
    np.testing.assert_allclose(Hn, Ht / Ht[2, 2], rtol=1e-7, atol=1e-12)
    assert g.mm_per_pixel == pytest.approx(cam_T_vis[2, 3] / 2000.0, rel=0.5)
    m = g.measure(cellframe.PixelFind(*pixels[5], 0.0))
    assert (m.x, m.y) == pytest.approx(tuple(vis[5]), abs=1e-8)


def test_grid_calibration_and_vision_frame_errors():
    vis = np.array([[0, 0], [100, 0], [0, 100], [100, 100.0]])
    for pixels, sheet, code in (
        (vis[:3], vis[:3], "TooFewInputs"),
        (vis, vis[:3], "SizeMismatch"),
        (np.zeros((4, 3)), vis, "SizeMismatch"),
        (np.where(vis == 100, np.nan, vis), vis, "NonFinite"),
        (np.array([[0, 0], [1, 1], [2, 2], [3, 3.0]]), vis, "CollinearPoints"),
    ):
        with pytest.raises(cellframe.Error) as e:
            cellframe.calibrate_grid(pixels, sheet)
        assert e.value.code == code
    # the vision frame checked against a UF taught on the same grid: exact touches give the identity
    base_T_ufcal = cellframe.Pose.from_xyzwpr(800, -100, 50, 0, 0, 30)
    touches = np.array([(base_T_ufcal @ [x, y, 0.0]) for x, y in vis])
    check = cellframe.check_vision_frame(base_T_ufcal, vis, touches)
    assert check.origin_offset_mm < 1e-9 and check.angle_deg < 1e-9
    with pytest.raises(cellframe.Error) as e:
        cellframe.check_vision_frame(base_T_ufcal, vis, touches[:3])
    assert e.value.code == "SizeMismatch"


# ---- cell transfer ----------------------------------------------------------------------------------


@pytest.mark.parametrize("case", range(20))
def test_align_cells_and_transfer_points_reach_the_same_place_on_the_fixture(case):
    rng = np.random.default_rng(SEED + 1500 + case)
    fixture = np.array([[0, 0, 0], [400, 0, 0], [0, 300, 0], [400, 300, 50.0]])
    baseA_T_fix, baseB_T_fix = random_pose_matrix(rng, 800), random_pose_matrix(rng, 800)
    inA = (baseA_T_fix[:3, :3] @ fixture.T).T + baseA_T_fix[:3, 3]
    inB = (baseB_T_fix[:3, :3] @ fixture.T).T + baseB_T_fix[:3, 3]
    al = cellframe.align_cells(fixture, inA, inB)
    truth = baseB_T_fix @ inv(baseA_T_fix)
    np.testing.assert_allclose(M(al.baseB_T_baseA), truth, atol=1e-9)
    np.testing.assert_allclose(M(cellframe.cell_base_transform(P(baseA_T_fix), P(baseB_T_fix))), truth, atol=1e-9)
    assert al.sigma_mm < 1e-9 and al.point_count == 4
    assert al.transfer_sigma_mm([0, 0, 0], 0.05) > 0 and al.rotation_sigma_deg(0.05) > 0
    uf1 = random_pose_matrix(rng, 600)
    frames = frames_with([(1, uf1)], [(1, random_pose_matrix(rng, 100))])
    pts = [point(random_pose_matrix(rng, 300), uframe=1, utool=1), point(random_pose_matrix(rng, 300), 0, 1)]
    for mode in (cellframe.TransferMode.ShiftPoints, cellframe.TransferMode.RewriteFrames):
        out = cellframe.transfer_points(pts, frames, al.baseB_T_baseA, mode, cellframe.ToolTransfer.UseTaughtTools)
        assert len(out.points) == 2 and out.shift_mm.shape == (2,)
        for a, b in zip(pts, out.points):
            in_a = M(frames.uframe(a.uframe)) @ M(a.uf_T_tool)
            in_b = M(out.frames.uframe(b.uframe)) @ M(b.uf_T_tool)
            np.testing.assert_allclose(in_b, truth @ in_a, atol=1e-8)
    oc = M(cellframe.cell_frame_offset(P(uf1), al.baseB_T_baseA))
    np.testing.assert_allclose(oc, inv(uf1) @ truth @ uf1, atol=1e-9)


def test_transfer_points_refuses_bad_tools():
    frames = cellframe.FrameTable()
    pts = [point(np.eye(4))]
    tools = [cellframe.RobotTool(1, cellframe.Pose()), cellframe.RobotTool(1, cellframe.Pose())]
    with pytest.raises(cellframe.Error) as e:
        cellframe.transfer_points(
            pts, frames, cellframe.Pose(), cellframe.TransferMode.ShiftPoints, cellframe.ToolTransfer.UseTaughtTools, tools
        )
    assert e.value.code == "Duplicate"
    with pytest.raises(cellframe.Error) as e:
        cellframe.align_cells(np.eye(3) * 100, np.eye(3) * 100, np.eye(4)[:, :3] * 100)
    assert e.value.code == "SizeMismatch"
