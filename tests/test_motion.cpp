// Motion: LSPB profile properties, synchronised joint moves, FINE/CNT joint paths, straightness
// and reachability of linear moves, circular moves, and every refusal.

#include <cellframe/kinematics/motion.hpp>
#include <cellframe/kinematics/robots.hpp>

#include <cmath>
#include <limits>
#include <random>

#include "cellframe_test.hpp"

namespace cf = cellframe;
using cf::ErrorCode;
using cf::Joints;

namespace {

double distance_to_segment(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
    const Eigen::Vector3d ab = b - a;
    const double t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
    return (a + t * ab - p).norm();
}

}  // namespace

// ---- LSPB --------------------------------------------------------------------------------------

TEST(Lspb, TrapezoidAndTriangleAreContinuousAndWithinLimits) {
    for (auto [rate, acc] : {std::pair{0.5, 2.0}, std::pair{4.0, 2.0}, std::pair{1.0, 1.0}, std::pair{0.01, 100.0}}) {
        const cf::LspbProfile p = cf::LspbProfile::plan(rate, acc);
        EXPECT_EQ(p.position(0.0), 0.0);
        EXPECT_DOUBLE_EQ(p.position(p.duration_s), 1.0);
        EXPECT_EQ(p.velocity(0.0), 0.0);
        EXPECT_EQ(p.velocity(p.duration_s), 0.0);
        EXPECT_LE(p.peak_rate, rate * (1 + 1e-12));
        EXPECT_LE(p.accel, acc);
        const int n = 20000;
        double prev_s = 0.0, prev_v = 0.0;
        for (int k = 1; k <= n; ++k) {
            const double t = p.duration_s * k / n;
            const double s = p.position(t), v = p.velocity(t);
            EXPECT_LE(std::abs(s - prev_s), p.peak_rate * p.duration_s / n * (1 + 1e-9) + 1e-15);  // s continuous
            EXPECT_LE(std::abs(v - prev_v), p.accel * p.duration_s / n * (1 + 1e-9) + 1e-15);      // ṡ continuous
            EXPECT_GE(s, prev_s - 1e-15);                                                          // monotonic
            prev_s = s;
            prev_v = v;
        }
        // time-optimal: either the rate or (triangle) the acceleration limit is reached
        if (rate * rate / acc >= 1.0) {
            EXPECT_NEAR(p.duration_s, 2.0 / std::sqrt(acc), 1e-12);
        } else {
            EXPECT_NEAR(p.duration_s, 1.0 / rate + rate / acc, 1e-12);
        }
    }
    EXPECT_CELLFRAME_ERROR((void)cf::LspbProfile::plan(0.0, 1.0), ErrorCode::InvalidArgument, {"positive"});
    EXPECT_CELLFRAME_ERROR((void)cf::LspbProfile::plan(1.0, -1.0), ErrorCode::InvalidArgument, {"positive"});
    EXPECT_CELLFRAME_ERROR((void)cf::LspbProfile::plan(std::nan(""), 1.0), ErrorCode::NonFinite, {"positive finite"});
}

// ---- joint moves ---------------------------------------------------------------------------------

TEST(JointMove, AllJointsStartAndEndTogetherWithinTheirLimits) {
    const cf::Robot lr = cf::robots::fanuc_lrmate_200id();
    std::mt19937_64 rng(cf::testing::default_seed);
    for (int c = 0; c < 200; ++c) {
        Joints a{}, b{};
        for (std::size_t i = 0; i < 6; ++i) {
            std::uniform_real_distribution<double> u(lr.model().limits.min_deg[i], lr.model().limits.max_deg[i]);
            a[i] = u(rng);
            b[i] = u(rng);
        }
        const double pct = std::uniform_real_distribution<double>(5.0, 100.0)(rng);
        const cf::JointMove m = cf::plan_joint_move(lr, a, b, pct);
        const auto samples = cf::sample(m, 0.004);
        EXPECT_EQ(samples.front().q_deg, a);
        EXPECT_EQ(samples.back().q_deg, b);
        double max_ratio_v = 0.0, max_ratio_a = 0.0;
        for (const auto& s : samples) {
            const double frac0 = (s.q_deg[0] - a[0]) / (b[0] - a[0]);
            for (std::size_t i = 0; i < 6; ++i) {
                // synchronised: every joint has covered the same fraction of its way
                EXPECT_NEAR((s.q_deg[i] - a[i]) / (b[i] - a[i]), frac0, 1e-9);
                const double vmax = pct / 100.0 * lr.model().max_speed_deg_s[i];
                max_ratio_v = std::max(max_ratio_v, std::abs(s.qd_deg_s[i]) / vmax);
                max_ratio_a = std::max(max_ratio_a, std::abs(s.qdd_deg_s2[i]) / lr.model().max_accel_deg_s2[i]);
            }
        }
        EXPECT_LE(max_ratio_v, 1.0 + 1e-12);
        EXPECT_LE(max_ratio_a, 1.0 + 1e-12);
        // time-optimal for the slowest joint: it reaches its speed or (short moves) its acceleration
        EXPECT_GT(std::max(max_ratio_v, max_ratio_a), 0.999);
        // velocity is zero at both ends (FINE)
        for (std::size_t i = 0; i < 6; ++i) {
            EXPECT_EQ(samples.front().qd_deg_s[i], 0.0);
            EXPECT_EQ(samples.back().qd_deg_s[i], 0.0);
        }
    }
}

TEST(JointMove, LowerSpeedTakesLongerAndZeroMoveTakesNoTime) {
    const cf::Robot lr = cf::robots::fanuc_lrmate_200id();
    const Joints a{0, 0, 0, 0, -90, 0}, b{90, 30, -20, 45, -45, 180};
    const double t100 = cf::plan_joint_move(lr, a, b, 100).duration_s();
    const double t50 = cf::plan_joint_move(lr, a, b, 50).duration_s();
    EXPECT_GT(t50, t100);
    // J1: 90° at 450 °/s = 0.2 s cruise + 0.2 s ramp; J6: 180° at 1000 °/s → J1 leads
    EXPECT_NEAR(t100, 90.0 / 450.0 + 450.0 / lr.model().max_accel_deg_s2[0], 1e-12);
    const cf::JointMove still = cf::plan_joint_move(lr, a, a, 100);
    EXPECT_EQ(still.duration_s(), 0.0);
    EXPECT_EQ(cf::sample(still, 0.008).size(), 1u);
}

TEST(JointMove, ErrorPaths) {
    const cf::Robot lr = cf::robots::fanuc_lrmate_200id();
    const Joints a{}, b{10, 0, 0, 0, 0, 0};
    EXPECT_CELLFRAME_ERROR((void)cf::plan_joint_move(lr, a, b, 0.0), ErrorCode::InvalidArgument, {"0 %", "(0, 100]"});
    EXPECT_CELLFRAME_ERROR((void)cf::plan_joint_move(lr, a, b, 120.0), ErrorCode::InvalidArgument, {"120 %"});
    EXPECT_CELLFRAME_ERROR((void)cf::plan_joint_move(lr, a, {0, 0, 0, 0, 130, 0}, 50), ErrorCode::JointLimit, {"J5"});
    EXPECT_CELLFRAME_ERROR((void)cf::plan_joint_move(lr, {std::nan(""), 0, 0, 0, 0, 0}, b, 50), ErrorCode::NonFinite,
                           {"J1"});
    EXPECT_CELLFRAME_ERROR((void)cf::sample(cf::plan_joint_move(lr, a, b, 50), 0.0), ErrorCode::InvalidArgument,
                           {"time step", "0.008"});
    EXPECT_CELLFRAME_ERROR((void)cf::plan_joint_move(lr, a, b, std::nan("")), ErrorCode::NonFinite, {"NaN %"});
    EXPECT_CELLFRAME_ERROR((void)cf::sample(cf::plan_joint_move(lr, a, b, 50), std::numeric_limits<double>::infinity()),
                           ErrorCode::NonFinite, {"time step", "finite"});
    // a time step that would cut the move into more than max_motion_samples samples: refused
    // before any memory is taken
    EXPECT_CELLFRAME_ERROR((void)cf::sample(cf::plan_joint_move(lr, a, b, 50), 1e-9), ErrorCode::ResourceLimit,
                           {"max_motion_samples", "larger time step"});
    const cf::Pose target = lr.forward(Joints{10, 10, -10, 0, -60, 0});
    cf::CartesianMoveOptions tiny;
    tiny.dt_s = 1e-9;
    EXPECT_CELLFRAME_ERROR((void)cf::plan_linear_move(lr, Joints{0, 0, 0, 0, -45, 0}, target, tiny),
                           ErrorCode::ResourceLimit, {"samples, more than 10000000"});
}

// ---- FINE and CNT ----------------------------------------------------------------------------------

TEST(JointPath, FineStopsAtTheCornerCntRoundsIt) {
    const cf::Robot lr = cf::robots::fanuc_lrmate_200id();
    const Joints a{0, 0, 0, 0, -90, 0}, corner{60, 20, 0, 0, -90, 0}, end{60, 20, 0, 0, -30, 90};
    const cf::JointPath fine = cf::plan_joint_path(lr, a, {{corner, 100, -1}, {end, 100, -1}});
    const cf::JointPath cnt = cf::plan_joint_path(lr, a, {{corner, 100, 100}, {end, 100, -1}});
    const cf::JointPath cnt50 = cf::plan_joint_path(lr, a, {{corner, 100, 50}, {end, 100, -1}});
    EXPECT_GT(fine.duration_s(), cnt50.duration_s());
    EXPECT_GT(cnt50.duration_s(), cnt.duration_s());
    // FINE: at the end of segment 1 the robot is exactly at the corner and stopped
    const double t1 = fine.start_times_s[1];
    const cf::JointSample at_corner = fine.at(t1);
    for (std::size_t i = 0; i < 6; ++i) {
        EXPECT_NEAR(at_corner.q_deg[i], corner[i], 1e-12);
        EXPECT_NEAR(at_corner.qd_deg_s[i], 0.0, 1e-12);
    }
    // CNT100: never stopped between start and end, and it cuts the corner
    double min_speed = 1e300, min_dist = 1e300;
    for (double t = 0.05; t < cnt.duration_s() - 0.05; t += 0.002) {
        const cf::JointSample s = cnt.at(t);
        double sp = 0.0, d = 0.0;
        for (std::size_t i = 0; i < 6; ++i) {
            sp += s.qd_deg_s[i] * s.qd_deg_s[i];
            d += (s.q_deg[i] - corner[i]) * (s.q_deg[i] - corner[i]);
        }
        min_speed = std::min(min_speed, std::sqrt(sp));
        min_dist = std::min(min_dist, std::sqrt(d));
    }
    EXPECT_GT(min_speed, 1.0);
    EXPECT_GT(min_dist, 0.1);
    // both end where they should, at rest, and are continuous
    for (const cf::JointPath* p : {&fine, &cnt, &cnt50}) {
        const cf::JointSample e = p->at(p->duration_s());
        for (std::size_t i = 0; i < 6; ++i) {
            EXPECT_NEAR(e.q_deg[i], end[i], 1e-12);
            EXPECT_NEAR(e.qd_deg_s[i], 0.0, 1e-12);
        }
        cf::JointSample prev = p->at(0.0);
        for (double t = 0.001; t <= p->duration_s(); t += 0.001) {
            const cf::JointSample s = p->at(t);
            for (std::size_t i = 0; i < 6; ++i) {
                EXPECT_LE(std::abs(s.q_deg[i] - prev.q_deg[i]), 2.0 * lr.model().max_speed_deg_s[i] * 0.001);
            }
            prev = s;
        }
    }
    EXPECT_CELLFRAME_ERROR((void)cf::plan_joint_path(lr, a, {{corner, 100, 101}}), ErrorCode::InvalidArgument,
                           {"CNT101", "0 to 100"});
    EXPECT_CELLFRAME_ERROR((void)cf::plan_joint_path(lr, a, {}), ErrorCode::TooFewInputs, {"at least one segment"});
}

// ---- linear moves ------------------------------------------------------------------------------------

TEST(LinearMove, TheToolStaysOnTheLineAtTheProgrammedSpeed) {
    const cf::Robot lr = cf::robots::fanuc_lrmate_200id();
    cf::CartesianMoveOptions o;
    o.speed_mm_s = 100.0;
    o.flange_T_tool = cf::Pose::from_xyzwpr({0, 0, 100, 0, 0, 0});
    const Joints start{0, 10, -10, 0, -70, 0};
    const cf::Pose a = lr.forward(start) * o.flange_T_tool;
    const cf::Pose b = cf::Pose::from_translation({60, 180, -40}) * a * cf::Pose::from_xyzwpr({0, 0, 0, 10, -5, 30});
    const cf::CartesianMove m = cf::plan_linear_move(lr, start, b, o);
    ASSERT_TRUE(m.ok()) << m.problem->message;
    const double L = cf::translation_distance_mm(a, b);
    EXPECT_NEAR(m.duration_s, L / 100.0 + 100.0 / 1000.0, 1e-9);
    double worst_line = 0.0, worst_pose_mm = 0.0, worst_pose_deg = 0.0, max_speed = 0.0;
    for (std::size_t k = 0; k < m.samples.size(); ++k) {
        const cf::PathSample& s = m.samples[k];
        const cf::Pose tool = lr.forward(s.q_deg) * o.flange_T_tool;  // where the robot really puts the tool
        worst_line = std::max(worst_line, distance_to_segment(tool.translation(), a.translation(), b.translation()));
        const cf::Pose want = cf::interpolate(a, b, s.s);
        worst_pose_mm = std::max(worst_pose_mm, cf::translation_distance_mm(tool, want));
        worst_pose_deg = std::max(worst_pose_deg, cf::rotation_distance_deg(tool, want));
        if (k > 0) {
            const double dt = s.t_s - m.samples[k - 1].t_s;
            if (dt > 1e-9)
                max_speed = std::max(
                    max_speed,
                    (tool.translation() - (lr.forward(m.samples[k - 1].q_deg) * o.flange_T_tool).translation()).norm() /
                        dt);
        }
        EXPECT_EQ(lr.config_of(s.q_deg).wrist, lr.config_of(start).wrist);
    }
    EXPECT_LE(worst_line, 1e-9);
    EXPECT_LE(worst_pose_mm, 1e-9);
    EXPECT_LE(worst_pose_deg, 1e-9);
    EXPECT_LE(max_speed, 100.0 * (1 + 1e-6));
    EXPECT_GT(max_speed, 99.9);
    EXPECT_POSE_NEAR(lr.forward(m.samples.back().q_deg) * o.flange_T_tool, b, 1e-9, 1e-9);
    EXPECT_NO_THROW(m.require_ok());
}

TEST(LinearMove, ReportsTheFirstUnreachablePoint) {
    const cf::Robot lr = cf::robots::fanuc_lrmate_200id();
    const Joints start{0, 0, 0, 0, -90, 0};
    const cf::Pose a = lr.forward(start);
    const cf::Pose b = cf::Pose::from_translation({600, 0, 0}) * a;  // 600 mm further out: beyond reach
    cf::CartesianMoveOptions o;
    o.speed_mm_s = 250;
    const cf::CartesianMove m = cf::plan_linear_move(lr, start, b, o);
    ASSERT_FALSE(m.ok());
    EXPECT_EQ(m.problem->code, ErrorCode::Unreachable);
    ASSERT_FALSE(m.samples.empty());
    EXPECT_EQ(m.problem->index, m.samples.size());
    // the last good point is within reach, the reported one is not
    EXPECT_FALSE(lr.inverse(m.problem->base_T_tool).size() > 0 &&
                 cf::translation_distance_mm(m.problem->base_T_tool, a) < 1e-9);
    EXPECT_TRUE(lr.inverse(m.problem->base_T_tool).empty());
    EXPECT_FALSE(lr.inverse(m.samples.back().base_T_tool).empty());
    EXPECT_CELLFRAME_ERROR(m.require_ok(), ErrorCode::Unreachable,
                           {"linear move: point", "% of the path", "unreachable"});
}

TEST(LinearMove, ReportsAWristSingularityOnThePath) {
    const cf::Robot lr = cf::robots::fanuc_lrmate_200id();
    const Joints start{0, 20, -10, 0, -15, 0};
    const cf::Pose b = lr.forward({0, 20, -10, 0, 15, 0});  // J5 must pass through 0
    const cf::CartesianMove m = cf::plan_linear_move(lr, start, b);
    ASSERT_FALSE(m.ok());
    EXPECT_EQ(m.problem->code, ErrorCode::Singular);
    EXPECT_NE(m.problem->message.find("wrist singularity"), std::string::npos) << m.problem->message;
    EXPECT_LT(std::abs(m.samples.back().q_deg[4]), 15.0);
}

TEST(LinearMove, ReportsAJointLimitOnThePath) {
    const cf::Robot lr = cf::robots::fanuc_lrmate_200id();
    cf::RobotModel wide = lr.model();
    wide.limits.min_deg[0] = -180;
    wide.limits.max_deg[0] = 180;
    const cf::Robot unlimited(wide);
    const Joints start{160, 30, -10, 0, -60, 0};
    const cf::Pose b = unlimited.forward({178, 30, -10, 0, -60, 0});  // J1 must pass 170
    const cf::CartesianMove m = cf::plan_linear_move(lr, start, b);
    ASSERT_FALSE(m.ok());
    EXPECT_EQ(m.problem->code, ErrorCode::JointLimit);
    EXPECT_NE(m.problem->message.find("J1 = 170."), std::string::npos) << m.problem->message;
    EXPECT_NE(m.problem->message.find("upper limit 170.000"), std::string::npos) << m.problem->message;
    EXPECT_TRUE(unlimited.solve_nearest(b, start).within_limits);
}

TEST(LinearMove, ReportsJointSpeedAboveTheMaximumNearASingularity) {
    const cf::Robot lr = cf::robots::fanuc_lrmate_200id();
    cf::CartesianMoveOptions o;
    o.singularity.wrist_deg = 1e-6;  // do not stop at the threshold: let the joint speed tell
    o.speed_mm_s = 2000;
    o.accel_mm_s2 = 20000;
    o.rotation_speed_deg_s = 720;
    o.rotation_accel_deg_s2 = 7200;
    const Joints start{0, 20, -10, 30, -1.0, 0};
    const cf::Pose b = lr.forward({0, 20, -10, 30, 0.0, 0}) * cf::Pose::from_translation({0, 0, 0});
    // a path that passes the wrist singularity at a short distance with a sideways component
    const cf::Pose target = cf::Pose::from_translation({0, 120, 0}) * b * cf::Pose::from_xyzwpr({0, 0, 0, 3, 0, 0});
    const cf::CartesianMove m = cf::plan_linear_move(lr, start, target, o);
    ASSERT_FALSE(m.ok());
    EXPECT_EQ(m.problem->code, ErrorCode::JointLimit) << m.problem->message;
    EXPECT_NE(m.problem->message.find("would have to turn at"), std::string::npos) << m.problem->message;
}

TEST(LinearMove, ReportsWhereTheConfigurationCeasesToExist) {
    // M-10iA: the wrist centre driven onto the J2 axis. The front (T) solutions vanish inside the
    // folded-arm circle (|c2 − k| ≈ 70.5 mm), only the back ones remain: the move must stop there.
    cf::RobotModel m10 = cf::robots::fanuc_m10ia().model();
    m10.limits.min_deg = {-360, -360, -360, -360, -360, -360};
    m10.limits.max_deg = {360, 360, 360, 360, 360, 360};
    const cf::Robot robot(m10);
    const Joints start{0, 0, 0, 0, -90, 0};
    const cf::Pose a = robot.forward(start);
    const cf::Pose b = cf::Pose::from_rotation_translation(a.rotation(), Eigen::Vector3d(150, 0, -100));
    cf::CartesianMoveOptions o;
    o.singularity = {1e-9, 1e-9, 1e-9};
    o.check_joint_speed = false;
    const cf::CartesianMove m = cf::plan_linear_move(robot, start, b, o);
    ASSERT_FALSE(m.ok());
    EXPECT_EQ(m.problem->code, ErrorCode::Singular) << m.problem->message;
    EXPECT_NE(m.problem->message.find("no longer reachable in configuration 'N U T"), std::string::npos)
        << m.problem->message;
    const double d = (robot.wrist_center(m.samples.back().q_deg) - Eigen::Vector3d(150, 0, 0)).norm();
    const double inner = std::hypot(200.0, 640.0) - 600.0;  // 70.5 mm; steps are 0.8 mm at 100 mm/s
    EXPECT_GT(d, inner);
    EXPECT_LT(d, inner + 1.0);
}

TEST(LinearMove, ErrorPaths) {
    const cf::Robot lr = cf::robots::fanuc_lrmate_200id();
    const Joints start{0, 0, 0, 0, -90, 0};
    const cf::Pose b = lr.forward(start);
    cf::CartesianMoveOptions o;
    o.speed_mm_s = 0;
    EXPECT_CELLFRAME_ERROR((void)cf::plan_linear_move(lr, start, b, o), ErrorCode::InvalidArgument, {"TCP speed is 0"});
    o.speed_mm_s = std::nan("");
    EXPECT_CELLFRAME_ERROR((void)cf::plan_linear_move(lr, start, b, o), ErrorCode::NonFinite, {"TCP speed is NaN"});
    o = {};
    o.rotation_speed_deg_s = -1;
    EXPECT_CELLFRAME_ERROR((void)cf::plan_linear_move(lr, start, b, o), ErrorCode::InvalidArgument,
                           {"orientation speed"});
    o = {};
    o.accel_mm_s2 = 0;
    EXPECT_CELLFRAME_ERROR((void)cf::plan_linear_move(lr, start, b, o), ErrorCode::InvalidArgument, {"accelerations"});
    o = {};
    o.dt_s = -0.1;
    EXPECT_CELLFRAME_ERROR((void)cf::plan_linear_move(lr, start, b, o), ErrorCode::InvalidArgument, {"time step"});
    EXPECT_CELLFRAME_ERROR((void)cf::plan_linear_move(lr, {0, 0, 0, 0, -90, 400}, b), ErrorCode::JointLimit, {"J6"});
    // a move to where it already is: one sample, no problem
    const cf::CartesianMove still = cf::plan_linear_move(lr, start, b);
    EXPECT_TRUE(still.ok());
    EXPECT_EQ(still.samples.size(), 1u);
}

// ---- circular moves -----------------------------------------------------------------------------------

TEST(CircularMove, TheToolStaysOnTheCircleThroughTheViaPose) {
    const cf::Robot lr = cf::robots::fanuc_lrmate_200id();
    const Joints start{-20, 15, -15, 0, -75, 0};
    const cf::Pose a = lr.forward(start);
    const cf::Pose via = cf::Pose::from_translation({80, 80, 0}) * a * cf::Pose::from_xyzwpr({0, 0, 0, 0, 0, 20});
    const cf::Pose end = cf::Pose::from_translation({160, 0, 0}) * a * cf::Pose::from_xyzwpr({0, 0, 0, 0, 0, 40});
    const cf::CartesianMove m = cf::plan_circular_move(lr, start, via, end);
    ASSERT_TRUE(m.ok()) << m.problem->message;
    const Eigen::Vector3d centre = a.translation() + Eigen::Vector3d(80, 0, 0);
    bool passed_via = false;
    for (const auto& s : m.samples) {
        const cf::Pose tool = lr.forward(s.q_deg);
        EXPECT_NEAR((tool.translation() - centre).norm(), 80.0, 1e-9);
        EXPECT_NEAR(tool.translation().z(), a.translation().z(), 1e-9);
        if ((tool.translation() - via.translation()).norm() < 1.0) {
            passed_via = true;
            EXPECT_LT(cf::rotation_distance_deg(tool, via), 1.0);
        }
    }
    EXPECT_TRUE(passed_via);
    EXPECT_POSE_NEAR(lr.forward(m.samples.back().q_deg), end, 1e-9, 1e-9);
    EXPECT_NEAR(m.duration_s, std::numbers::pi * 80.0 / 100.0 + 100.0 / 1000.0, 1e-9);
}

TEST(CircularMove, DegenerateCirclesAreRefused) {
    const Eigen::Vector3d p0(0, 0, 0), p1(50, 0, 0), p2(100, 0, 0);
    EXPECT_CELLFRAME_ERROR((void)cf::circle_through(p0, p1, p2), ErrorCode::CollinearPoints,
                           {"from the line", "linear move"});
    EXPECT_CELLFRAME_ERROR((void)cf::circle_through(p0, p0, p2), ErrorCode::CoincidentPoints, {"apart", "via point"});
    const cf::CircleArc arc = cf::circle_through(p0, {50, 50, 0}, p2);
    EXPECT_NEAR(arc.radius_mm, 50.0, 1e-12);
    EXPECT_VEC_NEAR(arc.centre, Eigen::Vector3d(50, 0, 0), 1e-12);
    EXPECT_NEAR(arc.angle_via, std::numbers::pi / 2, 1e-12);
    EXPECT_NEAR(arc.angle_end, std::numbers::pi, 1e-12);
    const cf::Robot lr = cf::robots::fanuc_lrmate_200id();
    const Joints start{0, 0, 0, 0, -90, 0};
    const cf::Pose a = lr.forward(start);
    EXPECT_CELLFRAME_ERROR((void)cf::plan_circular_move(lr, start, cf::Pose::from_translation({50, 0, 0}) * a,
                                                        cf::Pose::from_translation({100, 0, 0}) * a),
                           ErrorCode::CollinearPoints, {"via point"});
}
