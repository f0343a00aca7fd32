#pragma once
// Robot models of the `cellframe` command: `--robot NAME|FILE.json` of every command, a thin layer
// over the library's presets and model files (kinematics/robot_file.hpp; schema in
// docs/kinematics.md, "Robot model file"), which `cellframe robot show --json` writes.

#include <cellframe/kinematics/robot.hpp>
#include <cellframe/kinematics/robot_file.hpp>

#include <string>
#include <string_view>

#include "json.hpp"

namespace cellframe::cli {

/// "lrmate200id, m10ia, r2000ic165f" (for help texts and messages).
[[nodiscard]] std::string robot_preset_names();

/// `--robot VALUE`: a preset (short or long name) or a model file. Throws UsageError for a value
/// that is neither a preset nor an existing file (naming `option` and the presets), and as
/// cellframe::read_robot_file (IoError, ParseError, ... naming the file and the field) for a
/// model file that cannot be read.
[[nodiscard]] Robot load_robot(const std::string& value, std::string_view option = "--robot");

/// A model as the model file writes it (cellframe::robot_to_json), for embedding in a document.
[[nodiscard]] json robot_model_json(const RobotModel& m);

}  // namespace cellframe::cli
