"""The simulated LR Mate 200iD of the CLI tests' fixture generators (make_calib_fixtures.py,
robot_transfer_sim.py): 4x4 matrices as lists, FANUC xyzwpr, the robot's modified-DH chain and its
forward kinematics, and the perturbation that makes a robot with known kinematic errors. Written
independently of the library (its own math), so that the tests compare against a second
implementation. Lengths mm, angles deg.
"""

import math

rad = math.radians


def rx(a):
    c, s = math.cos(a), math.sin(a); return [[1, 0, 0, 0], [0, c, -s, 0], [0, s, c, 0], [0, 0, 0, 1]]
def ry(a):
    c, s = math.cos(a), math.sin(a); return [[c, 0, s, 0], [0, 1, 0, 0], [-s, 0, c, 0], [0, 0, 0, 1]]
def rz(a):
    c, s = math.cos(a), math.sin(a); return [[c, -s, 0, 0], [s, c, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]
def tr(x, y, z): return [[1, 0, 0, x], [0, 1, 0, y], [0, 0, 1, z], [0, 0, 0, 1]]
def apply(T, p): return [sum(T[i][k] * p[k] for k in range(3)) + T[i][3] for i in range(3)]
def mul(A, B): return [[sum(A[i][k] * B[k][j] for k in range(4)) for j in range(4)] for i in range(4)]
def inv(T):
    R = [[T[j][i] for j in range(3)] for i in range(3)]
    p = [-sum(R[i][k] * T[k][3] for k in range(3)) for i in range(3)]
    return [R[0] + [p[0]], R[1] + [p[1]], R[2] + [p[2]], [0, 0, 0, 1]]

def xyzwpr(x, y, z, w, p, r):  # FANUC: R = Rz(r) Ry(p) Rx(w)
    return mul(tr(x, y, z), mul(rz(rad(r)), mul(ry(rad(p)), rx(rad(w)))))

def to_xyzwpr(T):
    p = math.degrees(math.asin(max(-1.0, min(1.0, -T[2][0]))))
    w = math.degrees(math.atan2(T[2][1], T[2][2]))
    r = math.degrees(math.atan2(T[1][0], T[0][0]))
    return [T[0][3], T[1][3], T[2][3], w, p, r]

# LR Mate 200iD (kinematics/robots.cpp: OPW a1 50, a2 -35, b 0, c1 330, c2 330, c3 335, c4 80): modified DH rows (alpha, a, theta offset, d), FANUC
# mapping offsets and signs, J2/J3 coupled, base 330 mm below J2.
C1 = 330.0
ROWS = [(0, 0, 0, C1), (-90, 50.0, -90, 0.0), (0, 330.0, 90, 0), (90, -35.0, 0, 335.0), (-90, 0, 0, 0), (90, 0, 0, 80.0)]
OFFSET = [0, 0, 90, 0, 0, 180]
SIGN = [1, 1, -1, -1, -1, -1]
NOMINAL = [dict(alpha=al, a=a, theta=th + OFFSET[i], d=d, beta=0.0, dir=SIGN[i]) for i, (al, a, th, d) in enumerate(ROWS)]

def fk(chain, q):
    T = tr(0, 0, -C1)
    for i, j in enumerate(chain):
        u = q[i] + (q[1] if i == 2 else 0.0)
        th = rad(j["dir"] * u + j["theta"])
        T = mul(T, mul(rx(rad(j["alpha"])), mul(tr(j["a"], 0, 0), mul(ry(rad(j["beta"])), mul(rz(th), tr(0, 0, j["d"]))))))
    return T


def perturb(u):
    """The nominal chain with known errors: a, d ±1 mm, alpha, theta (and beta of the parallel
    J2/J3) ±0.1 deg, drawn with u(limit) in a fixed order; zero where no device on the flange can
    see them: J1's four parameters (they move the base frame R, which the calibration defines) and
    J6's d and theta (they move the flange frame along and about its z, absorbed by the target)."""
    out = []
    for i, j in enumerate(NOMINAL):
        t = dict(j)
        parallel = i >= 1 and abs(math.sin(rad(j["alpha"]))) < 1e-9
        t["a"] += u(1.0); t["alpha"] += u(0.1); t["theta"] += u(0.1)
        if parallel: t["beta"] += u(0.1)
        else: t["d"] += u(1.0)
        if i == 0: t = dict(j)
        if i == 5: t["d"], t["theta"] = j["d"], j["theta"]
        out.append(t)
    return out
