#pragma once
/// \file core/format.hpp
/// The one number formatter of cellframe: numbers as a pendant shows them, for messages, reports
/// and the command-line tool. (FANUC's /POS layout, which drops the leading zero, is
/// fanuc::format_ls_number.)

#include <Eigen/Core>

#include <cstddef>
#include <iosfwd>
#include <string>

namespace cellframe {

struct Xyzwpr;
class Pose;

/// `value` in fixed notation with `decimals` decimals (clamped to 0..17), correctly rounded from
/// the stored binary value (as printf "%.*f"; ties to even), whatever the program's locale; a
/// value that rounds to zero is written without a sign, so there is never a "-0.000". Values of
/// magnitude 1e15 or more — far beyond anything the library accepts (tol::max_length_mm) — are
/// written in the shortest exponent form that reads back exactly ("1.7e+308", "-1e+20"), so that
/// no text ever holds hundreds of digits. NaN and infinities are written "NaN", "infinity" and
/// "-infinity" (the function never throws, so that a message about a non-finite value can always
/// be built). Examples: format_number(2.5) == "2.500", format_number(-0.0004) == "0.000",
/// format_number(-0.0004, 4) == "-0.0004", format_number(2.675, 2) == "2.67" (2.675 is stored a
/// little below).
[[nodiscard]] std::string format_number(double value, int decimals = 3);

/// The most characters format_number writes, whatever the value and the decimals: a sign, 15
/// integer digits (below 1e15), the point and 17 decimals.
inline constexpr std::size_t format_number_max_chars = 40;

/// format_number(value, decimals) written to `first`, which has room for format_number_max_chars
/// characters, instead of into a new string; returns the end of what it wrote. For text made of
/// many numbers (the listing of a 100,000-point program) without a string per value. Never throws.
char* format_number_to(char* first, double value, int decimals = 3) noexcept;

/// "(x, y, z)" with format_number of each component.
[[nodiscard]] std::string format_vector(const Eigen::Vector3d& v, int decimals = 3);

/// "X 100.000 Y -20.500 Z 300.000 W 180.000 P 0.000 R 90.000": a pose as a pendant shows it
/// (mm and degrees), with format_number of each value.
[[nodiscard]] std::string format_xyzwpr(const Xyzwpr& v, int decimals = 3);

/// Prints format_xyzwpr(v).
std::ostream& operator<<(std::ostream& os, const Xyzwpr& v);

/// Prints format_xyzwpr(T.xyzwpr()).
std::ostream& operator<<(std::ostream& os, const Pose& T);

}  // namespace cellframe
