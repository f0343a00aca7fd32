// The compiled parts of cellframe::Pose (include/cellframe/core/pose.hpp): the checked factories,
// the angle extraction, quaternions, distances and interpolation.

#include "cellframe/core/pose.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cmath>
#include <cstddef>
#include <string>

#include "cellframe/core/error.hpp"
#include "cellframe/core/tolerances.hpp"
#include "cellframe/detail/linalg.hpp"
#include "euler.hpp"

namespace cellframe {

namespace detail {

void fail_non_finite(std::string_view what, double value) {
    fail(ErrorCode::NonFinite, what, " is ", value, ": it must be a finite number");
}

void fail_non_finite(std::string_view what, const double* values, std::ptrdiff_t count) {
    fail(ErrorCode::NonFinite, what, " contains a non-finite value (",
         Eigen::Map<const Eigen::RowVectorXd>(values, count), "): every coordinate must be a finite number");
}

namespace {

/// "a, b, c" of count values, each as a message writes a double (6 significant digits at most).
std::string comma_list(const double* values, std::ptrdiff_t count) {
    std::string s;
    for (std::ptrdiff_t i = 0; i < count; ++i) s += message(i > 0 ? ", " : "", values[i]);
    return s;
}

constexpr const char* length_limit_text =
    "beyond the plausibility limit of ±1e+06 mm (tol::max_length_mm, 1 km): check the value and its unit "
    "(lengths are mm)";
constexpr const char* angle_limit_text =
    "beyond the plausibility limit of ±1e+06 deg (tol::max_angle_deg): check the value and its unit "
    "(angles are degrees)";
static_assert(tol::max_length_mm == 1e6 && tol::max_angle_deg == 1e6, "update the limit texts");

}  // namespace

std::string beyond_length_limit(double value_mm) { return message("is ", value_mm, " mm, ", length_limit_text); }

std::string beyond_angle_limit(double value_deg) { return message("is ", value_deg, " deg, ", angle_limit_text); }

void fail_length(std::string_view what, double value_mm) {
    if (!std::isfinite(value_mm)) fail_non_finite(what, value_mm);
    fail(ErrorCode::OutOfRange, what, " ", beyond_length_limit(value_mm));
}

void fail_angle(std::string_view what, double value_deg) {
    if (!std::isfinite(value_deg)) fail_non_finite(what, value_deg);
    fail(ErrorCode::OutOfRange, what, " ", beyond_angle_limit(value_deg));
}

void fail_lengths(std::string_view what, const double* values, std::ptrdiff_t count) {
    std::ptrdiff_t worst = 0;
    for (std::ptrdiff_t i = 0; i < count; ++i) {
        if (!std::isfinite(values[i])) fail_non_finite(what, values, count);
        if (std::abs(values[i]) > std::abs(values[worst])) worst = i;
    }
    fail(ErrorCode::OutOfRange, what, " (", comma_list(values, count), ") has a coordinate of ", values[worst], " mm, ",
         length_limit_text);
}

void fail_xyzwpr(const Xyzwpr& v) {
    const double values[6] = {v.x, v.y, v.z, v.w, v.p, v.r};
    const std::string all = comma_list(values, 6);
    for (const double x : values) {
        if (!std::isfinite(x)) {
            fail(ErrorCode::NonFinite, "xyzwpr (", all,
                 ") contains a non-finite value: every coordinate must be a finite number");
        }
    }
    const char names[6] = {'x', 'y', 'z', 'w', 'p', 'r'};
    for (int i = 0; i < 3; ++i) {
        if (!plausible_length(values[i]))
            fail(ErrorCode::OutOfRange, "xyzwpr (", all, "): ", names[i], " is ", values[i], " mm, ",
                 length_limit_text);
    }
    for (int i = 3; i < 6; ++i) {
        if (!plausible_angle(values[i]))
            fail(ErrorCode::OutOfRange, "xyzwpr (", all, "): ", names[i], " is ", values[i], " deg, ",
                 angle_limit_text);
    }
    fail(ErrorCode::OutOfRange, "xyzwpr (", all, ") is out of range");  // not reached: one value is
}

}  // namespace detail

Pose Pose::from_matrix(const Eigen::Matrix4d& M) {
    detail::require_finite(M.reshaped(), "the 4x4 matrix");
    detail::require_lengths(M.topRightCorner<3, 1>(), "the translation of the 4x4 matrix");
    const Eigen::RowVector4d last = M.row(3);
    const double last_dev = (last - Eigen::RowVector4d(0, 0, 0, 1)).cwiseAbs().maxCoeff();
    if (last_dev > tol::rigid_last_row) {
        detail::fail(ErrorCode::NotRigid, "the last row of the matrix is (", last, ") and deviates from (0 0 0 1) by ",
                     last_dev, " (tolerance ", tol::rigid_last_row, "): a rigid transform has last row 0 0 0 1");
    }
    check_rotation(M.topLeftCorner<3, 3>());
    return Pose(M.topLeftCorner<3, 3>(), M.topRightCorner<3, 1>());
}

Pose Pose::from_rotation_translation(const Eigen::Matrix3d& R, const Eigen::Vector3d& t) {
    detail::require_finite(R.reshaped(), "the rotation matrix");
    detail::require_lengths(t, "the translation");
    check_rotation(R);
    return Pose(R, t);
}

Pose Pose::from_quaternion(const Eigen::Quaterniond& q, const Eigen::Vector3d& t) {
    detail::require_finite(q.coeffs(), "the quaternion");
    detail::require_lengths(t, "the translation");
    // Scale-safe normalisation: divided by the largest |component| first, the norm lies in [1, 2]
    // (no overflow of the squares of 1e300, no underflow of those of 1e-300); every direction a
    // double can hold is a rotation, only the zero quaternion is not.
    const double m = q.coeffs().cwiseAbs().maxCoeff();
    if (!(m > 0.0)) {
        detail::fail(ErrorCode::InvalidArgument, "the quaternion (w, x, y, z) = (", q.w(), ", ", q.x(), ", ", q.y(),
                     ", ", q.z(), ") is zero: a rotation needs a non-zero quaternion (normally of norm 1)");
    }
    Eigen::Quaterniond u(q.coeffs() / m);
    u.normalize();
    return Pose(u.toRotationMatrix(), t);
}

Pose Pose::project_from_matrix(const Eigen::Matrix4d& M) {
    detail::require_finite(M.reshaped(), "the 4x4 matrix");
    detail::require_lengths(M.topRightCorner<3, 1>(), "the translation of the 4x4 matrix");
    const Eigen::Matrix3d A = M.topLeftCorner<3, 3>();
    const detail::Svd3 svd = detail::svd3(A);
    const Eigen::Vector3d s = svd.singular_values;
    const double d = (svd.U * svd.V.transpose()).determinant() < 0.0 ? -1.0 : 1.0;
    if (s.minCoeff() < 0.5 || s.maxCoeff() > 1.5 || d < 0.0) {
        detail::fail(ErrorCode::NotRigid, "the 3x3 block has singular values (", s.transpose(), ") and determinant ",
                     A.determinant(),
                     ": projection needs a noisy rotation (singular values within 0.5..1.5, positive determinant); "
                     "check the matrix for scale, mirroring or missing rows");
    }
    const Eigen::Matrix3d R = svd.U * Eigen::Vector3d(1.0, 1.0, d).asDiagonal() * svd.V.transpose();
    return Pose(R, M.topRightCorner<3, 1>());
}

Xyzwpr Pose::xyzwpr() const noexcept {
    const auto a = detail::zyx_angles(R_);
    // + 0.0 turns a −0.0 (atan2 of a signed zero) into +0.0
    return {t_.x(),
            t_.y(),
            t_.z(),
            detail::half_open_deg(rad_to_deg(a.x)) + 0.0,
            rad_to_deg(a.y) + 0.0,
            detail::half_open_deg(rad_to_deg(a.z)) + 0.0};
}

namespace {

/// The value among a, a − 360, a + 360 nearest `reference` that lies within ±(180 + print_zero),
/// for a ∈ [−180, 180]: an angle on the side of ±180 where the reference is (it prints ±180.000).
double wrap_near(double a, double reference) noexcept {
    // |a| ≤ 179: a ± 360 lies beyond ±181, never within ±(180 + print_zero), so a is the answer
    // (the common case, without the two candidates: this runs six times for every edited point)
    if (std::abs(a) <= 179.0) return a;
    double best = a;
    for (double c : {a - 360.0, a + 360.0}) {
        if (std::abs(c) <= 180.0 + tol::print_zero && std::abs(c - reference) < std::abs(best - reference)) best = c;
    }
    return best;
}

/// |a − b| modulo 360, in [0, 180]. (No std::remainder on the common path: this runs six times
/// for every edited point.)
inline double angle_gap(double a, double b) noexcept {
    double d = std::abs(a - b);
    if (d > 360.0) d = std::fmod(d, 360.0);
    return d > 180.0 ? 360.0 - d : d;
}

/// a ∈ [0, 360] as an angle in (−180, 180].
double wrap_from_0_360(double a) noexcept { return a > 180.0 ? a - 360.0 : a; }

[[gnu::always_inline]] inline double gap_sum(double w, double p, double r, const Xyzwpr& reference) noexcept {
    return angle_gap(w, reference.w) + angle_gap(p, reference.p) + angle_gap(r, reference.r);
}

}  // namespace

Xyzwpr Pose::xyzwpr_near(const Xyzwpr& reference) const {
    if (!(std::isfinite(reference.w) && std::isfinite(reference.p) && std::isfinite(reference.r))) {
        detail::fail(ErrorCode::NonFinite, "the reference angles (W ", reference.w, ", P ", reference.p, ", R ",
                     reference.r, ") contain a non-finite value: the reference must be finite angles in degrees");
    }
    Xyzwpr v{t_.x(), t_.y(), t_.z(), 0.0, 0.0, 0.0};
    // cos p = hypot(R(0,0), R(1,0)) ≥ max(|R(0,0)|, |R(1,0)|) (also as rounded: hypot is faithful
    // and the maximum is a double), so the gimbal needs both below the threshold: hypot, a call of
    // ~50 instructions, only then
    const bool near_gimbal = std::abs(R_(0, 0)) < tol::gimbal_nearest_cos_pitch &&
                             std::abs(R_(1, 0)) < tol::gimbal_nearest_cos_pitch &&
                             std::hypot(R_(0, 0), R_(1, 0)) < tol::gimbal_nearest_cos_pitch;
    if (near_gimbal) {
        // P = ±90: R = Rz(r)·Ry(±90)·Rx(w) depends on w ∓ r only (docs/conventions.md §3):
        // P = +90: R(0,1) = sin(w − r), R(1,1) = cos(w − r); P = −90: R(0,1) = −sin(w + r),
        // R(1,1) = cos(w + r). Keep the reference W, derive R.
        const bool up = R_(2, 0) < 0.0;  // R(2,0) = −sin p
        v.p = up ? 90.0 : -90.0;
        v.w = wrap_near(wrap_deg(reference.w), reference.w);
        const double r =
            up ? v.w - rad_to_deg(std::atan2(R_(0, 1), R_(1, 1))) : rad_to_deg(std::atan2(-R_(0, 1), R_(1, 1))) - v.w;
        v.r = wrap_near(wrap_deg(r), reference.r);
    } else {
        const auto a = detail::zyx_angles_off_gimbal(R_);  // cos p ≥ 1e-10 > tol::gimbal_cos_pitch
        const double w0 = rad_to_deg(a.x), p0 = rad_to_deg(a.y), r0 = rad_to_deg(a.z);
        // the two branches, each angle on the reference's side of ±180
        const double wa = wrap_near(w0, reference.w), pa = wrap_near(p0, reference.p), ra = wrap_near(r0, reference.r);
        const double gap_a = gap_sum(wa, pa, ra, reference);
        v.w = wa;
        v.p = pa;
        v.r = ra;
        // The other triple turns W and R by 180, so its gaps to the reference are 180 − those of
        // this one: its sum is at least 360 − gap_a (up to rounding, ~1e-13). Below 170 it cannot
        // be nearer, and is not computed (the common case: an edit turns a point by little).
        if (!(gap_a < 170.0)) {
            const double wb = wrap_near(wrap_from_0_360(w0 + 180.0), reference.w),
                         pb = wrap_near(wrap_from_0_360(180.0 - p0), reference.p),
                         rb = wrap_near(wrap_from_0_360(r0 + 180.0), reference.r);
            if (gap_sum(wb, pb, rb, reference) < gap_a) {
                v.w = wb;
                v.p = pb;
                v.r = rb;
            }
        }
    }
    // + 0.0 turns a −0.0 into +0.0
    v.w += 0.0;
    v.p += 0.0;
    v.r += 0.0;
    return v;
}

Eigen::Quaterniond Pose::quaternion() const {
    Eigen::Quaterniond q(R_);
    q.normalize();
    if (q.w() < 0.0) q.coeffs() *= -1.0;
    return q;
}

bool Pose::is_near(const Pose& other, double mm_tol, double deg_tol) const noexcept {
    return translation_distance_mm(*this, other) <= mm_tol && rotation_distance_deg(*this, other) <= deg_tol;
}

void Pose::check_rotation(const Eigen::Matrix3d& R) {
    const double ortho = (R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
    const double det = R.determinant();
    if (ortho > tol::rigid_orthonormality || std::abs(det - 1.0) > tol::rigid_determinant) {
        detail::fail(ErrorCode::NotRigid, "the rotation part is not a rotation: max |RᵀR − I| = ", ortho,
                     " (tolerance ", tol::rigid_orthonormality, "), det R = ", det, " (must be +1 within ",
                     tol::rigid_determinant, ")",
                     det < 0.0 ? "; a negative determinant is a mirror image: check the handedness of the axes"
                               : "; for measured or rounded values use Pose::project_from_matrix");
    }
}

double rotation_distance_deg(const Pose& a, const Pose& b) noexcept {
    const Eigen::Matrix3d D = a.rotation().transpose() * b.rotation();
    const Eigen::Quaterniond q(D);
    // angle = 2·atan2(|v|, |w|) ∈ [0, π], accurate near 0 and near π alike
    return rad_to_deg(2.0 * std::atan2(q.vec().norm(), std::abs(q.w())));
}

Pose interpolate(const Pose& a, const Pose& b, double s) {
    detail::require_finite(s, "the interpolation parameter s");
    const Eigen::Quaterniond qa = a.quaternion();
    const Eigen::Quaterniond qb = b.quaternion();
    const Eigen::Quaterniond q = qa.slerp(s, qb);
    return Pose::from_quaternion(q, (1.0 - s) * a.translation() + s * b.translation());
}

}  // namespace cellframe
