#pragma once
// The robot model and the axis options of the editing `ls` subcommands (shift, tool-shift,
// transfer; docs/cli.md, "Joint points and extended axes"): --robot, --robot-group,
// --axis-offset, --uframe-value, --skip-unsolved, --arm-base-fixed, and the edits, checks and
// reports that go with them (fanuc::shift / tool_shift / transfer with JointEditOptions).
// The subcommands register the options with one call and run their edit through the functions
// below; without these options their output is what it was before.

#include <CLI/CLI.hpp>

#include <cellframe/cell/cell_transfer.hpp>
#include <cellframe/core/pose.hpp>
#include <cellframe/fanuc/ls.hpp>
#include <cellframe/fanuc/ls_edit.hpp>
#include <cellframe/frames/frame_table.hpp>

#include <set>
#include <span>
#include <string>
#include <vector>

#include "json.hpp"

namespace cellframe::cli {

/// Which editing command the options are for (the frames a joint point needs differ).
enum class RobotEditKind { Shift, ToolShift, Transfer };

/// The values of the robot and axis options.
struct RobotOptions {
    RobotEditKind kind = RobotEditKind::Shift;
    std::string robot;                       ///< --robot NAME or FILE.json
    int robot_group = 1;                     ///< --robot-group
    std::vector<std::string> axis_offsets;   ///< --axis-offset, repeatable
    std::vector<std::string> uframe_values;  ///< --uframe-value N=X,Y,Z,W,P,R (shift)
    bool skip_unsolved = false;              ///< --skip-unsolved
    bool arm_base_fixed = false;             ///< --arm-base-fixed
};

/// Adds the options to an editing subcommand (one line in each command's registration).
void add_robot_options(CLI::App& sub, RobotOptions& o, RobotEditKind kind);

/// The options checked and turned into the library's JointEditOptions, before the program is
/// read: the robot model loaded, the axis offsets parsed, the UF values given. Throws UsageError
/// for a malformed option or an unknown preset, Error for a model file that cannot be read.
struct RobotSetup {
    fanuc::JointEditOptions options;
    std::set<int> uframes_given;  ///< UF numbers given with --uframe-value (shift)
    bool skip_unsolved = false;
    [[nodiscard]] bool active() const noexcept { return options.robot || !options.axis_offsets.empty(); }
};
[[nodiscard]] RobotSetup prepare_robot(const RobotOptions& o);

/// `ls shift` with the robot options: fanuc::shift(program, O, selection, options). For joint
/// points in UF N it needs UFRAME[N] (--uframe-value N=..., or --old-frame when --uframe N is
/// given); refuses (UsageError) when one is missing, and (Error, exit 2) when joint points cannot
/// be solved unless --skip-unsolved. Nothing is written by this function.
[[nodiscard]] fanuc::JointEditReport robot_shift(fanuc::Program& program, const Pose& offset,
                                                 const fanuc::PointSelection& selection, RobotSetup setup,
                                                 const std::string& old_frame);

/// `ls tool-shift` with the robot options: the joint points' UTOOL is the --old-tool they were
/// taught with.
[[nodiscard]] fanuc::JointEditReport robot_tool_shift(fanuc::Program& program, const Pose& right,
                                                      const fanuc::PointSelection& selection, RobotSetup setup,
                                                      const Pose& old_tool);

/// `ls transfer` with the robot options (ShiftPoints, KeepToolValues as the command does).
[[nodiscard]] fanuc::CellTransferJointEdit robot_transfer(fanuc::Program& program, const FrameTable& frames_a,
                                                          const Pose& baseB_T_baseA,
                                                          std::span<const RobotTool> robot_b_tools,
                                                          const fanuc::PointSelection& selection, RobotSetup setup);

/// Prints the joint points converted or moved and the axis offsets (nothing when neither a robot
/// nor an axis offset was given); `brief` prints the summary lines only.
void print_robot_report(const fanuc::Program& program, const fanuc::JointEditReport& r, const RobotSetup& setup,
                        bool brief);

/// {"robot": {"name", "group"} or null, "joint_points": [...], "axis_offsets": [...]}; without
/// joint_points, "joint_points" is null, a place print_report_json fills from r.joints.
[[nodiscard]] json robot_json(const fanuc::JointEditReport& r, const RobotSetup& setup, bool joint_points = true);

}  // namespace cellframe::cli
