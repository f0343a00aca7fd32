"""Robot model files from Python (kinematics/robot_file.hpp): every preset round-trips exactly,
FK of the read model equals the preset's, a file by path, and every kind of bad file is a
cellframe.Error with its code and position."""

import numpy as np
import pytest

import cellframe as cf


@pytest.mark.parametrize("name", cf.Robot.preset_names())
def test_every_preset_round_trips_exactly(name, tmp_path):
    robot = cf.Robot.preset(name)
    text = robot.to_json()
    path = tmp_path / f"{name}.json"
    path.write_text(text, encoding="utf-8")
    for again in (cf.Robot.from_json(text), cf.Robot.from_file(path), cf.load_robot(str(path))):
        assert again.to_json() == text
        q = np.random.default_rng(5).uniform(-150, 150, size=(200, 6))
        assert np.array_equal(again.forward(q), robot.forward(q))


def test_long_and_short_preset_names_are_the_same_robot():
    assert cf.load_robot("fanuc_lrmate_200id").to_json() == cf.Robot.preset("lrmate200id").to_json()


def test_a_changed_geometry_moves_the_flange():
    text = cf.Robot.preset("lrmate200id").to_json().replace('"c4": 80', '"c4": 100')
    T0 = cf.fk(cf.Robot.preset("lrmate200id"), [0, 0, 0, 0, 0, 0])
    T1 = cf.fk(cf.Robot.from_json(text), [0, 0, 0, 0, 0, 0])
    # c4 is the wrist-to-flange length along the flange's Z axis: 20 mm more moves the flange by
    # 20 mm along that axis, the orientation unchanged
    assert np.allclose(T1.translation - T0.translation, 20.0 * T0.rotation[:, 2], atol=1e-9)
    assert np.allclose(T1.rotation, T0.rotation, atol=1e-12)


@pytest.mark.parametrize(
    "text, code, fragment",
    [
        ("{", "ParseError", "cell.json:1:"),
        ('{"name": "x", "geometry": {"a1": 50}}', "ParseError", "cell.json:1:"),
        ("", "ParseError", "cell.json"),
    ],
)
def test_bad_text_is_refused_with_its_position(text, code, fragment):
    with pytest.raises(cf.Error) as e:
        cf.Robot.from_json(text, "cell.json")
    assert e.value.code == code
    assert fragment in str(e.value)


def test_a_bad_value_names_the_field():
    text = cf.Robot.preset("lrmate200id").to_json().replace('"c2": 330', '"c2": -330')
    with pytest.raises(cf.Error) as e:
        cf.Robot.from_json(text, "cell.json")
    assert e.value.code == "InvalidArgument"
    assert "c2" in str(e.value) and "-330" in str(e.value)


def test_missing_file_and_unknown_name(tmp_path):
    with pytest.raises(cf.Error) as e:
        cf.Robot.from_file(tmp_path / "none.json")
    assert e.value.code in ("IoError", "NotFound")
    with pytest.raises(cf.Error) as e:
        cf.load_robot("lrmate")
    assert e.value.code == "NotFound" and "lrmate200id" in str(e.value)
