"""The simulated workcell (§4) through the Python bindings: devices, tags, snap helpers, the
calibrations against the real cell and the export of tags, against simulated truth; error paths."""

import numpy as np
import pytest

import cellframe
from apps_support import SEED, chapter_orientations, inv, matrix, touches_for

P = cellframe.Pose.from_matrix

BLOCK_VERTICES = [[0, 0, 0], [400, 0, 0], [400, 300, 0], [0, 300, 0], [0, 0, 100], [400, 0, 100], [400, 300, 100], [0, 300, 100]]
BLOCK_FACES = [[0, 3, 2, 1], [4, 5, 6, 7], [0, 1, 5, 4], [1, 2, 6, 5], [2, 3, 7, 6], [3, 0, 4, 7]]
TOP = 1


def block():
    return cellframe.DeviceGeometry(np.array(BLOCK_VERTICES, dtype=float), BLOCK_FACES)


def test_snap_helpers_on_a_block():
    g = block()
    assert g.vertices.shape == (8, 3)
    np.testing.assert_allclose(cellframe.snap_vertex(g, 6).matrix(), matrix(np.eye(3), [400, 300, 100]), atol=0)
    np.testing.assert_allclose(cellframe.snap_edge_midpoint(g, 4, 5).translation, [200, 0, 100], atol=1e-12)
    centre = cellframe.snap_polygon_centre(g, TOP, cellframe.Axis.MinusZ).matrix()
    np.testing.assert_allclose(centre[:3, 3], [200, 150, 100], atol=1e-9)
    np.testing.assert_allclose(centre[:3, 2], [0, 0, -1], atol=1e-12)  # +z into the surface
    np.testing.assert_allclose(centre[:3, 0], [1, 0, 0], atol=1e-12)  # x along the reference
    near = cellframe.snap_surface(g, TOP, [100, 50, 180], cellframe.Axis.MinusZ).matrix()
    np.testing.assert_allclose(near[:3, 3], [100, 50, 100], atol=1e-9)
    s = cellframe.surface_tag([1, 2, 3], [0, 0, 1e300], cellframe.Axis.PlusZ).matrix()
    np.testing.assert_allclose(s[:3, 2], [0, 0, 1], atol=1e-12)
    for call, code in (
        (lambda: cellframe.snap_vertex(g, 8), "OutOfRange"),
        (lambda: cellframe.snap_edge_midpoint(g, 0, 6), "NotFound"),
        (lambda: cellframe.snap_polygon_centre(g, 6, cellframe.Axis.PlusZ), "OutOfRange"),
        (lambda: cellframe.snap_surface(g, TOP, [900, 50, 100], cellframe.Axis.MinusZ), "InvalidArgument"),
        (lambda: cellframe.surface_tag([0, 0, 0], [0, 0, 0], cellframe.Axis.PlusZ), "InvalidArgument"),
        (lambda: cellframe.surface_tag([0, 0, np.nan], [0, 0, 1], cellframe.Axis.PlusZ), "NonFinite"),
        (lambda: cellframe.snap_vertex(g, 0, 2 * np.eye(3)), "NotRigid"),
    ):
        with pytest.raises(cellframe.Error) as e:
            call()
        assert e.value.code == code


def test_workcell_device_calibration_tool_calibration_and_export():
    rng = np.random.default_rng(SEED + 3000)
    cell_T_base = matrix(np.eye(3), [0, 0, 800])
    frames = cellframe.FrameTable()
    model_tool = matrix(np.eye(3), [0, 0, 150])
    frames.set_utool(1, P(model_tool))
    cell = cellframe.Workcell("robot", P(cell_T_base), frames)
    model = matrix(np.eye(3), [900, -200, 0])
    cell.add_device("fixture", P(model), block())
    cell.add_path("seam", "fixture")
    g = block()
    for i, v in enumerate([0, 1, 2, 3]):
        cell.add_tag("seam", f"T{i}", cellframe.snap_vertex(g, v))
    assert [t.name for t in cell.path("seam").tags] == ["T0", "T1", "T2", "T3"]
    assert [d.name for d in cell.devices] == ["robot", "fixture"]
    np.testing.assert_allclose(cell.base_T_device("fixture").matrix(), inv(cell_T_base) @ model, atol=1e-12)

    # the real fixture stands elsewhere; the real robot's tool tip (real UT 1) touched each tag
    real = model @ cellframe.Pose.from_xyzwpr(12, -7, 3, 0.5, -0.3, 2.0).matrix()
    real_frames = cellframe.FrameTable()
    real_tool = matrix(np.eye(3), [0.4, -0.3, 151.2])
    real_frames.set_utool(1, P(real_tool))
    touches = []
    for v, name in zip([0, 1, 2, 3], ["T0", "T1", "T2", "T3"]):
        base_p = (inv(cell_T_base) @ real @ np.append(BLOCK_VERTICES[v], 1.0))[:3]
        tool_pose = matrix(np.eye(3), base_p)
        touches.append(cellframe.TagTouch("seam", name, cellframe.CartesianPoint(P(tool_pose), uframe=0, utool=1)))
    result = cellframe.calibrate_device_frame(cell, touches, real_frames)
    np.testing.assert_allclose(result.cell_T_device_after.matrix(), real, atol=1e-9)
    np.testing.assert_allclose(cell.device("fixture").cell_T_device.matrix(), real, atol=1e-9)
    assert result.moved_mm > 10 and result.fit.rms_mm < 1e-9

    # the robot's UT from three real touches of one point
    ref = np.array([700.0, 100.0, -300.0])
    t = touches_for(real_tool, ref, chapter_orientations(rng, 3))
    tool_cal = cellframe.calibrate_robot_tool(cell, 1, P(t[0]), P(t[1]), P(t[2]))
    np.testing.assert_allclose(tool_cal.flange_T_tool_after.translation, real_tool[:3, 3], atol=1e-9)
    np.testing.assert_allclose(cell.robot_frames.utool(1).translation, real_tool[:3, 3], atol=1e-9)

    # a UF from three tags, and the tags exported as robot points in that UF
    uf = cellframe.user_frame_from_tags(cell, "seam", "T0", "T1", "T3")
    np.testing.assert_allclose(uf.base_T_uf.matrix(), inv(cell_T_base) @ real, atol=1e-9)
    frames2 = cell.robot_frames
    frames2.set_uframe(1, uf.base_T_uf)
    cell.robot_frames = frames2
    pts = cellframe.export_tags(cell, "seam", 1, 1)
    assert [p.comment for p in pts] == ["T0", "T1", "T2", "T3"]
    for p, name in zip(pts, ["T0", "T1", "T2", "T3"]):
        in_base = uf.base_T_uf.matrix() @ p.uf_T_tool.matrix()
        np.testing.assert_allclose(in_base, cell.base_T_tag("seam", name).matrix(), atol=1e-9)


def test_workcell_lookups_and_names():
    cell = cellframe.Workcell("robot", cellframe.Pose())
    cell.add_device("table", cellframe.Pose())
    for call, code in (
        (lambda: cell.device("nothing"), "NotFound"),
        (lambda: cell.add_device("table", cellframe.Pose()), "Duplicate"),
        (lambda: cell.add_device("", cellframe.Pose()), "InvalidArgument"),
        (lambda: cell.add_path("p", "nothing"), "NotFound"),
        (lambda: cell.tag("p", "x"), "NotFound"),
        (lambda: cellframe.Workcell("", cellframe.Pose()), "InvalidArgument"),
        (lambda: cellframe.calibrate_device_frame(cell, [], cellframe.FrameTable()), "TooFewInputs"),
        (lambda: cellframe.DeviceGeometry(np.zeros((3, 2))), "SizeMismatch"),
    ):
        with pytest.raises(cellframe.Error) as e:
            call()
        assert e.value.code == code
    cell.add_path("p", "table")
    cell.add_tag("p", "a", cellframe.Pose())
    with pytest.raises(cellframe.Error) as e:
        cell.add_tag("p", "a", cellframe.Pose())
    assert e.value.code == "Duplicate"
    cell.set_device_pose("table", cellframe.Pose.from_xyzwpr(100, 0, 0, 0, 0, 0))
    np.testing.assert_allclose(cell.base_T_tag("p", "a").translation, [100, 0, 0], atol=0)
