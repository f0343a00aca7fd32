#!/usr/bin/env python3
"""Every command's --json output has exactly the top-level keys docs/cli.md "JSON results" lists for its
kind of result, in that order, and every row of that table is run here (test cli_json_schema).

    python3 json_schema.py CELLFRAME SOURCE_DIR WORK

The table is read from the page itself: a row `| `command` | result | keys |`, whose keys are the
backquoted names of the third column outside parentheses (the parentheses give units and members).
Each case below runs one command on the test fixtures and names its row by the command and a fragment
of the result column.
"""
import json, os, re, shutil, subprocess, sys

CLI, SRC, WORK = (os.path.abspath(a) for a in sys.argv[1:4])
D = os.path.join(SRC, "tests", "cli", "data")
RT = os.path.join(D, "robot_transfer")
CAL = os.path.join(D, "calib")
UFS = ["--uframe-a", "1=1500,-300,200,0,0,15", "--uframe-a", "2=1500,400,200,0,0,-20"]
REPR = ["--robot", "lrmate200id", "--uframe-value", "1=600,-150,200,0,0,90", "--utool-value", "2=0,0,120,0,0,0"]
FOUND = ["--mode", "fixed", "--reference", "100,50,0", "--found", "103.2,48.9,1.5"]
P = os.path.join(D, "pick_place.ls")

# (command, fragment of the result column, arguments); "{cal}" is a calibration file made first
CASES = [
    ("ls info", "the program", ["ls", "info", "--json", P]),
    ("ls shift", "an edit", ["ls", "shift", P, "--offset", "1,0,0,0,0,0", "--uframe", "1", "--dry-run", "--json"]),
    ("ls tool-shift", "an edit", ["ls", "tool-shift", P, "--old-tool", "0,0,200,0,0,0", "--new-tool",
                                  "1.5,-0.7,198.2,0,0,0.5", "--dry-run", "--json"]),
    ("ls transfer", "cell A", ["ls", "transfer", P, "--points-a", os.path.join(D, "align_a_noisy.csv"), "--points-b",
                               os.path.join(D, "align_b_noisy.csv")] + UFS + ["--dry-run", "--json"]),
    ("ls transfer", "robot A", ["ls", "transfer", os.path.join(RT, "prog_a.ls"), "--calibration-a",
                                os.path.join(RT, "calA.json"), "--calibration-b", os.path.join(RT, "calB.json"),
                                "--tool-a", "1=12.5,-4,140,0,0,30", "--uframe-a", "1=600,-100,150,0,0,15",
                                "--dry-run", "--json"]),
    ("ls to-joint", "a conversion", ["ls", "to-joint", os.path.join(D, "repr_cell.ls")] + REPR + ["--dry-run", "--json"]),
    ("ls to-cartesian", "a conversion", ["ls", "to-cartesian", os.path.join(D, "repr_cell.ls")] + REPR +
     ["--dry-run", "--json"]),
    ("ls compensate", "an edit", ["ls", "compensate", os.path.join(CAL, "program.ls"), "--robot", "lrmate200id",
                                  "--calibration", "{cal}", "--dry-run", "--json"]),
    ("convert", "a pose", ["convert", "--from", "fanuc", "--to", "kuka", "--json", "550,-20,300,175,-5,95"]),
    ("teach tool", "a TCP", ["teach", "tool", os.path.join(D, "touches_three.csv"), "--json"]),
    ("teach tool", "orientation", ["teach", "tool", os.path.join(D, "touches_six_xz.csv"), "--method", "six-xz",
                                   "--json"]),
    ("teach frame", "three or four", ["teach", "frame", os.path.join(D, "uf_four.csv"), "--method", "four", "--json"]),
    ("teach frame", "fitted", ["teach", "frame", os.path.join(D, "uf_fit.csv"), "--method", "fit", "--json"]),
    ("robot list", "presets", ["robot", "list", "--json"]),
    ("robot show", "model file", ["robot", "show", "lrmate200id", "--json"]),
    ("fk", "a pose", ["fk", "--robot", "lrmate200id", "--json", "10,20,-10,30,-60,40"]),
    ("ik", "joint solutions", ["ik", "--robot", "lrmate200id", "--json", "400,100,300,180,0,0"]),
    ("vision offset", "the offset", ["vision", "offset"] + FOUND + ["--json"]),
    ("vision offset", "applied", ["vision", "offset"] + FOUND + ["--apply", os.path.join(D, "vision_part.ls"),
                                                                 "--uframe", "1", "--dry-run", "--json"]),
    ("vision grid", "grid calibration", ["vision", "grid", os.path.join(D, "vision_grid_flat.csv"), "--touches",
                                         os.path.join(D, "vision_grid_touches.csv"), "--json"]),
    ("calibrate", "a calibration", ["calibrate", "--robot", "lrmate200id", os.path.join(CAL, "tracker.csv"), "--json"]),
    ("calibrate plan", "poses", ["calibrate", "plan", "--robot", "lrmate200id", "--count", "30", "--json"]),
    ("cell align", "fixture points", ["cell", "align", "--points-a", os.path.join(D, "cell_a.csv"), "--points-b",
                                      os.path.join(D, "cell_b.csv"), "--json"]),
    ("cell align", "measured points only", ["cell", "align", "--points-a", os.path.join(D, "cell_a_measured.csv"),
                                            "--points-b", os.path.join(D, "cell_b_measured.csv"), "--json"]),
    ("workcell calibrate", "device base", ["workcell", "calibrate", "--tags", os.path.join(D, "workcell_tags.csv"),
                                           "--touches", os.path.join(D, "workcell_touches.csv"), "--sim-device",
                                           "950,320,-40,0,0,90", "--json"]),
    ("workcell export", "base given", ["workcell", "export", "--tags", os.path.join(D, "workcell_tags.csv"),
                                       "--device-base", "950,320,-40,0,0,90", "--uframe", "3=700,100,0,0,0,45",
                                       "--utool", "2", "--json"]),
    ("workcell export", "base calibrated", ["workcell", "export", "--tags", os.path.join(D, "workcell_tags.csv"),
                                            "--touches", os.path.join(D, "workcell_touches.csv"), "--uframe",
                                            "3=700,100,0,0,0,45", "--utool", "2", "--json"]),
]


def documented_rows():
    text = open(os.path.join(SRC, "docs", "cli.md"), encoding="utf-8").read()
    start = text.index("\n## JSON results\n")
    end = text.index("\n## ", start + 1)
    rows = []
    for line in text[start:end].splitlines():
        m = re.match(r"^\| `([^`]+)` \| (.*?) \| (.*) \|$", line)
        if not m:
            continue
        keys = m.group(3)
        while True:  # drop the parentheses (units, members), innermost first
            k2 = re.sub(r"\([^()]*\)", "", keys)
            if k2 == keys:
                break
            keys = k2
        rows.append((m.group(1), m.group(2), re.findall(r"`([^`]+)`", keys)))
    return rows


def run(args):
    r = subprocess.run([CLI] + args, cwd=WORK, capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit("FAILED: cellframe %s: exit %d\n%s" % (" ".join(args), r.returncode, r.stderr))
    return json.loads(r.stdout)


def main():
    shutil.rmtree(WORK, ignore_errors=True)
    os.makedirs(WORK)
    cal = os.path.join(WORK, "cal.json")
    run(["calibrate", "--robot", "lrmate200id", os.path.join(CAL, "tracker.csv"), "-o", cal, "--json"])
    rows = documented_rows()
    if len(rows) < 20:
        sys.exit("FAILED: docs/cli.md \"JSON results\" lists %d rows: the table was not found" % len(rows))
    used = set()
    failures = []
    for command, fragment, args in CASES:
        match = [i for i, (c, result, _) in enumerate(rows) if c == command and fragment in result]
        if len(match) != 1:
            failures.append("%s / %s: %d rows of the table match" % (command, fragment, len(match)))
            continue
        used.add(match[0])
        want = rows[match[0]][2]
        doc = run([a.replace("{cal}", cal) for a in args])
        got = list(doc.keys()) if isinstance(doc, dict) else None
        if got != want:
            failures.append("%s (%s): the JSON has the top-level keys\n    %s\n  docs/cli.md lists\n    %s" %
                            (command, rows[match[0]][1], got, want))
    for i, (c, result, _) in enumerate(rows):
        if i not in used:
            failures.append("docs/cli.md lists %s (%s), which no case of tests/cli/json_schema.py runs" % (c, result))
    # every leaf command of the tool has a row (help excepted: it prints text)
    commands = {c for c, _, _ in rows}
    for leaf in ["ls info", "ls shift", "ls tool-shift", "ls transfer", "ls to-joint", "ls to-cartesian",
                 "ls compensate", "convert", "teach tool", "teach frame", "robot list", "robot show", "fk", "ik",
                 "vision offset", "vision grid", "calibrate", "calibrate plan", "cell align", "workcell calibrate",
                 "workcell export"]:
        if leaf not in commands:
            failures.append("docs/cli.md \"JSON results\" has no row for %s" % leaf)
    if failures:
        sys.exit("FAILED:\n" + "\n".join("  " + f for f in failures))
    print("%d kinds of result: every --json output has exactly the documented top-level keys" % len(CASES))


main()
