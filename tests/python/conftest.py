"""Shared fixtures of the Python tests (run by ctest as python_tests: PYTHONPATH=build/python)."""
import os
import pathlib

import numpy as np
import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]


@pytest.fixture
def data_dir() -> pathlib.Path:
    return pathlib.Path(os.environ.get("CELLFRAME_TEST_DATA_DIR", ROOT / "tests" / "data"))


@pytest.fixture
def ls_dir(data_dir) -> pathlib.Path:
    return data_dir / "ls"


@pytest.fixture
def rng() -> np.random.Generator:
    """A seeded generator: every run draws the same cases."""
    return np.random.default_rng(20261215)


def random_xyzwpr(rng: np.random.Generator, n: int) -> np.ndarray:
    """n rows of x, y, z in ±1000 mm and w, p, r in ±180 deg (p in ±90)."""
    v = np.empty((n, 6))
    v[:, :3] = rng.uniform(-1000.0, 1000.0, (n, 3))
    v[:, 3] = rng.uniform(-180.0, 180.0, n)
    v[:, 4] = rng.uniform(-90.0, 90.0, n)
    v[:, 5] = rng.uniform(-180.0, 180.0, n)
    return v
