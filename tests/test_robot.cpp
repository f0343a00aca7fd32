// The OPW robot model (kinematics/robot.hpp): forward and inverse kinematics, CONFIG,
// singularities, limits and model checks. Property tests run FK → IK → FK over seeded random joints
// of every preset and of unusual models.

#include <cellframe/kinematics/dh_chain.hpp>
#include <cellframe/kinematics/robot.hpp>
#include <cellframe/kinematics/robots.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "cellframe_test.hpp"
#include "kinematics_test.hpp"

namespace cf = cellframe;
using cf::ErrorCode;
using cf::Joints;
using cf::testing::max_joint_diff_mod360;
using cf::testing::random_joints;
using cf::testing::same_letters;

namespace {

// Centre of the 360° window IK returns joint j in: 0 for the CONFIG turn joints, else the middle of
// its limit range (the definition, written independently of the implementation's pre-computed one).
double ik_window_centre(const cf::RobotModel& m, std::size_t j) {
    const auto& turns = m.config_convention.turn_joints;
    const bool turn = std::find(turns.begin(), turns.end(), static_cast<int>(j)) != turns.end();
    return turn ? 0.0 : 0.5 * (m.limits.min_deg[j] + m.limits.max_deg[j]);
}

using cf::testing::Preset;
class KinematicsPreset : public ::testing::TestWithParam<Preset> {};

}  // namespace

// ---- forward kinematics ------------------------------------------------------------------------

TEST(Kinematics, WristCentreIsC4BehindTheFlange) {
    const cf::Robot robot = cf::robots::fanuc_lrmate_200id();
    std::mt19937_64 rng(cf::testing::default_seed);
    for (int i = 0; i < 100; ++i) {
        const Joints q = random_joints(robot, rng);
        const cf::Pose T = robot.forward(q);
        EXPECT_VEC_NEAR(robot.wrist_center(q), T.translation() - 80.0 * T.rotation().col(2), 1e-9);
    }
}

// ---- FK → IK → FK ------------------------------------------------------------------------------

TEST_P(KinematicsPreset, ForwardInverseForwardOver100000RandomJointSets) {
    const cf::Robot robot = GetParam().make();
    std::mt19937_64 rng(cf::testing::default_seed);
    constexpr int n = 100000;
    double worst_mm = 0.0, worst_deg = 0.0;
    int found_original = 0, checked_original = 0;
    for (int i = 0; i < n; ++i) {
        const Joints q = random_joints(robot, rng);
        const cf::Pose T = robot.forward(q);
        const cf::IkSolutions sols = robot.inverse(T);
        ASSERT_TRUE(sols.size() == 4 || sols.size() == 8) << "case " << i << ": " << sols.size() << " solutions";
        for (const auto& s : sols) {
            const cf::Pose Ts = robot.forward(s.joints_deg);
            worst_mm = std::max(worst_mm, cf::translation_distance_mm(Ts, T));
            worst_deg = std::max(worst_deg, cf::rotation_distance_deg(Ts, T));
            EXPECT_EQ(s.within_limits, robot.within_limits(s.joints_deg));
            // IK's in-place CONFIG is config_of() of its joints (turns 0: turn joints wrapped
            // into (−180, 180], the others into their limit range's centre ± 180), everywhere
            ASSERT_EQ(s.config, robot.config_of(s.joints_deg)) << "case " << i;
            for (std::size_t j = 0; j < 6; ++j) {
                const double centre = ik_window_centre(robot.model(), j);
                ASSERT_GT(s.joints_deg[j], centre - 180.0) << "case " << i << " J" << j + 1;
                ASSERT_LE(s.joints_deg[j], centre + 180.0) << "case " << i << " J" << j + 1;
            }
        }
        // the original joints are among the solutions (mod 360), with the same CONFIG letters;
        // skipped within 1e-3 deg of a wrist singularity, where J4/J6 are not unique
        if (robot.singularity_distances(q).wrist_deg > 1e-3) {
            ++checked_original;
            const cf::Config c = robot.config_of(q);
            for (const auto& s : sols) {
                if (max_joint_diff_mod360(s.joints_deg, q) < 1e-6) {
                    EXPECT_TRUE(same_letters(s.config, c)) << "case " << i;
                    ++found_original;
                    break;
                }
            }
        }
    }
    EXPECT_LE(worst_mm, 1e-9);
    EXPECT_LE(worst_deg, 1e-9);
    EXPECT_EQ(found_original, checked_original);
}

TEST_P(KinematicsPreset, EverySolutionHasADistinctConfig) {
    const cf::Robot robot = GetParam().make();
    std::mt19937_64 rng(cf::testing::default_seed + 1);
    for (int i = 0; i < 2000; ++i) {
        const Joints q = random_joints(robot, rng);
        const auto d = robot.singularity_distances(q);
        if (d.wrist_deg < 0.01 || d.elbow_deg < 0.01 || d.shoulder_mm < 0.01) continue;
        const cf::IkSolutions sols = robot.inverse(robot.forward(q));
        for (std::size_t a = 0; a < sols.size(); ++a) {
            for (std::size_t b = a + 1; b < sols.size(); ++b) {
                EXPECT_FALSE(same_letters(sols[a].config, sols[b].config)) << "case " << i;
            }
        }
    }
}

// ---- CONFIG ----------------------------------------------------------------------------------------

TEST_P(KinematicsPreset, ConfigRoundTripSolvesBackToTheSameJoints) {
    const cf::Robot robot = GetParam().make();
    std::mt19937_64 rng(cf::testing::default_seed + 3);
    const auto& tj = robot.model().config_convention.turn_joints;
    for (int i = 0; i < 20000; ++i) {
        const Joints q = random_joints(robot, rng);
        const auto d = robot.singularity_distances(q);
        if (d.wrist_deg < 1e-3 || d.elbow_deg < 1e-6 || d.shoulder_mm < 1e-6) continue;
        const cf::Config c = robot.config_of(q);
        const Joints back = robot.solve(robot.forward(q), c);
        // turn joints come back exactly (their turn is in the CONFIG); the others mod 360
        for (int j : tj)
            EXPECT_NEAR(back[static_cast<std::size_t>(j)], q[static_cast<std::size_t>(j)], 1e-6) << "case " << i;
        EXPECT_LT(max_joint_diff_mod360(back, q), 1e-6) << "case " << i;
        EXPECT_EQ(robot.config_of(back), c) << "case " << i;
        // and the CONFIG survives its text form
        EXPECT_EQ(cf::Config::parse(c.to_string()), c);
    }
}

TEST(Config, TableCases) {
    const cf::Robot lr = cf::robots::fanuc_lrmate_200id();
    EXPECT_EQ(lr.config_of({0, 0, 0, 0, -90, 0}).wrist, cf::Wrist::NoFlip);  // J5 < 0: N
    EXPECT_EQ(lr.config_of({0, 0, 0, 0, 30, 0}).wrist, cf::Wrist::Flip);     // J5 > 0: F
    EXPECT_EQ(lr.config_of({0, 0, 0, 0, 0, 0}).wrist, cf::Wrist::NoFlip);    // boundary: N
    // turn numbers are J1, J4, J6
    EXPECT_EQ(lr.config_of({0, 0, 0, 185, -30, 0}).turns, (std::array<int, 3>{0, 1, 0}));
    EXPECT_EQ(lr.config_of({0, 0, 0, 0, -30, -200}).turns, (std::array<int, 3>{0, 0, -1}));
    EXPECT_EQ(lr.config_of({0, 0, 0, 0, -30, 180}).turns, (std::array<int, 3>{0, 0, 0}));  // (−180, 180] is turn 0
    EXPECT_EQ(lr.config_of({0, 0, 0, 0, -30, -180}).turns, (std::array<int, 3>{0, 0, -1}));
    // joint values up to the plausibility limit (tol::max_angle_deg = 1e6°) give their turn; beyond
    // it they are refused (no turn number overflows)
    EXPECT_EQ(lr.config_of({1e6, 0, 0, 0, -30, 0}).turns[0], 2778);
    EXPECT_EQ(lr.config_of({-1e6, 0, 0, 0, -30, 0}).turns[0], -2778);
    EXPECT_CELLFRAME_ERROR((void)lr.config_of({1e12, 0, 0, 0, -30, 0}), ErrorCode::OutOfRange,
                           {"config_of: J1 is 1e+12 deg", "±1e+06 deg", "tol::max_angle_deg"});
    const cf::Robot big = cf::robots::fanuc_r2000ic_165f();
    // a target behind the base reached past J1 = ±180: first turn number nonzero
    EXPECT_EQ(big.config_of({-183, 0, 0, 0, -30, 0}).turns, (std::array<int, 3>{-1, 0, 0}));
    // elbow down: upper arm leaning far forward, forearm bent back up toward the wrist
    const cf::IkSolutions s = lr.inverse(lr.forward({0, 20, -10, 0, -60, 0}));
    int downs = 0, backs = 0;
    for (const auto& x : s) {
        downs += x.config.elbow == cf::Elbow::Down;
        backs += x.config.arm == cf::Arm::Back;
    }
    EXPECT_EQ(downs, static_cast<int>(s.size()) / 2);
    EXPECT_EQ(backs, static_cast<int>(s.size()) - 4);
    // the physical meaning of U: the elbow (J3 axis) above the line J2 → wrist centre
    for (const auto& x : s) {
        const auto th = lr.model_angles_rad(x.joints_deg);
        const Eigen::Vector3d shoulder(50 * std::cos(th[0]), 50 * std::sin(th[0]), 0);
        const Eigen::Vector3d elbow =
            shoulder + 330 * Eigen::Vector3d(std::cos(th[0]) * std::sin(th[1]), std::sin(th[0]) * std::sin(th[1]),
                                             std::cos(th[1]));
        const Eigen::Vector3d wc = lr.wrist_center(x.joints_deg);
        const double t = (elbow - shoulder).head<2>().norm() / (wc - shoulder).head<2>().norm();
        const double line_z = shoulder.z() + t * (wc.z() - shoulder.z());
        const bool same_side = (elbow - shoulder).head<2>().dot((wc - shoulder).head<2>()) > 0;
        if (!same_side) continue;  // elbow behind the shoulder as seen toward the wrist: no "above"
        EXPECT_EQ(x.config.elbow == cf::Elbow::Up, elbow.z() > line_z) << x.config;
    }
}

TEST(Config, SolveChoosesTheTurnsAndChecksLimits) {
    const cf::Robot lr = cf::robots::fanuc_lrmate_200id();
    const Joints q{10, 20, -30, 40, -50, 60};
    const cf::Pose T = lr.forward(q);
    const Joints a = lr.solve(T, cf::Config::parse("N U T, 0, 0, 0"));
    EXPECT_LT(max_joint_diff_mod360(a, q), 1e-9);
    const Joints b = lr.solve(T, cf::Config::parse("N U T, 0, 0, -1"));
    EXPECT_NEAR(b[5], 60 - 360, 1e-9);
    EXPECT_POSE_NEAR(lr.forward(b), T, 1e-9, 1e-9);
    EXPECT_CELLFRAME_ERROR((void)lr.solve(T, cf::Config::parse("N U T, 0, 1, 0")), ErrorCode::JointLimit,
                           {"N U T, 0, 1, 0", "J4 = 400.000", "190.000"});
    EXPECT_CELLFRAME_ERROR((void)lr.solve(T, cf::Config::parse("N U T, 1, 0, 0")), ErrorCode::JointLimit,
                           {"J1 = 370.000", "upper limit 170.000"});
    EXPECT_CELLFRAME_ERROR((void)lr.solve(cf::Pose::from_xyzwpr({2000, 0, 0, 180, 0, 0}), cf::Config{}),
                           ErrorCode::Unreachable, {"unreachable", "reaches at most", "closer"});
}

TEST(Config, UnreachableInTheRequestedConfigListsTheOthers) {
    // a point far out in front is reachable in front only: asking for B fails and says what works
    const cf::Robot lr = cf::robots::fanuc_lrmate_200id();
    const cf::Pose T = lr.forward({0, 60, -20, 0, -40, 0});
    ASSERT_EQ(lr.inverse(T).size(), 4u);
    EXPECT_CELLFRAME_ERROR((void)lr.solve(T, cf::Config::parse("N U B, 0, 0, 0")), ErrorCode::Unreachable,
                           {"not reachable with CONFIG 'N U B, 0, 0, 0'", "N U T, 0, 0, 0"});
}

TEST(Kinematics, SolveNearestFollowsTheSeedAcrossTurns) {
    const cf::Robot lr = cf::robots::fanuc_lrmate_200id();
    std::mt19937_64 rng(cf::testing::default_seed + 4);
    for (int i = 0; i < 5000; ++i) {
        const Joints q = random_joints(lr, rng);
        if (lr.singularity_distances(q).wrist_deg < 1e-3) continue;
        const cf::IkSolution s = lr.solve_nearest(lr.forward(q), q);
        for (std::size_t j = 0; j < 6; ++j) EXPECT_NEAR(s.joints_deg[j], q[j], 1e-6) << "case " << i;
        EXPECT_TRUE(s.within_limits);
        EXPECT_EQ(s.config, lr.config_of(q));
    }
    // a far-out seed on J6 picks the turn of J6 nearest to it
    const Joints q{0, 10, -10, 0, -45, 100};
    const cf::IkSolution s = lr.solve_nearest(lr.forward(q), {0, 10, -10, 0, -45, 100 - 355});
    EXPECT_NEAR(s.joints_deg[5], 100 - 360, 1e-9);
    EXPECT_EQ(s.config.turns[2], -1);
    // ... and one that the limits allow: 100 + 360 is beyond +360, so 100 it is
    const cf::IkSolution s2 = lr.solve_nearest(lr.forward(q), {0, 10, -10, 0, -45, 100 + 300});
    EXPECT_NEAR(s2.joints_deg[5], 100, 1e-9);
}

TEST(Kinematics, J3WiderThan360DegreesHasATwinThatOnlyTheSeedResolves) {
    // the LR Mate's J3 spans -140.43..280 deg and CONFIG has no J3 turn: J3 = 250 and -110 are the
    // same pose with the same CONFIG (docs/kinematics.md, section 4)
    const cf::Robot lr = cf::robots::fanuc_lrmate_200id();
    const Joints q{10, 20, 250, 30, -40, 50};
    Joints twin = q;
    twin[2] = 250 - 360;
    ASSERT_TRUE(lr.within_limits(q));
    ASSERT_TRUE(lr.within_limits(twin));
    const cf::Pose T = lr.forward(q);
    EXPECT_LT((lr.forward(twin).matrix() - T.matrix()).cwiseAbs().maxCoeff(), 1e-9);
    EXPECT_EQ(lr.config_of(q), lr.config_of(twin));
    // solve: the twin inside the window centred on the range (-110.2..249.8)
    const Joints s = lr.solve(T, lr.config_of(q));
    EXPECT_NEAR(s[2], -110, 1e-9);
    // solve_nearest keeps the seed's J3, either way
    EXPECT_NEAR(lr.solve_nearest(T, q).joints_deg[2], 250, 1e-9);
    EXPECT_NEAR(lr.solve_nearest(T, twin).joints_deg[2], -110, 1e-9);
}

TEST(Kinematics, SolveNearestErrorPaths) {
    const cf::Robot lr = cf::robots::fanuc_lrmate_200id();
    EXPECT_CELLFRAME_ERROR((void)lr.solve_nearest(cf::Pose::from_xyzwpr({0, 0, 1500, 0, 0, 0}), Joints{}),
                           ErrorCode::Unreachable, {"unreachable", "reaches at most"});
    // directly behind the base, only J1 = ±180 reaches with the arm in front: beyond ±170
    const cf::Pose behind = cf::Pose::from_xyzwpr({-500, 0, 100, 180, 0, 0});
    bool all_out = true;
    for (const auto& s : lr.inverse(behind)) {
        if (s.config.arm == cf::Arm::Front) all_out = all_out && !s.within_limits;
    }
    EXPECT_TRUE(all_out);
    // restrict J1 to ±90: nothing can reach behind
    cf::RobotModel m = lr.model();
    m.limits.min_deg[0] = -90;
    m.limits.max_deg[0] = 90;
    m.limits.min_deg[1] = -10;  // and no leaning back
    const cf::Robot narrow(m);
    EXPECT_CELLFRAME_ERROR((void)narrow.solve_nearest(behind, Joints{}), ErrorCode::JointLimit,
                           {"every inverse-kinematics solution", "exceeds a joint limit"});
    const Joints nan_seed{0, 0, 0, std::nan(""), 0, 0};
    EXPECT_CELLFRAME_ERROR((void)lr.solve_nearest(behind, nan_seed), ErrorCode::NonFinite, {"seed", "J4"});
}

TEST(Kinematics, InsideTheFoldedArmIsUnreachable) {
    // an arm with a short forearm cannot fold its wrist centre closer than |c2 − c3| = 400 mm to J2;
    // with the wrist centre on J2 the back branch (300 mm away) is inside that circle as well
    cf::RobotModel m = cf::robots::fanuc_m10ia().model();
    m.geometry.a2 = 0;
    m.geometry.c3 = 200;
    const cf::Robot m10(m);
    const cf::Pose T = cf::Pose::from_translation({150 + 100, 0, 800 - 800 + 0.0}) *
                       cf::Pose::from_xyzwpr({0, 0, 0, 0, 90, 0});  // flange z along +X, wrist centre on J2
    EXPECT_TRUE(m10.inverse(T).empty());
    EXPECT_CELLFRAME_ERROR((void)m10.solve(T, cf::Config{}), ErrorCode::Unreachable, {"cannot fold closer than"});
}

TEST(Kinematics, LateralOffsetBCylinderIsUnreachable) {
    cf::RobotModel m = cf::robots::fanuc_lrmate_200id().model();
    m.geometry.b = 40.0;
    const cf::Robot r(m);
    // wrist centre on the J1 axis: no J1 angle puts an arm offset sideways by 40 mm there
    const cf::Pose T = cf::Pose::from_translation({0, 0, 400}) * cf::Pose::from_xyzwpr({0, 0, 0, 0, 0, 0}) *
                       cf::Pose::from_translation({0, 0, 80});
    EXPECT_TRUE(r.inverse(T).empty());
    EXPECT_CELLFRAME_ERROR((void)r.solve(T, cf::Config{}), ErrorCode::Unreachable, {"inside the offset b"});
    // and with b ≠ 0 the round trip still holds
    std::mt19937_64 rng(cf::testing::default_seed + 5);
    for (int i = 0; i < 2000; ++i) {
        const Joints q = random_joints(r, rng);
        const cf::Pose Tq = r.forward(q);
        const auto sols = r.inverse(Tq);
        ASSERT_FALSE(sols.empty());
        for (const auto& s : sols) ASSERT_POSE_NEAR(r.forward(s.joints_deg), Tq, 1e-9, 1e-9);
        ASSERT_POSE_NEAR(cf::forward(cf::dh_chain_of(r), q), Tq, 1e-9, 1e-9);
    }
}

// ---- singularities -----------------------------------------------------------------------------------

TEST(Singularity, WristExactlyAndNearlySingularStillRoundTrips) {
    const cf::Robot lr = cf::robots::fanuc_lrmate_200id();
    for (double j5 : {0.0, 1e-12, -1e-10, 1e-8, 1e-6, -1e-3}) {
        const Joints q{15, 10, -20, 35, j5, -50};
        const cf::Pose T = lr.forward(q);
        const auto sols = lr.inverse(T);
        ASSERT_EQ(sols.size(), 8u);
        for (const auto& s : sols) EXPECT_POSE_NEAR(lr.forward(s.joints_deg), T, 1e-9, 1e-9) << "J5 " << j5;
        EXPECT_NEAR(lr.singularity_distances(q).wrist_deg, std::abs(j5), 1e-12);
        // solve_nearest keeps J4 of the seed when the wrist is exactly singular
        const cf::IkSolution n = lr.solve_nearest(T, q);
        EXPECT_POSE_NEAR(lr.forward(n.joints_deg), T, 1e-9, 1e-9);
        if (j5 == 0.0) {
            EXPECT_NEAR(n.joints_deg[3], 35.0, 1e-9);
        }
    }
    EXPECT_CELLFRAME_ERROR(lr.check_singularity({0, 0, 0, 0, 0.5, 0}), ErrorCode::Singular,
                           {"wrist singularity", "J5 is 0.500 deg", "threshold 1"});
    EXPECT_NO_THROW(lr.check_singularity({0, 0, 0, 0, 1.5, 0}));
    // thresholds that would switch the check off silently are refused
    cf::SingularityThresholds bad;
    bad.wrist_deg = std::nan("");
    EXPECT_CELLFRAME_ERROR(lr.check_singularity({0, 0, 0, 0, 0.5, 0}, bad), ErrorCode::NonFinite,
                           {"threshold wrist_deg", "NaN"});
    bad = {};
    bad.shoulder_mm = -1.0;
    EXPECT_CELLFRAME_ERROR(lr.check_singularity({0, 0, 0, 0, 0.5, 0}, bad), ErrorCode::InvalidArgument,
                           {"threshold shoulder_mm is -1", ">= 0"});
}

TEST(Singularity, InverseWithASeedTakesJ4FromTheSeedAtTheWrist) {
    const cf::Robot lr = cf::robots::fanuc_lrmate_200id();
    // exactly singular (J5 = 0): without a seed J4 = 0, with one J4 is the seed's and J6 takes the rest
    const Joints q{15, 10, -20, 35, 0, -50};
    const cf::Pose T = lr.forward(q);
    const cf::IkSolutions plain = lr.inverse(T);
    const cf::IkSolutions seeded = lr.inverse(T, Joints{0, 0, 0, -70, 0, 0});
    ASSERT_EQ(plain.size(), seeded.size());
    int singular = 0;
    for (std::size_t i = 0; i < seeded.size(); ++i) {
        EXPECT_POSE_NEAR(lr.forward(seeded[i].joints_deg), T, 1e-9, 1e-9);
        EXPECT_TRUE(same_letters(seeded[i].config, plain[i].config)) << i;
        // the solutions with the original shoulder and elbow are singular: there J4 differs from the
        // plain solution's by the seed's −70 (mod 360, for both wrist flips); the others are regular
        const double j4_plain = plain[i].joints_deg[3], j4_seeded = seeded[i].joints_deg[3];
        if (lr.singularity_distances(plain[i].joints_deg).wrist_deg < 1e-9) {
            ++singular;
            EXPECT_NEAR(cf::testing::angle_diff_deg(j4_seeded - j4_plain, -70.0), 0.0, 1e-9) << i;
        } else {
            EXPECT_EQ(j4_seeded, j4_plain) << i;
        }
    }
    EXPECT_EQ(singular, 2);
    // away from the singularity the seed changes nothing
    const Joints q2{15, 10, -20, 35, -40, -50};
    const cf::IkSolutions a = lr.inverse(lr.forward(q2)), b = lr.inverse(lr.forward(q2), Joints{1, 2, 3, 4, 5, 6});
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
        EXPECT_EQ(a[i].joints_deg, b[i].joints_deg) << i;
        EXPECT_EQ(a[i].config, b[i].config) << i;
    }
    const Joints nan_seed{0, 0, 0, std::nan(""), 0, 0};
    EXPECT_CELLFRAME_ERROR((void)lr.inverse(T, nan_seed), ErrorCode::NonFinite, {"seed", "J4"});
}

TEST(Singularity, ShoulderWristCentreOnTheJ1Axis) {
    const cf::Robot lr = cf::robots::fanuc_lrmate_200id();
    // wrist centre on J1 at height 450, tool pointing along +X
    const cf::Pose T = cf::Pose::from_translation({80, 0, 450}) * cf::Pose::from_xyzwpr({0, 0, 0, 0, 90, 0});
    EXPECT_VEC_NEAR(T.translation() - 80 * T.rotation().col(2), Eigen::Vector3d(0, 0, 450), 1e-12);
    const auto sols = lr.inverse(T);
    ASSERT_FALSE(sols.empty());
    for (const auto& s : sols) {
        EXPECT_POSE_NEAR(lr.forward(s.joints_deg), T, 1e-9, 1e-9);
        EXPECT_NEAR(lr.singularity_distances(s.joints_deg).shoulder_mm, 0.0, 1e-9);
    }
    EXPECT_CELLFRAME_ERROR(lr.check_singularity(sols[0].joints_deg), ErrorCode::Singular,
                           {"shoulder singularity", "from the J1 axis"});
    // 1e-6 mm off the axis: still a clean round trip
    const cf::Pose T2 = cf::Pose::from_translation({1e-6, 0, 0}) * T;
    for (const auto& s : lr.inverse(T2)) EXPECT_POSE_NEAR(lr.forward(s.joints_deg), T2, 1e-9, 1e-9);
}

TEST(Singularity, ElbowStretched) {
    const cf::Robot lr = cf::robots::fanuc_lrmate_200id();
    const double psi3 = cf::rad_to_deg(std::atan2(-35.0, 335.0));
    const Joints q{0, 10, 90 + psi3 - 10, 0, -40, 0};  // ε = 90 − J2 − J3 + ψ3 = 0: arm straight
    EXPECT_NEAR(lr.singularity_distances(q).elbow_deg, 0.0, 1e-9);
    const cf::Pose T = lr.forward(q);
    const auto sols = lr.inverse(T);
    ASSERT_FALSE(sols.empty());
    for (const auto& s : sols) EXPECT_POSE_NEAR(lr.forward(s.joints_deg), T, 1e-9, 1e-9);
    EXPECT_CELLFRAME_ERROR(lr.check_singularity(q), ErrorCode::Singular, {"elbow singularity", "stretched"});
    // the flange is at full reach: 1 mm further is unreachable, and says so
    const cf::Pose beyond =
        cf::Pose::from_translation(1.0 * (lr.wrist_center(q) - Eigen::Vector3d(50, 0, 0)).normalized()) * T;
    EXPECT_TRUE(lr.inverse(beyond).empty());
    EXPECT_CELLFRAME_ERROR((void)lr.solve(beyond, cf::Config{}), ErrorCode::Unreachable, {"move the target 1.000 mm"});
}

// ---- CONFIG exactly at the singularities: IK's letters are config_of's (one rule) ------------------

namespace {

// Every IK solution of T carries config_of() of its joints, and solve(T, its CONFIG) returns joints
// that reproduce T and whose config_of() is that CONFIG.
void expect_config_agrees(const cf::Robot& robot, const cf::Pose& T, const std::string& what) {
    const cf::IkSolutions sols = robot.inverse(T);
    ASSERT_FALSE(sols.empty()) << what;
    for (const auto& s : sols) {
        EXPECT_POSE_NEAR(robot.forward(s.joints_deg), T, 1e-9, 1e-9) << what;
        EXPECT_EQ(s.config, robot.config_of(s.joints_deg)) << what << ": IK says " << s.config;
        Joints q{};
        try {
            q = robot.solve(T, s.config);
        } catch (const cf::Error& e) {
            EXPECT_EQ(e.code(), ErrorCode::JointLimit) << what << ": " << e.what();
            continue;  // this CONFIG's solution lies beyond a joint limit
        }
        EXPECT_EQ(robot.config_of(q), s.config) << what;
        EXPECT_POSE_NEAR(robot.forward(q), T, 1e-9, 1e-9) << what;
    }
}

// base_T_flange with the wrist centre at base_p_wrist and the tool rotated by R.
cf::Pose flange_for_wrist(const cf::Robot& robot, const Eigen::Vector3d& base_p_wrist, const Eigen::Matrix3d& R) {
    return cf::Pose::from_rotation_translation(R, base_p_wrist + robot.model().geometry.c4 * R.col(2));
}

}  // namespace

TEST(Singularity, ConfigOnTheJ1AxisIsTheSameInInverseConfigOfAndSolve) {
    // issue 13: wrist centre on the J1 axis at Z = 220 mm, random orientations. Before the one rule,
    // 4 of 30 requests labelled a solution N U T whose config_of was N D B (x' = −1e-13 mm).
    const cf::Robot lr = cf::robots::fanuc_lrmate_200id();
    std::mt19937_64 rng(cf::testing::default_seed + 13);
    std::uniform_real_distribution<double> angle(-180.0, 180.0), pitch(-89.0, 89.0);
    int checked = 0;
    for (const double z : {220.0, 0.0, 450.0, 600.0}) {
        for (int i = 0; i < 30; ++i) {
            const Eigen::Matrix3d R = cf::Pose::from_xyzwpr({0, 0, 0, angle(rng), pitch(rng), angle(rng)}).rotation();
            const cf::Pose T = flange_for_wrist(lr, {0, 0, z}, R);
            if (lr.inverse(T).empty()) continue;
            ++checked;
            expect_config_agrees(lr, T, "z " + std::to_string(z) + " case " + std::to_string(i));
            // on the axis front and back coincide: every solution is T, and asking for B says why
            for (const auto& s : lr.inverse(T)) EXPECT_EQ(s.config.arm, cf::Arm::Front);
            cf::Config back = lr.inverse(T)[0].config;
            back.arm = cf::Arm::Back;
            EXPECT_CELLFRAME_ERROR((void)lr.solve(T, back), ErrorCode::Unreachable,
                                   {"front and back coincide (it counts as T)"});
        }
    }
    EXPECT_GE(checked, 90);
    // exactly on the axis (ρ = 0 exactly) and within rounding of it
    for (const double x : {0.0, 1e-14, -3e-13, 5e-10}) {
        expect_config_agrees(lr, cf::Pose::from_xyzwpr({x, 0, 530, 0, 0, 0}), "x = " + std::to_string(x));
    }
    // joints with the wrist centre on the axis: config_of says T, and solve finds them again
    const Joints on_axis = lr.inverse(cf::Pose::from_xyzwpr({0, 0, 530, 0, 0, 0}))[0].joints_deg;
    EXPECT_LT(lr.singularity_distances(on_axis).shoulder_mm, 1e-9);
    EXPECT_EQ(lr.config_of(on_axis).arm, cf::Arm::Front);
    // just outside the band (1e-6 mm, tol::config_shoulder_mm) the two sides are told apart again
    const cf::Pose off = flange_for_wrist(lr, {1e-5, 0, 220}, Eigen::Matrix3d::Identity());
    expect_config_agrees(lr, off, "1e-5 mm off the axis");
    int front = 0, back_count = 0;
    for (const auto& s : lr.inverse(off)) (s.config.arm == cf::Arm::Front ? front : back_count)++;
    EXPECT_EQ(front, 4);
    EXPECT_EQ(back_count, 4);
}

TEST(Singularity, OffsetArmOnItsShoulderCylinderIsReachedAndAgrees) {
    // b ≠ 0: the shoulder singularity is the cylinder ρ = |b|; rounding put half of such targets
    // inside it (no solution at all) before tol::ik_shoulder_slack
    cf::RobotModel m = cf::robots::fanuc_lrmate_200id().model();
    m.name = "offset arm";
    m.geometry.b = 100.0;
    const cf::Robot robot(m);
    std::mt19937_64 rng(cf::testing::default_seed + 14);
    std::uniform_real_distribution<double> angle(-180.0, 180.0), pitch(-89.0, 89.0);
    for (int i = 0; i < 50; ++i) {
        const double phi = cf::deg_to_rad(angle(rng));
        const Eigen::Vector3d foot_p_wrist(-100.0 * std::sin(phi), 100.0 * std::cos(phi), 450.0);  // Rz(φ)·(0, b, z)
        const Eigen::Matrix3d R = cf::Pose::from_xyzwpr({0, 0, 0, angle(rng), pitch(rng), angle(rng)}).rotation();
        const cf::Pose T = flange_for_wrist(robot, m.base_T_foot * foot_p_wrist, R);
        ASSERT_FALSE(robot.inverse(T).empty()) << "case " << i;
        expect_config_agrees(robot, T, "case " + std::to_string(i));
    }
    // clearly inside the cylinder: still unreachable, and said so
    const cf::Pose inside =
        flange_for_wrist(robot, m.base_T_foot * Eigen::Vector3d(0, 99.9, 450), Eigen::Matrix3d::Identity());
    EXPECT_TRUE(robot.inverse(inside).empty());
    EXPECT_CELLFRAME_ERROR((void)robot.solve(inside, cf::Config{}), ErrorCode::Unreachable, {"inside the offset b"});
}

TEST(Singularity, ConfigAtTheElbowAndWristSingularitiesIsTheSameInInverseConfigOfAndSolve) {
    const cf::Robot lr = cf::robots::fanuc_lrmate_200id();
    const double psi3 = cf::rad_to_deg(std::atan2(-35.0, 335.0));
    // elbow exactly stretched (ε = 0): both elbow solutions count as U
    for (const double j5 : {-40.0, 30.0}) {
        const Joints q{20, 10, 90 + psi3 - 10, 15, j5, 5};
        const cf::Pose T = lr.forward(q);
        EXPECT_EQ(lr.config_of(q).elbow, cf::Elbow::Up);
        expect_config_agrees(lr, T, "stretched, J5 " + std::to_string(j5));
        EXPECT_EQ(lr.config_of(lr.solve(T, lr.config_of(q))), lr.config_of(q));
        for (const auto& s : lr.inverse(T)) {
            if (lr.singularity_distances(s.joints_deg).elbow_deg < 1e-3) {
                EXPECT_EQ(s.config.elbow, cf::Elbow::Up);
            }
        }
    }
    // elbow folded back on itself (ε = 180°): U as well
    const Joints folded{0, 10, -90 + psi3 - 10, 0, -40, 0};
    EXPECT_NEAR(lr.singularity_distances(folded).elbow_deg, 0.0, 1e-9);
    EXPECT_EQ(lr.config_of(folded).elbow, cf::Elbow::Up);
    expect_config_agrees(lr, lr.forward(folded), "folded");
    // wrist exactly singular (J5 = 0): both flips count as N (the boundary value), solve(…, N) keeps
    // J4 at 0 (the hint), and asking for F says why it cannot
    for (const double j5 : {0.0, 1e-12, -1e-11}) {
        const Joints q{15, 10, -20, 35, j5, -50};
        const cf::Pose T = lr.forward(q);
        EXPECT_EQ(lr.config_of(q).wrist, cf::Wrist::NoFlip) << j5;
        expect_config_agrees(lr, T, "J5 " + std::to_string(j5));
        int singular = 0;
        for (const auto& s : lr.inverse(T)) {
            if (lr.singularity_distances(s.joints_deg).wrist_deg < 1e-9) {
                ++singular;
                EXPECT_EQ(s.config.wrist, cf::Wrist::NoFlip) << j5;
            }
        }
        EXPECT_EQ(singular, 2) << j5;  // the two flips of the original shoulder and elbow
        cf::Config c = lr.config_of(q);
        EXPECT_NEAR(lr.solve(T, c)[3], 0.0, 1e-9) << j5;
        c.wrist = cf::Wrist::Flip;
        EXPECT_CELLFRAME_ERROR((void)lr.solve(T, c), ErrorCode::Unreachable, {"J5 is 0 or 180 deg"});
    }
    // J5 = ±180 (beyond the LR Mate's limits, but solutions are returned): counts as 180, F
    const Joints q180{15, 10, -20, 35, 180, -50};
    EXPECT_EQ(lr.config_of(q180).wrist, cf::Wrist::Flip);
    EXPECT_EQ(lr.config_of({15, 10, -20, 35, -180 + 1e-12, -50}).wrist, cf::Wrist::Flip);
    expect_config_agrees(lr, lr.forward(q180), "J5 180");
    // just outside the band (1e-9°, tol::config_wrist_deg) the sign decides again
    EXPECT_EQ(lr.config_of({15, 10, -20, 35, 1e-8, -50}).wrist, cf::Wrist::Flip);
    EXPECT_EQ(lr.config_of({15, 10, -20, 35, -1e-8, -50}).wrist, cf::Wrist::NoFlip);
}

// ---- limits and errors -------------------------------------------------------------------------------

TEST(Kinematics, JointLimitChecks) {
    const cf::Robot lr = cf::robots::fanuc_lrmate_200id();
    EXPECT_TRUE(lr.within_limits({170, 145, 280, -190, 125, 360}));
    EXPECT_FALSE(lr.within_limits({170.001, 0, 0, 0, 0, 0}));
    EXPECT_CELLFRAME_ERROR(lr.check_limits({0, 0, 0, 0, -126, 0}), ErrorCode::JointLimit,
                           {"J5 = -126.000", "lower limit -125.000", "LR Mate 200iD"});
    // just beyond: as many decimals as show that it is beyond (not "-170.000 is beyond -170.000")
    EXPECT_CELLFRAME_ERROR(lr.check_limits({-170.00001, 0, 0, 0, 0, 0}), ErrorCode::JointLimit,
                           {"J1 = -170.00001 deg", "lower limit -170.000"});
    EXPECT_CELLFRAME_ERROR(lr.check_limits({0, 0, 0, 0, 0, std::nan("")}), ErrorCode::NonFinite, {"J6"});
}

TEST(Kinematics, NonFiniteJointsAreRejected) {
    const cf::Robot lr = cf::robots::fanuc_lrmate_200id();
    const Joints bad{0, std::numeric_limits<double>::infinity(), 0, 0, 0, 0};
    EXPECT_CELLFRAME_ERROR((void)lr.forward(bad), ErrorCode::NonFinite, {"forward kinematics", "J2"});
    EXPECT_CELLFRAME_ERROR((void)lr.wrist_center(bad), ErrorCode::NonFinite, {"J2"});
    EXPECT_CELLFRAME_ERROR((void)lr.config_of(bad), ErrorCode::NonFinite, {"config_of"});
    EXPECT_CELLFRAME_ERROR((void)lr.singularity_distances(bad), ErrorCode::NonFinite, {"singularity"});
}

TEST(Kinematics, ValuesBeyondThePlausibilityLimitAreRefused) {
    const cf::Robot lr = cf::robots::fanuc_lrmate_200id();
    // joint values: ±1e6° (tol::max_angle_deg), everywhere joints enter
    for (const double bad : {1.7e308, -1e7}) {
        const Joints q{0, 0, bad, 0, 0, 0};
        EXPECT_CELLFRAME_ERROR((void)lr.forward(q), ErrorCode::OutOfRange,
                               {"forward kinematics: J3 is ", "beyond the plausibility limit of ±1e+06 deg"});
        EXPECT_CELLFRAME_ERROR((void)lr.config_of(q), ErrorCode::OutOfRange, {"config_of: J3"});
        EXPECT_CELLFRAME_ERROR((void)lr.solve_nearest(lr.forward({}), q), ErrorCode::OutOfRange, {"seed", "J3"});
        EXPECT_CELLFRAME_ERROR((void)lr.inverse(lr.forward({}), q), ErrorCode::OutOfRange, {"seed", "J3"});
    }
    EXPECT_CELLFRAME_ERROR((void)lr.forward({0, 0, -std::numeric_limits<double>::infinity(), 0, 0, 0}),
                           ErrorCode::NonFinite, {"J3 is -infinity"});
    EXPECT_NO_THROW((void)lr.forward({1e6, -1e6, 0, 0, 0, 0}));
    // an IK target beyond ±1e6 mm (only a product of poses can be one): an Error, never 8 NaN
    // solutions (the squares of its coordinates would overflow far out)
    const cf::Pose far = cf::Pose::from_translation({9e5, 0, 0}) * cf::Pose::from_translation({9e5, 0, 0});
    EXPECT_CELLFRAME_ERROR((void)lr.inverse(far), ErrorCode::OutOfRange,
                           {"the inverse-kinematics target (base_T_flange) (1.8e+06, 0, 0)", "±1e+06 mm"});
    EXPECT_CELLFRAME_ERROR((void)lr.solve(far, cf::Config{}), ErrorCode::OutOfRange, {"inverse-kinematics target"});
    EXPECT_CELLFRAME_ERROR((void)lr.solve_nearest(far, Joints{}), ErrorCode::OutOfRange, {"target"});
    // at the limit: unreachable, said so, no NaN
    const cf::Pose edge = cf::Pose::from_xyzwpr({1e6, -1e6, 1e6, 0, 0, 0});
    EXPECT_TRUE(lr.inverse(edge).empty());
    EXPECT_CELLFRAME_ERROR((void)lr.solve(edge, cf::Config{}), ErrorCode::Unreachable, {"unreachable"});
    // the model: lengths ±1e6 mm, joint offsets and limits ±1e6°
    const cf::RobotModel good = lr.model();
    for (const double bad : {1.7e308, -1e7}) {
        cf::RobotModel m = good;
        m.geometry.c3 = bad;
        EXPECT_CELLFRAME_ERROR(cf::Robot{m}, ErrorCode::OutOfRange,
                               {"the OPW geometry parameter c3 of robot 'FANUC LR Mate 200iD' is ", "±1e+06 mm"});
        m = good;
        m.mapping.offset_deg[5] = bad;
        EXPECT_CELLFRAME_ERROR(cf::Robot{m}, ErrorCode::OutOfRange, {"a joint offset J6 is ", "±1e+06 deg"});
        m = good;
        m.limits.max_deg[0] = std::abs(bad);
        EXPECT_CELLFRAME_ERROR(cf::Robot{m}, ErrorCode::OutOfRange, {"an upper joint limit J1"});
    }
    cf::RobotModel m = good;
    m.base_T_foot = far;
    EXPECT_CELLFRAME_ERROR(cf::Robot{m}, ErrorCode::OutOfRange, {"base_T_foot of robot"});
    m = good;
    m.geometry.a1 = -std::numeric_limits<double>::infinity();
    EXPECT_CELLFRAME_ERROR(cf::Robot{m}, ErrorCode::NonFinite, {"a1", "-infinity"});
}

TEST(Kinematics, DegenerateModelsAreRefused) {
    const cf::RobotModel good = cf::robots::fanuc_lrmate_200id().model();
    cf::RobotModel m = good;
    m.geometry.c2 = 0;
    EXPECT_CELLFRAME_ERROR(cf::Robot{m}, ErrorCode::InvalidArgument, {"c2 = 0", "positive"});
    m = good;
    m.geometry.a2 = 0;
    m.geometry.c3 = 0;
    EXPECT_CELLFRAME_ERROR(cf::Robot{m}, ErrorCode::InvalidArgument, {"a2 = c3 = 0"});
    m = good;
    m.mapping.sign[3] = 0;
    EXPECT_CELLFRAME_ERROR(cf::Robot{m}, ErrorCode::InvalidArgument, {"sign 0 for J4"});
    m = good;
    m.limits.min_deg[1] = 200;
    EXPECT_CELLFRAME_ERROR(cf::Robot{m}, ErrorCode::InvalidArgument, {"J2 limits 200"});
    m = good;
    m.max_speed_deg_s[0] = 0;
    EXPECT_CELLFRAME_ERROR(cf::Robot{m}, ErrorCode::InvalidArgument, {"J1 speed 0"});
    m.max_speed_deg_s[0] = std::numeric_limits<double>::infinity();
    EXPECT_CELLFRAME_ERROR(cf::Robot{m}, ErrorCode::NonFinite, {"J1 speed infinity", "finite"});
    m = good;
    m.config_convention.turn_joints[1] = 6;
    EXPECT_CELLFRAME_ERROR(cf::Robot{m}, ErrorCode::InvalidArgument, {"joint index 6"});
    m = good;
    m.geometry.c4 = std::nan("");
    EXPECT_CELLFRAME_ERROR(cf::Robot{m}, ErrorCode::NonFinite, {"OPW geometry"});
}

TEST(Kinematics, ConfigConventionIsConfigurable) {
    // the other reading of the public sources: turn numbers of J4, J5, J6 and F for J5 < 0
    cf::RobotModel m = cf::robots::fanuc_lrmate_200id().model();
    m.config_convention.turn_joints = {3, 4, 5};
    m.config_convention.flip_when_j5_positive = false;
    const cf::Robot r(m);
    const cf::Config c = r.config_of({0, 0, 0, 200, -30, 0});
    EXPECT_EQ(c.wrist, cf::Wrist::Flip);
    EXPECT_EQ(c.turns, (std::array<int, 3>{1, 0, 0}));
}

// ---- unusual models: every mapping the constructor accepts -----------------------------------------

// IK's joint windows are computed from pre-wrapped shifts; models unlike the FANUC presets (same-sign
// J2/J3 coupling, uncoupled, offsets of several turns, an off-centre J5 range, a lateral offset b)
// must give the same solutions, windows and CONFIG as the definitions (FK, config_of). (Offsets or
// joint values up to the plausibility limit of 1e6° are accepted too, but FK itself then loses the
// 1e-9 mm: the angle in radians carries ~1e-11 rad of rounding.)
TEST(Kinematics, UnusualMappingsRoundTripWithTheirWindowsAndConfig) {
    cf::RobotModel base = cf::robots::fanuc_lrmate_200id().model();
    std::vector<cf::RobotModel> models;
    {
        cf::RobotModel m = base;  // same-sign coupling, large offsets, off-centre J5 and J3 windows
        m.name = "same-sign coupled";
        m.mapping.sign = {1, 1, 1, -1, 1, 1};
        m.mapping.offset_deg = {725.5, -1097.0, 3600.25, 170.0, -33.0, 7211.0};  // several turns
        m.limits.min_deg = {-170, -100, -50, -190, -100, -360};
        m.limits.max_deg = {170, 145, 310, 190, 140, 360};
        models.push_back(m);
    }
    {
        cf::RobotModel m = base;  // uncoupled, lateral offset b, mirrored signs
        m.name = "uncoupled with b";
        m.geometry.b = 40.0;
        m.mapping.j2_j3_coupled = false;
        m.mapping.sign = {-1, -1, 1, 1, -1, -1};
        m.mapping.offset_deg = {-90, 12, -170, 0, 90, -45};
        m.limits.min_deg = {-1e4, -90, -200, -180, -10, -180};
        m.limits.max_deg = {1e4, 200, 100, 180, 230, 180};
        m.config_convention.turn_joints = {3, 4, 5};
        models.push_back(m);
    }
    for (const cf::RobotModel& m : models) {
        const cf::Robot robot(m);
        std::mt19937_64 rng(cf::testing::default_seed + 7);
        int found = 0, checked = 0;
        for (int i = 0; i < 20000; ++i) {
            Joints q = random_joints(robot, rng);
            const cf::Pose T = robot.forward(q);
            const cf::IkSolutions sols = robot.inverse(T);
            ASSERT_FALSE(sols.empty()) << m.name << " case " << i;
            bool original = false;
            for (const auto& s : sols) {
                ASSERT_POSE_NEAR(robot.forward(s.joints_deg), T, 1e-9, 1e-9) << m.name << " case " << i;
                ASSERT_EQ(s.config, robot.config_of(s.joints_deg)) << m.name << " case " << i;
                for (std::size_t j = 0; j < 6; ++j) {
                    const double centre = ik_window_centre(m, j);
                    ASSERT_GT(s.joints_deg[j], centre - 180.0 - 1e-9) << m.name << " case " << i << " J" << j + 1;
                    ASSERT_LE(s.joints_deg[j], centre + 180.0 + 1e-9) << m.name << " case " << i << " J" << j + 1;
                }
                ASSERT_EQ(s.within_limits, robot.within_limits(s.joints_deg));
                original = original || max_joint_diff_mod360(s.joints_deg, q) < 1e-6;
            }
            if (robot.singularity_distances(q).wrist_deg > 1e-3) {
                ++checked;
                found += original ? 1 : 0;
            }
        }
        EXPECT_EQ(found, checked) << m.name;
        EXPECT_GT(checked, 19000) << m.name;
    }
}

TEST(Singularity, WristCentreWithinRoundingOfTheJ1AxisGivesFiniteExactSolutions) {
    // ρ² of the wrist centre subnormal or zero: 1/ρ² would overflow; the solver must fall back and
    // still reproduce the pose (and never return NaN).
    const cf::Robot robot = cf::robots::fanuc_lrmate_200id();
    for (double x : {1e-160, -3e-170, 1e-300, 0.0, -0.0}) {
        const cf::Pose T = cf::Pose::from_xyzwpr({x, 0.0, 530.0, 0.0, 0.0, 0.0});  // tool straight up
        const cf::IkSolutions sols = robot.inverse(T);
        ASSERT_FALSE(sols.empty()) << "x = " << x;
        for (const auto& s : sols) {
            for (double v : s.joints_deg) ASSERT_TRUE(std::isfinite(v)) << "x = " << x;
            EXPECT_POSE_NEAR(robot.forward(s.joints_deg), T, 1e-9, 1e-9) << "x = " << x;
        }
    }
}

// ---- batches -----------------------------------------------------------------------------------

// inverse_batch gives, pose by pose, exactly inverse()'s solutions in the documented layout, with
// unreachable poses at count 0, zeros in the unused slots (also after a batch with more solutions),
// and no reallocation when the result is reused for a batch no larger.
TEST(Kinematics, InverseBatchIsInverseOfEachPoseInTheDocumentedLayout) {
    cf::RobotModel m = cf::robots::fanuc_lrmate_200id().model();
    m.geometry.b = 25.0;  // an offset arm with narrow limits: every flag and count occurs
    m.limits.min_deg = {-120, -80, -100, -150, -100, -200};
    m.limits.max_deg = {150, 120, 200, 150, 110, 250};
    for (const cf::Robot& robot : {cf::robots::fanuc_lrmate_200id(), cf::Robot(m)}) {
        std::mt19937_64 rng(cf::testing::default_seed + 3);
        std::vector<cf::Pose> poses;
        for (int i = 0; i < 3000; ++i) {
            if (i % 10 == 7) {
                poses.push_back(cf::Pose::from_translation(Eigen::Vector3d(5000.0, 0.0, 0.0)));  // out of reach
            } else {
                poses.push_back(robot.forward(random_joints(robot, rng)));
            }
        }
        cf::IkBatchResult out;
        robot.inverse_batch(poses, out);
        ASSERT_EQ(out.size(), poses.size());
        ASSERT_EQ(out.joints_deg.size(), poses.size() * 8 * 6);
        ASSERT_EQ(out.config.size(), poses.size() * 8);
        ASSERT_EQ(out.within_limits.size(), poses.size() * 8);
        int unreachable = 0, outside = 0;
        for (std::size_t i = 0; i < poses.size(); ++i) {
            const cf::IkSolutions one = robot.inverse(poses[i]);
            ASSERT_EQ(out.count[i], one.size()) << robot.name() << " pose " << i;
            unreachable += one.empty() ? 1 : 0;
            for (std::size_t k = 0; k < 8; ++k) {
                const std::size_t slot = 8 * i + k;
                for (std::size_t j = 0; j < 6; ++j) {
                    const double expected = k < one.size() ? one[k].joints_deg[j] : 0.0;
                    ASSERT_EQ(out.joints_deg[slot * 6 + j], expected) << robot.name() << " pose " << i << " slot " << k;
                }
                ASSERT_EQ(out.config[slot], k < one.size() ? one[k].config : cf::Config{});
                ASSERT_EQ(out.within_limits[slot], k < one.size() && one[k].within_limits ? 1 : 0);
                if (k < one.size()) {
                    const cf::IkSolution s = out.solution(i, k);
                    ASSERT_EQ(s.joints_deg, one[k].joints_deg);
                    ASSERT_EQ(s.config, one[k].config);
                    ASSERT_EQ(s.within_limits, one[k].within_limits);
                    outside += one[k].within_limits ? 0 : 1;
                }
            }
        }
        EXPECT_EQ(unreachable, 300);
        if (robot.model().geometry.b != 0.0) {
            EXPECT_GT(outside, 1000);
        }
        // reused for a smaller batch of unreachable poses: no reallocation, stale slots zeroed
        const double* data = out.joints_deg.data();
        const std::vector<cf::Pose> far(100, cf::Pose::from_translation(Eigen::Vector3d(0.0, 0.0, 9000.0)));
        robot.inverse_batch(far, out);
        EXPECT_EQ(out.joints_deg.data(), data);
        ASSERT_EQ(out.size(), 100u);
        for (std::size_t i = 0; i < 100; ++i) ASSERT_EQ(out.count[i], 0);
        for (double v : out.joints_deg) ASSERT_EQ(v, 0.0);
        robot.inverse_batch({}, out);
        EXPECT_EQ(out.size(), 0u);
    }
}

TEST(Kinematics, ForwardBatchIsForwardOfEachJointSet) {
    const cf::Robot robot = cf::robots::fanuc_m10ia();
    std::mt19937_64 rng(cf::testing::default_seed + 4);
    std::vector<Joints> q(500);
    for (auto& j : q) j = random_joints(robot, rng);
    std::vector<cf::Pose> T(q.size());
    robot.forward_batch(q, T);
    for (std::size_t i = 0; i < q.size(); ++i) {
        const cf::Pose one = robot.forward(q[i]);
        ASSERT_TRUE(T[i].rotation() == one.rotation() && T[i].translation() == one.translation()) << i;
    }
}

TEST(Kinematics, BatchErrorsNameThePoseOrJointSet) {
    const cf::Robot robot = cf::robots::fanuc_lrmate_200id();
    std::vector<Joints> q(3, Joints{});
    std::vector<cf::Pose> T(2);
    EXPECT_CELLFRAME_ERROR(robot.forward_batch(q, T), ErrorCode::SizeMismatch,
                           {"3 joint sets but room for 2 poses", "one output pose per joint set"});
    T.resize(3);
    q[2][4] = std::nan("");
    EXPECT_CELLFRAME_ERROR(robot.forward_batch(q, T), ErrorCode::NonFinite, {"forward_batch: joint set 2: J5 is NaN"});
    q[2][4] = 2e6;
    EXPECT_CELLFRAME_ERROR(robot.forward_batch(q, T), ErrorCode::OutOfRange, {"joint set 2: J5", "plausibility"});
    const cf::Pose far = cf::Pose::from_translation(Eigen::Vector3d(9e5, 0, 0));
    const std::vector<cf::Pose> poses{robot.forward({}), far * far};  // a product beyond 1e6 mm
    cf::IkBatchResult out;
    EXPECT_CELLFRAME_ERROR(robot.inverse_batch(poses, out), ErrorCode::OutOfRange, {"target 1", "of the batch"});
    robot.inverse_batch(std::vector<cf::Pose>{robot.forward({})}, out);
    EXPECT_CELLFRAME_ERROR((void)out.solution(0, 8), ErrorCode::OutOfRange,
                           {"solution(0, 8)", "1 poses and pose 0 has 8 solutions"});
    EXPECT_CELLFRAME_ERROR((void)out.solution(1, 0), ErrorCode::OutOfRange, {"solution(1, 0)", "has 1 poses"});
}

INSTANTIATE_TEST_SUITE_P(Presets, KinematicsPreset, ::testing::ValuesIn(cf::testing::presets),
                         [](const ::testing::TestParamInfo<Preset>& param_info) {
                             return std::string(param_info.param.name);
                         });
