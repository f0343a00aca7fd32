// Kinematics benchmarks, cellframe paired with KDL on the same arm (LR Mate 200iD) in the same
// binary: closed-form all-solutions IK (goal ≤ 0.6 µs per pose), FK (goal ≤ 0.1 µs), KDL's
// recursive FK and its numerical IK (Levenberg–Marquardt, ChainIkSolverPos_LMA). The KDL chain is
// the standard-DH chain of the robot in the OPW model angles (radians), with the chain's root offset
// (base_T_chain).
// Run: cmake --build build --target bench_kinematics_kdl && build/tests/benchmarks/bench_kinematics_kdl

#include <benchmark/benchmark.h>

#include <cellframe/detail/atan2.hpp>
#include <cellframe/kinematics/dh_chain.hpp>
#include <cellframe/kinematics/robot.hpp>
#include <cellframe/kinematics/robots.hpp>

#include <kdl/chain.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainiksolverpos_lma.hpp>
#include <kdl/frames.hpp>

#include "opw_textbook.hpp"

#include <cmath>
#include <cstdint>
#include <random>
#include <string>
#include <utility>
#include <vector>

namespace cf = cellframe;

namespace {

const cf::Robot& robot() {
    static const cf::Robot r = cf::robots::fanuc_lrmate_200id();
    return r;
}

std::vector<cf::Joints> random_joint_sets(std::size_t n) {
    std::mt19937_64 rng(20261212);
    std::vector<cf::Joints> out(n);
    const auto& lim = robot().model().limits;
    for (auto& q : out) {
        for (std::size_t i = 0; i < 6; ++i)
            q[i] = std::uniform_real_distribution<double>(lim.min_deg[i], lim.max_deg[i])(rng);
    }
    return out;
}

// KDL chain: the root offset base_T_chain, then standard DH links in model angles θ (joint value = θ − offset).
KDL::Chain kdl_chain() {
    const cf::DhChain dh = cf::dh_chain_of(robot(), cf::DhConvention::Standard);
    KDL::Chain chain;
    const Eigen::Vector3d t = dh.base_T_chain.translation();
    chain.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::None), KDL::Frame(KDL::Vector(t.x(), t.y(), t.z()))));
    for (const auto& j : dh.joints) {
        chain.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::RotZ),
                                      KDL::Frame::DH(j.a_mm, cf::deg_to_rad(j.alpha_deg), j.d_mm, 0.0)));
    }
    return chain;
}

KDL::JntArray kdl_angles(const cf::Joints& q) {
    const auto th = robot().model_angles_rad(q);
    const cf::DhChain dh = cf::dh_chain_of(robot(), cf::DhConvention::Standard);
    KDL::JntArray a(6);
    for (unsigned i = 0; i < 6; ++i)
        a(i) = th[i] + cf::deg_to_rad(dh.joints[i].theta_offset_deg - robot().model().mapping.offset_deg[i]);
    return a;
}

void BM_cellframe_forward(benchmark::State& state) {
    const auto qs = random_joint_sets(1024);
    std::size_t i = 0;
    for (auto _ : state) {
        benchmark::DoNotOptimize(robot().forward(qs[i++ & 1023]));
    }
}
BENCHMARK(BM_cellframe_forward);

void BM_cellframe_inverse_all_solutions(benchmark::State& state) {
    const auto qs = random_joint_sets(1024);
    std::vector<cf::Pose> poses;
    for (const auto& q : qs) poses.push_back(robot().forward(q));
    std::size_t i = 0;
    for (auto _ : state) {
        benchmark::DoNotOptimize(robot().inverse(poses[i++ & 1023]));
    }
}
BENCHMARK(BM_cellframe_inverse_all_solutions);

void BM_kdl_forward(benchmark::State& state) {
    const KDL::Chain chain = kdl_chain();
    KDL::ChainFkSolverPos_recursive fk(chain);
    const auto qs = random_joint_sets(1024);
    std::vector<KDL::JntArray> as;
    for (const auto& q : qs) as.push_back(kdl_angles(q));
    // sanity: KDL agrees with cellframe (the benchmark compares the same arm)
    KDL::Frame f;
    fk.JntToCart(as[0], f);
    const cf::Pose T = robot().forward(qs[0]);
    if ((Eigen::Vector3d(f.p.x(), f.p.y(), f.p.z()) - T.translation()).norm() > 1e-6) {
        state.SkipWithError("KDL chain does not match the cellframe model");
        return;
    }
    std::size_t i = 0;
    for (auto _ : state) {
        fk.JntToCart(as[i++ & 1023], f);
        benchmark::DoNotOptimize(f);
    }
}
BENCHMARK(BM_kdl_forward);

void BM_kdl_inverse_lma_one_solution(benchmark::State& state) {
    const KDL::Chain chain = kdl_chain();
    KDL::ChainFkSolverPos_recursive fk(chain);
    KDL::ChainIkSolverPos_LMA ik(chain, 1e-9, 500, 1e-12);
    const auto qs = random_joint_sets(256);
    std::vector<KDL::Frame> targets;
    std::vector<KDL::JntArray> seeds;
    std::mt19937_64 rng(7);
    std::normal_distribution<double> noise(0.0, 0.05);  // seed 0.05 rad (3°) from the answer
    for (const auto& q : qs) {
        KDL::JntArray a = kdl_angles(q);
        KDL::Frame f;
        fk.JntToCart(a, f);
        targets.push_back(f);
        for (unsigned j = 0; j < 6; ++j) a(j) += noise(rng);
        seeds.push_back(a);
    }
    KDL::JntArray out(6);
    std::size_t i = 0;
    for (auto _ : state) {
        const std::size_t k = i++ & 255;
        benchmark::DoNotOptimize(ik.CartToJnt(seeds[k], targets[k], out));
    }
}
BENCHMARK(BM_kdl_inverse_lma_one_solution);

// The atan2 of the IK inner loop (detail::atan2_fast, ≤ 3 ulp) against glibc's
// std::atan2, on the same 1024 seeded pairs in every octant.
std::vector<std::pair<double, double>> random_pairs() {
    std::mt19937_64 rng(20261212);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    std::vector<std::pair<double, double>> v(1024);
    for (auto& p : v) p = {u(rng), u(rng)};
    return v;
}

void BM_atan2_std(benchmark::State& state) {
    const auto v = random_pairs();
    std::size_t i = 0;
    for (auto _ : state) {
        const auto& p = v[i++ & 1023];
        benchmark::DoNotOptimize(std::atan2(p.first, p.second));
    }
}
BENCHMARK(BM_atan2_std);

void BM_atan2_cellframe_fast(benchmark::State& state) {
    const auto v = random_pairs();
    std::size_t i = 0;
    for (auto _ : state) {
        const auto& p = v[i++ & 1023];
        benchmark::DoNotOptimize(cf::detail::atan2_fast(p.first, p.second));
    }
}
BENCHMARK(BM_atan2_cellframe_fast);

// ---- all-solution IK against the textbook OPW solver, per arm (issue 17) ------------------------
// The same 1024 seeded poses per arm (FK of joints uniform in ±180°) for both: the textbook solver
// of opw_textbook.hpp (the paper's equations, no CONFIG, no limits) and Robot::inverse (CONFIG,
// limits, joint windows). Arms: opw_kinematics' six parameter sets and six random OPW arms
// (opw_textbook::comparison_arms). Run interleaved for a fair ratio on a loaded machine:
//   bench_kinematics_kdl --benchmark_filter=IK_ --benchmark_repetitions=10 \
//     --benchmark_enable_random_interleaving=true --benchmark_report_aggregates_only=true

struct ArmPoses {
    opw_textbook::Arm arm;
    std::vector<cf::Pose> poses;
    std::vector<Eigen::Matrix3d> R;
    std::vector<Eigen::Vector3d> p;
};

const std::vector<ArmPoses>& arm_poses() {
    static const std::vector<ArmPoses> all = [] {
        std::vector<ArmPoses> v;
        unsigned long long seed = 1;
        for (auto& a : opw_textbook::comparison_arms()) {
            ArmPoses ap{a, {}, {}, {}};
            for (const auto& q : opw_textbook::random_joints(1024, 20261215 + seed++)) {
                const cf::Pose T = ap.arm.robot.forward(q);
                ap.poses.push_back(T);
                ap.R.push_back(T.rotation());
                ap.p.push_back(T.translation());
            }
            v.push_back(std::move(ap));
        }
        return v;
    }();
    return all;
}

void BM_IK_textbook(benchmark::State& state, std::size_t arm) {
    const ArmPoses& ap = arm_poses()[arm];
    opw_textbook::Solutions out;
    std::size_t i = 0;
    for (auto _ : state) {
        const std::size_t k = i++ & 1023;
        opw_textbook::inverse(ap.arm.params, ap.R[k], ap.p[k], out);
        benchmark::DoNotOptimize(out);
        benchmark::ClobberMemory();
    }
}

void BM_IK_cellframe(benchmark::State& state, std::size_t arm) {
    const ArmPoses& ap = arm_poses()[arm];
    std::size_t i = 0;
    for (auto _ : state) {
        benchmark::DoNotOptimize(ap.arm.robot.inverse(ap.poses[i++ & 1023]));
    }
}

const int registered_ik_per_arm = [] {
    for (std::size_t a = 0; a < arm_poses().size(); ++a) {
        const std::string& id = arm_poses()[a].arm.id;
        benchmark::RegisterBenchmark(("IK_textbook/" + id).c_str(), BM_IK_textbook, a);
        benchmark::RegisterBenchmark(("IK_cellframe/" + id).c_str(), BM_IK_cellframe, a);
    }
    return 0;
}();

// ---- batches: Robot::inverse_batch / forward_batch against the per-pose loop (1024 poses) -------
// items_per_second = poses per second; the time per iteration is that of 1024 poses.

void BM_IK_loop_1024(benchmark::State& state, std::size_t arm) {
    const ArmPoses& ap = arm_poses()[arm];
    std::vector<cf::IkSolutions> out(ap.poses.size());
    for (auto _ : state) {
        for (std::size_t i = 0; i < ap.poses.size(); ++i) out[i] = ap.arm.robot.inverse(ap.poses[i]);
        benchmark::DoNotOptimize(out.data());
        benchmark::ClobberMemory();
    }
    state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * 1024);
}

void BM_IK_batch_1024(benchmark::State& state, std::size_t arm) {
    const ArmPoses& ap = arm_poses()[arm];
    cf::IkBatchResult out;
    for (auto _ : state) {
        ap.arm.robot.inverse_batch(ap.poses, out);
        benchmark::DoNotOptimize(out.joints_deg.data());
        benchmark::ClobberMemory();
    }
    state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * 1024);
}

void BM_FK_loop_1024(benchmark::State& state) {
    const auto qs = random_joint_sets(1024);
    std::vector<cf::Pose> out(qs.size());
    for (auto _ : state) {
        for (std::size_t i = 0; i < qs.size(); ++i) out[i] = robot().forward(qs[i]);
        benchmark::DoNotOptimize(out.data());
        benchmark::ClobberMemory();
    }
    state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * 1024);
}
BENCHMARK(BM_FK_loop_1024);

void BM_FK_batch_1024(benchmark::State& state) {
    const auto qs = random_joint_sets(1024);
    std::vector<cf::Pose> out(qs.size());
    for (auto _ : state) {
        robot().forward_batch(qs, out);
        benchmark::DoNotOptimize(out.data());
        benchmark::ClobberMemory();
    }
    state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * 1024);
}
BENCHMARK(BM_FK_batch_1024);

const int registered_batches = [] {
    for (std::size_t a : {std::size_t{0}, std::size_t{11}}) {  // IRB2400 and random arm 6
        const std::string& id = arm_poses()[a].arm.id;
        benchmark::RegisterBenchmark(("IK_loop_1024/" + id).c_str(), BM_IK_loop_1024, a);
        benchmark::RegisterBenchmark(("IK_batch_1024/" + id).c_str(), BM_IK_batch_1024, a);
    }
    return 0;
}();

}  // namespace
