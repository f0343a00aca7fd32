#pragma once
/// \file kinematics/motion.hpp
/// Motion interpolation (chapter §2, Table 1): joint moves with the "linear segment with parabolic
/// blends" (LSPB) profile, all joints starting and ending together (J P[1] 50% FINE); linear moves
/// of the TCP at a speed in mm/s with inverse kinematics at every interpolated point (L P[2]
/// 100mm/sec FINE); circular moves through a via point (C); FINE and CNT termination.
///
/// What this is: a planner that says where the robot would be, and where a Cartesian path fails
/// (unreachable, singular, beyond a limit) — not a reproduction of FANUC's servo-level planner,
/// whose acceleration times and CNT corner shapes are not public. docs/kinematics.md says how
/// FINE and CNT are approximated. Poses are in the robot's base frame (base_T_tool).

#include <cmath>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "cellframe/core/error.hpp"
#include "cellframe/core/pose.hpp"
#include "cellframe/kinematics/robot.hpp"

namespace cellframe {

/// A normalised LSPB profile s(t) from 0 to 1 over [0, duration_s]: constant acceleration for
/// blend_s, cruise at peak_rate, constant deceleration for blend_s (a triangle when the cruise
/// speed is never reached). s, ṡ are continuous; s̈ is piecewise constant.
struct LspbProfile {
    double duration_s = 0.0;
    double blend_s = 0.0;
    double peak_rate = 0.0;  ///< max ṡ, 1/s
    double accel = 0.0;      ///< |s̈| in the blends, 1/s²

    /// The time-optimal profile for s: 0 → 1 with |ṡ| ≤ max_rate and |s̈| ≤ max_accel. Both must be
    /// positive and finite (Error(InvalidArgument) otherwise). Triangle when max_rate²/max_accel ≥ 1:
    /// blend_s = √(1/max_accel), duration 2·blend_s; else blend_s = max_rate/max_accel and duration
    /// 1/max_rate + blend_s.
    [[nodiscard]] static LspbProfile plan(double max_rate, double max_accel);

    /// s(t), clamped to 0 before the start and 1 after the end.
    [[nodiscard]] double position(double t) const noexcept {
        if (duration_s <= 0.0) return 1.0;
        if (t <= 0.0) return 0.0;
        if (t >= duration_s) return 1.0;
        if (t < blend_s) return 0.5 * accel * t * t;
        const double te = duration_s - t;
        if (te < blend_s) return 1.0 - 0.5 * accel * te * te;
        return 0.5 * accel * blend_s * blend_s + peak_rate * (t - blend_s);
    }
    /// ṡ(t), 1/s.
    [[nodiscard]] double velocity(double t) const noexcept {
        if (duration_s <= 0.0 || t <= 0.0 || t >= duration_s) return 0.0;
        if (t < blend_s) return accel * t;
        const double te = duration_s - t;
        if (te < blend_s) return accel * te;
        return peak_rate;
    }
    /// s̈(t), 1/s².
    [[nodiscard]] double acceleration(double t) const noexcept {
        if (duration_s <= 0.0 || t <= 0.0 || t >= duration_s) return 0.0;
        if (t < blend_s) return accel;
        if (duration_s - t < blend_s) return -accel;
        return 0.0;
    }
};

/// One sample of a joint trajectory: time s, joints deg, velocities deg/s, accelerations deg/s².
struct JointSample {
    double t_s = 0.0;
    Joints q_deg{};
    Joints qd_deg_s{};
    Joints qdd_deg_s2{};
};

/// A planned joint move (J): q(t) = start + (end − start)·s(t) with one LSPB profile s shared by all
/// joints, so that they start and end together and move on a straight line in joint space.
struct JointMove {
    Joints start_deg{};
    Joints end_deg{};
    LspbProfile profile;

    [[nodiscard]] double duration_s() const noexcept { return profile.duration_s; }

    /// The state at time t (clamped to the move).
    [[nodiscard]] JointSample at(double t) const noexcept {
        JointSample s;
        s.t_s = t;
        const double p = profile.position(t), v = profile.velocity(t), a = profile.acceleration(t);
        for (std::size_t i = 0; i < 6; ++i) {
            const double d = end_deg[i] - start_deg[i];
            s.q_deg[i] = p >= 1.0 ? end_deg[i] : start_deg[i] + d * p;  // lands exactly on the target
            s.qd_deg_s[i] = d * v;
            s.qdd_deg_s2[i] = d * a;
        }
        return s;
    }
};

/// The most samples a move is cut into (sample, plan_linear_move): 10,000,000 — about 22 hours at
/// the controller's 8 ms; a smaller time step over a longer move is refused (ResourceLimit)
/// instead of exhausting the memory.
inline constexpr std::size_t max_motion_samples = 10'000'000;

/// Samples of a joint move every dt_s seconds, including t = 0 and the end. Throws
/// Error(InvalidArgument) for dt_s ≤ 0 or non-finite, Error(ResourceLimit) for more than
/// max_motion_samples samples.
[[nodiscard]] std::vector<JointSample> sample(const JointMove& move, double dt_s);

/// Plans "J P[n] speed% FINE" (Table 1): the synchronised LSPB joint move from start to end. Joint i
/// may move at speed_percent/100 · max_speed_i and accelerate at max_accel_i (acceleration is not
/// scaled by the speed override, as ACC 100); the common profile is the fastest one that keeps
/// every joint within both: ṡ ≤ min_i v_i/|Δ_i|, s̈ ≤ min_i a_i/|Δ_i|. Throws
/// Error(InvalidArgument) for speed_percent outside (0, 100], Error(JointLimit) when start or end
/// is beyond a limit, Error(NonFinite).
[[nodiscard]] JointMove plan_joint_move(const Robot& robot, const Joints& start_deg, const Joints& end_deg,
                                        double speed_percent);

/// One segment of a joint path: the target, the speed in percent and the termination: FINE
/// (cnt < 0) or CNT0..CNT100.
struct JointSegment {
    Joints target_deg{};
    double speed_percent = 100.0;
    int cnt = -1;  ///< −1 = FINE, 0..100 = CNT
};

/// A sequence of joint moves with FINE/CNT blending. q(t) = start + Σ_k Δ_k · s_k(t − t_k)
/// (superposition of LSPB segments). FINE: segment k+1 starts when k has stopped. CNTc: it starts
/// c/100 · min(blend_k, blend_k+1) before segment k ends, so the deceleration of k overlaps the
/// acceleration of k+1 and the robot rounds the corner without stopping (CNT100: full overlap of
/// the blends). The path then misses the corner point; by how much depends on the overlap.
struct JointPath {
    Joints start_deg{};
    std::vector<JointMove> moves;
    std::vector<double> start_times_s;

    [[nodiscard]] double duration_s() const noexcept {
        return moves.empty() ? 0.0 : start_times_s.back() + moves.back().duration_s();
    }
    /// The state at time t: the superposition of the segments' states (clamped to the path).
    [[nodiscard]] JointSample at(double t) const noexcept;
};

/// Plans a joint path from start through the segments (see JointPath). The last segment always
/// ends FINE. Throws as plan_joint_move, Error(TooFewInputs) for no segments and
/// Error(InvalidArgument) for cnt > 100.
[[nodiscard]] JointPath plan_joint_path(const Robot& robot, const Joints& start_deg,
                                        const std::vector<JointSegment>& segments);

// ---------------------------------------------------------------------------------------------
// Cartesian moves

/// Options of a Cartesian (L or C) move.
struct CartesianMoveOptions {
    double speed_mm_s = 100.0;             ///< TCP speed (Table 1: "100 mm/sec")
    double rotation_speed_deg_s = 90.0;    ///< orientation speed limit (matters for pure re-orientation)
    double accel_mm_s2 = 1000.0;           ///< TCP acceleration in the blends (estimate; FANUC's is not public)
    double rotation_accel_deg_s2 = 450.0;  ///< orientation acceleration (estimate)
    double dt_s = 0.008;                   ///< interpolation period (FANUC ITP 8 ms)
    Pose flange_T_tool;                    ///< active tool (UT); identity = flange
    SingularityThresholds singularity;     ///< what counts as too near a singularity
    bool check_joint_speed = true;         ///< report a step whose joint speeds exceed max_speed
};

/// One interpolated point of a Cartesian move: time, path parameter, tool pose and joints.
struct PathSample {
    double t_s = 0.0;
    double s = 0.0;
    Pose base_T_tool;
    Joints q_deg{};
};

/// Where a Cartesian move fails: the first interpolated point that is unreachable, singular (or
/// changes configuration, which only happens through a singularity), beyond a joint limit, or
/// needs a joint faster than its maximum.
struct MoveProblem {
    ErrorCode code = ErrorCode::Unreachable;  ///< Unreachable, Singular or JointLimit
    std::size_t index = 0;                    ///< index of the interpolated point
    double t_s = 0.0;
    double s = 0.0;
    Pose base_T_tool;
    std::string message;
};

/// A checked Cartesian move: the samples up to the last good point, and the first problem if any.
struct CartesianMove {
    std::vector<PathSample> samples;
    std::optional<MoveProblem> problem;
    double duration_s = 0.0;  ///< planned duration of the whole move

    [[nodiscard]] bool ok() const noexcept { return !problem.has_value(); }
    /// Throws Error(problem code, message) when the move has a problem.
    void require_ok() const {
        if (problem) throw Error(problem->code, problem->message);
    }
};

/// Plans and checks "L P[n] speed FINE" (Table 1): the tool moves from its pose at start_deg to
/// base_T_tool_end on a straight line (position interpolated linearly, orientation by slerp, one
/// path parameter s(t) with an LSPB profile at the TCP speed), inverse kinematics at every
/// interpolated point, each solution the one nearest the previous (continuous configuration). The
/// result lists the points and the first that is unreachable, singular, changes configuration,
/// exceeds a joint limit or a joint speed — never NaN. Throws (before planning) Error(InvalidArgument)
/// for bad options, Error(JointLimit) when the start is beyond a limit, Error(NonFinite).
[[nodiscard]] CartesianMove plan_linear_move(const Robot& robot, const Joints& start_deg, const Pose& base_T_tool_end,
                                             const CartesianMoveOptions& options = {});

/// The circle through three points: centre, radius, the in-plane unit vectors u (toward p0) and v,
/// and the angles of p1 and p2 from p0 along the arc (0 < angle_via < angle_end < 2π).
struct CircleArc {
    Eigen::Vector3d centre;
    double radius_mm = 0.0;
    Eigen::Vector3d u, v;
    double angle_via = 0.0, angle_end = 0.0;

    /// centre + radius·(cos(angle)·u + sin(angle)·v), mm.
    [[nodiscard]] Eigen::Vector3d point(double angle) const {
        return centre + radius_mm * (std::cos(angle) * u + std::sin(angle) * v);
    }
};

/// The arc from p0 through p1 to p2 (mm): the circumcentre c = p0 + (|a|²(b×n) + |b|²(n×a)) / (2|n|²)
/// with a = p1 − p0, b = p2 − p0, n = a × b. Throws Error(CoincidentPoints) when two points are
/// within min_distance_mm, Error(CollinearPoints) when the three lie on a line (the via point
/// nearer than min_distance_mm to the line through the others), Error(NonFinite).
[[nodiscard]] CircleArc circle_through(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1, const Eigen::Vector3d& p2,
                                       double min_distance_mm = 1e-3);

/// Plans and checks "C P[via] P[end] speed FINE": the tool moves on the circular arc from its pose
/// at start_deg through the via position to the end position at the TCP speed; orientation is
/// slerped start → via over the first part of the arc and via → end over the rest (so it passes
/// through the via pose). Checks as plan_linear_move. Throws Error(CoincidentPoints) or
/// Error(CollinearPoints) for a degenerate circle, and as plan_linear_move.
[[nodiscard]] CartesianMove plan_circular_move(const Robot& robot, const Joints& start_deg, const Pose& base_T_tool_via,
                                               const Pose& base_T_tool_end, const CartesianMoveOptions& options = {});

}  // namespace cellframe
