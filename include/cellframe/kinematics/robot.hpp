#pragma once
/// \file kinematics/robot.hpp
/// The robot model and its kinematics (chapter §2, Eq. 4): the OPW model of 6-axis arms with a
/// spherical wrist (Brandstötter, Angerer, Hofbaur 2014) with forward kinematics and closed-form
/// inverse kinematics returning every solution; FANUC joint conventions (J2/J3 coupling); FANUC
/// CONFIG (flip, elbow, front/back, turn numbers); singularity distances; joint limits.
///
/// The rest of the kinematics module: kinematics/dh_chain.hpp (a general DH / modified-DH chain
/// with perturbable parameters, for calibration), kinematics/representation.hpp (joint ↔ Cartesian
/// in a UF/UT, the pendant's "Representation"), kinematics/robots.hpp (presets of real arms) and
/// kinematics/motion.hpp (J, L, C moves).
///
/// Conventions: lengths mm, user-facing angles degrees, radians only inside. Joint values are
/// "as the controller shows them" (FANUC: J3 measured from the horizontal). Poses are
/// base_T_flange: the flange (Def_TCP, UT 0) in the robot's base frame `base` (R; FANUC calls it
/// the World frame, UF 0).

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "cellframe/core/pose.hpp"
#include "cellframe/core/tolerances.hpp"
#include "cellframe/frames/point.hpp"

namespace cellframe {

/// Six joint values, degrees, as the controller shows them (J1..J6).
using Joints = std::array<double, 6>;

/// OPW geometric parameters (Brandstötter, Angerer, Hofbaur 2014, Fig. 1), mm. In the model's zero
/// position the J1 axis is the z axis of the model frame `foot`, J2 sits at (a1, b, c1) — b along
/// the J2 axis —, the upper arm of length c2 points straight up to J3, the forearm has the lateral
/// offset a2 (perpendicular to it, in the arm plane) and the length c3 from the J3 axis to the
/// wrist centre along the J4 axis, and the flange is c4 beyond the wrist centre along the J6 axis.
struct OpwGeometry {
    double a1 = 0.0;  ///< J1 axis → J2 axis, horizontal, mm
    double a2 = 0.0;  ///< forearm offset (J3 axis → J4 axis, perpendicular to J4), mm (FANUC: negative = up)
    double b = 0.0;   ///< lateral offset along the J2 axis, mm
    double c1 = 0.0;  ///< foot → J2 axis height, mm
    double c2 = 0.0;  ///< J2 → J3 (upper arm), mm
    double c3 = 0.0;  ///< J3 → wrist centre along J4, mm
    double c4 = 0.0;  ///< wrist centre → flange along J6, mm
};

/// How the controller's joint values map onto the model angles of the OPW model:
///   u = J, except u3 = J3 + J2 when j2_j3_coupled (FANUC),
///   θ_i = sign_i · u_i + offset_deg_i   (degrees).
/// FANUC measures J3 from the horizontal, independent of J2: the kinematic elbow angle is then
/// θ3 = −(J2 + J3) + 90° (derivation in docs/kinematics.md).
struct JointMapping {
    std::array<double, 6> offset_deg{0, 0, 0, 0, 0, 0};
    std::array<int, 6> sign{1, 1, 1, 1, 1, 1};
    bool j2_j3_coupled = false;
};

/// Joint limits, degrees, as the controller shows them.
struct JointLimits {
    Joints min_deg{-180, -180, -180, -180, -180, -180};
    Joints max_deg{180, 180, 180, 180, 180, 180};
};

/// Which joints the three CONFIG turn numbers belong to (0-based joint indices) and the sense of
/// the flip letter. The one table of the CONFIG mapping is documented at Robot::config_of().
struct ConfigConvention {
    std::array<int, 3> turn_joints{0, 3, 5};  ///< J1, J4, J6 (see docs/kinematics.md for the evidence)
    bool flip_when_j5_positive = true;        ///< F when J5 ∈ (0, 180], N when J5 ∈ (−180, 0]
};

/// Everything that defines a robot arm; a plain struct, checked when a Robot is made from it.
struct RobotModel {
    std::string name;
    OpwGeometry geometry;
    JointMapping mapping;
    JointLimits limits;
    Joints max_speed_deg_s{360, 360, 360, 360, 360, 360};         ///< per joint at 100 %
    Joints max_accel_deg_s2{1800, 1800, 1800, 1800, 1800, 1800};  ///< per joint (estimates, see presets)
    /// base_T_foot: the OPW model frame `foot` (J1 axis = z, origin at the foot) in the robot's base
    /// frame. FANUC: the base frame has its origin on J1 at the height of J2, so base_T_foot = Tz(−c1).
    Pose base_T_foot;
    ConfigConvention config_convention;
};

/// One inverse-kinematics solution: joint values as the controller shows them, its CONFIG, and
/// whether every joint is within the robot's limits.
struct IkSolution {
    Joints joints_deg{};
    Config config;
    bool within_limits = false;
};

/// Up to eight solutions without heap allocation; iterate with range-for.
class IkSolutions {
public:
    [[nodiscard]] std::size_t size() const noexcept { return count_; }
    [[nodiscard]] bool empty() const noexcept { return count_ == 0; }
    [[nodiscard]] const IkSolution* begin() const noexcept { return items_.data(); }
    [[nodiscard]] const IkSolution* end() const noexcept { return items_.data() + count_; }
    [[nodiscard]] const IkSolution& operator[](std::size_t i) const noexcept { return items_[i]; }
    void push_back(const IkSolution& s) noexcept {
        if (count_ < items_.size()) items_[count_++] = s;
    }

private:
    friend class Robot;
    // The next slot, filled in place by inverse kinematics (building an IkSolution on the stack and
    // copying it costs a store-forwarding stall per solution). Precondition: size() < 8.
    IkSolution& append_unchecked() noexcept { return items_[count_++]; }

    std::array<IkSolution, 8> items_{};
    std::size_t count_ = 0;
};

/// The solutions of a batch of poses (Robot::inverse_batch), in contiguous arrays with 8 slots per
/// pose, ready to be viewed as arrays (NumPy: joints_deg as shape (n, 8, 6)):
///
///   | array           | size  | element [...]                                                   |
///   |-----------------|-------|-----------------------------------------------------------------|
///   | `count`         | n     | [i]: number of solutions of pose i, 0 (unreachable) … 8          |
///   | `joints_deg`    | n·8·6 | [(8·i + k)·6 + j]: joint j (J1..J6, degrees) of solution k      |
///   | `config`        | n·8   | [8·i + k]: CONFIG of solution k (turns 0, as Robot::inverse)    |
///   | `within_limits` | n·8   | [8·i + k]: 1 when every joint is within the limits, else 0      |
///
/// Solution k < count[i] of pose i is exactly inverse(pose i)[k] (same order, values, CONFIG and
/// flag); slots k ≥ count[i] hold zeros. Reuse one result for many batches: its arrays only
/// allocate when a batch is larger than every earlier one.
struct IkBatchResult {
    static constexpr std::size_t slots = 8;  ///< solution slots per pose
    std::vector<double> joints_deg;
    std::vector<Config> config;
    std::vector<std::uint8_t> within_limits;
    std::vector<std::uint8_t> count;

    /// Number of poses.
    [[nodiscard]] std::size_t size() const noexcept { return count.size(); }
    /// Solution k of pose i as an IkSolution. Throws Error(OutOfRange) for i ≥ size() or
    /// k ≥ count[i].
    [[nodiscard]] IkSolution solution(std::size_t pose, std::size_t k) const;
};

/// Distances of a joint set to the three singularities of the OPW arm.
struct SingularityDistances {
    double wrist_deg = 0.0;    ///< |J5| to the nearest of 0°/180° (J4 and J6 axes aligned)
    double shoulder_mm = 0.0;  ///< wrist centre to the J1 axis (offset by b), mm
    double elbow_deg = 0.0;    ///< elbow angle to stretched (0°) or folded (180°), degrees
};

/// Thresholds for "too near a singularity" (defaults in tol::).
struct SingularityThresholds {
    double wrist_deg = tol::wrist_singularity_deg;
    double shoulder_mm = tol::shoulder_singularity_mm;
    double elbow_deg = tol::elbow_singularity_deg;
};

namespace detail {
/// Throws Error(NonFinite) naming the first non-finite joint value ("<what> J3 is NaN: ..."), or
/// Error(OutOfRange) for the first beyond ±tol::max_angle_deg (the plausibility limit, 1e6°).
/// Shared by the kinematics and calibration sources.
void require_joint_values(std::span<const double> q, std::string_view what);
}  // namespace detail

/// A 6-axis arm with a spherical wrist in the OPW parameterisation, in the controller's
/// conventions (joint values as shown, poses in the robot's base frame). Immutable; cheap to copy.
class Robot {
public:
    /// Makes a robot from its model. Throws Error(NonFinite) for non-finite numbers,
    /// Error(OutOfRange) for a length (geometry, base_T_foot) beyond ±tol::max_length_mm or a
    /// joint offset or limit beyond ±tol::max_angle_deg (the plausibility limits), and
    /// Error(InvalidArgument) for a degenerate model: c2 ≤ 0, c3 = a2 = 0 (no forearm), signs
    /// other than ±1, min > max limits, non-positive speeds or accelerations, turn joints outside
    /// 0..5.
    explicit Robot(RobotModel model);

    [[nodiscard]] const RobotModel& model() const noexcept { return model_; }
    [[nodiscard]] const std::string& name() const noexcept { return model_.name; }

    /// Forward kinematics (Eq. 4): base_T_flange = base_T_foot · f(θ(q)) for joint values q_deg as
    /// the controller shows them (degrees), with the OPW closed form
    ///   C = Rz(θ1)·(x', b, z), x' = a1 + c2 sin θ2 + c3 sin(θ2+θ3) + a2 cos(θ2+θ3),
    ///   z = c1 + c2 cos θ2 + c3 cos(θ2+θ3) − a2 sin(θ2+θ3),
    ///   R = Rz(θ1)·Ry(θ2+θ3)·Rz(θ4)·Ry(θ5)·Rz(θ6), p = C + c4·R·ẑ   (mm).
    /// Any joint values within ±tol::max_angle_deg are accepted (limits are not checked here: see
    /// check_limits). Throws Error(NonFinite), or Error(OutOfRange) beyond ±tol::max_angle_deg
    /// (as every function here that takes joint values).
    [[nodiscard]] Pose forward(const Joints& q_deg) const;

    /// Forward kinematics to a tool: base_T_tool = base_T_flange(q) · flange_T_tool.
    [[nodiscard]] Pose forward(const Joints& q_deg, const Pose& flange_T_tool) const {
        return forward(q_deg) * flange_T_tool;
    }

    /// The wrist centre (intersection of J4, J5, J6) in the robot's base frame, base_p_wrist, mm.
    /// Throws Error(NonFinite).
    [[nodiscard]] Eigen::Vector3d wrist_center(const Joints& q_deg) const;

    /// Closed-form inverse kinematics (Eq. 4 solved for q): every solution for base_T_flange, up
    /// to 8 (2 front/back × 2 elbow × 2 wrist), each with its CONFIG and whether it lies within
    /// the joint limits. Joints named by the turn numbers are given with turn 0 (in (−180, 180]);
    /// the others in the 360° window centred on their limit range. At a wrist singularity J4 = 0
    /// and J6 takes the whole rotation. An unreachable pose gives an empty set (never NaN); use
    /// solve()/solve_nearest() for an Error that says how far out of reach it is. The CONFIG of
    /// each solution is config_of() of its joints, exactly at the singularities too (one rule,
    /// see config_of). Throws Error(OutOfRange) for a target whose position is beyond
    /// ±tol::max_length_mm (a Pose from a factory never is; a product of poses may be), never
    /// returns NaN.
    [[nodiscard]] IkSolutions inverse(const Pose& base_T_flange) const;

    /// As inverse(), but at a wrist singularity J4 is taken from the seed's J4 instead of 0 (and J6
    /// takes the rest of the rotation): for following a path through or near the singularity
    /// without a jump of J4. The solutions are the same as inverse()'s everywhere else (the seed
    /// does not choose or reorder them: see solve_nearest for that). Throws Error(NonFinite) or
    /// Error(OutOfRange) for a seed beyond ±tol::max_angle_deg, Error(OutOfRange) as inverse().
    [[nodiscard]] IkSolutions inverse(const Pose& base_T_flange, const Joints& seed_deg) const;

    /// Forward kinematics of many joint sets: base_T_flange[i] = forward(q_deg[i]), into storage the
    /// caller provides (no allocation). Throws Error(SizeMismatch) when the spans differ in length,
    /// Error(NonFinite) or Error(OutOfRange) naming the joint set and joint, as forward().
    void forward_batch(std::span<const Joints> q_deg, std::span<Pose> base_T_flange) const;

    /// Inverse kinematics of many poses: for pose i the solutions of inverse(base_T_flange[i]), in
    /// the contiguous arrays of `out` (layout at IkBatchResult), resized to the batch; nothing is
    /// allocated per pose, and nothing at all when `out` already held a batch this large. An
    /// unreachable pose has count 0. Throws Error(OutOfRange) naming the pose for a target beyond
    /// ±tol::max_length_mm (as inverse()); `out` is then partly filled.
    void inverse_batch(std::span<const Pose> base_T_flange, IkBatchResult& out) const;

    /// FANUC CONFIG of a joint set. The one mapping table (docs/kinematics.md, "CONFIG"):
    ///
    ///  | field  | value | condition on the joints as the controller shows them                  |
    ///  |--------|-------|-----------------------------------------------------------------------|
    ///  | flip   | N / F | F when J5 wrapped into (−180, 180] is > 0, N otherwise                 |
    ///  | elbow  | U / D | U when the elbow lies above the line J2 axis → wrist centre, looking   |
    ///  |        |       | along the arm toward the side where the wrist is; D below it            |
    ///  | arm    | T / B | T when the wrist centre is in front of the J1 axis (toward the arm's   |
    ///  |        |       | forward direction set by J1), B behind it                              |
    ///  | turns  | k1..3 | turn of J1, J4, J6 (config_convention.turn_joints): q = q0 + 360·k,    |
    ///  |        |       | q0 ∈ (−180, 180]                                                       |
    ///
    /// Exactly at a singularity the letter is the one of the boundary value, within a band far
    /// above rounding (tol::config_wrist_deg, config_shoulder_mm, config_elbow_sin): J5 within
    /// 1e-9° of 0 → N (of ±180 → as 180, F); wrist centre within 1e-6 mm of the J1 axis → T; elbow
    /// stretched or folded (|sin ε| ≤ 1e-6) → U. Inverse kinematics labels its solutions with the
    /// same rule, so inverse()'s CONFIG of a solution is config_of() of its joints and solve(pose,
    /// c) returns joints whose config_of() is c, at the singularities too. Throws Error(NonFinite).
    [[nodiscard]] Config config_of(const Joints& q_deg) const;

    /// The joint solution for base_T_flange that has the given CONFIG (flip, elbow, front/back and
    /// turn numbers), as the controller chooses it when moving to a Cartesian point.
    /// Throws Error(Unreachable) when the pose is out of reach or not reachable in this
    /// configuration (the message lists the configurations that do reach it),
    /// Error(JointLimit) when the solution with these turn numbers exceeds a limit.
    [[nodiscard]] Joints solve(const Pose& base_T_flange, const Config& config) const;

    /// The solution within the joint limits nearest to a seed (e.g. the current joints): each
    /// joint is taken in the 360° turn nearest the seed, and the solution needing the shortest
    /// joint move (max over joints of |Δq_i| / max_speed_i, i.e. the time a joint move needs)
    /// wins. At a wrist singularity J4 is kept at the seed's J4 (as inverse(pose, seed)). Throws
    /// Error(Unreachable), Error(JointLimit) when every solution violates a limit (the message
    /// names the least bad), Error(NonFinite) for a non-finite seed.
    [[nodiscard]] IkSolution solve_nearest(const Pose& base_T_flange, const Joints& seed_deg) const;

    /// True when every joint lies within its limits (tolerance tol::joint_limit_deg); false for NaN.
    [[nodiscard]] bool within_limits(const Joints& q_deg) const noexcept {
        for (std::size_t i = 0; i < 6; ++i) {
            if (!(q_deg[i] >= model_.limits.min_deg[i] - tol::joint_limit_deg) ||
                !(q_deg[i] <= model_.limits.max_deg[i] + tol::joint_limit_deg)) {
                return false;
            }
        }
        return true;
    }

    /// Throws Error(JointLimit) naming the first joint beyond its limit, its value and the limit;
    /// Error(NonFinite).
    void check_limits(const Joints& q_deg) const;

    /// Distances of q to the wrist, shoulder and elbow singularities. Throws Error(NonFinite).
    [[nodiscard]] SingularityDistances singularity_distances(const Joints& q_deg) const;

    /// Throws Error(Singular) when q is nearer than the thresholds to a singularity, naming which
    /// one, the distance found and the threshold; Error(NonFinite).
    void check_singularity(const Joints& q_deg, const SingularityThresholds& thresholds = {}) const;

    /// The OPW model angles θ (radians) of controller joint values (the JointMapping:
    /// θ_i = sign_i·u_i + offset_i, u3 = J3 + J2 when coupled), not wrapped. For handing the same
    /// arm to another OPW or DH solver (opw_kinematics, KDL, a URDF), which work in model angles.
    [[nodiscard]] std::array<double, 6> model_angles_rad(const Joints& q_deg) const noexcept;

    /// Controller joint values (degrees, not wrapped) of OPW model angles θ (radians): the inverse
    /// of model_angles_rad, for reading back another solver's result.
    [[nodiscard]] Joints joints_from_model_rad(const std::array<double, 6>& theta) const noexcept;

private:
    struct ArmState {
        double x_prime;  // wrist centre along the arm's forward direction, from the J1 axis (mm)
        double eps;      // elbow angle of the effective forearm relative to the upper arm (rad)
        double sin_eps;  // sin(eps)
    };
    [[nodiscard]] ArmState arm_state(const std::array<double, 6>& theta) const noexcept;
    [[nodiscard]] Config config_from(const Joints& q, const ArmState& arm) const noexcept;
    // The CONFIG letters (the table at config_of): the one rule, used by config_from and by
    // inverse_impl on the same quantities (J5 as returned, x', sin ε), so that both give the same
    // letters for the same joints, exactly at the singularities too (bands: tol::config_*).
    // J5 wrapped into (−180, 180]; within the band of 0 it counts as 0, within it of ±180 as 180.
    [[nodiscard]] Wrist wrist_letter(double j5_wrapped_deg) const noexcept {
        const bool positive =  // | rather than ||: no branch (IK labels random targets)
            (j5_wrapped_deg > tol::config_wrist_deg) | (std::abs(j5_wrapped_deg) >= 180.0 - tol::config_wrist_deg);
        return (positive == model_.config_convention.flip_when_j5_positive) ? Wrist::Flip : Wrist::NoFlip;
    }
    // x' of the wrist centre (mm, along the arm's forward direction from the J1 axis): on the axis
    // (within the band) counts as in front.
    [[nodiscard]] static Arm arm_letter(double x_prime) noexcept {
        return x_prime >= -tol::config_shoulder_mm ? Arm::Front : Arm::Back;
    }
    // ε > 0: the forearm is turned "forward" (about +y of the arm plane) relative to the upper arm,
    // which puts the elbow above the shoulder→wrist line when the wrist is in front, below it when
    // the wrist is behind (the arm then reaches backward). Stretched or folded (|sin ε| within the
    // band) counts as U.
    [[nodiscard]] static Elbow elbow_letter(Arm arm, double sin_eps) noexcept {
        if (std::abs(sin_eps) <= tol::config_elbow_sin) return Elbow::Up;
        return ((sin_eps > 0.0) == (arm == Arm::Front)) ? Elbow::Up : Elbow::Down;
    }
    // Inverse kinematics (src/kinematics/inverse.cpp) with θ4 at a wrist singularity given
    // (radians, any finite value).
    [[nodiscard]] IkSolutions inverse_impl(const Pose& base_T_flange, double theta4_hint_rad) const;
    // The solver itself, for both outputs (an IkSolutions, a batch's slots): sink.add(q, letters,
    // within_limits) for each solution. Defined and instantiated in inverse.cpp only.
    struct SolutionsSink;
    struct BatchSink;
    template <class Sink>
    void inverse_into(const Pose& base_T_flange, double theta4_hint_rad, Sink& sink) const;
    [[nodiscard]] std::string reach_message(const Pose& base_T_flange) const;

    RobotModel model_;
    Pose foot_T_base_;
    double k_ = 0.0;                          // |forearm vector| = hypot(a2, c3)
    double psi3_ = 0.0;                       // atan2(a2, c3)
    double cos_psi3_ = 1.0, sin_psi3_ = 0.0;  // c3 / k, a2 / k
    // the elbow triangle's constants: c2 + k, c2 − k, |c2 − k|, 1 / (2 c2 k)
    double c2_plus_k_ = 0.0, c2_minus_k_ = 0.0, c2_minus_k_abs_ = 0.0, inv_two_c2k_ = 0.0;
    // IK wraps joint j into rep_centre_[j] ± 180: 0 for turn joints, else the limit range's centre.
    std::array<double, 6> rep_centre_{};
    // IK's joint values: J_j − rep_centre_j ≡ ik_scale_j·θ_j + ik_shift_j (mod 360°), with J3 also
    // − ik_scale_1·θ2 when coupled; ik_shift_ wrapped exactly into (−180, 180].
    std::array<double, 6> ik_scale_{}, ik_shift_{};
    // within_limits' bounds: limits.min_deg − tol::joint_limit_deg, limits.max_deg + tol::joint_limit_deg
    std::array<double, 6> lo_{}, hi_{};
    bool j5_small_ = true;  // |rep_centre_[4]| < 1000: IK's J5 values stay below 1260 (wrap_deg_small)
    std::array<double, 6> offset_rad_{};
};

}  // namespace cellframe
