#pragma once
// The textbook all-solution OPW inverse kinematics, written for the benchmark from the paper's
// equations: M. Brandstötter, A. Angerer, M. Hofbaur, "An analytical solution of the inverse
// kinematics problem of industrial serial manipulators with an ortho-parallel basis and a spherical
// wrist", Austrian Robotics Workshop 2014, section "Inverse kinematics" (wrist centre, θ1 i/ii,
// θ2 i..iv, θ3 i..iv, θ4..θ6 p/q). No CONFIG, no joint limits, no wrapping, no checks: unreachable
// branches are NaN (acos of a value beyond ±1), as in the paper. It is the baseline the library's
// Robot::inverse (with CONFIG, limits and the windows of its joint values) is measured against in
// bench_kinematics_kdl.cpp, and the independent solver tests/test_robot_opw.cpp compares it with.
// Not part of the library.
//
// Also here: the arm parameter sets of the opw_kinematics project (Jmeyer1292/opw_kinematics,
// include/opw_kinematics/opw_parameters_examples.h: ABB IRB2400-10, FANUC R2000iB/200R, KUKA KR6
// R700 sixx, Stäubli TX40; and the ABB IRB2600-12/1.65 and IRB4600-60/2.05 of its tests
// test/opw_kinematics_tests (makeIrb2600_12_165, makeIrb4600_60_205), whose values are those of the
// Rust port rs-opw-kinematics, `irb2600_12_165()` and `irb4600_60_205()`), converted to mm and to
// cellframe's mapping θ = sign·q + offset (opw_kinematics has θ = sign·q − offset), and seeded
// random OPW arms with arbitrary offsets, signs, b ≠ 0 and limits.

#include <cellframe/core/pose.hpp>
#include <cellframe/kinematics/robot.hpp>

#include <Eigen/Core>

#include <array>
#include <cmath>
#include <cstddef>
#include <numbers>
#include <random>
#include <string>
#include <vector>

namespace opw_textbook {

/// The paper's seven lengths (mm) and the joint mapping θ_i = sign_i·q_i + offset_i (radians).
struct Params {
    double a1 = 0, a2 = 0, b = 0, c1 = 0, c2 = 0, c3 = 0, c4 = 0;
    std::array<double, 6> offset_rad{};
    std::array<double, 6> sign{1, 1, 1, 1, 1, 1};
};

/// Eight solutions q (radians, joint values: q_i = sign_i·(θ_i − offset_i)); NaN where a branch does
/// not exist. Order of the paper: (i, ii, iii, iv) × wrist p, then the same with wrist q.
using Solutions = std::array<std::array<double, 6>, 8>;

/// The paper's equations, in the model frame (J1 axis = z): R, p of the flange.
inline void inverse(const Params& P, const Eigen::Matrix3d& R, const Eigen::Vector3d& p, Solutions& out) noexcept {
    // wrist centre C = p − c4·R·ẑ
    const double cx = p.x() - P.c4 * R(0, 2);
    const double cy = p.y() - P.c4 * R(1, 2);
    const double cz = p.z() - P.c4 * R(2, 2);
    const double nx1 = std::sqrt(cx * cx + cy * cy - P.b * P.b) - P.a1;
    const double s1_2 = nx1 * nx1 + (cz - P.c1) * (cz - P.c1);
    const double s2_2 = (nx1 + 2.0 * P.a1) * (nx1 + 2.0 * P.a1) + (cz - P.c1) * (cz - P.c1);
    const double k_2 = P.a2 * P.a2 + P.c3 * P.c3;
    const double s1 = std::sqrt(s1_2), s2 = std::sqrt(s2_2);
    // θ1
    const double t1_i = std::atan2(cy, cx) - std::atan2(P.b, nx1 + P.a1);
    const double t1_ii = std::atan2(cy, cx) + std::atan2(P.b, nx1 + P.a1) - std::numbers::pi;
    // θ2
    const double a_s1 = std::acos((s1_2 + P.c2 * P.c2 - k_2) / (2.0 * s1 * P.c2));
    const double a_s2 = std::acos((s2_2 + P.c2 * P.c2 - k_2) / (2.0 * s2 * P.c2));
    const double d1 = std::atan2(nx1, cz - P.c1), d2 = std::atan2(nx1 + 2.0 * P.a1, cz - P.c1);
    const double t2_i = -a_s1 + d1, t2_ii = a_s1 + d1;
    const double t2_iii = -a_s2 - d2, t2_iv = a_s2 - d2;
    // θ3
    const double k = std::sqrt(k_2);
    const double psi3 = std::atan2(P.a2, P.c3);
    const double e1 = std::acos((s1_2 - P.c2 * P.c2 - k_2) / (2.0 * P.c2 * k));
    const double e2 = std::acos((s2_2 - P.c2 * P.c2 - k_2) / (2.0 * P.c2 * k));
    const double t3_i = e1 - psi3, t3_ii = -e1 - psi3, t3_iii = e2 - psi3, t3_iv = -e2 - psi3;
    const std::array<double, 4> t1{t1_i, t1_i, t1_ii, t1_ii};
    const std::array<double, 4> t2{t2_i, t2_ii, t2_iii, t2_iv};
    const std::array<double, 4> t3{t3_i, t3_ii, t3_iii, t3_iv};
    for (std::size_t i = 0; i < 4; ++i) {
        const double sn1 = std::sin(t1[i]), cs1 = std::cos(t1[i]);
        const double s23 = std::sin(t2[i] + t3[i]), c23 = std::cos(t2[i] + t3[i]);
        const double m = R(0, 2) * s23 * cs1 + R(1, 2) * s23 * sn1 + R(2, 2) * c23;
        const double t4 =
            std::atan2(R(1, 2) * cs1 - R(0, 2) * sn1, R(0, 2) * c23 * cs1 + R(1, 2) * c23 * sn1 - R(2, 2) * s23);
        const double t5 = std::atan2(std::sqrt(1.0 - m * m), m);
        const double t6 = std::atan2(R(0, 1) * s23 * cs1 + R(1, 1) * s23 * sn1 + R(2, 1) * c23,
                                     -R(0, 0) * s23 * cs1 - R(1, 0) * s23 * sn1 - R(2, 0) * c23);
        const std::array<double, 6> th_p{t1[i], t2[i], t3[i], t4, t5, t6};
        const std::array<double, 6> th_q{t1[i], t2[i], t3[i], t4 + std::numbers::pi, -t5, t6 - std::numbers::pi};
        for (std::size_t j = 0; j < 6; ++j) {
            out[i][j] = P.sign[j] * (th_p[j] - P.offset_rad[j]);
            out[i + 4][j] = P.sign[j] * (th_q[j] - P.offset_rad[j]);
        }
    }
}

/// True when every value of a solution is a number (the branch exists).
[[nodiscard]] inline bool valid(const std::array<double, 6>& q) noexcept {
    for (double v : q) {
        if (!std::isfinite(v)) return false;
    }
    return true;
}

/// An arm for the comparison: the cellframe model and the same arm for the textbook solver.
struct Arm {
    std::string id;  ///< short name for benchmark names and test messages
    std::string name;
    cellframe::Robot robot;
    Params params;
};

/// The textbook parameters of a cellframe model with base_T_foot = identity and no J2/J3 coupling.
[[nodiscard]] inline Params params_of(const cellframe::RobotModel& m) {
    Params P{m.geometry.a1, m.geometry.a2, m.geometry.b, m.geometry.c1, m.geometry.c2, m.geometry.c3, m.geometry.c4};
    for (std::size_t i = 0; i < 6; ++i) {
        P.offset_rad[i] = m.mapping.offset_deg[i] * (std::numbers::pi / 180.0);
        P.sign[i] = m.mapping.sign[i];
    }
    return P;
}

/// An opw_kinematics parameter set (metres, radians, its mapping θ = sign·q − offset) as a
/// cellframe model (mm, degrees, θ = sign·q + offset), limits ±180° except J4, J6 ±360°.
[[nodiscard]] inline Arm opw_arm(std::string id, std::string name, std::array<double, 7> a1_a2_b_c1_c2_c3_c4_m,
                                 std::array<double, 6> opw_offsets_rad, std::array<int, 6> signs) {
    cellframe::RobotModel m;
    m.name = name;
    const auto& v = a1_a2_b_c1_c2_c3_c4_m;
    m.geometry = {v[0] * 1000, v[1] * 1000, v[2] * 1000, v[3] * 1000, v[4] * 1000, v[5] * 1000, v[6] * 1000};
    for (std::size_t i = 0; i < 6; ++i) {
        m.mapping.offset_deg[i] = -opw_offsets_rad[i] * (180.0 / std::numbers::pi);
        m.mapping.sign[i] = signs[i];
    }
    m.limits.min_deg = {-180, -180, -180, -360, -180, -360};
    m.limits.max_deg = {180, 180, 180, 360, 180, 360};
    Params P = params_of(m);
    return Arm{std::move(id), std::move(name), cellframe::Robot(m), P};
}

/// The six arms of opw_kinematics (sources in the file comment; the two it marks "UN-TESTED, the
/// offsets are a guess" are taken as given: only the geometry and mapping matter here).
[[nodiscard]] inline std::vector<Arm> opw_project_arms() {
    constexpr double h = std::numbers::pi / 2.0;
    std::vector<Arm> arms;
    arms.push_back(opw_arm("irb2400", "ABB IRB2400-10", {0.100, -0.135, 0.0, 0.615, 0.705, 0.755, 0.085},
                           {0, 0, -h, 0, 0, 0}, {1, 1, 1, 1, 1, 1}));
    arms.push_back(opw_arm("irb2600", "ABB IRB2600-12/1.65", {0.150, -0.115, 0.0, 0.445, 0.700, 0.795, 0.085},
                           {0, 0, -h, 0, 0, 0}, {1, 1, 1, 1, 1, 1}));
    arms.push_back(opw_arm("irb4600", "ABB IRB4600-60/2.05", {0.175, -0.175, 0.0, 0.495, 0.900, 0.960, 0.135},
                           {0, 0, -h, 0, 0, 0}, {1, 1, 1, 1, 1, 1}));
    arms.push_back(opw_arm("kr6r700", "KUKA KR6 R700 sixx", {0.025, -0.035, 0.0, 0.400, 0.315, 0.365, 0.080},
                           {0, -h, 0, 0, 0, 0}, {-1, 1, 1, -1, 1, -1}));
    arms.push_back(opw_arm("r2000ib", "FANUC R2000iB/200R", {0.720, -0.225, 0.0, 0.600, 1.075, 1.280, 0.235},
                           {0, 0, -h, 0, 0, 0}, {1, 1, 1, 1, 1, 1}));
    arms.push_back(opw_arm("tx40", "Staubli TX40", {0.0, 0.0, 0.035, 0.320, 0.225, 0.225, 0.065}, {0, 0, -h, 0, 0, 0},
                           {1, 1, 1, 1, 1, 1}));
    return arms;
}

/// Seeded random OPW arms: lengths of industrial arms (mm), b ≠ 0 on every other arm, an arbitrary
/// offset on every joint, random signs, no J2/J3 coupling, limit windows of random centre and width.
[[nodiscard]] inline std::vector<Arm> random_arms(std::size_t n, unsigned long long seed) {
    std::mt19937_64 rng(seed);
    auto U = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
    std::vector<Arm> arms;
    for (std::size_t a = 0; a < n; ++a) {
        cellframe::RobotModel m;
        m.name = "random OPW arm " + std::to_string(a + 1);
        m.geometry = {U(0, 400),    U(-300, 300), a % 2 == 1 ? U(-200, 200) : 0.0, U(200, 900), U(300, 1200),
                      U(300, 1300), U(50, 300)};
        for (std::size_t i = 0; i < 6; ++i) {
            m.mapping.offset_deg[i] = U(-180, 180);
            m.mapping.sign[i] = U(0, 1) < 0.5 ? -1 : 1;
            const double centre = U(-90, 90), half = U(120, 200);
            m.limits.min_deg[i] = centre - half;
            m.limits.max_deg[i] = centre + half;
        }
        Params P = params_of(m);
        arms.push_back(Arm{"random" + std::to_string(a + 1), m.name, cellframe::Robot(m), P});
    }
    return arms;
}

/// The twelve arms of the comparison: opw_kinematics' six, then six random ones (seed 20261215).
[[nodiscard]] inline std::vector<Arm> comparison_arms() {
    std::vector<Arm> arms = opw_project_arms();
    for (auto& a : random_arms(6, 20261215)) arms.push_back(std::move(a));
    return arms;
}

/// Seeded joint sets uniform in ±180° on every joint (degrees).
[[nodiscard]] inline std::vector<cellframe::Joints> random_joints(std::size_t n, unsigned long long seed) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(-180.0, 180.0);
    std::vector<cellframe::Joints> out(n);
    for (auto& q : out) {
        for (auto& v : q) v = u(rng);
    }
    return out;
}

}  // namespace opw_textbook
