"""Simulated cells for the tests of the application bindings (tests/python/test_apps_*.py), in plain
numpy: rotations, poses as 4x4 matrices, touches of a known tool, a robot with known kinematic errors
(modified DH forward kinematics written here, independently of the library), random joints.
Lengths mm, angles degrees."""

import numpy as np

import cellframe

SEED = 20261215


def robot(name="lrmate200id"):
    """A robot preset by its short name (lrmate200id, m10ia, r2000ic165f)."""
    return cellframe.Robot.preset(name)


def singularity_distances(robot_, q):
    """(wrist_deg, shoulder_mm, elbow_deg) of a joint set, whether the binding returns a record or a tuple."""
    d = robot_.singularity_distances(q)
    if hasattr(d, "wrist_deg"):
        return d.wrist_deg, d.shoulder_mm, d.elbow_deg
    return tuple(d)


def rot(axis, deg):
    """Rotation about an axis (any length) by deg degrees (Rodrigues)."""
    k = np.asarray(axis, dtype=float)
    k = k / np.linalg.norm(k)
    a = np.radians(deg)
    K = np.array([[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]])
    return np.eye(3) + np.sin(a) * K + (1 - np.cos(a)) * K @ K


def rx(deg):
    return rot([1, 0, 0], deg)


def ry(deg):
    return rot([0, 1, 0], deg)


def rz(deg):
    return rot([0, 0, 1], deg)


def random_rotation(rng):
    """A uniformly random rotation (unit quaternion from 4 normals)."""
    q = rng.normal(size=4)
    w, x, y, z = q / np.linalg.norm(q)
    return np.array(
        [
            [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
            [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
            [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)],
        ]
    )


def matrix(R, t):
    """The 4x4 homogeneous matrix of rotation R and translation t."""
    M = np.eye(4)
    M[:3, :3] = R
    M[:3, 3] = t
    return M


def pose(R, t):
    """A cellframe.Pose from R and t."""
    return cellframe.Pose.from_matrix(matrix(R, t))


def xyzwpr_matrix(x, y, z, w, p, r):
    """FANUC x, y, z, w, p, r as a 4x4 matrix: R = Rz(r) Ry(p) Rx(w)."""
    return matrix(rz(r) @ ry(p) @ rx(w), [x, y, z])


def inv(M):
    """Inverse of a rigid 4x4 matrix."""
    R, t = M[:3, :3], M[:3, 3]
    return matrix(R.T, -R.T @ t)


def random_pose_matrix(rng, spread_mm=500.0):
    return matrix(random_rotation(rng), rng.uniform(-spread_mm, spread_mm, 3))


def random_tool(rng):
    """A realistic tool: |x|, |y| <= 150 mm, z in [30, 300] mm, any orientation (a 4x4 matrix)."""
    return matrix(random_rotation(rng), [rng.uniform(-150, 150), rng.uniform(-150, 150), rng.uniform(30, 300)])


def chapter_orientations(rng, n):
    """n >= 3 flange orientations the chapter's way: an approach (flange z down, turned and tilted),
    then rotated 90-120 deg about flange x, 60-90 deg about flange y, further ones 30-90 deg about random axes."""
    R0 = rz(rng.uniform(-180, 180)) @ rx(rng.uniform(-20, 20)) @ ry(rng.uniform(-20, 20)) @ rx(180)
    sx, sy = rng.choice([-1.0, 1.0], 2)
    out = [R0, R0 @ rx(sx * rng.uniform(90, 120)), R0 @ ry(sy * rng.uniform(60, 90))]
    while len(out) < n:
        out.append(R0 @ rot(rng.normal(size=3), rng.uniform(30, 90)))
    return out


def touches_for(flange_T_tool, base_p_reference, orientations):
    """(N, 4, 4) flange poses putting the tool tip on the reference point with each flange orientation:
    base_T_flange = base_T_tip . flange_T_tool^-1."""
    out = []
    for R in orientations:
        base_T_tip = matrix(R @ flange_T_tool[:3, :3], base_p_reference)
        out.append(base_T_tip @ inv(flange_T_tool))
    return np.array(out)


# ---- a robot with known kinematic errors (modified DH, independent of the library's code) ----------


def dh_forward(joints, base_T_chain, last_T_flange, coupled, q_deg):
    """Forward kinematics of a modified DH chain (Craig): ^{i-1}T_i = Rx(a)Tx(a)Ry(b)Rz(t)Tz(d),
    theta_i = direction*u_i + offset, u3 = J3 + J2 when J2/J3 are coupled. joints: rows
    (a_mm, alpha_deg, d_mm, theta_offset_deg, beta_deg, direction)."""
    u = np.array(q_deg, dtype=float)
    if coupled:
        u[2] = u[2] + u[1]
    T = base_T_chain.copy()
    for i, (a, alpha, d, off, beta, direction) in enumerate(joints):
        theta = direction * u[i] + off
        Tx = np.eye(4)
        Tx[0, 3] = a
        Tz = np.eye(4)
        Tz[2, 3] = d
        T = T @ matrix(rx(alpha), [0, 0, 0]) @ Tx @ matrix(ry(beta), [0, 0, 0]) @ matrix(rz(theta), [0, 0, 0]) @ Tz
    return T @ last_T_flange


def chain_rows(chain):
    return np.array([[j.a_mm, j.alpha_deg, j.d_mm, j.theta_offset_deg, j.beta_deg, j.direction] for j in chain.joints])


class SimRobot:
    """The true robot: the nominal modified DH chain of `robot` with every parameter perturbed (a, d by
    up to length_mm, alpha and beta by up to angle_deg, theta offsets by up to offset_deg; d of the
    parallel J3 left, the model replaces it by beta), a tracker 2-3 m away, one target on the flange."""

    def __init__(self, robot_, rng, length_mm=1.0, angle_deg=0.1, offset_deg=0.1):
        chain = cellframe.dh_chain_of(robot_)
        self.nominal = chain_rows(chain)
        self.base_T_chain = chain.base_T_chain.matrix()
        self.last_T_flange = chain.last_T_flange.matrix()
        self.coupled = chain.j2_j3_coupled
        rows = self.nominal.copy()
        for i in range(len(rows)):
            parallel = i >= 1 and abs(np.sin(np.radians(rows[i, 1]))) < 1e-9
            rows[i, 0] += rng.uniform(-length_mm, length_mm)
            rows[i, 1] += rng.uniform(-angle_deg, angle_deg)
            if not parallel:
                rows[i, 2] += rng.uniform(-length_mm, length_mm)
            else:
                rows[i, 4] += rng.uniform(-angle_deg, angle_deg)
            rows[i, 3] += rng.uniform(-offset_deg, offset_deg)
        self.truth = rows
        self.device_T_base = matrix(
            rot(rng.normal(size=3), rng.uniform(-180, 180)),
            [2000 + rng.uniform(-500, 500), rng.uniform(-800, 800), rng.uniform(-400, 400)],
        )
        self.flange_p_target = np.array([rng.uniform(-30, 30), rng.uniform(-30, 30), 90 + rng.uniform(-30, 30)])

    def base_T_flange(self, q, truth=True):
        rows = self.truth if truth else self.nominal
        return dh_forward(rows, self.base_T_chain, self.last_T_flange, self.coupled, q)

    def device_p(self, poses, rng=None, sigma_mm=0.0):
        """What the tracker reports: the true target in the device frame (+ N(0, sigma) noise), (N, 3)."""
        out = []
        for q in poses:
            p = (self.device_T_base @ self.base_T_flange(q) @ np.append(self.flange_p_target, 1.0))[:3]
            if sigma_mm > 0:
                p = p + rng.normal(0.0, sigma_mm, 3)
            out.append(p)
        return np.array(out)


def random_poses(rng, n):
    """(n, 6) joint sets in a realistic calibration range (J5 10 deg or more from the wrist singularity)."""
    q = np.column_stack(
        [
            rng.uniform(-150, 150, n),
            rng.uniform(-40, 80, n),
            rng.uniform(-60, 60, n),
            rng.uniform(-180, 180, n),
            rng.choice([-1.0, 1.0], n) * rng.uniform(10, 110, n),
            rng.uniform(-180, 180, n),
        ]
    )
    return q
