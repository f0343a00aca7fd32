// The DH / modified-DH chain (kinematics/dh_chain.hpp): the chain of each preset agrees with the
// OPW forward kinematics; every parameter acts where it says; error paths.

#include <cellframe/kinematics/dh_chain.hpp>
#include <cellframe/kinematics/robot.hpp>
#include <cellframe/kinematics/robots.hpp>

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
using cf::testing::random_joints;

namespace {
using cf::testing::Preset;
class KinematicsPreset : public ::testing::TestWithParam<Preset> {};
}  // namespace

// ---- OPW against the DH chain --------------------------------------------------------------------

TEST_P(KinematicsPreset, OpwForwardAgreesWithDhAndModifiedDhChains) {
    const cf::Robot robot = GetParam().make();
    const cf::DhChain mdh = cf::dh_chain_of(robot, cf::DhConvention::Modified);
    const cf::DhChain sdh = cf::dh_chain_of(robot, cf::DhConvention::Standard);
    std::mt19937_64 rng(cf::testing::default_seed + 2);
    for (int i = 0; i < 20000; ++i) {
        Joints q = random_joints(robot, rng);
        if (i % 2 == 1) {
            for (double& v : q) v = std::uniform_real_distribution<double>(-720.0, 720.0)(rng);  // any values
        }
        const cf::Pose T = robot.forward(q);
        ASSERT_POSE_NEAR(cf::forward(mdh, q), T, 1e-9, 1e-9) << "case " << i;
        ASSERT_POSE_NEAR(cf::forward(sdh, q), T, 1e-9, 1e-9) << "case " << i;
    }
}

TEST(DhChain, ParametersArePerturbableAndActWhereTheySay) {
    const cf::Robot robot = cf::robots::fanuc_lrmate_200id();
    const Joints q{0, 0, 0, 0, 0, 0};
    const cf::Pose T0 = robot.forward(q);
    cf::DhChain chain = cf::dh_chain_of(robot);
    chain.joints[0].d_mm += 1.0;  // J2 one mm higher: everything rises by 1 mm
    EXPECT_VEC_NEAR(cf::forward(chain, q).translation(), T0.translation() + Eigen::Vector3d(0, 0, 1), 1e-12);
    chain = cf::dh_chain_of(robot);
    chain.joints[2].a_mm += 2.0;  // upper arm 2 mm longer (vertical at zero)
    EXPECT_VEC_NEAR(cf::forward(chain, q).translation(), T0.translation() + Eigen::Vector3d(0, 0, 2), 1e-12);
    chain = cf::dh_chain_of(robot);
    chain.joints[1].theta_offset_deg += 0.01;  // J2 zero offset: the flange swings forward about J2
    const double arm = 365.0;                  // height of the flange above J2
    EXPECT_NEAR(cf::forward(chain, q).translation().x() - T0.translation().x(), arm * cf::deg_to_rad(0.01), 1e-5);
    // Hayati's β about y of joint 3 (J2 ∥ J3): β = 0 is plain DH; β tilts the J3 axis, which
    // moves the flange sideways (along Y) when J3 is then turned.
    chain = cf::dh_chain_of(robot);
    EXPECT_POSE_NEAR(cf::forward(chain, q), T0, 1e-12, 1e-12);
    chain.joints[2].beta_deg = 0.1;
    const Joints q3{0, 0, 30, 0, 0, 0};
    const double dy = cf::forward(chain, q3).translation().y() - robot.forward(q3).translation().y();
    EXPECT_GT(std::abs(dy), 0.1);
    // the chain's root (base_T_chain) and tool transform (last_T_flange) apply where they should
    chain = cf::dh_chain_of(robot);
    chain.base_T_chain = cf::Pose::from_translation({10, 20, 30}) * chain.base_T_chain;
    chain.last_T_flange = cf::Pose::from_translation({0, 0, 100});
    EXPECT_POSE_NEAR(cf::forward(chain, q),
                     cf::Pose::from_translation({10, 20, 30}) * T0 * cf::Pose::from_translation({0, 0, 100}), 1e-12,
                     1e-12);
    const auto frames = cf::link_frames(chain, q);
    ASSERT_EQ(frames.size(), 7u);
    EXPECT_POSE_NEAR(frames[5], cf::Pose::from_translation({10, 20, 30}) * T0, 1e-12, 1e-12);
}

TEST(DhChain, ForwardIsTheLastOfTheLinkFrames) {
    // forward() multiplies the links without building the frames; link_frames() builds them: the
    // same product in the same order, so the same pose to the last bit, for both conventions
    const cf::Robot robot = cf::robots::fanuc_m10ia();
    std::mt19937_64 rng(cf::testing::default_seed + 3);
    for (const auto convention : {cf::DhConvention::Modified, cf::DhConvention::Standard}) {
        cf::DhChain chain = cf::dh_chain_of(robot, convention);
        chain.joints[2].beta_deg = 0.2;
        chain.last_T_flange = cf::Pose::from_xyzwpr({1, 2, 90, 3, -4, 5});
        for (int i = 0; i < 200; ++i) {
            const Joints q = random_joints(robot, rng);
            const std::vector<cf::Pose> frames = cf::link_frames(chain, q);
            ASSERT_EQ(frames.size(), 7u);
            const cf::Pose T = cf::forward(chain, q);
            EXPECT_EQ(T.matrix(), frames.back().matrix()) << "case " << i;
        }
    }
}

TEST(DhChain, ErrorPaths) {
    const cf::Robot robot = cf::robots::fanuc_lrmate_200id();
    cf::DhChain chain = cf::dh_chain_of(robot);
    const std::vector<double> five{0, 0, 0, 0, 0};
    EXPECT_CELLFRAME_ERROR((void)cf::forward(chain, five), ErrorCode::SizeMismatch, {"6 joints", "5 joint values"});
    EXPECT_CELLFRAME_ERROR((void)cf::link_frames(chain, five), ErrorCode::SizeMismatch, {"6 joints", "5 joint values"});
    const Joints nan_q{0, 0, std::nan(""), 0, 0, 0};
    EXPECT_CELLFRAME_ERROR((void)cf::forward(chain, nan_q), ErrorCode::NonFinite, {"J3", "finite"});
    chain.joints[3].direction = 2;
    EXPECT_CELLFRAME_ERROR((void)cf::forward(chain, Joints{}), ErrorCode::InvalidArgument, {"DH joint 4", "+1 or -1"});
    cf::DhChain small;
    small.j2_j3_coupled = true;
    small.joints.resize(2);
    const std::vector<double> two{0, 0};
    EXPECT_CELLFRAME_ERROR((void)cf::forward(small, two), ErrorCode::InvalidArgument, {"at least 3 joints"});
    // link parameters: never a NaN pose, never a silent overflow
    chain = cf::dh_chain_of(robot);
    chain.joints[0].a_mm = std::nan("");
    EXPECT_CELLFRAME_ERROR((void)cf::forward(chain, Joints{}), ErrorCode::NonFinite, {"DH joint 1", "a_mm = NaN"});
    chain = cf::dh_chain_of(robot);
    chain.joints[2].d_mm = 2e6;
    EXPECT_CELLFRAME_ERROR((void)cf::link_frames(chain, Joints{}), ErrorCode::OutOfRange,
                           {"DH joint 3", "d_mm = 2e+06"});
    chain = cf::dh_chain_of(robot);
    chain.joints[4].beta_deg = std::numeric_limits<double>::infinity();
    EXPECT_CELLFRAME_ERROR((void)cf::forward(chain, Joints{}), ErrorCode::NonFinite, {"DH joint 5", "beta_deg"});
    chain = cf::dh_chain_of(robot);
    chain.joints[5].theta_offset_deg = -3e6;
    EXPECT_CELLFRAME_ERROR((void)cf::forward(chain, Joints{}), ErrorCode::OutOfRange,
                           {"DH joint 6", "theta_offset_deg"});
}

INSTANTIATE_TEST_SUITE_P(Presets, KinematicsPreset, ::testing::ValuesIn(cf::testing::presets),
                         [](const ::testing::TestParamInfo<Preset>& param_info) {
                             return std::string(param_info.param.name);
                         });
