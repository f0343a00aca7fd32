#pragma once
/// \file kinematics/robot_file.hpp
/// Robot models as files: the presets of kinematics/robots.hpp by name, and the robot model file
/// (JSON, schema in docs/kinematics.md, "Robot model file"), read and written. The same files
/// serve the library and the `cellframe` command (`--robot NAME|FILE.json`; `cellframe robot show
/// NAME --json` writes one).
///
/// A model file holds the fields of RobotModel (kinematics/robot.hpp): the OPW geometry (mm), the
/// joint mapping, the joint limits, speeds and accelerations (deg, deg/s, deg/s²), base_T_foot
/// (X,Y,Z,W,P,R in mm and deg) and the CONFIG convention (joints numbered 1..6). It may start from
/// a preset ("preset": "m10ia") and change some fields. Every field is checked where it is read:
/// a bad one is refused naming the field, its line and column, the value found and what is
/// expected; a key that is not in the schema is refused (a misspelt key would otherwise be a
/// silent default).
///
/// The JSON reader is the library's own (in src/kinematics/robot_file.cpp), so that the library
/// keeps Eigen as its only dependency: strict RFC 8259 JSON (no comments, no trailing commas),
/// UTF-8, duplicate keys refused, nesting at most 64 deep.

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "cellframe/kinematics/robot.hpp"

namespace cellframe {

/// A preset of kinematics/robots.hpp under the names files and commands accept.
struct RobotPreset {
    const char* name;       ///< the short name: "lrmate200id"
    const char* long_name;  ///< the function's name in cellframe::robots, also accepted: "fanuc_lrmate_200id"
    Robot (*make)();        ///< the preset itself
};

/// Every preset, in a fixed order (lrmate200id, m10ia, r2000ic165f).
[[nodiscard]] const std::vector<RobotPreset>& robot_presets();

/// The preset of that short or long name ("m10ia" or "fanuc_m10ia"; exact, case-sensitive).
/// Throws Error(NotFound) for another name, listing the names.
[[nodiscard]] Robot robot_preset(std::string_view name);

/// The identification a model file may carry ("format": "cellframe-robot", "version": 1); both
/// keys are optional when reading, and robot_to_json writes them.
inline constexpr std::string_view robot_file_format = "cellframe-robot";
inline constexpr int robot_file_version = 1;

/// The largest model file read_robot_file reads: 1 MiB (a model file is about 1 KB; a larger
/// input is not a model file).
inline constexpr std::uintmax_t max_robot_file_bytes = std::uintmax_t{1} << 20;

/// A robot from the text of a model file (schema: docs/kinematics.md, "Robot model file");
/// `source` names it in messages and gives the model's name when the text has neither "name"
/// nor "preset" (the stem of `source`: "cell3.json" → "cell3"). Throws Error(ParseError)
/// "source:line:column: ..." for text that is not JSON, a key outside the schema, a field of the
/// wrong type or size, a missing geometry field (without a preset) or an unknown preset;
/// Error(OutOfRange) "source:line:column: FIELD is VALUE ..." for a number beyond the plausibility
/// limits (±tol::max_length_mm, ±tol::max_angle_deg); Error(InvalidArgument) for a field whose value
/// cannot be (c2 ≤ 0, a sign other than 1 or −1, a lower limit above the upper, a speed or
/// acceleration ≤ 0, a turn joint outside 1..6 or named twice, an unknown format or version);
/// and, prefixed with `source`, what Robot's constructor refuses (a2 = c3 = 0).
[[nodiscard]] Robot robot_from_json(std::string_view text, std::string_view source = "model");

/// Reads the model file at `path` (never writes). Throws Error(IoError) when it cannot be read or
/// is a directory, Error(ResourceLimit) for more than max_robot_file_bytes, and as robot_from_json
/// (with the file's name as the source).
[[nodiscard]] Robot read_robot_file(const std::filesystem::path& path);

/// The model as a model file (what `cellframe robot show NAME --json` prints): every field,
/// numbers in the shortest form that reads back to the same double, so that
/// robot_from_json(robot_to_json(m)) has exactly m's fields (base_T_foot through X,Y,Z,W,P,R:
/// exact for the presets' pure translations, within rounding, ~1e-13, for rotated ones).
/// Ends with a newline.
[[nodiscard]] std::string robot_to_json(const RobotModel& model);

/// A preset by its short or long name, else the model file at that path. Throws Error(NotFound)
/// when it is neither a preset nor an existing file (listing the presets), else as
/// read_robot_file.
[[nodiscard]] Robot load_robot(std::string_view name_or_path);

}  // namespace cellframe
