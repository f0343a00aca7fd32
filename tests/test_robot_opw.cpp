// Robot::inverse against an independent solver, and FK → IK → FK on arms other than the presets:
// the textbook OPW solution (tests/benchmarks/opw_textbook.hpp, the paper's equations, also the
// baseline of bench_kinematics_kdl) on the parameter sets of the opw_kinematics project and on
// seeded random OPW arms with arbitrary joint offsets, signs, b ≠ 0, J2/J3 coupling and limits.

#include <cellframe/kinematics/robot.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "benchmarks/opw_textbook.hpp"
#include "cellframe_test.hpp"
#include "kinematics_test.hpp"

namespace cf = cellframe;
using cf::Joints;
using cf::testing::max_joint_diff_mod360;

namespace {

// Joint sets per arm of the FK → IK → FK property test: 100,000, as for the presets
// (test_robot.cpp); under AddressSanitizer (the CI's sanitizer build, ~10× slower) 10,000.
#if defined(__SANITIZE_ADDRESS__)
constexpr int property_cases = 10000;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr int property_cases = 10000;
#else
constexpr int property_cases = 100000;
#endif
#else
constexpr int property_cases = 100000;
#endif

Joints to_degrees(const std::array<double, 6>& q_rad) {
    Joints q{};
    for (std::size_t j = 0; j < 6; ++j) q[j] = q_rad[j] * (180.0 / std::numbers::pi);
    return q;
}

// The arms of the property test: the comparison arms (opw_kinematics' six and six random ones)
// and four random arms of other kinds: J2/J3 coupled as FANUC, a base_T_foot that is not the
// identity, and turn joints other than J1, J4, J6.
std::vector<cf::Robot> property_arms() {
    std::vector<cf::Robot> robots;
    for (const auto& a : opw_textbook::comparison_arms()) robots.push_back(a.robot);
    std::mt19937_64 rng(cf::testing::default_seed + 17);
    auto U = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
    for (const auto& a : opw_textbook::random_arms(4, 99)) {
        cf::RobotModel m = a.robot.model();
        m.name += " (coupled, moved foot)";
        m.mapping.j2_j3_coupled = true;
        m.base_T_foot =
            cf::Pose::from_xyzwpr({U(-500, 500), U(-500, 500), U(-900, 0), U(-180, 180), U(-90, 90), U(-180, 180)});
        if (robots.size() % 2 == 1) m.config_convention.turn_joints = {3, 4, 5};
        robots.emplace_back(m);
    }
    return robots;
}

}  // namespace

// Both solvers find the same solutions (as joint values modulo 360°) for the same poses: every
// textbook solution that exists (no NaN) is one of cellframe's and no cellframe solution is
// missing from the textbook's, on opw_kinematics' six arms and six random arms, 4,000 poses each.
TEST(OpwTextbook, SameSolutionSetsAsTheTextbookSolverOnEveryArm) {
    std::size_t total = 0;
    for (const auto& arm : opw_textbook::comparison_arms()) {
        const auto joints = opw_textbook::random_joints(4000, 20261215 + total);
        double worst_match_deg = 0.0, worst_textbook_mm = 0.0;
        for (std::size_t i = 0; i < joints.size(); ++i) {
            const cf::Pose T = arm.robot.forward(joints[i]);
            opw_textbook::Solutions tb{};
            opw_textbook::inverse(arm.params, T.rotation(), T.translation(), tb);
            const cf::IkSolutions cs = arm.robot.inverse(T);
            std::size_t valid = 0;
            std::vector<bool> used(cs.size(), false);
            for (const auto& s : tb) {
                if (!opw_textbook::valid(s)) continue;
                ++valid;
                const Joints q = to_degrees(s);
                // the textbook solution is one (acos near ±1 keeps only half the digits: 1e-6)
                worst_textbook_mm = std::max(worst_textbook_mm, cf::translation_distance_mm(arm.robot.forward(q), T));
                double best = 1e300;
                std::size_t best_k = cs.size();
                for (std::size_t k = 0; k < cs.size(); ++k) {
                    const double d = max_joint_diff_mod360(cs[k].joints_deg, q);
                    if (!used[k] && d < best) {
                        best = d;
                        best_k = k;
                    }
                }
                ASSERT_LT(best, 1e-5) << arm.name << " case " << i << ": a textbook solution cellframe does not have";
                used[best_k] = true;
                worst_match_deg = std::max(worst_match_deg, best);
            }
            ASSERT_EQ(cs.size(), valid) << arm.name << " case " << i;
            total += valid;
        }
        EXPECT_LT(worst_textbook_mm, 1e-6) << arm.name;
        EXPECT_LT(worst_match_deg, 1e-5) << arm.name;
    }
    EXPECT_GT(total, 12u * 4000u * 4u);  // most poses have 8 solutions, none fewer than 4
}

// FK → IK → FK over 100,000 seeded joint sets per arm (10,000 under AddressSanitizer), every
// solution within 1e-9 mm and 1e-9°, its CONFIG that of config_of() and its limit flag that of
// within_limits(), and the original joints among the solutions (away from the singularities).
TEST(OpwTextbook, ForwardInverseForwardOnRandomArmsWithArbitraryMappings) {
    for (const cf::Robot& robot : property_arms()) {
        std::mt19937_64 rng(cf::testing::default_seed);
        std::uniform_real_distribution<double> u(-180.0, 180.0);
        double worst_mm = 0.0, worst_deg = 0.0;
        int found = 0, checked = 0;
        for (int i = 0; i < property_cases; ++i) {
            Joints q{};
            for (auto& v : q) v = u(rng);
            const cf::Pose T = robot.forward(q);
            const cf::IkSolutions sols = robot.inverse(T);
            ASSERT_TRUE(sols.size() == 4 || sols.size() == 8) << robot.name() << " case " << i << ": " << sols.size();
            bool original = false;
            for (const auto& s : sols) {
                const cf::Pose Ts = robot.forward(s.joints_deg);
                worst_mm = std::max(worst_mm, cf::translation_distance_mm(Ts, T));
                worst_deg = std::max(worst_deg, cf::rotation_distance_deg(Ts, T));
                ASSERT_EQ(s.config, robot.config_of(s.joints_deg)) << robot.name() << " case " << i;
                ASSERT_EQ(s.within_limits, robot.within_limits(s.joints_deg)) << robot.name() << " case " << i;
                original = original || max_joint_diff_mod360(s.joints_deg, q) < 1e-6;
            }
            // where the joints are ill-conditioned (within 1e-3° of the wrist or elbow singularity,
            // 1e-3 mm of the shoulder's) the pose is reproduced (above) but another joint set may
            // be closer to the rounded pose than the original: e.g. the Stäubli TX40 (a1 = 0,
            // c2 = c3) folded to 5e-5° with its wrist centre 2e-4 mm from the b-cylinder
            const cf::SingularityDistances d = robot.singularity_distances(q);
            if (d.wrist_deg > 1e-3 && d.elbow_deg > 1e-3 && d.shoulder_mm > 1e-3) {
                ++checked;
                found += original ? 1 : 0;
            }
        }
        EXPECT_LE(worst_mm, 1e-9) << robot.name();
        EXPECT_LE(worst_deg, 1e-9) << robot.name();
        EXPECT_EQ(found, checked) << robot.name();
    }
}
