#!/usr/bin/env python3
"""Calibrate a simulated robot from laser-tracker data, then compensate program points (chapter §5).

The true LR Mate 200iD differs from its nominal model by up to 1 mm in link lengths and 0.1° in twists
and zero offsets (a perturbed copy of the library's DH chain plays the real robot). A tracker somewhere
in the cell measures a reflector on the flange at 40 poses chosen by plan_calibration_poses, with
0.02 mm of noise. calibrate identifies the model; the parameters come back as records with their 1σ
and whether the data identify them. Then program targets are compensated: the true robot executing
the compensated joints reaches the targets, where the nominal joints miss by a millimetre or more.

Run: PYTHONPATH=build/python python3 examples/python/calibrate_and_compensate.py"""

import numpy as np

import cellframe

rng = np.random.default_rng(11)


robot = cellframe.Robot.preset("lrmate200id")

# ---- the real robot: the nominal chain with errors ------------------------------------------------
truth = cellframe.dh_chain_of(robot)
joints = truth.joints
for i, j in enumerate(joints):
    parallel = i >= 1 and abs(np.sin(np.radians(j.alpha_deg))) < 1e-9  # J3 ∥ J2: β instead of d
    j.a_mm += rng.uniform(-1, 1)
    j.alpha_deg += rng.uniform(-0.1, 0.1)
    if parallel:
        j.beta_deg += rng.uniform(-0.1, 0.1)
    else:
        j.d_mm += rng.uniform(-1, 1)
    j.theta_offset_deg += rng.uniform(-0.1, 0.1)
truth.joints = joints
device_T_base = cellframe.Pose.from_xyzwpr(2300, 400, -150, 3, -2, 160)  # where the tracker stands
reflector = np.array([25.0, -15.0, 95.0])  # on the flange


def measure(poses, sigma_mm):
    """What the tracker reports: the reflector in its own frame, (N, 3)."""
    out = [device_T_base @ (truth.forward(q) @ reflector) for q in poses]
    return np.array(out) + rng.normal(0.0, sigma_mm, (len(poses), 3))


def random_joints(n):
    return np.column_stack(
        [
            rng.uniform(-150, 150, n),
            rng.uniform(-40, 80, n),
            rng.uniform(-60, 60, n),
            rng.uniform(-180, 180, n),
            rng.choice([-1, 1], n) * rng.uniform(10, 110, n),
            rng.uniform(-180, 180, n),
        ]
    )


# ---- choose the poses, measure, identify -----------------------------------------------------------
candidates = random_joints(300)
plan = cellframe.plan_calibration_poses(robot, candidates, 40)
poses = candidates[plan.selected]
print("planned 40 of 300 candidate poses: O1 = %.4f, unidentifiable: %s" % (plan.indices.o1, ", ".join(plan.unidentifiable)))

cal = cellframe.calibrate(robot, poses, device_p=measure(poses, 0.02))
print("calibrated in %d iterations: rms %.4f mm (before: %.3f mm), noise estimate %.4f mm"
      % (cal.iterations, cal.rms_mm, cal.nominal.stats.rms_mm, cal.sigma_mm))
print("%-12s %10s %10s %8s  %s" % ("parameter", "nominal", "value", "1-sigma", "status"))
for p in cal.parameters:
    if p.joint >= 2 and p.identified:
        print("%-12s %10.4f %10.4f %8.4f  %s" % (p.name, p.nominal, p.value, p.std_dev, p.status.name))
for w in cal.warnings:
    print("warning:", w.message)

validation = random_joints(100)
truth_v = measure(validation, 0.0)
after = cellframe.evaluate(cal, validation, device_p=truth_v)
before = cellframe.evaluate(cal, validation, device_p=truth_v, model=cellframe.ModelChoice.Nominal)
print("validation poses: max error %.3f mm before, %.3f mm after calibration" % (before.max_mm, after.max_mm))
assert after.max_mm < 0.1 < before.max_mm

# ---- compensate program targets --------------------------------------------------------------------
# targets given where the tracker sees them (e.g. on a fixture the tracker located), taken into the
# identified base frame; the tool is the reflector with the flange's orientation
true_tool = cellframe.Pose.from_translation(reflector)
tool = cellframe.tool_from_target(cal, np.eye(3))
program = np.column_stack(
    [
        rng.uniform(-90, 90, 20),
        rng.uniform(-10, 40, 20),
        rng.uniform(-30, 20, 20),
        rng.uniform(-90, 90, 20),
        rng.uniform(-100, -30, 20),
        rng.uniform(-90, 90, 20),
    ]
)
worst_nominal = worst_compensated = 0.0
for q in program:
    device_T_goal = device_T_base @ truth.forward(q) @ true_tool  # a pose the real robot can reach
    base_T_flange = cal.base_T_device() @ device_T_goal @ tool.inverse()
    config = robot.config_of(q)
    nominal_q = robot.solve(base_T_flange, config)  # what the uncompensated controller would do
    c = cellframe.compensate(cal, robot, base_T_flange, config)
    goal = device_T_goal.translation
    miss_nominal = np.linalg.norm((device_T_base @ truth.forward(nominal_q) @ true_tool).translation - goal)
    miss = np.linalg.norm((device_T_base @ truth.forward(c.joints_deg) @ true_tool).translation - goal)
    worst_nominal, worst_compensated = max(worst_nominal, miss_nominal), max(worst_compensated, miss)
print("program targets: the real robot misses by up to %.3f mm with nominal joints, %.3f mm compensated"
      % (worst_nominal, worst_compensated))
assert worst_compensated < 0.1 < worst_nominal
print("ok")
