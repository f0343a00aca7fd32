// The DH / modified-DH chain (include/cellframe/kinematics/dh_chain.hpp).

#include "cellframe/kinematics/dh_chain.hpp"

#include <array>
#include <cmath>
#include <cstddef>
#include <utility>

#include "cellframe/core/error.hpp"
#include "cellframe/detail/rotation.hpp"

namespace cellframe {

namespace {

/// ^{i-1}T_i of one joint at the DH angle θ (radians), in the chain's convention.
[[nodiscard]] Pose dh_link(DhConvention conv, const DhJoint& p, double theta_rad) {
    const double a = deg_to_rad(p.alpha_deg), b = deg_to_rad(p.beta_deg);
    Eigen::Matrix3d R;
    Eigen::Vector3d t;
    if (conv == DhConvention::Standard) {
        // Rz(θ)·Tz(d)·Tx(a)·Rx(α)·Ry(β)
        const Eigen::Matrix3d Rz = detail::rot_z(theta_rad);
        R = Rz * detail::rot_x(a) * detail::rot_y(b);
        t = Rz * Eigen::Vector3d(p.a_mm, 0.0, 0.0) + Eigen::Vector3d(0.0, 0.0, p.d_mm);
    } else {
        // Rx(α)·Tx(a)·Ry(β)·Rz(θ)·Tz(d)
        const Eigen::Matrix3d Rxy = detail::rot_x(a) * detail::rot_y(b);
        R = Rxy * detail::rot_z(theta_rad);
        t = Eigen::Vector3d(p.a_mm, 0.0, 0.0) + Rxy * Eigen::Vector3d(0.0, 0.0, p.d_mm);
    }
    return detail::make_pose_unchecked(R, t);  // product of elementary rotations: rigid by construction
}

void check_chain(const DhChain& chain, std::span<const double> joints_deg) {
    if (joints_deg.size() != chain.joints.size()) {
        detail::fail(ErrorCode::SizeMismatch, "the DH chain has ", chain.joints.size(), " joints but ",
                     joints_deg.size(), " joint values were given: give one value per joint");
    }
    if (chain.j2_j3_coupled && chain.joints.size() < 3) {
        detail::fail(ErrorCode::InvalidArgument, "a J2/J3-coupled DH chain needs at least 3 joints, it has ",
                     chain.joints.size());
    }
    detail::require_joint_values(joints_deg, "DH chain:");
    for (std::size_t i = 0; i < chain.joints.size(); ++i) {
        const int d = chain.joints[i].direction;
        if (d != 1 && d != -1) {
            detail::fail(ErrorCode::InvalidArgument, "DH joint ", i + 1, " has direction ", d, ": it must be +1 or -1");
        }
        const DhJoint& j = chain.joints[i];
        const std::pair<const char*, double> lengths[] = {{"a_mm", j.a_mm}, {"d_mm", j.d_mm}};
        const std::pair<const char*, double> angles[] = {
            {"alpha_deg", j.alpha_deg}, {"theta_offset_deg", j.theta_offset_deg}, {"beta_deg", j.beta_deg}};
        for (const auto& [name, v] : lengths) {
            if (!detail::plausible_length(v)) {
                detail::fail(std::isfinite(v) ? ErrorCode::OutOfRange : ErrorCode::NonFinite, "DH joint ", i + 1,
                             " has ", name, " = ", v,
                             ": a link length must be finite and within ±1e6 mm (tol::max_length_mm)");
            }
        }
        for (const auto& [name, v] : angles) {
            if (!detail::plausible_angle(v)) {
                detail::fail(std::isfinite(v) ? ErrorCode::OutOfRange : ErrorCode::NonFinite, "DH joint ", i + 1,
                             " has ", name, " = ", v,
                             ": an angle must be finite and within ±1e6 deg (tol::max_angle_deg)");
            }
        }
    }
}

/// base_T_chain · Π ^{i-1}T_i, calling on_link(base_T_link_i) after each joint; returns base_T_link_n.
/// Precondition: check_chain passed.
template <typename OnLink>
Pose walk_chain(const DhChain& chain, std::span<const double> joints_deg, OnLink on_link) {
    Pose T = chain.base_T_chain;
    for (std::size_t i = 0; i < chain.joints.size(); ++i) {
        const DhJoint& p = chain.joints[i];
        double u = joints_deg[i];
        if (chain.j2_j3_coupled && i == 2) u += joints_deg[1];
        T = T * dh_link(chain.convention, p, deg_to_rad(p.direction * u + p.theta_offset_deg));
        on_link(T);
    }
    return T;
}

}  // namespace

std::vector<Pose> link_frames(const DhChain& chain, std::span<const double> joints_deg) {
    check_chain(chain, joints_deg);
    std::vector<Pose> frames;
    frames.reserve(chain.joints.size() + 1);
    const Pose base_T_last =
        walk_chain(chain, joints_deg, [&](const Pose& base_T_link) { frames.push_back(base_T_link); });
    frames.push_back(base_T_last * chain.last_T_flange);
    return frames;
}

Pose forward(const DhChain& chain, std::span<const double> joints_deg) {
    check_chain(chain, joints_deg);
    return walk_chain(chain, joints_deg, [](const Pose&) {}) * chain.last_T_flange;
}

DhChain dh_chain_of(const Robot& robot, DhConvention convention) {
    const auto& m = robot.model();
    const auto& g = m.geometry;
    struct Row {
        double alpha, a, theta, d;
    };
    const std::array<Row, 6> mod{{{0, 0, 0, g.c1},
                                  {-90, g.a1, -90, g.b},
                                  {0, g.c2, 90, 0},
                                  {90, g.a2, 0, g.c3},
                                  {-90, 0, 0, 0},
                                  {90, 0, 0, g.c4}}};
    DhChain chain;
    chain.convention = convention;
    chain.base_T_chain = m.base_T_foot;
    chain.j2_j3_coupled = m.mapping.j2_j3_coupled;
    chain.joints.reserve(6);
    for (std::size_t i = 0; i < 6; ++i) {
        DhJoint j;
        j.direction = m.mapping.sign[i];
        j.theta_offset_deg = m.mapping.offset_deg[i] + mod[i].theta;
        j.d_mm = mod[i].d;
        if (convention == DhConvention::Modified) {
            j.alpha_deg = mod[i].alpha;
            j.a_mm = mod[i].a;
        } else if (i + 1 < 6) {
            j.alpha_deg = mod[i + 1].alpha;
            j.a_mm = mod[i + 1].a;
        }
        chain.joints.push_back(j);
    }
    return chain;
}

}  // namespace cellframe
