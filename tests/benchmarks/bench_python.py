#!/usr/bin/env python3
"""Throughput of the vectorised Python API, each paired with its baseline in the same run
(docs/performance.md, "Python"): Pose @ N×3 points against the plain C++ loop out[i] = T * p[i]
(cellframe._bench_transform_points_cpp, the same points, the same process), and the batch
functions against the per-item Python loop they replace. Not a test (no timed tests): a script.

Run: PYTHONPATH=build/python python3 tests/benchmarks/bench_python.py [--points N] [--repeats R]
(or cmake --build build --target bench_python)."""
import argparse
import os
import platform
import time

import numpy as np

import cellframe as cf


def best(fn, repeats):
    t = float("inf")
    for _ in range(repeats):
        t0 = time.perf_counter()
        fn()
        t = min(t, time.perf_counter() - t0)
    return t


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--points", type=int, default=1_000_000)
    ap.add_argument("--repeats", type=int, default=7)
    args = ap.parse_args()
    rng = np.random.default_rng(1)
    n = args.points
    T = cf.Pose.from_xyzwpr(550, -20, 300, 180, -5, 90)
    pts = rng.uniform(-1000, 1000, (n, 3))

    print(f"# cellframe {cf.__version__} Python benchmarks, {time.strftime('%Y-%m-%d %H:%M UTC', time.gmtime())}")
    print(f"# {platform.machine()}, {os.cpu_count()} CPUs, load average {os.getloadavg()[0]:.2f}, "
          f"Python {platform.python_version()}, numpy {np.__version__}")
    print()
    print("| operation | N | time | per item | rate | baseline | ratio |")
    print("|---|---:|---:|---:|---:|---|---:|")

    def row(name, count, t, base_name, base_t):
        ratio = f"{t / base_t:.2f}" if base_t else "-"
        print(f"| {name} | {count:,} | {t * 1e3:.2f} ms | {t / count * 1e9:.1f} ns | {count / t / 1e6:.2f} M/s | "
              f"{base_name} | {ratio} |")

    # The C++ loop (best of `repeats` passes over preallocated vectors) is measured before and after
    # the Python calls and the better of the two kept, so that both see the same load (the machine
    # may be shared). "out=buffer" writes into a preallocated array as the C++ loop does; the other
    # rows allocate their result (24 MB for 10^6 points: page faults included).
    out = np.empty_like(pts)
    cpp = cf._bench_transform_points_cpp(T, pts, args.repeats) * n
    tpo = best(lambda: cf.transform_points(T, pts, out=out), args.repeats)
    py = best(lambda: T @ pts, args.repeats)
    tp = best(lambda: cf.transform_points(T, pts), args.repeats)
    cpp = min(cpp, cf._bench_transform_points_cpp(T, pts, args.repeats) * n)
    row("Pose @ (N, 3) points (new output array)", n, py, f"C++ loop T * p[i]: {cpp / n * 1e9:.1f} ns", cpp)
    row("transform_points(T, (N, 3))", n, tp, "C++ loop", cpp)
    row("transform_points(T, (N, 3), out=buffer)", n, tpo, "C++ loop", cpp)
    npy = best(lambda: pts @ T.rotation.T + T.translation, args.repeats)
    row("numpy pts @ R.T + t (reference)", n, npy, "C++ loop", cpp)

    m = min(n, 100_000)
    v = np.column_stack([rng.uniform(-500, 500, (m, 3)), rng.uniform(-180, 180, m), rng.uniform(-90, 90, m),
                         rng.uniform(-180, 180, m)])
    k = min(m, 10_000)
    loop = best(lambda: [cf.Pose.from_xyzwpr(*r).matrix() for r in v[:k]], 3) * (m / k)
    row("matrices_from_xyzwpr (N, 6)", m, best(lambda: cf.matrices_from_xyzwpr(v), args.repeats),
        "Python loop of Pose.from_xyzwpr(...).matrix()", loop)
    M = cf.matrices_from_xyzwpr(v)
    loop = best(lambda: [cf.Pose(x).xyzwpr() for x in M[:k]], 3) * (m / k)
    row("xyzwpr_from_matrices (N, 4, 4)", m, best(lambda: cf.xyzwpr_from_matrices(M), args.repeats),
        "Python loop of Pose(M).xyzwpr()", loop)

    robot = cf.Robot.preset("lrmate200id")
    q = rng.uniform(-60, 60, (m, 6))
    loop = best(lambda: [robot.forward(x) for x in q[:k]], 3) * (m / k)
    row("Robot.forward (N, 6) joints", m, best(lambda: robot.forward(q), args.repeats),
        "Python loop of robot.forward(q)", loop)
    P = robot.forward(q[:k])
    loop = best(lambda: [robot.inverse(cf.Pose(x)) for x in P[: k // 10]], 3) * 10
    row("Robot.inverse_batch (N, 4, 4)", k, best(lambda: robot.inverse_batch(P), args.repeats),
        "Python loop of robot.inverse(Pose)", loop)


if __name__ == "__main__":
    main()
