"""The examples of docs/python.md run and print what the page says (doctest of its >>> lines, run
from the source tree so that the page's relative paths such as tests/data/ls/... resolve)."""
import doctest
import os
import pathlib

ROOT = pathlib.Path(__file__).resolve().parents[2]


def test_docs_python_md_examples():
    cwd = os.getcwd()
    os.chdir(ROOT)
    try:
        result = doctest.testfile(str(ROOT / "docs" / "python.md"), module_relative=False,
                                  optionflags=doctest.ELLIPSIS | doctest.NORMALIZE_WHITESPACE)
    finally:
        os.chdir(cwd)
    assert result.attempted > 20
    assert result.failed == 0
