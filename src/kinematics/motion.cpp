// Motion interpolation (include/cellframe/kinematics/motion.hpp): LSPB profiles, joint moves and
// paths, linear and circular Cartesian moves checked point by point.

#include "cellframe/kinematics/motion.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include "cellframe/core/error.hpp"
#include "cellframe/core/format.hpp"

namespace cellframe {

namespace {

// NaN or infinity: Error(NonFinite); otherwise ≤ 0: Error(InvalidArgument).
ErrorCode positive_code(double v) noexcept {
    return std::isfinite(v) ? ErrorCode::InvalidArgument : ErrorCode::NonFinite;
}

void require_time_step(double dt_s) {
    if (!(dt_s > 0.0) || !std::isfinite(dt_s)) {
        detail::fail(positive_code(dt_s), "the time step is ", dt_s,
                     " s: it must be positive and finite (FANUC interpolates every 8 ms, i.e. 0.008)");
    }
}

/// ceil(duration / dt) − tolerance, refused (ResourceLimit) above max_motion_samples.
std::size_t sample_count(double duration_s, double dt_s) {
    const double n = std::ceil(duration_s / dt_s - 1e-9);
    if (!(n <= static_cast<double>(max_motion_samples))) {
        detail::fail(ErrorCode::ResourceLimit, "a move of ", duration_s, " s sampled every ", dt_s, " s gives ", n,
                     " samples, more than ", max_motion_samples,
                     " (max_motion_samples): use a larger time step (FANUC interpolates every 0.008 s)");
    }
    return static_cast<std::size_t>(std::max(n, 0.0));
}

void check_move_options(const CartesianMoveOptions& o) {
    if (!(o.speed_mm_s > 0.0) || !std::isfinite(o.speed_mm_s)) {
        detail::fail(positive_code(o.speed_mm_s), "the TCP speed is ", o.speed_mm_s,
                     " mm/s: it must be positive and finite");
    }
    if (!(o.rotation_speed_deg_s > 0.0) || !std::isfinite(o.rotation_speed_deg_s)) {
        detail::fail(positive_code(o.rotation_speed_deg_s), "the orientation speed is ", o.rotation_speed_deg_s,
                     " deg/s: it must be positive and finite");
    }
    if (!(o.accel_mm_s2 > 0.0) || !std::isfinite(o.accel_mm_s2) || !(o.rotation_accel_deg_s2 > 0.0) ||
        !std::isfinite(o.rotation_accel_deg_s2)) {
        const bool finite = std::isfinite(o.accel_mm_s2) && std::isfinite(o.rotation_accel_deg_s2);
        detail::fail(finite ? ErrorCode::InvalidArgument : ErrorCode::NonFinite, "the accelerations are ",
                     o.accel_mm_s2, " mm/s^2 and ", o.rotation_accel_deg_s2,
                     " deg/s^2: both must be positive and finite");
    }
    require_time_step(o.dt_s);
}

/// Runs a Cartesian path pose_at(s), s ∈ [0, 1], of length length_mm and rotation angle_deg.
template <typename PoseAt>
CartesianMove run_cartesian(const Robot& robot, const Joints& start_deg, double length_mm, double angle_deg,
                            const CartesianMoveOptions& o, PoseAt pose_at, const char* kind) {
    CartesianMove out;
    robot.check_limits(start_deg);
    // the profile on s: cruise at the TCP speed (or the orientation speed, whichever is slower)
    const double t_lin = length_mm / o.speed_mm_s, t_rot = angle_deg / o.rotation_speed_deg_s;
    const Pose tool_T_flange = o.flange_T_tool.inverse();
    if (std::max(t_lin, t_rot) <= 0.0) {
        out.samples.push_back({0.0, 1.0, pose_at(1.0), start_deg});
        return out;
    }
    // both limits apply: the slower of TCP speed/acceleration and orientation speed/acceleration
    double rate = std::numeric_limits<double>::infinity(), acc = rate;
    if (length_mm > 0.0) {
        rate = o.speed_mm_s / length_mm;
        acc = o.accel_mm_s2 / length_mm;
    }
    if (angle_deg > 0.0) {
        rate = std::min(rate, o.rotation_speed_deg_s / angle_deg);
        acc = std::min(acc, o.rotation_accel_deg_s2 / angle_deg);
    }
    const LspbProfile prof = LspbProfile::plan(rate, acc);
    out.duration_s = prof.duration_s;
    const Config start_config = robot.config_of(start_deg);
    Joints prev = start_deg;
    const std::size_t n = sample_count(prof.duration_s, o.dt_s);
    for (std::size_t k = 0; k <= n; ++k) {
        const double t = k == n ? prof.duration_s : static_cast<double>(k) * o.dt_s;
        const double s = prof.position(t);
        const Pose base_T_tool = pose_at(s);
        auto report = [&](ErrorCode code, const std::string& why) {
            out.problem = MoveProblem{code,
                                      k,
                                      t,
                                      s,
                                      base_T_tool,
                                      detail::message(kind, " move: point ", k, " of ", n + 1,
                                                      " (t = ", format_number(t), " s, ", format_number(100.0 * s, 1),
                                                      " % of the path, tool at ", base_T_tool.xyzwpr(), "): ", why)};
        };
        // continuous configuration: the solution with the start's letters, each joint in the turn
        // nearest the previous point; it must then be within the limits (no switching to another
        // configuration that happens to be within them). At a wrist singularity J4 stays at the
        // previous point's J4.
        const Pose base_T_flange = base_T_tool * tool_T_flange;
        const IkSolutions all = robot.inverse(base_T_flange, prev);
        if (all.empty()) {
            try {
                (void)robot.solve(base_T_flange, start_config);
            } catch (const Error& e) {
                report(e.code(), e.what());
            }
            return out;
        }
        const IkSolution* same = nullptr;
        for (const auto& x : all) {
            if (x.config.wrist == start_config.wrist && x.config.elbow == start_config.elbow &&
                x.config.arm == start_config.arm) {
                same = &x;
                break;
            }
        }
        if (same == nullptr) {
            Config a = start_config;
            a.turns = {0, 0, 0};
            report(ErrorCode::Singular,
                   detail::message("the pose is no longer reachable in configuration '", a.to_string(),
                                   "': the path crosses a singularity, which a Cartesian move cannot do; "
                                   "re-teach the points in one configuration or use a joint move"));
            return out;
        }
        IkSolution sol = *same;
        for (std::size_t i = 0; i < 6; ++i) sol.joints_deg[i] = prev[i] + wrap_deg(sol.joints_deg[i] - prev[i]);
        try {
            robot.check_limits(sol.joints_deg);
        } catch (const Error& e) {
            report(e.code(), e.what());
            return out;
        }
        sol.config = robot.config_of(sol.joints_deg);
        try {
            robot.check_singularity(sol.joints_deg, o.singularity);
        } catch (const Error& e) {
            report(e.code(), e.what());
            return out;
        }
        if (o.check_joint_speed && k > 0) {
            const double dt = t - out.samples.back().t_s;
            for (std::size_t i = 0; i < 6 && dt > 0.0; ++i) {
                const double v = std::abs(sol.joints_deg[i] - prev[i]) / dt;
                if (v > robot.model().max_speed_deg_s[i] * (1.0 + 1e-9)) {
                    report(ErrorCode::JointLimit,
                           detail::message("J", i + 1, " would have to turn at ", format_number(v, 1),
                                           " deg/s, above its maximum ",
                                           format_number(robot.model().max_speed_deg_s[i], 1),
                                           " deg/s (a singularity is near): lower the speed or change the path"));
                    return out;
                }
            }
        }
        out.samples.push_back({t, s, base_T_tool, sol.joints_deg});
        prev = sol.joints_deg;
    }
    return out;
}

}  // namespace

LspbProfile LspbProfile::plan(double max_rate, double max_accel) {
    if (!(max_rate > 0.0) || !(max_accel > 0.0) || !std::isfinite(max_rate) || !std::isfinite(max_accel)) {
        const bool finite = std::isfinite(max_rate) && std::isfinite(max_accel);
        detail::fail(finite ? ErrorCode::InvalidArgument : ErrorCode::NonFinite,
                     "an LSPB profile needs a positive finite rate and acceleration, got ", max_rate, " and ",
                     max_accel);
    }
    LspbProfile p;
    p.accel = max_accel;
    if (max_rate * max_rate / max_accel >= 1.0) {  // never reaches the cruise rate
        p.blend_s = std::sqrt(1.0 / max_accel);
        p.duration_s = 2.0 * p.blend_s;
        p.peak_rate = max_accel * p.blend_s;
    } else {
        p.blend_s = max_rate / max_accel;
        p.duration_s = 1.0 / max_rate + p.blend_s;
        p.peak_rate = max_rate;
    }
    return p;
}

std::vector<JointSample> sample(const JointMove& move, double dt_s) {
    require_time_step(dt_s);
    std::vector<JointSample> out;
    const double T = move.duration_s();
    const std::size_t n = sample_count(T, dt_s);
    out.reserve(n + 1);
    for (std::size_t k = 0; k < n; ++k) out.push_back(move.at(static_cast<double>(k) * dt_s));
    out.push_back(move.at(T));
    return out;
}

JointMove plan_joint_move(const Robot& robot, const Joints& start_deg, const Joints& end_deg, double speed_percent) {
    if (!(speed_percent > 0.0 && speed_percent <= 100.0)) {
        detail::fail(std::isnan(speed_percent) ? ErrorCode::NonFinite : ErrorCode::InvalidArgument,
                     "the joint speed is ", speed_percent,
                     " %: it must lie in (0, 100] (percent of each joint's maximum speed)");
    }
    robot.check_limits(start_deg);
    robot.check_limits(end_deg);
    double rate = std::numeric_limits<double>::infinity(), acc = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < 6; ++i) {
        const double d = std::abs(end_deg[i] - start_deg[i]);
        if (d == 0.0) continue;
        rate = std::min(rate, speed_percent / 100.0 * robot.model().max_speed_deg_s[i] / d);
        acc = std::min(acc, robot.model().max_accel_deg_s2[i] / d);
    }
    JointMove m;
    m.start_deg = start_deg;
    m.end_deg = end_deg;
    if (std::isfinite(rate)) m.profile = LspbProfile::plan(rate, acc);
    return m;
}

JointSample JointPath::at(double t) const noexcept {
    JointSample s;
    s.t_s = t;
    s.q_deg = start_deg;
    for (std::size_t k = 0; k < moves.size(); ++k) {
        const JointSample part = moves[k].at(t - start_times_s[k]);
        for (std::size_t i = 0; i < 6; ++i) {
            s.q_deg[i] += part.q_deg[i] - moves[k].start_deg[i];
            s.qd_deg_s[i] += part.qd_deg_s[i];
            s.qdd_deg_s2[i] += part.qdd_deg_s2[i];
        }
    }
    return s;
}

JointPath plan_joint_path(const Robot& robot, const Joints& start_deg, const std::vector<JointSegment>& segments) {
    if (segments.empty()) {
        detail::fail(ErrorCode::TooFewInputs, "a joint path needs at least one segment, none was given");
    }
    JointPath path;
    path.start_deg = start_deg;
    Joints from = start_deg;
    for (std::size_t k = 0; k < segments.size(); ++k) {
        if (segments[k].cnt > 100) {
            detail::fail(ErrorCode::InvalidArgument, "segment ", k + 1, " has CNT", segments[k].cnt,
                         ": CNT values run from 0 to 100 (use cnt = -1 for FINE)");
        }
        path.moves.push_back(plan_joint_move(robot, from, segments[k].target_deg, segments[k].speed_percent));
        from = segments[k].target_deg;
    }
    double t = 0.0;
    for (std::size_t k = 0; k < path.moves.size(); ++k) {
        path.start_times_s.push_back(t);
        double next = t + path.moves[k].duration_s();
        if (k + 1 < path.moves.size() && segments[k].cnt >= 0) {
            const double overlap =
                segments[k].cnt / 100.0 * std::min(path.moves[k].profile.blend_s, path.moves[k + 1].profile.blend_s);
            next -= overlap;
        }
        t = next;
    }
    return path;
}

CartesianMove plan_linear_move(const Robot& robot, const Joints& start_deg, const Pose& base_T_tool_end,
                               const CartesianMoveOptions& options) {
    check_move_options(options);
    const Pose a = robot.forward(start_deg) * options.flange_T_tool;
    const double length = translation_distance_mm(a, base_T_tool_end);
    const double angle = rotation_distance_deg(a, base_T_tool_end);
    return run_cartesian(
        robot, start_deg, length, angle, options, [&](double s) { return interpolate(a, base_T_tool_end, s); },
        "linear");
}

CircleArc circle_through(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1, const Eigen::Vector3d& p2,
                         double min_distance_mm) {
    detail::require_lengths(p0, "the start point");
    detail::require_lengths(p1, "the via point");
    detail::require_lengths(p2, "the end point");
    const double d01 = (p1 - p0).norm(), d12 = (p2 - p1).norm(), d02 = (p2 - p0).norm();
    if (std::min({d01, d12, d02}) < min_distance_mm) {
        detail::fail(ErrorCode::CoincidentPoints, "the start, via and end points of the circle are ",
                     format_number(d01), ", ", format_number(d12), " and ", format_number(d02), " mm apart; at least ",
                     min_distance_mm, " mm is needed: teach the via point between the others");
    }
    const Eigen::Vector3d a = p1 - p0, b = p2 - p0;
    const Eigen::Vector3d n = a.cross(b);
    // distance of the via point from the line p0–p2 (twice the triangle area over the base)
    const double off_line = n.norm() / d02;
    if (off_line < min_distance_mm) {
        detail::fail(ErrorCode::CollinearPoints, "the via point is ", format_number(off_line, 6),
                     " mm from the line through the start and end points; at least ", min_distance_mm,
                     " mm is needed for a circle: move the via point off the line or use a linear move");
    }
    // circumcentre: p0 + (|a|²(b×n) + |b|²(n×a)) / (2|n|²)
    const Eigen::Vector3d c =
        p0 + (a.squaredNorm() * b.cross(n) + b.squaredNorm() * n.cross(a)) / (2.0 * n.squaredNorm());
    CircleArc arc;
    arc.centre = c;
    arc.radius_mm = (p0 - c).norm();
    arc.u = (p0 - c) / arc.radius_mm;
    arc.v = n.normalized().cross(arc.u);
    auto angle_of = [&](const Eigen::Vector3d& p) {
        double ang = std::atan2((p - c).dot(arc.v), (p - c).dot(arc.u));
        if (ang <= 0.0) ang += 2.0 * std::numbers::pi;
        return ang;
    };
    arc.angle_via = angle_of(p1);
    arc.angle_end = angle_of(p2);
    return arc;
}

CartesianMove plan_circular_move(const Robot& robot, const Joints& start_deg, const Pose& base_T_tool_via,
                                 const Pose& base_T_tool_end, const CartesianMoveOptions& options) {
    check_move_options(options);
    const Pose a = robot.forward(start_deg) * options.flange_T_tool;
    const CircleArc arc = circle_through(a.translation(), base_T_tool_via.translation(), base_T_tool_end.translation());
    const double length = arc.radius_mm * arc.angle_end;
    const double angle =
        rotation_distance_deg(a, base_T_tool_via) + rotation_distance_deg(base_T_tool_via, base_T_tool_end);
    const double f_via = arc.angle_via / arc.angle_end;
    return run_cartesian(
        robot, start_deg, length, angle, options,
        [&](double s) {
            const Eigen::Matrix3d R =
                s <= f_via ? interpolate(a, base_T_tool_via, s / f_via).rotation()
                           : interpolate(base_T_tool_via, base_T_tool_end, (s - f_via) / (1.0 - f_via)).rotation();
            return Pose::from_rotation_translation(R, arc.point(s * arc.angle_end));
        },
        "circular");
}

}  // namespace cellframe
