// The OPW robot model (include/cellframe/kinematics/robot.hpp): construction and checks, the joint
// mapping, forward kinematics, CONFIG, limits and singularities. Inverse kinematics: inverse.cpp.

#include "cellframe/kinematics/robot.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <numbers>
#include <utility>

#include "angles.hpp"
#include "cellframe/core/error.hpp"
#include "cellframe/core/format.hpp"

namespace cellframe {

namespace {

/// Turn number of an angle: q = q0 + 360·turn with q0 ∈ (−180, 180] (|q| ≤ tol::max_angle_deg,
/// checked by every caller: at most 2778 turns).
[[nodiscard]] int turn_of(double q_deg) noexcept {
    return static_cast<int>(std::round((q_deg - detail::wrap_deg_fast(q_deg)) / 360.0));
}

// The hot paths (forward kinematics) check and map the joints here, inline: the library is built
// position-independent, where calls to its exported functions are not inlined. One comparison per
// joint covers NaN, infinity and the plausibility limit.
inline void check_joints(const Joints& q, std::string_view what) {
    if (!(detail::plausible_angle(q[0]) && detail::plausible_angle(q[1]) && detail::plausible_angle(q[2]) &&
          detail::plausible_angle(q[3]) && detail::plausible_angle(q[4]) && detail::plausible_angle(q[5])))
        [[unlikely]] {
        detail::require_joint_values(q, what);  // throws, naming the joint
    }
}

inline std::array<double, 6> model_angles(const JointMapping& mapping, const std::array<double, 6>& offset_rad,
                                          const Joints& q) noexcept {
    std::array<double, 6> u = q;
    if (mapping.j2_j3_coupled) u[2] = q[2] + q[1];
    std::array<double, 6> th{};
    for (std::size_t i = 0; i < 6; ++i) th[i] = mapping.sign[i] * deg_to_rad(u[i]) + offset_rad[i];
    return th;
}

}  // namespace

namespace detail {

void require_joint_values(std::span<const double> q, std::string_view what) {
    for (std::size_t i = 0; i < q.size(); ++i) {
        if (!std::isfinite(q[i])) {
            fail(ErrorCode::NonFinite, what, " J", i + 1, " is ", q[i], ": every joint value must be a finite number");
        }
        if (!plausible_angle(q[i])) {
            fail(ErrorCode::OutOfRange, what, " J", i + 1, " is ", q[i],
                 " deg, beyond the plausibility limit of ±1e+06 deg (tol::max_angle_deg): check the value and its "
                 "unit (joint values are degrees)");
        }
    }
}

}  // namespace detail

Robot::Robot(RobotModel model) : model_(std::move(model)) {
    const auto& g = model_.geometry;
    const std::pair<double, const char*> lengths[] = {{g.a1, "a1"}, {g.a2, "a2"}, {g.b, "b"},  {g.c1, "c1"},
                                                      {g.c2, "c2"}, {g.c3, "c3"}, {g.c4, "c4"}};
    for (const auto& [v, name] : lengths) {
        if (!detail::plausible_length(v)) {
            detail::fail_length(detail::message("the OPW geometry parameter ", name, " of robot '", model_.name, "'"),
                                v);
        }
    }
    detail::require_lengths(model_.base_T_foot.translation(),
                            detail::message("base_T_foot of robot '", model_.name, "'"));
    detail::require_joint_values(model_.mapping.offset_deg, "a joint offset");
    detail::require_joint_values(model_.limits.min_deg, "a lower joint limit");
    detail::require_joint_values(model_.limits.max_deg, "an upper joint limit");
    if (!(g.c2 > 0.0)) {
        detail::fail(ErrorCode::InvalidArgument, "robot '", model_.name, "' has upper arm length c2 = ", g.c2,
                     " mm: it must be positive");
    }
    if (std::hypot(g.a2, g.c3) <= 0.0) {
        detail::fail(ErrorCode::InvalidArgument, "robot '", model_.name,
                     "' has a2 = c3 = 0: the forearm needs a length (c3) or an offset (a2)");
    }
    for (std::size_t i = 0; i < 6; ++i) {
        const int s = model_.mapping.sign[i];
        if (s != 1 && s != -1) {
            detail::fail(ErrorCode::InvalidArgument, "robot '", model_.name, "' has sign ", s, " for J", i + 1,
                         ": joint signs are +1 or -1");
        }
        if (model_.limits.min_deg[i] > model_.limits.max_deg[i]) {
            detail::fail(ErrorCode::InvalidArgument, "robot '", model_.name, "' has J", i + 1, " limits ",
                         model_.limits.min_deg[i], " > ", model_.limits.max_deg[i],
                         " deg: the lower limit must not exceed the upper");
        }
        if (!std::isfinite(model_.max_speed_deg_s[i]) || !std::isfinite(model_.max_accel_deg_s2[i])) {
            detail::fail(ErrorCode::NonFinite, "robot '", model_.name, "' has J", i + 1, " speed ",
                         model_.max_speed_deg_s[i], " deg/s and acceleration ", model_.max_accel_deg_s2[i],
                         " deg/s^2: both must be positive and finite");
        }
        if (!(model_.max_speed_deg_s[i] > 0.0) || !(model_.max_accel_deg_s2[i] > 0.0)) {
            detail::fail(ErrorCode::InvalidArgument, "robot '", model_.name, "' has J", i + 1, " speed ",
                         model_.max_speed_deg_s[i], " deg/s and acceleration ", model_.max_accel_deg_s2[i],
                         " deg/s^2: both must be positive and finite");
        }
        offset_rad_[i] = deg_to_rad(model_.mapping.offset_deg[i]);
    }
    for (int j : model_.config_convention.turn_joints) {
        if (j < 0 || j > 5) {
            detail::fail(ErrorCode::InvalidArgument, "robot '", model_.name, "' names joint index ", j,
                         " for a turn number: indices run 0..5 (J1..J6)");
        }
    }
    foot_T_base_ = model_.base_T_foot.inverse();
    k_ = std::hypot(g.a2, g.c3);
    psi3_ = std::atan2(g.a2, g.c3);
    cos_psi3_ = g.c3 / k_;
    sin_psi3_ = g.a2 / k_;
    c2_plus_k_ = g.c2 + k_;
    c2_minus_k_ = g.c2 - k_;
    c2_minus_k_abs_ = std::abs(c2_minus_k_);
    inv_two_c2k_ = 1.0 / (2.0 * g.c2 * k_);
    for (std::size_t j = 0; j < 6; ++j) {
        const auto& turns = model_.config_convention.turn_joints;
        const bool turn = std::find(turns.begin(), turns.end(), static_cast<int>(j)) != turns.end();
        rep_centre_[j] = turn ? 0.0 : 0.5 * model_.limits.min_deg[j] + 0.5 * model_.limits.max_deg[j];
    }
    // u_j = sign_j·(θ_j − offset_j) in degrees = ik_scale_j·θ_j + b_j; J = u except J3 = u3 − J2.
    std::array<double, 6> b{};
    for (std::size_t j = 0; j < 6; ++j) {
        ik_scale_[j] = model_.mapping.sign[j] * (180.0 / std::numbers::pi);
        b[j] = -model_.mapping.sign[j] * model_.mapping.offset_deg[j];
    }
    // Each term wrapped exactly (std::remainder) before they are combined, so that any finite offset
    // or limit gives a shift in (−180, 180] without overflow or loss.
    for (std::size_t j = 0; j < 6; ++j) {
        const double coupled = (j == 2 && model_.mapping.j2_j3_coupled) ? wrap_deg(b[1]) : 0.0;
        ik_shift_[j] = wrap_deg(wrap_deg(b[j]) - coupled - wrap_deg(rep_centre_[j]));
    }
    j5_small_ = std::abs(rep_centre_[4]) < 1000.0;
    for (std::size_t j = 0; j < 6; ++j) {
        lo_[j] = model_.limits.min_deg[j] - tol::joint_limit_deg;
        hi_[j] = model_.limits.max_deg[j] + tol::joint_limit_deg;
    }
}

std::array<double, 6> Robot::model_angles_rad(const Joints& q) const noexcept {
    return model_angles(model_.mapping, offset_rad_, q);
}

Joints Robot::joints_from_model_rad(const std::array<double, 6>& th) const noexcept {
    Joints q{};
    for (std::size_t i = 0; i < 6; ++i) q[i] = model_.mapping.sign[i] * rad_to_deg(th[i] - offset_rad_[i]);
    if (model_.mapping.j2_j3_coupled) q[2] -= q[1];
    return q;
}

Pose Robot::forward(const Joints& q_deg) const {
    check_joints(q_deg, "forward kinematics:");
    const auto th = model_angles(model_.mapping, offset_rad_, q_deg);
    const auto& g = model_.geometry;
    const double c1 = std::cos(th[0]), s1 = std::sin(th[0]);
    const double c2 = std::cos(th[1]), s2 = std::sin(th[1]);
    const double c23 = std::cos(th[1] + th[2]), s23 = std::sin(th[1] + th[2]);
    const double c4 = std::cos(th[3]), s4 = std::sin(th[3]);
    const double c5 = std::cos(th[4]), s5 = std::sin(th[4]);
    const double c6 = std::cos(th[5]), s6 = std::sin(th[5]);
    // Wrist centre in the arm plane (x' forward, z up), then rotated by θ1 (paper Eq. for C).
    const double xp = g.a1 + g.c2 * s2 + g.c3 * s23 + g.a2 * c23;
    const double zc = g.c1 + g.c2 * c2 + g.c3 * c23 - g.a2 * s23;
    const Eigen::Vector3d C(xp * c1 - g.b * s1, xp * s1 + g.b * c1, zc);
    // R = Rz(θ1)·Ry(θ2+θ3)·Rz(θ4)·Ry(θ5)·Rz(θ6)
    Eigen::Matrix3d R0c;
    R0c << c1 * c23, -s1, c1 * s23,  //
        s1 * c23, c1, s1 * s23,      //
        -s23, 0.0, c23;
    Eigen::Matrix3d Rw;                                              // Rz(θ4)·Ry(θ5)·Rz(θ6)
    Rw << c4 * c5 * c6 - s4 * s6, -c4 * c5 * s6 - s4 * c6, c4 * s5,  //
        s4 * c5 * c6 + c4 * s6, -s4 * c5 * s6 + c4 * c6, s4 * s5,    //
        -s5 * c6, s5 * s6, c5;
    const Eigen::Matrix3d R = R0c * Rw;
    const Eigen::Vector3d p = C + g.c4 * R.col(2);
    return model_.base_T_foot * detail::make_pose_unchecked(R, p);  // foot_T_flange: rigid by construction
}

void Robot::forward_batch(std::span<const Joints> q_deg, std::span<Pose> base_T_flange) const {
    if (q_deg.size() != base_T_flange.size()) {
        detail::fail(ErrorCode::SizeMismatch, "forward_batch: ", q_deg.size(), " joint sets but room for ",
                     base_T_flange.size(), " poses: give one output pose per joint set");
    }
    for (std::size_t i = 0; i < q_deg.size(); ++i) {
        const Joints& q = q_deg[i];
        if (!(detail::plausible_angle(q[0]) && detail::plausible_angle(q[1]) && detail::plausible_angle(q[2]) &&
              detail::plausible_angle(q[3]) && detail::plausible_angle(q[4]) && detail::plausible_angle(q[5])))
            [[unlikely]] {
            detail::require_joint_values(q, detail::message("forward_batch: joint set ", i, ":"));
        }
        base_T_flange[i] = forward(q);
    }
}

Eigen::Vector3d Robot::wrist_center(const Joints& q_deg) const {
    check_joints(q_deg, "wrist_center:");
    const auto th = model_angles(model_.mapping, offset_rad_, q_deg);
    const auto& g = model_.geometry;
    const double xp = g.a1 + g.c2 * std::sin(th[1]) + g.c3 * std::sin(th[1] + th[2]) + g.a2 * std::cos(th[1] + th[2]);
    const double zc = g.c1 + g.c2 * std::cos(th[1]) + g.c3 * std::cos(th[1] + th[2]) - g.a2 * std::sin(th[1] + th[2]);
    const double c1 = std::cos(th[0]), s1 = std::sin(th[0]);
    return model_.base_T_foot * Eigen::Vector3d(xp * c1 - g.b * s1, xp * s1 + g.b * c1, zc);
}

Robot::ArmState Robot::arm_state(const std::array<double, 6>& th) const noexcept {
    const auto& g = model_.geometry;
    const double eps = detail::wrap_pi(th[2] + psi3_);
    const double xp = g.a1 + g.c2 * std::sin(th[1]) + k_ * std::sin(th[1] + eps);
    return {xp, eps, std::sin(eps)};
}

Config Robot::config_from(const Joints& q, const ArmState& arm) const noexcept {
    Config c;
    c.wrist = wrist_letter(detail::wrap_deg_fast(q[4]));
    c.arm = arm_letter(arm.x_prime);
    c.elbow = elbow_letter(c.arm, arm.sin_eps);
    for (std::size_t k = 0; k < 3; ++k) {
        c.turns[k] = turn_of(q[static_cast<std::size_t>(model_.config_convention.turn_joints[k])]);
    }
    return c;
}

Config Robot::config_of(const Joints& q_deg) const {
    check_joints(q_deg, "config_of:");
    return config_from(q_deg, arm_state(model_angles(model_.mapping, offset_rad_, q_deg)));
}

void Robot::check_limits(const Joints& q) const {
    check_joints(q, "check_limits:");
    for (std::size_t i = 0; i < 6; ++i) {
        const double lo = model_.limits.min_deg[i], hi = model_.limits.max_deg[i];
        if (q[i] < lo - tol::joint_limit_deg || q[i] > hi + tol::joint_limit_deg) {
            // as many decimals as show the difference (a value 1e-5 beyond -170 is not "-170.000")
            const double limit = q[i] < lo ? lo : hi;
            int decimals = 3;
            while (decimals < 9 && format_number(q[i], decimals) == format_number(limit, decimals)) ++decimals;
            detail::fail(ErrorCode::JointLimit, "J", i + 1, " = ", format_number(q[i], decimals), " deg is beyond its ",
                         q[i] < lo ? "lower" : "upper", " limit ", format_number(limit), " deg (range ",
                         format_number(lo), " .. ", format_number(hi), " on ", model_.name,
                         "): choose another configuration or turn number, or move the target");
        }
    }
}

SingularityDistances Robot::singularity_distances(const Joints& q_deg) const {
    check_joints(q_deg, "singularity_distances:");
    const auto th = model_angles(model_.mapping, offset_rad_, q_deg);
    const ArmState arm = arm_state(th);
    const double t5 = std::abs(rad_to_deg(detail::wrap_pi(th[4])));
    const double e = std::abs(rad_to_deg(arm.eps));
    return {std::min(t5, 180.0 - t5), std::abs(arm.x_prime), std::min(e, 180.0 - e)};
}

void Robot::check_singularity(const Joints& q_deg, const SingularityThresholds& t) const {
    const std::pair<const char*, double> limits[] = {
        {"wrist_deg", t.wrist_deg}, {"shoulder_mm", t.shoulder_mm}, {"elbow_deg", t.elbow_deg}};
    for (const auto& [name, v] : limits) {
        if (!(v >= 0.0) || !std::isfinite(v)) {
            detail::fail(std::isfinite(v) ? ErrorCode::InvalidArgument : ErrorCode::NonFinite,
                         "the singularity threshold ", name, " is ", v,
                         ": it must be a finite number >= 0 (0 switches that check off)");
        }
    }
    const SingularityDistances d = singularity_distances(q_deg);
    if (d.wrist_deg < t.wrist_deg) {
        detail::fail(ErrorCode::Singular, "wrist singularity: J5 is ", format_number(d.wrist_deg),
                     " deg from aligning J4 and J6 (threshold ", t.wrist_deg,
                     " deg): tilt the tool so that J5 moves away from 0, or use a joint move");
    }
    if (d.shoulder_mm < t.shoulder_mm) {
        detail::fail(ErrorCode::Singular, "shoulder singularity: the wrist centre is ", format_number(d.shoulder_mm),
                     " mm from the J1 axis (threshold ", t.shoulder_mm,
                     " mm): keep the target away from the space above and below the base");
    }
    if (d.elbow_deg < t.elbow_deg) {
        detail::fail(ErrorCode::Singular, "elbow singularity: the arm is ", format_number(d.elbow_deg),
                     " deg from fully stretched or folded (threshold ", t.elbow_deg,
                     " deg): bring the target closer to the shoulder or further from it");
    }
}

}  // namespace cellframe
