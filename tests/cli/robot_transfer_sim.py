#!/usr/bin/env python3
"""Robot A -> robot B (`cellframe ls transfer --calibration-a/-b`) against simulated truth, with its own
math (no cellframe): two LR Mate 200iD that differ from the nominal model, and from each other, by
known errors (a, d +-1 mm, alpha and the joint zero offsets +-0.1 deg, Hayati's beta of J3; none in
J1 and in J6's d and theta, which define the base and flange frames, as in make_calib_fixtures.py).

  python3 robot_transfer_sim.py generate   writes tests/cli/data/robot_transfer/: calA.json, calB.json
      (calibration files in the format of `cellframe calibrate -o`, holding each robot's true
      parameters: what a perfect calibration writes), prog_a.ls (points jogged on robot A: Cartesian
      values as A's controller shows them, i.e. the nominal FK of the jogged joints, in UF 0 and
      UF 1 with UT 1, and a joint point) and truth.json (where robot A's real tool really is for each
      point, base_A_T_tool, full precision: the nominal IK of the written value, then A's true FK).
  python3 robot_transfer_sim.py check OUT.json X,Y,Z,W,P,R   reads the JSON of the transfer and
      checks that robot B's true FK at each point's joints_b_deg puts B's tool at
      base_B_T_base_A * base_A_T_tool (1e-6 mm, 1e-9 rad); prints the largest miss, exit 1 on failure.
"""
import json, math, os, random, sys

HERE = os.path.dirname(os.path.abspath(__file__))
OUT = os.path.join(HERE, "data", "robot_transfer")
from sim_lrmate import C1, NOMINAL, fk, inv, mul, perturb, rad, rx, ry, rz, to_xyzwpr, tr, xyzwpr  # noqa: F401


def perturbed(seed):
    rng = random.Random(seed)
    return perturb(lambda a: rng.uniform(-a, a))

def solve6(A, b):  # Gaussian elimination with partial pivoting
    n = len(b); M = [row[:] + [b[i]] for i, row in enumerate(A)]
    for c in range(n):
        piv = max(range(c, n), key=lambda r: abs(M[r][c])); M[c], M[piv] = M[piv], M[c]
        for r in range(c + 1, n):
            f = M[r][c] / M[c][c]
            for k in range(c, n + 1): M[r][k] -= f * M[c][k]
    x = [0.0] * n
    for r in range(n - 1, -1, -1):
        x[r] = (M[r][n] - sum(M[r][k] * x[k] for k in range(r + 1, n))) / M[r][r]
    return x

def pose_error(T, G):  # [dp (mm); rotation error (rad)] taking T to G
    dp = [G[i][3] - T[i][3] for i in range(3)]
    w = [0.0, 0.0, 0.0]
    for k in range(3):  # 0.5 * sum_k (T_k x G_k), columns
        a = [T[i][k] for i in range(3)]; g = [G[i][k] for i in range(3)]
        w[0] += 0.5 * (a[1] * g[2] - a[2] * g[1]); w[1] += 0.5 * (a[2] * g[0] - a[0] * g[2]); w[2] += 0.5 * (a[0] * g[1] - a[1] * g[0])
    return dp + w

def ik_near(chain, G, seed):  # Newton on base_T_flange = G from seed (deg), numerical Jacobian
    q = list(seed)
    for _ in range(50):
        e = pose_error(fk(chain, q), G)
        if max(abs(v) for v in e[:3]) < 1e-10 and max(abs(v) for v in e[3:]) < 1e-13: return q
        h = 1e-6; J = [[0.0] * 6 for _ in range(6)]
        for k in range(6):
            qq = list(q); qq[k] += h
            ek = pose_error(fk(chain, qq), G)
            for i in range(6): J[i][k] = (e[i] - ek[i]) / h
        dq = solve6(J, e)
        q = [q[i] + dq[i] for i in range(6)]
    raise SystemExit("ik_near did not converge")

UT1 = [12.5, -4.0, 140.0, 0.0, 0.0, 30.0]
UF1 = [600.0, -100.0, 150.0, 0.0, 0.0, 15.0]
# jogged joints of robot A: (point, UF, joint point?), all with CONFIG 'N U T, 0, 0, 0'
JOGGED = [([10, 20, -10, 30, -60, 40], 0, False), ([-25, 35, 5, -40, -45, 10], 0, False),
          ([20, 10, 15, 60, -70, -30], 1, False), ([5, 25, -20, 10, -90, 0], 1, False),
          ([-10, 15, -5, 20, -50, 60], 0, True)]

def calibration_file(chain):
    joints = [dict(a_mm=j["a"], alpha_deg=j["alpha"], d_mm=j["d"], theta_offset_deg=j["theta"], beta_deg=j["beta"],
                   direction=j["dir"]) for j in chain]
    zero = dict(x=0.0, y=0.0, z=0.0, w=0.0, p=0.0, r=0.0)
    return {"format": "cellframe-calibration", "version": 1, "robot": "FANUC LR Mate 200iD", "device": "tracker",
            "chain": {"convention": "modified", "j2_j3_coupled": True, "base_T_chain": dict(zero, z=-C1),
                      "last_T_flange": zero, "joints": joints},
            "device_T_base": zero, "flange_p_targets": [[0.0, 0.0, 0.0]],
            "note": "the true parameters of a simulated robot (tests/cli/robot_transfer_sim.py)"}

def generate():
    os.makedirs(OUT, exist_ok=True)
    truth_a, truth_b = perturbed(3001), perturbed(3002)
    for name, chain in (("calA.json", truth_a), ("calB.json", truth_b)):
        with open(os.path.join(OUT, name), "w") as f:
            json.dump(calibration_file(chain), f, indent=2)
            f.write("\n")
    tool, uf1 = xyzwpr(*UT1), xyzwpr(*UF1)
    lines = ["/PROG  PICK_A", "/ATTR", "COMMENT = \"taught on robot A\";", "/MN"]
    for k in range(len(JOGGED)):
        lines.append("   %d:%s P[%d] 100mm/sec FINE    ;" % (k + 1, "J" if JOGGED[k][2] else "L", k + 1))
    lines.append("/POS")
    real = {}
    for k, (q, uf, joint) in enumerate(JOGGED):
        n = k + 1
        if joint:
            lines += ["P[%d]{" % n, "   GP1:", "\tUF : 0, UT : 1,",
                      "\tJ1= %.3f deg,\tJ2= %.3f deg,\tJ3= %.3f deg," % tuple(q[:3]),
                      "\tJ4= %.3f deg,\tJ5= %.3f deg,\tJ6= %.3f deg" % tuple(q[3:]), "};"]
            qa = q
        else:
            base_T_uf = uf1 if uf == 1 else tr(0, 0, 0)
            v = [round(x, 3) for x in to_xyzwpr(mul(inv(base_T_uf), mul(fk(NOMINAL, q), tool)))]
            lines += ["P[%d]{" % n, "   GP1:", "\tUF : %d, UT : 1,\t\tCONFIG : 'N U T, 0, 0, 0'," % uf,
                      "\tX = %.3f  mm,\tY = %.3f  mm,\tZ = %.3f  mm," % tuple(v[:3]),
                      "\tW = %.3f deg,\tP = %.3f deg,\tR = %.3f deg" % tuple(v[3:]), "};"]
            # what A's controller does with the written value: nominal IK (the branch of the jogged joints)
            qa = ik_near(NOMINAL, mul(base_T_uf, mul(xyzwpr(*v), inv(tool))), q)
        real[str(n)] = {"joints_a_deg": qa, "base_A_T_tool": mul(fk(truth_a, qa), tool)}
    lines.append("/END")
    with open(os.path.join(OUT, "prog_a.ls"), "w") as f:
        f.write("\n".join(lines) + "\n")
    with open(os.path.join(OUT, "truth.json"), "w") as f:
        json.dump({"utool_1": UT1, "uframe_1": UF1, "robot_b": truth_b, "points": real}, f, indent=1)
        f.write("\n")

def check(out_json, base_b_t_base_a):
    truth = json.load(open(os.path.join(OUT, "truth.json")))
    doc = json.load(open(out_json))
    X = xyzwpr(*[float(v) for v in base_b_t_base_a.split(",")])
    tool = xyzwpr(*truth["utool_1"])
    worst_mm = worst_rad = 0.0
    n = 0
    for p in doc["robot_b_points"]:
        want = mul(X, truth["points"][str(p["point"])]["base_A_T_tool"])
        got = mul(fk(truth["robot_b"], p["joints_b_deg"]), tool)
        e = pose_error(got, want)
        worst_mm = max(worst_mm, math.sqrt(sum(v * v for v in e[:3])))
        worst_rad = max(worst_rad, math.sqrt(sum(v * v for v in e[3:])))
        n += 1
    print("%d points: robot B's true tool misses robot A's true tool by at most %.3g mm, %.3g rad" % (n, worst_mm, worst_rad))
    if n != len(truth["points"]) or worst_mm > 1e-6 or worst_rad > 1e-9:
        print("FAILED: expected %d points within 1e-6 mm and 1e-9 rad" % len(truth["points"]))
        sys.exit(1)

if __name__ == "__main__":
    if len(sys.argv) >= 2 and sys.argv[1] == "generate":
        generate()
    elif len(sys.argv) == 4 and sys.argv[1] == "check":
        check(sys.argv[2], sys.argv[3])
    else:
        sys.exit(__doc__)
