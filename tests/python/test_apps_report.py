"""cellframe.report: the HTML pages of the CLI's --report from Python, on simulated truth: a
self-contained page (no script, no URL) with its plots and tables, names from files escaped, and
bad arguments refused with cellframe.Error."""

import pathlib
import re

import numpy as np
import pytest

import cellframe as cf
from cellframe import fanuc

import apps_support as sim

LS = pathlib.Path(__file__).resolve().parents[1] / "data" / "ls" / "basic_cartesian.ls"


def self_contained(html):
    assert html.startswith("<!DOCTYPE html>")
    assert "<script" not in html.lower()
    assert re.search(r"(src|href)\s*=\s*\"(https?:)?//", html) is None
    assert "<svg" in html


def test_program_edit_report_lists_every_change():
    program = fanuc.read_ls(LS)
    offset = cf.Pose.from_xyzwpr(1.5, -0.8, 0.3, 0, 0, 0.7)
    rep = fanuc.shift(program, offset, fanuc.PointSelection(uframe=1))
    html = cf.report.program_edit_report(program, rep, facts=[("input", "<b>basic</b>")], edit="frame offset",
                                         offset=offset)
    self_contained(html)
    assert "&lt;b&gt;basic&lt;/b&gt;" in html and "<b>basic</b>" not in html
    # one table row per changed point, with its value after the shift as written
    for e in rep.changed:
        assert cf.format_number(e.after.x, 3) in html


def test_tool_teach_report_from_simulated_touches():
    rng = np.random.default_rng(sim.SEED)
    tcp = np.array([12.5, -4.0, 235.0])
    ref = np.array([900.0, 50.0, 300.0])
    poses = []
    for _ in range(6):
        R = sim.rot(rng.normal(size=3), rng.uniform(20, 60)) @ sim.rot([1, 0, 0], 180)
        poses.append(cf.Pose.from_rotation_translation(R, ref - R @ tcp))
    fit = cf.teach_tool_points(poses)
    assert np.allclose(fit.tcp_mm, tcp, atol=1e-9)
    html = cf.report.tool_teach_report(poses, fit, names=[f"T{i}" for i in range(6)])
    self_contained(html)
    assert "T5" in html
    with pytest.raises(cf.Error) as e:
        cf.report.tool_teach_report(poses, fit, names=["only one"])
    assert e.value.code == "SizeMismatch"


def test_alignment_report_draws_the_offset():
    T = cf.Pose.from_xyzwpr(2500, 100, 0, 0, 0, 30)
    html = cf.report.alignment_report(T, title="cells A and B")
    self_contained(html)
    assert "cells A and B" in html
    with pytest.raises(cf.Error) as e:
        cf.report.alignment_report(T, fits=[("only a title",)])
    assert e.value.code == "InvalidArgument"
