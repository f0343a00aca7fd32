"""cellframe.fanuc: .LS programs read losslessly, shifted and written; every changed value checked
against the physical truth computed independently in numpy (O·P, P·R, UF⁻¹·UF'...)."""
import difflib
import os

import numpy as np
import pytest

import cellframe as cf

fanuc = cf.fanuc
Rotation = pytest.importorskip("scipy.spatial.transform").Rotation


def numpy_pose(v):
    """The 4x4 matrix of FANUC x y z w p r, built with scipy (independent of cellframe)."""
    M = np.eye(4)
    M[:3, :3] = Rotation.from_euler("xyz", np.asarray(v)[3:6], degrees=True).as_matrix()
    M[:3, 3] = np.asarray(v)[:3]
    return M


def fixtures(ls_dir):
    return sorted(p for p in ls_dir.glob("*.ls"))


def test_every_fixture_reads_and_writes_back_byte_identical(ls_dir):
    files = fixtures(ls_dir)
    assert len(files) >= 10
    for path in files:
        prog = fanuc.read_ls(path)
        data = path.read_bytes()
        assert fanuc.to_ls_bytes(prog) == data, path.name
        # the str form carries bytes that are not UTF-8 as surrogates: parse_ls gives them back
        assert fanuc.to_ls_bytes(fanuc.parse_ls(fanuc.to_ls_text(prog), path.name)) == data, path.name
        assert fanuc.to_ls_bytes(fanuc.parse_ls(data)) == data


def test_inspect_a_program(ls_dir):
    prog = fanuc.read_ls(ls_dir / "basic_cartesian.ls")
    assert prog.name == "BASIC_CART" and prog.comment() == "basic fixture"
    assert prog.point_numbers == [1, 2, 3, 4, 5, 6, 7]
    g = prog.position(1).group(1)
    assert (g.uframe, g.utool, g.representation) == (1, 2, fanuc.Representation.Cartesian)
    assert g.xyzwpr == cf.Xyzwpr(550, 0, 300, 180, 0, 90)
    assert prog.position(1).comment == "HOME"
    cp = prog.cartesian_point(1)
    assert cp.uf_T_tool == cf.Pose.from_xyzwpr(550, 0, 300, 180, 0, 90) and cp.config == cf.Config("N U T, 0, 0, 0")
    numbers, values = prog.cartesian_arrays()
    assert list(numbers) == prog.point_numbers and values.shape == (7, 6)
    s = prog.summary()
    assert s.positions == 7 and s.groups[0].cartesian == 7 and s.offset_motions >= 1
    assert "UFRAME_NUM=1" in prog.instructions[1]
    assert s.register_motions == 1 and s.palletizing_motions == 0


def test_palletizing_motions_are_counted_and_their_points_not_shifted(ls_dir):
    src = ls_dir / "pallet_stack.ls"
    prog = fanuc.read_ls(src)
    s = prog.summary()
    assert (s.motions, s.palletizing_motions, s.register_motions) == (4, 2, 0)
    assert s.undefined_points == [] and s.unused_points == []
    report = fanuc.shift(prog, cf.Pose.from_xyzwpr([10, 0, 0, 0, 0, 0]))
    assert report.count(fanuc.EditStatus.Changed) == 1
    before, after = src.read_bytes(), fanuc.to_ls_bytes(prog)
    assert after[: after.index(b"/MN")] == before[: before.index(b"/MN")]  # /APPL as it was


def test_shift_is_o_times_p_for_every_point(ls_dir, tmp_path):
    src = ls_dir / "basic_cartesian.ls"
    prog = fanuc.read_ls(src)
    _, before = prog.cartesian_arrays()
    offset = [1.5, -0.8, 0.3, 0.2, -0.1, 0.7]
    O = numpy_pose(offset)
    report = fanuc.shift(prog, cf.Pose.from_xyzwpr(offset))
    assert report.count(fanuc.EditStatus.Changed) == 7
    _, after = prog.cartesian_arrays()
    for b, a, e in zip(before, after, report.entries):
        np.testing.assert_allclose(numpy_pose(a), O @ numpy_pose(b), atol=1e-9)
        assert e.before == cf.Xyzwpr(*b) and e.after == cf.Xyzwpr(*a)
    out = tmp_path / "moved.ls"
    result = fanuc.write_ls(prog, out)
    assert result.written == str(out) and not result.replaced
    back = fanuc.read_ls(out)
    _, printed = back.cartesian_arrays()
    for b, p in zip(before, printed):  # the file holds 3 decimals
        np.testing.assert_allclose(numpy_pose(p)[:3, 3], (O @ numpy_pose(b))[:3, 3], atol=1e-3)
    # the diff shows the moved values and nothing else: only X..R lines of /POS change
    diff = [l for l in difflib.unified_diff(src.read_text().splitlines(), out.read_text().splitlines(), n=0, lineterm="")
            if l[:1] in "+-" and not l.startswith(("+++", "---"))]
    assert diff and all(("X =" in l or "W =" in l or "Y =" in l or "Z =" in l or "P =" in l or "R =" in l) for l in diff)


def test_identity_shift_and_inverse_shift_give_the_text_back(ls_dir):
    src = ls_dir / "basic_cartesian.ls"
    prog = fanuc.read_ls(src)
    fanuc.shift(prog, cf.Pose())
    assert fanuc.to_ls_bytes(prog) == src.read_bytes()
    O = cf.Pose.from_xyzwpr(10, -5, 2, 0, 0, 3)
    fanuc.shift(prog, O)
    assert fanuc.to_ls_bytes(prog) != src.read_bytes()
    fanuc.shift(prog, O.inverse())
    assert fanuc.to_ls_bytes(prog) == src.read_bytes()


def test_tool_shift_is_p_times_right_and_reexpress_keeps_the_robot_pose(ls_dir):
    prog = fanuc.read_ls(ls_dir / "basic_cartesian.ls")
    _, before = prog.cartesian_arrays()
    right = [0.5, -0.2, 1.0, 0, 0, 0.5]
    fanuc.tool_shift(prog.copy(), cf.Pose.from_xyzwpr(right))  # a copy: prog is unchanged
    assert np.array_equal(prog.cartesian_arrays()[1], before)
    fanuc.tool_shift(prog, cf.Pose.from_xyzwpr(right))
    _, after = prog.cartesian_arrays()
    for b, a in zip(before, after):
        np.testing.assert_allclose(numpy_pose(a), numpy_pose(b) @ numpy_pose(right), atol=1e-9)
    uf1 = [800, -250, -120, 0, 0, 30]
    uf2 = [100, 50, 0, 0, 0, -10]
    frames = cf.FrameTable(uframes={1: cf.Pose.from_xyzwpr(uf1), 2: cf.Pose.from_xyzwpr(uf2)})
    prog2 = fanuc.read_ls(ls_dir / "basic_cartesian.ls")
    fanuc.reexpress(prog2, 2, 2, frames)
    _, re = prog2.cartesian_arrays()
    for b, a in zip(before, re):
        np.testing.assert_allclose(numpy_pose(uf2) @ numpy_pose(a), numpy_pose(uf1) @ numpy_pose(b), atol=1e-8)
    assert prog2.position(1).group(1).uframe == 2


def test_transfer_to_another_cell(ls_dir):
    prog = fanuc.read_ls(ls_dir / "basic_cartesian.ls")
    _, before = prog.cartesian_arrays()
    uf1 = cf.Pose.from_xyzwpr(800, -250, -120, 0, 0, 30)
    frames_a = cf.FrameTable(uframes={1: uf1})
    X = cf.Pose.from_xyzwpr(12, -3, 0.5, 0, 0, 1.5)  # baseB_T_baseA
    edit = fanuc.transfer(prog, frames_a, X, cf.TransferMode.ShiftPoints, cf.ToolTransfer.KeepToolValues)
    assert [u.uframe for u in edit.uframe_offsets] == [1]
    _, after = prog.cartesian_arrays()
    for b, a in zip(before, after):  # robot B's tool where robot A's was: X·UF·P_A == UF·P_B
        np.testing.assert_allclose(uf1.matrix() @ numpy_pose(a), X.matrix() @ uf1.matrix() @ numpy_pose(b), atol=1e-8)
    prog2 = fanuc.read_ls(ls_dir / "basic_cartesian.ls")
    edit2 = fanuc.transfer(prog2, frames_a, X, cf.TransferMode.RewriteFrames, cf.ToolTransfer.UseTaughtTools,
                           robot_b_tools={2: cf.Pose.from_xyzwpr(0, 0, 201, 0, 0, 0)})
    assert edit2.frames_b.uframe(1).is_near(X @ uf1, 1e-9, 1e-9)
    assert edit2.frames_b.utool(2).is_near(cf.Pose.from_xyzwpr(0, 0, 201, 0, 0, 0), 1e-12, 1e-12)


def test_selection_and_python_edit_callback(ls_dir):
    prog = fanuc.read_ls(ls_dir / "basic_cartesian.ls")
    report = fanuc.shift(prog, cf.Pose.from_xyzwpr(1, 0, 0, 0, 0, 0), fanuc.PointSelection(numbers="2-3,5"))
    assert [e.point for e in report.changed] == [2, 3, 5]
    assert fanuc.parse_point_numbers("1-20,25") == [fanuc.NumberRange(1, 20), fanuc.NumberRange(25, 25)]
    sel = fanuc.PointSelection(numbers=[1, (4, 5)], uframe=1)
    assert len(sel.numbers) == 2 and sel.filtered()

    def raise_z(p):
        p.uf_T_tool = cf.Pose.from_translation([0, 0, 10]) @ p.uf_T_tool
        return p

    prog2 = fanuc.read_ls(ls_dir / "basic_cartesian.ls")
    rep = fanuc.edit_points(prog2, fanuc.PointSelection(numbers=1), raise_z)
    assert rep.count(fanuc.EditStatus.Changed) == 1
    assert prog2.position(1).group(1).xyzwpr.z == pytest.approx(310)

    def broken(p):
        raise ValueError("from the callback")

    with pytest.raises(ValueError, match="from the callback"):
        fanuc.edit_points(fanuc.read_ls(ls_dir / "basic_cartesian.ls"), None, broken)


def test_edit_a_group_directly(ls_dir):
    prog = fanuc.read_ls(ls_dir / "basic_cartesian.ls")
    g = prog.position(3).group(1)
    v = g.xyzwpr
    v.x += 1
    g.xyzwpr = v
    text = fanuc.to_ls_text(prog)
    assert text != (ls_dir / "basic_cartesian.ls").read_text()
    assert fanuc.parse_ls(text).position(3).group(1).xyzwpr.x == pytest.approx(v.x, abs=1e-3)


def test_unreadable_config_text_is_shown_and_kept_as_found():
    # a 4-axis robot's shorter CONFIG: not interpreted, shown and written as found
    text = ("/PROG  SCARA\n/MN\n   1:L P[1] 100mm/sec FINE    ;\n/POS\nP[1]{\n   GP1:\n"
            "\tUF : 1, UT : 1,\t\tCONFIG : 'N, 0',\n"
            "\tX =   100.000  mm,\tY =   200.000  mm,\tZ =   300.000  mm,\n"
            "\tW =     0.000 deg,\tP =     0.000 deg,\tR =    90.000 deg\n};\n/END\n")
    prog = fanuc.parse_ls(text, "scara.ls")
    g = prog.position(1).group(1)
    assert g.config_parsed is False
    assert g.config_text == "N, 0"
    assert "'N, 0'" in repr(g)
    assert fanuc.to_ls_text(prog) == text
    ok = fanuc.parse_ls(text.replace("'N, 0'", "'N U T, 0, 0, 0'"))
    assert ok.position(1).group(1).config_parsed is True
    assert "'N U T, 0, 0, 0'" in repr(ok.position(1).group(1))


def test_joint_program_and_representation(ls_dir):
    prog = fanuc.read_ls(ls_dir / "crlf_joint.ls")
    joints = [p for p in prog.positions for g in p.groups if g.representation == fanuc.Representation.Joint]
    assert joints
    robot = cf.Robot.preset("lrmate200id")
    report = fanuc.to_cartesian(prog, robot, cf.FrameTable(),
                                options=fanuc.RepresentationOptions(skip_unsolved=True, arm_base_fixed=True))
    assert len(report.points) >= 1
    for cp in report.points:
        if cp.status == fanuc.EditStatus.Changed:
            T = robot.forward(cp.joints[:6])
            assert cf.Pose.from_xyzwpr(cp.base_T_flange).is_near(T, 1e-9, 1e-9)


def test_write_protocol_refusals(ls_dir, tmp_path):
    src = tmp_path / "in.ls"
    src.write_bytes((ls_dir / "basic_cartesian.ls").read_bytes())
    prog = fanuc.read_ls(src)
    with pytest.raises(cf.Error) as e:
        fanuc.write_ls(prog, src)
    assert e.value.code == "InvalidArgument"
    fanuc.write_ls(prog, src, allow_overwrite_input=True)
    other = tmp_path / "other.ls"
    other.write_text("x")
    with pytest.raises(cf.Error) as e:
        fanuc.write_ls(prog, other, allow_overwrite_existing=False)
    assert "exists" in str(e.value)
    with pytest.raises(cf.Error) as e:
        fanuc.write_ls(prog, tmp_path)
    assert e.value.code == "IoError"
    assert fanuc.write_ls(prog, other).replaced
    assert not [p for p in os.listdir(tmp_path) if ".tmp-" in p]
