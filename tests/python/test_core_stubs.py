"""The type stubs (src/python/cellframe.pyi, installed next to the module) name every public
object of the module and nothing that does not exist: editors see what Python has."""
import ast
import pathlib

import cellframe as cf

STUB = pathlib.Path(__file__).resolve().parents[2] / "src" / "python" / "cellframe.pyi"


def names(body):
    out = set()
    for node in body:
        if isinstance(node, (ast.ClassDef, ast.FunctionDef)):
            out.add(node.name)
        elif isinstance(node, ast.AnnAssign) and isinstance(node.target, ast.Name):
            out.add(node.target.id)
        elif isinstance(node, ast.Assign):
            out.update(t.id for t in node.targets if isinstance(t, ast.Name))
    return out


def stub_tree():
    return ast.parse(STUB.read_text(encoding="utf-8"))


def test_every_public_name_has_a_stub_and_every_stub_exists():
    tree = stub_tree()
    stub = names(tree.body)
    public = {n for n in dir(cf) if not n.startswith("__")}
    assert public - stub == set(), "missing in cellframe.pyi"
    helpers = {"ArrayLike", "NDArray", "PoseLike", "PathLike", "__version__"}
    assert stub - public - helpers == set(), "in cellframe.pyi but not in the module"


def test_the_fanuc_and_robots_submodules_match():
    tree = stub_tree()
    classes = {n.name: n for n in tree.body if isinstance(n, ast.ClassDef)}
    for sub in ("fanuc", "robots", "report"):
        stub = names(classes[sub].body)
        public = {n for n in dir(getattr(cf, sub)) if not n.startswith("__")}
        assert public - stub == set(), f"missing in cellframe.pyi class {sub}"
        assert stub - public == set(), f"in cellframe.pyi class {sub} but not in cellframe.{sub}"


def test_the_core_section_is_marked_for_the_application_bindings():
    text = STUB.read_text(encoding="utf-8")
    assert "==== core section" in text and "==== end of the core section" in text
