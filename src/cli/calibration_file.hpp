#pragma once
// The calibration file of `cellframe calibrate -o` (docs/cli.md, "Calibration file"), read by every
// command that takes one: `ls compensate --calibration`, `ls transfer --calibration-a/-b`. The reader
// is in calibrate.cpp, next to the writer, so that the two keep the same format.

#include <cellframe/calibration/calibration.hpp>
#include <cellframe/kinematics/robot.hpp>

#include <string>

namespace cellframe::cli {

/// Reads the calibration file `path` (given with `option`, named in messages) of the robot model
/// `robot`. Throws Error(IoError) for a file that cannot be opened, Error(ParseError) naming the
/// field for a malformed one, Error(WrongKind) for a calibration of another robot model.
[[nodiscard]] Calibration read_calibration(const std::string& path, const Robot& robot, const char* option);

}  // namespace cellframe::cli
