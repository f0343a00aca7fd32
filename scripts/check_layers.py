#!/usr/bin/env python3
"""Checks that cellframe's dependencies run one way (docs/architecture.md, "Layers").

Every header under include/cellframe/ and every source under src/ belongs to the layer of its
folder. A file may include cellframe headers of its own layer and of the layers before it, never
one of a later layer:

    core (core/, detail/, version.hpp) -> frames -> teach -> cell -> kinematics -> calibration
    -> fanuc -> report -> cli (src/cli/) -> python (src/python/)

The umbrella header cellframe.hpp includes everything and is exempt; only the CLI and the Python module may include it. Prints every violation as
"file:line: ..." and exits 1 when there is one; exits 0 and prints a one-line summary otherwise.

Usage: check_layers.py [REPOSITORY_ROOT]
"""

import pathlib
import re
import sys

LAYERS = ["core", "frames", "teach", "cell", "kinematics", "calibration", "fanuc", "report", "cli", "python"]
# folders (relative to include/cellframe/ or src/) that belong to a layer other than their name
ALIASES = {"detail": "core"}
INCLUDE = re.compile(r'^\s*#\s*include\s*[<"](cellframe/[^>"]+)[>"]')


def layer_of(relative: pathlib.PurePosixPath):
    """The layer of a path relative to include/cellframe/ or src/, or None when it has none."""
    parts = relative.parts
    if len(parts) == 1:  # a file directly in include/cellframe/ or src/
        return "core" if parts[0] in ("version.hpp", "version.hpp.in") else None
    folder = ALIASES.get(parts[0], parts[0])
    return folder if folder in LAYERS else None


def main() -> int:
    root = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else pathlib.Path(__file__).resolve().parent.parent)
    problems = []
    checked = 0
    trees = [(root / "include" / "cellframe", "include/cellframe"), (root / "src", "src")]
    for base, shown in trees:
        for path in sorted(base.rglob("*")):
            if path.suffix not in (".hpp", ".cpp", ".h") or not path.is_file():
                continue
            rel = pathlib.PurePosixPath(path.relative_to(base).as_posix())
            if shown == "include/cellframe" and rel.as_posix() == "cellframe.hpp":
                continue  # the umbrella header
            own = layer_of(rel)
            if own is None:
                problems.append(f"{shown}/{rel}: not in a layer folder ({', '.join(LAYERS)})")
                continue
            checked += 1
            for number, line in enumerate(path.read_text(encoding="utf-8", errors="replace").splitlines(), 1):
                m = INCLUDE.match(line)
                if not m:
                    continue
                target = pathlib.PurePosixPath(m.group(1)).relative_to("cellframe")
                if target.as_posix() == "cellframe.hpp":
                    if own in ("cli", "python"):
                        continue  # the top layer may use everything
                    problems.append(f"{shown}/{rel}:{number}: includes the umbrella header; include what is used")
                    continue
                theirs = layer_of(target)
                if theirs is None:
                    problems.append(f"{shown}/{rel}:{number}: includes {m.group(1)}, which is in no layer")
                elif LAYERS.index(theirs) > LAYERS.index(own):
                    problems.append(
                        f"{shown}/{rel}:{number}: the {own} layer includes {m.group(1)} of the later {theirs} layer "
                        f"(dependencies run {' -> '.join(LAYERS)})")
    for p in problems:
        print(p)
    if problems:
        print(f"check_layers: {len(problems)} problem(s) in {checked} files")
        return 1
    print(f"check_layers: {checked} files, every include goes to the same or an earlier layer")
    return 0


if __name__ == "__main__":
    sys.exit(main())
