#!/usr/bin/env python3
"""Renders the report gallery in headless Chromium and checks each page (ctest `report_browser`,
label `browser`; docs/reports.md).

    check_reports.py GALLERY_EXE OUT_DIR [--chromium PATH] [--docs DIR]

1. runs GALLERY_EXE OUT_DIR/html (examples/report_gallery.cpp: one page per report kind);
2. for each page, Chromium (--headless=new, no sandbox: ctest may run as root in a container; its
   own profile and HOME in a temporary directory; every host name resolves to nothing and every
   connection goes to a closed proxy, so that a page which tried to fetch anything would fail
   loudly) dumps the DOM it parsed: the page must load (exit 0 within the timeout, no network
   attempt in Chromium's log), the DOM must end with the footer (the parser reached the end) and
   hold the expected plots (svg ids) and tables (with the expected numbers of rows);
3. writes a screenshot OUT_DIR/<page>.png of each page (and copies it to --docs DIR when given:
   that is how the pictures of docs/reports.md are made).

Exits 77 (ctest SKIP_RETURN_CODE) with the reason when Chromium is not installed.
"""

import argparse
import html.parser
import os
import pathlib
import shutil
import subprocess
import sys
import tempfile

SKIP = 77
TIMEOUT_S = 90

# page -> (svg ids, {table id: rows in tbody or None for any})
EXPECTED = {
    "program_edit": (["edit-top", "edit-side"], {"not-moved": 2, "changes": 63}),
    "tool_teach": (["touches-top", "touches-side", "residuals"], {"touch-table": 6}),
    "frame_teach": (["frame-top", "frame-side"], {"point-table": 3}),
    "calibration": (["pose-errors", "error-histogram", "validation-errors", "correlation"],
                    {"parameters": None, "observability": 5, "pose-table": 40}),
    "vision_offset": (["frames-top", "frames-side"], {}),
    "cell_alignment": (["frames-top", "frames-side", "residuals-1", "residuals-2"],
                       {"residual-table-1": 4, "residual-table-2": 4}),
}


class Dom(html.parser.HTMLParser):
    """Counts what the checks need: svg ids, table ids with their body rows, markers, footer."""

    def __init__(self):
        super().__init__()
        self.svgs = []
        self.tables = {}
        self.table = None
        self.in_body = False
        self.footer = False
        self.markers = 0
        self.scripts = 0

    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        if tag == "svg":
            self.svgs.append(a.get("id", ""))
        elif tag == "table":
            self.table = a.get("id", "")
            self.tables[self.table] = 0
        elif tag == "tbody":
            self.in_body = True
        elif tag == "tr" and self.in_body and self.table is not None:
            self.tables[self.table] += 1
        elif tag in ("circle", "path", "rect"):
            self.markers += 1
        elif tag == "footer":
            self.footer = True
        elif tag in ("script", "img", "iframe", "object", "embed", "link"):
            self.scripts += 1

    def handle_endtag(self, tag):
        if tag == "tbody":
            self.in_body = False
        elif tag == "table":
            self.table = None


def chromium_args(exe, profile):
    return [exe, "--headless=new", "--disable-gpu", "--no-sandbox", "--no-first-run", "--no-default-browser-check",
            "--disable-extensions", "--disable-background-networking", "--disable-sync", "--disable-component-update",
            "--disable-default-apps", "--metrics-recording-only", "--mute-audio", "--hide-scrollbars",
            f"--user-data-dir={profile}", "--host-resolver-rules=MAP * ~NOTFOUND", "--proxy-server=127.0.0.1:9",
            "--enable-logging=stderr", "--v=0"]


NARROW_PX = 480  # a phone held upright, or a narrow browser window


def page_overflow_px(exe, profile, page, tmp, env):
    """How far the page is wider than a NARROW_PX window (px; 0 when it fits): a copy of the page
    with a probe script (the page itself has none) that writes the document's scroll width minus
    the window's width into the DOM that Chromium dumps. A wide table must scroll inside its own
    box, never widen the page."""
    probe = pathlib.Path(tmp) / f"probe-{page.name}"
    text = page.read_text(encoding="utf-8")
    script = ("<script>document.body.setAttribute('data-overflow',"
              "String(document.documentElement.scrollWidth-document.documentElement.clientWidth))</script>")
    probe.write_text(text.replace("</body>", script + "</body>"), encoding="utf-8")
    r = run(chromium_args(exe, profile) + [f"--window-size={NARROW_PX},900", "--virtual-time-budget=5000",
                                           "--dump-dom", probe.resolve().as_uri()], env)
    dom = r.stdout.decode("utf-8", "replace")
    at = dom.find('data-overflow="')
    if r.returncode != 0 or at < 0:
        return None
    return int(dom[at + len('data-overflow="'):dom.index('"', at + len('data-overflow="'))])


def run(cmd, env):
    return subprocess.run(cmd, env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, timeout=TIMEOUT_S, check=False)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("gallery")
    ap.add_argument("out")
    ap.add_argument("--chromium", default=None)
    ap.add_argument("--docs", default=None)
    args = ap.parse_args()

    exe = args.chromium or shutil.which("chromium") or shutil.which("chromium-browser")
    if not exe:
        print("skipped: Chromium is not installed (Debian package chromium; scripts/quickstart.sh installs it)")
        return SKIP

    out = pathlib.Path(args.out)
    pages = out / "html"
    shutil.rmtree(pages, ignore_errors=True)
    pages.mkdir(parents=True)
    g = subprocess.run([args.gallery, str(pages)], stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                       timeout=TIMEOUT_S, check=False)
    if g.returncode != 0:
        print(g.stdout)
        print(f"FAIL: {args.gallery} exited with {g.returncode}")
        return 1

    failures = []
    with tempfile.TemporaryDirectory(prefix="cellframe-chromium-") as tmp:
        env = dict(os.environ, HOME=tmp, XDG_CONFIG_HOME=tmp, XDG_CACHE_HOME=tmp, LANG="C.UTF-8")
        env.pop("DBUS_SESSION_BUS_ADDRESS", None)
        for name, (svg_ids, tables) in EXPECTED.items():
            page = pages / f"{name}.html"
            url = page.resolve().as_uri()
            problems = []
            try:
                dom_run = run(chromium_args(exe, pathlib.Path(tmp) / "profile") + ["--dump-dom", url], env)
            except subprocess.TimeoutExpired:
                failures.append(f"{name}: Chromium did not finish within {TIMEOUT_S} s")
                continue
            log = dom_run.stderr.decode("utf-8", "replace")
            if dom_run.returncode != 0:
                problems.append(f"chromium --dump-dom exited with {dom_run.returncode}: {log[-2000:]}")
            for needle in ("net::ERR_", "Failed to load resource", "Refused to", "Uncaught"):
                if needle in log:
                    problems.append(f"Chromium's log shows '{needle}' (a fetch or a script): {log[-2000:]}")
            dom = Dom()
            dom.feed(dom_run.stdout.decode("utf-8", "replace"))
            if not dom.footer:
                problems.append("the DOM has no footer: the page did not load to its end")
            if dom.scripts:
                problems.append(f"{dom.scripts} script/img/iframe/object/embed/link elements")
            for i in svg_ids:
                if i not in dom.svgs:
                    problems.append(f"no plot <svg id={i}> in the DOM (plots found: {dom.svgs})")
            for t, rows in tables.items():
                if t not in dom.tables:
                    problems.append(f"no <table id={t}> in the DOM (tables: {list(dom.tables)})")
                elif rows is not None and dom.tables[t] != rows:
                    problems.append(f"table {t} has {dom.tables[t]} rows, expected {rows}")
            if dom.markers < 10:
                problems.append(f"only {dom.markers} drawn elements")
            shot = out / f"{name}.png"
            if shot.exists():
                shot.unlink()
            try:
                shot_run = run(chromium_args(exe, pathlib.Path(tmp) / "profile") +
                               ["--window-size=1280,1700", f"--screenshot={shot}", url], env)
                if shot_run.returncode != 0:
                    problems.append(f"chromium --screenshot exited with {shot_run.returncode}")
            except subprocess.TimeoutExpired:
                problems.append(f"the screenshot did not finish within {TIMEOUT_S} s")
            if not shot.exists() or shot.stat().st_size < 10000 or shot.read_bytes()[:8] != b"\x89PNG\r\n\x1a\n":
                problems.append(f"no screenshot {shot} (or not a PNG of some size)")
            elif args.docs:
                shutil.copy(shot, pathlib.Path(args.docs) / f"report_{name}.png")
            try:
                over = page_overflow_px(exe, pathlib.Path(tmp) / "profile", page, tmp, env)
                if over is None:
                    problems.append("the narrow-window probe gave no width")
                elif over > 0:
                    problems.append(f"the page is {over} px wider than a {NARROW_PX} px window: something does not "
                                    "wrap or scroll in its own box")
            except subprocess.TimeoutExpired:
                problems.append(f"the narrow-window probe did not finish within {TIMEOUT_S} s")
            if problems:
                failures.extend(f"{name}: {p}" for p in problems)
            else:
                print(f"ok: {name}: {len(dom.svgs)} plots, tables {dom.tables}, screenshot {shot}")
    for f in failures:
        print("FAIL:", f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
