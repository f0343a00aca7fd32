"""The type stubs (src/python/cellframe.pyi) declare every name the application bindings register,
with the attributes and methods of each class, so editors never miss one."""

import ast
import pathlib

import cellframe

STUBS = pathlib.Path(__file__).resolve().parents[2] / "src" / "python" / "cellframe.pyi"
# Declared by the core section of the stubs (bind_core / bind_pose / bind_error).
CORE = {"Error", "Pose", "Xyzwpr", "Config", "CartesianPoint", "JointPoint", "FrameTable", "PositionRegister", "Robot"}


def declared():
    tree = ast.parse(STUBS.read_text(encoding="utf-8"))
    names = {}
    for node in tree.body:
        if isinstance(node, ast.ClassDef):
            names[node.name] = {
                n.name if isinstance(n, (ast.FunctionDef, ast.ClassDef)) else
                (n.target.id if isinstance(n, ast.AnnAssign) else n.targets[0].id)
                for n in node.body
                if isinstance(n, (ast.FunctionDef, ast.ClassDef, ast.Assign))
                or (isinstance(n, ast.AnnAssign) and isinstance(n.target, ast.Name))
            }
        elif isinstance(node, ast.FunctionDef):
            names[node.name] = set()
        elif isinstance(node, ast.AnnAssign) and isinstance(node.target, ast.Name):
            names[node.target.id] = set()  # a module constant: `max_utool: int`
    return names


def test_every_application_name_has_a_stub():
    stubs = declared()
    apps = [n for n in dir(cellframe) if not n.startswith("_") and n not in CORE]
    missing = [n for n in apps if n not in stubs]
    assert missing == []
    for n in apps:
        obj = getattr(cellframe, n)
        if isinstance(obj, type):
            members = {m for m in vars(obj) if not m.startswith("_")}
            if hasattr(obj, "__members__"):
                members = set(obj.__members__)
            assert members - stubs[n] == set(), n
