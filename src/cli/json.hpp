#pragma once
// JSON output of the `cellframe` commands (--json): the one place where the library's results
// become JSON, one `to_json` per type, each with the keys docs/cli.md documents. Plain functions
// returning the value (not nlohmann's ADL hooks `to_json(json&, const T&)`, which would have to
// live in the library's namespaces); a command builds its document from them, e.g.
//   print_json(merge({{"command", "teach tool"}, {"input", file}}, to_json(fit, row_names(rows))));

#include <nlohmann/json.hpp>

#include <Eigen/Core>

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace cellframe {
struct Xyzwpr;
class Pose;
struct Warning;
struct FrameFit;
struct ToolFit;
struct ToolOrientationFit;
struct TouchResidual;
struct UserFrameFit;
struct CellAlignment;
namespace fanuc {
struct ActiveFrame;
struct EditEntry;
struct EditReport;
struct FrameMismatch;
struct GroupSummary;
struct Instruction;
struct JointEditEntry;
struct MotionTarget;
struct Position;
struct PositionGroup;
struct Program;
struct ProgramSummary;
}  // namespace fanuc
}  // namespace cellframe

namespace cellframe::cli {

/// JSON documents keep their keys in insertion order (easier to read than sorted keys).
using json = nlohmann::ordered_json;

/// The bytes as a JSON-safe UTF-8 string: kept when they are valid UTF-8, otherwise read as
/// ISO-8859-1 (what FANUC controllers write) and converted.
[[nodiscard]] std::string utf8(std::string_view bytes);

/// `head` with the members of the object `tail` appended in their order (a command's own keys,
/// then a result's; the members of `tail` are moved, so pass a temporary to avoid a copy).
[[nodiscard]] json merge(json head, json tail);

/// Writes the JSON document to stdout (2-space indent, invalid UTF-8 replaced).
void print_json(const json& j);

// ---- core --------------------------------------------------------------------------------------

/// {"x", "y", "z", "w", "p", "r"} (mm, deg).
[[nodiscard]] json to_json(const Xyzwpr& v);

/// {"xyzwpr": {...}, "matrix": [4 rows of 4]} (row-major, mm).
[[nodiscard]] json to_json(const Pose& T);

/// [x, y, z]
[[nodiscard]] json to_json(const Eigen::Vector3d& v);

/// {"kind": "LargeResidual", "message": "..."}
[[nodiscard]] json to_json(const Warning& w);

/// [{"kind", "message"}, ...]
[[nodiscard]] json to_json(const std::vector<Warning>& ws);

// ---- teach -------------------------------------------------------------------------------------

/// {"pose", "residual_mm": [...], "rms_mm", "max_mm", "frame_spread_mm", "warnings"}.
[[nodiscard]] json to_json(const FrameFit& fit);

/// A fit of named points: {pose_key: pose, "points": [{"name", "residual_mm",
/// "residual_vector_mm"}, ...], "rms_mm", "max_mm", "frame_spread_mm", "warnings"}; `pose_key`
/// says what the fitted pose is (e.g. "base_T_uf"), point_names has one name per point.
[[nodiscard]] json to_json(const FrameFit& fit, const std::vector<std::string>& point_names, std::string_view pose_key);

/// {"residual_mm", "residual_vector_mm", "deleted_residual_mm" (null when absent), "outlier"}.
[[nodiscard]] json to_json(const TouchResidual& r);

/// {"second_axis": "Z" or "Y", "direction_angle_deg", "x_move_mm", "second_move_mm"}.
[[nodiscard]] json to_json(const ToolOrientationFit& o);

/// {"flange_T_tool", "reference_point", "touches": [{"name", ...TouchResidual}], "rms_mm",
/// "max_mm", "sigma_mm", "dof", "tcp_sigma_mm", "reference_sigma_mm", "condition_number",
/// "max_relative_rotation_deg", "weakest_rotation_deg", "weakest_axis_flange", "warnings"} and,
/// for a six-point fit, "orientation"; touch_names has one name per touch.
[[nodiscard]] json to_json(const ToolFit& fit, const std::vector<std::string>& touch_names);

/// {"base_T_uf", "points": [{"name", "point"}, ...], "xy_angle_deg", "x_distance_mm",
/// "y_distance_mm", "origin_height_mm", "origin_shift_mm", "warnings"}: the frame with the points
/// it was taught from (names[i] for points[i]).
[[nodiscard]] json to_json(const UserFrameFit& fit, const std::vector<std::string>& names,
                           const std::vector<Eigen::Vector3d>& points);

// ---- cell --------------------------------------------------------------------------------------

/// {"baseB_T_baseA", "fixture_in_a", "fixture_in_b" (FrameFit), "sigma_mm"}.
[[nodiscard]] json to_json(const CellAlignment& a);

// ---- fanuc -------------------------------------------------------------------------------------

/// One entry of an edit report: {"point", "comment" (the point's, from `program`; null when it has
/// none), "group", "status", and when present "reason", "before", "after"}.
[[nodiscard]] json to_json(const fanuc::EditEntry& e, const fanuc::Program& program);

/// {"summary": {status: count, ...}, "entries": [...]}: what an edit of `program` did.
[[nodiscard]] json to_json(const fanuc::EditReport& r, const fanuc::Program& program);

/// Writes to stdout exactly what print_json(merge(head, to_json(r, program))) writes, an entry at a
/// time: the report of a large program is never held as one JSON document (docs/performance.md).
/// With `joint_points`, head's member "joint_points" (null, holding its place) is written as the
/// array of to_json of these entries, without building it (robot_json(r, setup, false) leaves the
/// place).
void print_report_json(const json& head, const fanuc::EditReport& r, const fanuc::Program& program,
                       const std::vector<fanuc::JointEditEntry>* joint_points = nullptr);

/// {"state": "not_set"}, {"state": "number", "number", "set_at_line", "set_by"} or
/// {"state": "unknown", "set_at_line", "set_by"}.
[[nodiscard]] json to_json(const fanuc::ActiveFrame& f, const fanuc::Program& program);

/// {"group", "representation", "taught", "uframe", "utool", "line"} and, as they apply, "config",
/// "xyzwpr", "joints", "extended_axes" ([{"value", "unit"}]), "name_prefix".
[[nodiscard]] json to_json(const fanuc::PositionGroup& g);

/// {"number", "comment", "line", "groups": [...]}.
[[nodiscard]] json to_json(const fanuc::Position& p);

/// {"position": "P[3:pick]", "kind": "P", "PR" or "PAL" (PAL_n[...]: "index" is n), "index", "offsets":
/// ["Offset,PR[1]", ...]}.
[[nodiscard]] json to_json(const fanuc::MotionTarget& t);

/// A motion line: {"line", "number", "type", "incremental", "targets", "active_frames": {"GPn":
/// {"uframe", "utool"}}} for the motion groups `groups`. `ins` must be a motion.
[[nodiscard]] json to_json(const fanuc::Instruction& ins, const fanuc::Program& program,
                           const std::vector<int>& groups);

/// {"line", "point", "group", "frame": "uframe" or "utool", "point_frame", "active_frame"}.
[[nodiscard]] json to_json(const fanuc::FrameMismatch& m, const fanuc::Program& program);

/// {"group", "points", "cartesian", "joint", "untaught", "uframes", "utools", "frames": [{"uframe",
/// "utool"}]}: "points" counts all three kinds; uframes / utools are the UF and UT numbers written
/// in the group's points, taught or not (GroupSummary::frames holds those of the taught ones).
[[nodiscard]] json to_json(const fanuc::GroupSummary& g, const std::vector<int>& uframes,
                           const std::vector<int>& utools);

/// The "motions" object of `ls info`: {"total", "J", "L", "C", "A", "to_register", "to_palletizing", "with_offset",
/// "with_tool_offset", "with_vision_offset", "incremental"}; the counts per motion type from
/// `program`, the others from its summary.
[[nodiscard]] json to_json(const fanuc::ProgramSummary& s, const fanuc::Program& program);

// ---- fanuc: joint points and extended axes (ls_robot.cpp) -----------------------------------

}  // namespace cellframe::cli

namespace cellframe::fanuc {
struct JointEditEntry;
struct AxisOffsetResult;
}  // namespace cellframe::fanuc

namespace cellframe::cli {

/// {"point", "group", "status", "reason" (when not empty), "joints_before", "joints_after",
/// "extended_axes_before", "extended_axes_after", and for a point converted through the robot model
/// "base_T_flange_before", "base_T_flange_after" (xyzwpr), "config", "config_after" (text)}.
[[nodiscard]] json to_json(const fanuc::JointEditEntry& e);

/// {"axis" ("GP1:E1"), "offset", "unit" (the offset's, or null), "axis_unit" (the file's, or null),
/// "moved", "points"}.
[[nodiscard]] json to_json(const fanuc::AxisOffsetResult& a);

}  // namespace cellframe::cli
