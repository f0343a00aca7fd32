// Closed-form inverse kinematics of the OPW arm (include/cellframe/kinematics/robot.hpp):
// Robot::inverse, solve (by CONFIG) and solve_nearest (nearest to a seed). The formulas are derived
// in docs/kinematics.md, section 1.

#include "cellframe/kinematics/robot.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <numbers>
#include <optional>
#include <string>

#include "angles.hpp"
#include "cellframe/core/error.hpp"
#include "cellframe/core/format.hpp"
#include "cellframe/detail/atan2.hpp"

namespace cellframe {

namespace {

/// wrap_deg for |a| < 1260 (into (−180, 180]) without floor or division: the inner loop of
/// inverse kinematics, whose values are bounded (|a| ≤ 900 there, see Robot::inverse_impl). The
/// turn k is a/360 rounded to the nearest integer by the 1.5·2⁵² trick (round-to-nearest, as
/// every build of the library uses: no -ffast-math); a − 360·k is exact below 1260, and the two
/// corrections fire only where a/360 lies within rounding of a half-integer, so their branches
/// are always predicted (where corrections one after another, k = 0, 1, 2, …, are a coin toss on
/// random targets). The result is exactly wrap_deg_fast's: both are the exact a − 360·k.
[[nodiscard]] inline double wrap_deg_small(double a) noexcept {
    constexpr double round_magic = 6755399441055744.0;  // 1.5·2⁵²: x + it − it rounds x to an integer
    const double k = (a * (1.0 / 360.0) + round_magic) - round_magic;
    double r = a - 360.0 * k;
    if (r > 180.0) [[unlikely]]
        r -= 360.0;
    if (r <= -180.0) [[unlikely]]
        r += 360.0;
    return r;
}

}  // namespace

// Where inverse_into puts each solution: an IkSolutions, or the pose's slots of an IkBatchResult.
struct Robot::SolutionsSink {
    IkSolutions& out;
    void add(const Joints& q, Wrist w, Elbow e, Arm a, bool within) const noexcept {
        IkSolution& s = out.append_unchecked();  // at most 2 × 2 × 2 = 8 solutions
        s.joints_deg = q;
        s.config.wrist = w;
        s.config.elbow = e;
        s.config.arm = a;
        s.config.turns = {0, 0, 0};  // every turn joint is wrapped into (−180, 180]
        s.within_limits = within;
    }
};

struct Robot::BatchSink {
    double* joints;        // 8 × 6 values of this pose
    Config* config;        // 8
    std::uint8_t* within;  // 8
    std::uint8_t count = 0;
    void add(const Joints& q, Wrist w, Elbow e, Arm a, bool ok) noexcept {
        std::copy(q.begin(), q.end(), joints + 6 * count);
        config[count] = Config{w, e, a, {0, 0, 0}};
        within[count] = static_cast<std::uint8_t>(ok);
        ++count;
    }
};

IkSolutions Robot::inverse(const Pose& base_T_flange) const { return inverse_impl(base_T_flange, 0.0); }

IkSolutions Robot::inverse(const Pose& base_T_flange, const Joints& seed_deg) const {
    detail::require_joint_values(seed_deg, "the seed of inverse:");
    return inverse_impl(base_T_flange, model_angles_rad(seed_deg)[3]);
}

IkSolutions Robot::inverse_impl(const Pose& base_T_flange, double theta4_hint) const {
    IkSolutions out;
    SolutionsSink sink{out};
    inverse_into(base_T_flange, theta4_hint, sink);
    return out;
}

void Robot::inverse_batch(std::span<const Pose> base_T_flange, IkBatchResult& out) const {
    const std::size_t n = base_T_flange.size();
    // resize only allocates when the result grows: a result reused for batches of the same size
    // allocates nothing
    out.joints_deg.resize(n * IkBatchResult::slots * 6);
    out.config.resize(n * IkBatchResult::slots);
    out.within_limits.resize(n * IkBatchResult::slots);
    out.count.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        if (!detail::plausible_lengths(base_T_flange[i].translation())) [[unlikely]] {
            detail::fail_lengths(detail::message("the inverse-kinematics target ", i, " (base_T_flange) of the batch"),
                                 base_T_flange[i].translation().data(), 3);
        }
        BatchSink sink{out.joints_deg.data() + i * IkBatchResult::slots * 6,
                       out.config.data() + i * IkBatchResult::slots,
                       out.within_limits.data() + i * IkBatchResult::slots};
        inverse_into(base_T_flange[i], 0.0, sink);
        out.count[i] = sink.count;
        // the unused slots: zeros, never stale values of an earlier batch
        std::fill(sink.joints + 6 * sink.count, sink.joints + 6 * IkBatchResult::slots, 0.0);
        std::fill(sink.config + sink.count, sink.config + IkBatchResult::slots, Config{});
        std::fill(sink.within + sink.count, sink.within + IkBatchResult::slots, std::uint8_t{0});
    }
}

IkSolution IkBatchResult::solution(std::size_t pose, std::size_t k) const {
    if (pose >= count.size() || k >= count[pose]) {
        detail::fail(ErrorCode::OutOfRange, "IkBatchResult::solution(", pose, ", ", k, "): the batch has ",
                     count.size(), " poses",
                     pose < count.size() ? detail::message(" and pose ", pose, " has ", int{count[pose]}, " solutions")
                                         : std::string(),
                     ": ask for a pose below size() and a solution below count[pose]");
    }
    IkSolution s;
    const std::size_t slot = pose * slots + k;
    std::copy_n(joints_deg.begin() + static_cast<std::ptrdiff_t>(slot * 6), 6, s.joints_deg.begin());
    s.config = config[slot];
    s.within_limits = within_limits[slot] != 0;
    return s;
}

template <class Sink>
void Robot::inverse_into(const Pose& base_T_flange, double theta4_hint, Sink& out) const {
    // Speed matters here (docs/performance.md): 19 atan2 per pose for b = 0 (20 otherwise), with
    // detail::atan2_fast (≤ 3 ulp), and no sin/cos. cos/sin of θ1 and of θ2+θ3 follow from the
    // geometry by the angle-sum identities; the second elbow and shoulder solutions reuse the
    // first's angles (ε → −ε, γ → −γ, θ1 → θ1 + π).
    // A Pose is finite and rigid by construction; only a product of poses can lie beyond the
    // plausibility limit (whose squares would overflow far out): refused, never NaN solutions.
    if (!detail::plausible_lengths(base_T_flange.translation())) [[unlikely]] {
        detail::fail_lengths("the inverse-kinematics target (base_T_flange)", base_T_flange.translation().data(), 3);
    }
    const auto& g = model_.geometry;
    constexpr double pi = std::numbers::pi;
    const Pose foot_T_flange = foot_T_base_ * base_T_flange;
    const Eigen::Matrix3d& R = foot_T_flange.rotation();
    const Eigen::Vector3d C = foot_T_flange.translation() - g.c4 * R.col(2);  // foot_p_wrist
    const double rho2 = C.x() * C.x() + C.y() * C.y();
    double n2 = rho2 - g.b * g.b;
    if (n2 < 0.0) {
        // inside the cylinder of radius |b| around J1: no shoulder angle exists, except within
        // rounding of its surface (the shoulder singularity of an offset arm), which is on it
        if (n2 < -tol::ik_shoulder_slack * (g.b * g.b)) return;
        n2 = 0.0;
    }
    const double n = std::sqrt(n2);
    const double v = C.z() - g.c1;
    // θ4 at a wrist singularity, in [−π, π] (std::remainder only when needed: it is slow)
    const double hint = std::abs(theta4_hint) <= pi ? theta4_hint : detail::wrap_pi(theta4_hint);
    double th1_front = 0.0;
    for (int shoulder = 0; shoulder < 2; ++shoulder) {
        const double xp = shoulder == 0 ? n : -n;
        // θ1 = φ − β with (cos φ, sin φ) = (Cx, Cy)/ρ and (cos β, sin β) = (x', b)/ρ. On the J1 axis
        // itself (ρ = 0, so b = 0) θ1 is free: atan2 gives 0 or ±π.
        double c1 = 0.0, s1 = 0.0, th1 = 0.0;
        if (rho2 > 1e-200) {  // (1/ρ² stays finite and exact to rounding)
            const double inv_rho2 = 1.0 / rho2;
            c1 = (C.x() * xp + C.y() * g.b) * inv_rho2;
            s1 = (C.y() * xp - C.x() * g.b) * inv_rho2;
            th1 = (shoulder == 1 && g.b == 0.0) ? th1_front + pi : detail::atan2_fast(s1, c1);
        } else {  // on (or within 1e-100 mm of) the J1 axis: the general formula, with trigonometry
            th1 = std::atan2(C.y(), C.x()) - std::atan2(g.b, xp);
            c1 = std::cos(th1);
            s1 = std::sin(th1);
        }
        if (shoulder == 0) th1_front = th1;
        const double u = xp - g.a1;
        // The triangle upper arm c2, effective forearm k, distance d = |J2 → wrist centre|:
        // cos ε = (d² − c2² − k²)/(2 c2 k), written as 1 + cos ε = (d − |c2−k|)(d + |c2−k|)/(2 c2 k)
        // and 1 − cos ε = (c2+k − d)(c2+k + d)/(2 c2 k): each accurate to rounding where it is
        // small (the arm folded or stretched), where 1 − cos² of one cos ε loses half the digits
        // (an arm folded to 5e-5° of 180° lost 1e-8 mm that way).
        const double dist = std::sqrt(u * u + v * v);
        double one_plus = (dist - c2_minus_k_abs_) * (dist + c2_minus_k_abs_) * inv_two_c2k_;
        double one_minus = (c2_plus_k_ - dist) * (c2_plus_k_ + dist) * inv_two_c2k_;
        if (one_plus < -tol::ik_elbow_cos_slack || one_minus < -tol::ik_elbow_cos_slack)
            continue;  // |cos ε| > 1 + slack
        one_plus = std::max(one_plus, 0.0);
        one_minus = std::max(one_minus, 0.0);
        const double cos_eps = 0.5 * (one_plus - one_minus);
        const double sin_eps_abs = std::sqrt(one_plus * one_minus);
        const double eps_abs = detail::atan2_fast(sin_eps_abs, cos_eps);
        // θ2 = dir − γ: dir is the direction J2 → wrist centre from the vertical, γ the angle of the
        // effective forearm's end seen from J2 relative to the upper arm, (gx, gy) its components
        // (gx = c2 + k cos ε = (c2 − k) + k (1 + cos ε): no cancellation when folded).
        const double gx = c2_minus_k_ + k_ * one_plus, gy = k_ * sin_eps_abs;
        const double gamma_abs = detail::atan2_fast(gy, gx);
        const double dir = detail::atan2_fast(u, v);
        const double glen = std::sqrt(gx * gx + gy * gy);
        // cos/sin of (dir − ψ3) and of δ = |ε| − |γ|; θ2 + θ3 = (dir − ψ3) ± δ for the two elbows.
        // (below 1e-100 mm the squares lose precision: the angles' own cos/sin instead)
        const bool dist_ok = dist > 1e-100, glen_ok = glen > 1e-100;
        const double inv_dist = dist_ok ? 1.0 / dist : 0.0, inv_glen = glen_ok ? 1.0 / glen : 0.0;
        const double cdir = dist_ok ? v * inv_dist : std::cos(dir), sdir = dist_ok ? u * inv_dist : std::sin(dir);
        const double cg = glen_ok ? gx * inv_glen : std::cos(gamma_abs);
        const double sg = glen_ok ? gy * inv_glen : std::sin(gamma_abs);
        const double cdp = cdir * cos_psi3_ + sdir * sin_psi3_, sdp = sdir * cos_psi3_ - cdir * sin_psi3_;
        const double cdelta = cos_eps * cg + sin_eps_abs * sg, sdelta = sin_eps_abs * cg - cos_eps * sg;
        // Rows of (Rz(θ1)·Ry(θ2+θ3))ᵀ·R = Rz(θ4)·Ry(θ5)·Rz(θ6) (columns 0 and 2 are all that is
        // needed): row 0 = c23·A − s23·R.row(2), row 1 = B, row 2 = s23·A + c23·R.row(2).
        const double A0 = c1 * R(0, 0) + s1 * R(1, 0), A2 = c1 * R(0, 2) + s1 * R(1, 2);
        const double B0 = -s1 * R(0, 0) + c1 * R(1, 0), B2 = -s1 * R(0, 2) + c1 * R(1, 2);
        const Arm arm = arm_letter(xp);  // the letter rule of config_of, on the same x' (mm)
        // One elbow (sigma = ±1) and its two wrists. Written without data-dependent branches (the
        // letters, limits and windows by selections and masks), and unrolled by hand: with random
        // targets every such branch is a coin toss, and a mispredicted one costs ~15 cycles.
        const auto solve_elbow = [&](double sigma) {
            const double th2 = dir - sigma * gamma_abs;
            const double th3 = sigma * eps_abs - psi3_;
            const double c23 = cdp * cdelta - sigma * sdp * sdelta;
            const double s23 = sdp * cdelta + sigma * cdp * sdelta;
            const double w00 = c23 * A0 - s23 * R(2, 0), w02 = c23 * A2 - s23 * R(2, 2);
            const double w10 = B0, w12 = B2;
            const double w20 = s23 * A0 + c23 * R(2, 0), w22 = s23 * A2 + c23 * R(2, 2);
            const double s5 = std::sqrt(w02 * w02 + w12 * w12);  // components ≤ 1: no overflow
            const double th5 = detail::atan2_fast(s5, w22);
            const bool regular = s5 > tol::ik_wrist_sin;
            const double th4 = regular ? detail::atan2_fast(w12, w02) : hint;
            // θ6 from (Rz(θ4)·Ry(θ5))ᵀ·Rw = Rz(θ6): consistent with θ4 even where θ4 is noisy.
            const double inv_s5 = regular ? 1.0 / s5 : 0.0;
            const double c4 = regular ? w02 * inv_s5 : std::cos(th4);
            const double s4 = regular ? w12 * inv_s5 : std::sin(th4);
            const double m0 = c4 * w00 + s4 * w10;
            const double m1 = -s4 * w00 + c4 * w10;
            const double th6 = detail::atan2_fast(m1, w22 * m0 - s5 * w20);
            const Elbow elbow_l = elbow_letter(arm, sigma * sin_eps_abs);  // sin ε of this solution
            // Joint values wrapped into their windows without floor or division: every θ here lies
            // in [−2π, 2π] (atan2 results, sums or differences of two of them, or one plus π; the
            // hint is wrapped above), so |ik_scale·θ| ≤ 360 (720 for the coupled J3, two terms) and
            // with the shift in (−180, 180] the offset from the window centre is at most 900 in
            // magnitude: inside wrap_deg_small's 1260. J1..J3 are the same for both wrists.
            double q0 = rep_centre_[0] + wrap_deg_small(ik_scale_[0] * th1 + ik_shift_[0]);
            double q1 = rep_centre_[1] + wrap_deg_small(ik_scale_[1] * th2 + ik_shift_[1]);
            double u2 = ik_scale_[2] * th3 + ik_shift_[2];
            if (model_.mapping.j2_j3_coupled) u2 -= ik_scale_[1] * th2;  // a model constant: predicted
            double q2 = rep_centre_[2] + wrap_deg_small(u2);
            const bool arm_ok =
                (q0 >= lo_[0]) & (q0 <= hi_[0]) & (q1 >= lo_[1]) & (q1 <= hi_[1]) & (q2 >= lo_[2]) & (q2 <= hi_[2]);
            const auto emit = [&](double t4, double t5, double t6) {
                const double q3 = rep_centre_[3] + wrap_deg_small(ik_scale_[3] * t4 + ik_shift_[3]);
                const double q4 = rep_centre_[4] + wrap_deg_small(ik_scale_[4] * t5 + ik_shift_[4]);
                const double q5 = rep_centre_[5] + wrap_deg_small(ik_scale_[5] * t6 + ik_shift_[5]);
                // the flip letter from the J5 value returned, as config_of() does (wrap_deg_small
                // gives exactly wrap_deg_fast's value below 1260: both are the exact a − 360·k)
                const double j5 = j5_small_ ? wrap_deg_small(q4) : detail::wrap_deg_fast(q4);
                const bool within = arm_ok & (q3 >= lo_[3]) & (q3 <= hi_[3]) & (q4 >= lo_[4]) & (q4 <= hi_[4]) &
                                    (q5 >= lo_[5]) & (q5 <= hi_[5]);
                out.add(Joints{q0, q1, q2, q3, q4, q5}, wrist_letter(j5), elbow_l, arm, within);
            };
            emit(th4, th5, th6);
            emit(th4 + pi, -th5, th6 + pi);
        };
        solve_elbow(1.0);
        solve_elbow(-1.0);
    }
}

std::string Robot::reach_message(const Pose& base_T_flange) const {
    const auto& g = model_.geometry;
    const Pose foot_T_flange = foot_T_base_ * base_T_flange;
    const Eigen::Vector3d C = foot_T_flange.translation() - g.c4 * foot_T_flange.rotation().col(2);
    const double rho2 = C.x() * C.x() + C.y() * C.y();
    const double n = std::sqrt(std::max(0.0, rho2 - g.b * g.b));
    const double v = C.z() - g.c1;
    const double d_front = std::hypot(n - g.a1, v), d_back = std::hypot(-n - g.a1, v);
    const double d = std::min(d_front, d_back);
    const double reach = g.c2 + k_, inner = std::abs(g.c2 - k_);
    if (rho2 < g.b * g.b) {
        return detail::message("the wrist centre is ", format_number(std::sqrt(rho2)),
                               " mm from the J1 axis, inside the offset b = ", g.b, " mm of ", model_.name,
                               ": move the target away from the J1 axis");
    }
    if (d > reach) {
        return detail::message("the wrist centre (flange minus c4 along the tool z) is ", format_number(d),
                               " mm from the J2 axis but ", model_.name, " reaches at most ", format_number(reach),
                               " mm: move the target ", format_number(d - reach), " mm closer to the robot");
    }
    return detail::message("the wrist centre is ", format_number(std::max(d_front, d_back)), " / ", format_number(d),
                           " mm from the J2 axis but ", model_.name, " cannot fold closer than ", format_number(inner),
                           " mm: move the target away from the shoulder");
}

Joints Robot::solve(const Pose& base_T_flange, const Config& config) const {
    const IkSolutions all = inverse(base_T_flange);
    if (all.empty()) {
        throw Error(ErrorCode::Unreachable, "the pose is unreachable: " + reach_message(base_T_flange));
    }
    const IkSolution* match = nullptr;
    for (const auto& s : all) {
        if (s.config.wrist == config.wrist && s.config.elbow == config.elbow && s.config.arm == config.arm) {
            match = &s;
            break;
        }
    }
    if (match == nullptr) {
        std::string reachable;
        for (const auto& s : all) {
            if (!reachable.empty()) reachable += "', '";
            Config c = s.config;
            c.turns = {0, 0, 0};
            reachable += c.to_string();
        }
        // at a singularity two letters of a field coincide (the rule of config_of): say so
        bool shoulder = false, elbow = false, wrist = false;
        for (const auto& s : all) {
            const SingularityDistances d = singularity_distances(s.joints_deg);
            shoulder = shoulder || d.shoulder_mm <= tol::config_shoulder_mm;
            elbow = elbow || std::sin(deg_to_rad(d.elbow_deg)) <= tol::config_elbow_sin;
            wrist = wrist || d.wrist_deg <= tol::config_wrist_deg;
        }
        std::string note;
        if (shoulder) note += "; the wrist centre is on the J1 axis, where front and back coincide (it counts as T)";
        if (elbow) note += "; the arm is stretched or folded, where up and down coincide (it counts as U)";
        if (wrist) note += "; J5 is 0 or 180 deg, where the flip letter is that of J5 = 0 (N) or 180";
        detail::fail(ErrorCode::Unreachable, "the pose is not reachable with CONFIG '", config.to_string(), "' on ",
                     model_.name, "; it is reachable with '", reachable, "' (turns as needed)", note,
                     ": choose one of these or move the target");
    }
    Joints q = match->joints_deg;
    for (std::size_t k = 0; k < 3; ++k) {
        const auto j = static_cast<std::size_t>(model_.config_convention.turn_joints[k]);
        q[j] = wrap_deg(q[j]) + 360.0 * config.turns[k];
    }
    try {
        check_limits(q);
    } catch (const Error& e) {
        throw Error(ErrorCode::JointLimit, detail::message("with CONFIG '", config.to_string(), "' ", e.what()));
    }
    return q;
}

IkSolution Robot::solve_nearest(const Pose& base_T_flange, const Joints& seed) const {
    detail::require_joint_values(seed, "the seed of solve_nearest:");
    // the path of inverse(pose, seed): J4 of the seed at a wrist singularity
    const IkSolutions all = inverse_impl(base_T_flange, model_angles_rad(seed)[3]);
    if (all.empty()) {
        throw Error(ErrorCode::Unreachable, "the pose is unreachable: " + reach_message(base_T_flange));
    }
    std::optional<IkSolution> best;
    double best_cost = 0.0;
    std::string worst_limit;
    for (const auto& s : all) {
        Joints q = s.joints_deg;
        bool ok = true;
        for (std::size_t i = 0; i < 6; ++i) {
            const double lo = model_.limits.min_deg[i] - tol::joint_limit_deg;
            const double hi = model_.limits.max_deg[i] + tol::joint_limit_deg;
            double v = seed[i] + wrap_deg(q[i] - seed[i]);  // the turn nearest the seed
            if (v > hi) v -= 360.0 * std::ceil((v - hi) / 360.0);
            if (v < lo) v += 360.0 * std::ceil((lo - v) / 360.0);
            if (v > hi) {
                ok = false;
                if (worst_limit.empty()) {
                    worst_limit = detail::message("J", i + 1, " = ", format_number(seed[i] + wrap_deg(q[i] - seed[i])),
                                                  " deg (CONFIG '", s.config.to_string(), "') lies outside ",
                                                  format_number(model_.limits.min_deg[i]), " .. ",
                                                  format_number(model_.limits.max_deg[i]), " deg");
                }
                break;
            }
            q[i] = v;
        }
        if (!ok) continue;
        double cost = 0.0;
        for (std::size_t i = 0; i < 6; ++i) cost = std::max(cost, std::abs(q[i] - seed[i]) / model_.max_speed_deg_s[i]);
        if (!best || cost < best_cost) {
            best = IkSolution{q, config_of(q), true};
            best_cost = cost;
        }
    }
    if (!best) {
        detail::fail(ErrorCode::JointLimit, "every inverse-kinematics solution of the pose exceeds a joint limit of ",
                     model_.name, ", e.g. ", worst_limit, ": move the target or the robot's base");
    }
    return *best;
}

}  // namespace cellframe
