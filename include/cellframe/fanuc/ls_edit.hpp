#pragma once
/// \file fanuc/ls_edit.hpp
/// Editing the /POS points of a FANUC .LS program with the library's frame math: the general
/// edit_points and the edits the `cellframe ls` commands make — shift (chapter Eq. 15), tool_shift
/// (Eq. 10), reexpress (Eq. 6, 12), transfer to another cell (Eq. 22–24), compensate for an
/// identified robot (§5) and transfer to another calibrated robot (§5). Every edit keeps the bytes
/// of what it does not change (fanuc/ls.hpp's lossless policy). The program model, reading and
/// writing are fanuc/ls.hpp.
///
/// What no edit here moves: the edits change the points of /POS only. A motion to a position
/// register (PositionRef::Kind::Register, PR[x]) goes where the controller's register says, and
/// a motion to a palletizing point (PositionRef::Kind::Palletizing, PAL_n[A_1], PAL_n[BTM], ...)
/// where its /APPL Palletizing[n] block says: those blocks are kept verbatim (Program::appl_lines)
/// and never edited, and such motions go where they went. summarize() counts them
/// (register_motions, palletizing_motions); the `cellframe ls` commands name them in a note.

#include <cstddef>
#include <functional>
#include <map>
#include <optional>
#include <set>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "cellframe/calibration/calibration.hpp"
#include "cellframe/calibration/compensation.hpp"
#include "cellframe/calibration/robot_transfer.hpp"
#include "cellframe/cell/cell_transfer.hpp"
#include "cellframe/core/pose.hpp"
#include "cellframe/fanuc/ls.hpp"
#include "cellframe/frames/frame_table.hpp"
#include "cellframe/frames/point.hpp"
#include "cellframe/kinematics/robot.hpp"

namespace cellframe::fanuc {

/// An edit whose result differs from its input by at most this (each translation component in
/// mm; each rotation-matrix entry by at most this many degrees taken in radians) leaves the point
/// as it was, bytes included.
/// /POS prints 1e-3; products of rigid transforms built from printed values agree to ~1e-12.
/// 1e-9 separates "the identity applied" (needed for `--offset 0,0,0,0,0,0` to reproduce a
/// file even at the gimbal, where xyzwpr → pose → xyzwpr does not return the same numbers)
/// from any intended change. (Kept here rather than in tolerances.hpp because it is a policy
/// of this module only.)
inline constexpr double unchanged_pose_tolerance = 1e-9;

// ---- editing -------------------------------------------------------------------------------

/// An inclusive range of point numbers.
struct NumberRange {
    int first = 0;
    int last = 0;
    friend bool operator==(const NumberRange&, const NumberRange&) = default;
};

/// Parses a point list such as "1-20,25" (blanks allowed). Throws Error(InvalidArgument) for
/// anything else, e.g. "3-1", "1,,2", "x".
[[nodiscard]] std::vector<NumberRange> parse_point_numbers(std::string_view text);

/// Which groups of which positions an edit touches. Empty lists / nullopt mean "all".
///
/// The filters (groups, uframe, utool, numbers) accept any number: the program decides which
/// exist (real controllers use tool numbers beyond UTOOL[10], e.g. UT 24). A filter that matches
/// no group of the program is refused by check_selection (Error(NotFound)), so that a mistyped
/// selection never gives an unchanged copy.
struct PointSelection {
    std::vector<int> groups;           ///< GP numbers; empty: every group
    std::optional<int> uframe;         ///< only groups taught in this UF
    std::optional<int> utool;          ///< only groups taught with this UT
    std::vector<NumberRange> numbers;  ///< point numbers; empty: every point
    /// Also edit points used by INC motions (their values are increments; a frame shift would
    /// move them wrongly, so they are skipped by default).
    bool include_incremental = false;
    /// Also edit groups written with RX..RR names (PositionGroup::name_prefix "R").
    bool include_prefixed_names = false;
    /// Let shift edit points of several user frames, and tool_shift points of several tools, with
    /// the one offset. Off by default: a moved fixture is one UF and a changed tool is one UT, so
    /// an edit whose points lie in several is refused (check_selection, Error(Ambiguous)) until
    /// the caller selects one (uframe / utool) or sets this flag.
    bool all_frames = false;

    /// True when the selection's groups / UF / UT / numbers match (the flags are not looked at).
    [[nodiscard]] bool matches(const Position& position, const PositionGroup& group) const;
    /// True when groups, uframe, utool or numbers restrict the selection.
    [[nodiscard]] bool filtered() const noexcept;
};

/// What a program holds and what a selection picks from it: the facts check_selection decides on,
/// for callers that word their own messages (the CLI names its options).
struct SelectionSummary {
    std::size_t positions = 0;  ///< positions of the program
    int first_point = 0;        ///< lowest point number (0 without positions)
    int last_point = 0;         ///< highest point number (0 without positions)
    std::set<int> groups;       ///< GP numbers of the program's groups
    std::set<int> uframes;      ///< UF numbers of the program's groups (UF "F" is not a number)
    std::set<int> utools;       ///< UT numbers of the program's groups
    std::size_t matched = 0;    ///< groups the selection's filters match, of any kind
    /// Groups a Cartesian edit transforms (matched, taught, Cartesian, not skipped as INC or for
    /// RX..RR names; see edit_points), counted per UF and per UT as the number of positions with
    /// such a group in that frame.
    std::map<int, std::size_t> edited_uframes;
    std::map<int, std::size_t> edited_utools;
};

/// The summary of `selection` over `program` (one pass over the positions).
[[nodiscard]] SelectionSummary summarize_selection(const Program& program, const PointSelection& selection);

/// The frames an edit must stay in (check_selection).
enum class FrameScope {
    Any,        ///< points of any UF and UT (reexpress, transfer: each point by its own frames)
    OneUframe,  ///< one user frame (shift: a moved fixture is one UF)
    OneUtool,   ///< one tool (tool_shift: a changed tool is one UT)
};

/// The checks before an edit, made by shift (OneUframe) and tool_shift (OneUtool) before anything
/// is edited, and for any other edit by the caller. Throws
/// - Error(NotFound) when the selection is filtered (PointSelection::filtered) and its filters
///   match no group of the program; the message gives what the program holds (point numbers, the
///   UF, UT and GP numbers used), so a selection that matches nothing never gives an unchanged
///   copy (a selection that matches only joint or untaught points is not refused: the report
///   says why each was left);
/// - Error(Ambiguous) when `scope` is OneUframe (OneUtool), selection.all_frames is false and the
///   groups the edit transforms lie in more than one UF (UT); the message counts the points per
///   frame ("UF 0 (12 points), UF 1 (40), UF 3 (2)") and says how to choose.
void check_selection(const Program& program, const PointSelection& selection, FrameScope scope = FrameScope::Any);

/// What an edit did to one group of one position.
enum class EditStatus {
    Changed,        ///< new values written
    Unchanged,      ///< selected and edited, but the values print the same: original bytes kept
    Joint,          ///< a joint group and no joint edit was given: left as is
    Untaught,       ///< "********" values or UF/UT "F": nothing to transform
    NotSelected,    ///< outside the selection
    Incremental,    ///< used by an INC motion (see PointSelection::include_incremental)
    PrefixedNames,  ///< RX..RR names (see PointSelection::include_prefixed_names)
    // joint points converted through a robot model (JointEditOptions, below), left as they were
    // because JointEditOptions::skip_unsolved asked to skip what cannot be solved:
    Unreachable,    ///< the edited pose is out of the robot's reach (or of its reach in the point's CONFIG)
    JointLimit,     ///< the solution in the point's configuration is beyond a joint limit
    Singular,       ///< the solution is nearer a singularity than the thresholds (the original was not)
    ConfigChanged,  ///< the solution nearest the original joints has other CONFIG letters (flip, elbow, arm)
};

/// Name of an edit status ("Changed", "NotSelected", ...).
[[nodiscard]] std::string_view to_string(EditStatus status) noexcept;

/// One line of an edit report.
struct EditEntry {
    int point = 0;
    int group = 1;
    EditStatus status = EditStatus::NotSelected;
    std::string reason;            ///< a sentence saying why (for the skipped statuses)
    std::optional<Xyzwpr> before;  ///< Cartesian values before (Changed / Unchanged)
    std::optional<Xyzwpr> after;   ///< Cartesian values after (Changed / Unchanged)
};

/// What an edit did, one entry per group of every position, in file order.
struct EditReport {
    std::vector<EditEntry> entries;
    /// Number of entries with this status.
    [[nodiscard]] std::size_t count(EditStatus status) const noexcept;
};

/// A transformation of a Cartesian point (the CartesianPoint of point.hpp: uf_T_tool, UF, UT,
/// CONFIG, extended axes, comment). It may change every field; the number of extended axes must
/// stay the same.
using CartesianEdit = std::function<CartesianPoint(const CartesianPoint&)>;

/// A transformation of a joint point (J1..Jn in deg or mm); the number of joints and extended
/// axes must stay the same. (For joint ↔ Cartesian conversion with a kinematic model.)
using JointEdit = std::function<JointPoint(const JointPoint&)>;

/// Applies `cartesian` to every selected, taught Cartesian group, and `joint` (when given) to
/// every selected, taught joint group. A result that prints like the input keeps the original
/// bytes. An unchanged orientation keeps its W, P, R exactly; a changed one is written as the
/// equivalent W, P, R nearest the values as read (Pose::xyzwpr_near: same P branch, same side of
/// ±180°, the same W at P = ±90), so a shift and its inverse give the text back. The comment of the
/// CartesianPoint is the position's comment; a changed comment changes the P[n:"..."] line.
/// Throws Error(SizeMismatch) when an edit changes the number of extended axes or joints,
/// Error(OutOfRange) when it returns a negative UF/UT, Error(NonFinite) for a non-finite result,
/// and whatever the callbacks throw; on a throw the program may be partly edited (edit a copy to
/// keep the original).
EditReport edit_points(Program& program, const PointSelection& selection, const CartesianEdit& cartesian,
                       const JointEdit& joint = {});

/// Frame offset (chapter Eq. 15, FANUC "Offset"; `cellframe ls shift`): uf_T_tool' = offset · uf_T_tool for each
/// selected Cartesian point, in the point's own UF, with offset = ^UF T_UF' (mm, from
/// Pose::from_xyzwpr). Also a vision offset or a cell-to-cell correction expressed in the
/// point's UF. The identity leaves the file byte-identical. Checks the selection first
/// (check_selection with FrameScope::OneUframe): Error(NotFound) for filters that match nothing,
/// Error(Ambiguous) for points in several UFs without selection.all_frames; nothing is edited then.
/// (The check is made in the edit's own pass over the points: the points edited before a second
/// UF shows up are restored. For the same reason, without all_frames any other throw, e.g. a point
/// moved beyond ±1e6 mm, also leaves the program as it was.)
EditReport shift(Program& program, const Pose& offset, const PointSelection& selection = {});

/// Right multiplication (chapter Eq. 10, FANUC "Tool_Offset"; `cellframe ls tool-shift`):
/// uf_T_tool' = uf_T_tool · right for each selected Cartesian point; `right` is expressed in the
/// point's tool frame. For a tool that changed from old_flange_T_tool to new_flange_T_tool while
/// UTOOL keeps the old values, right = tool_offset_in_tool_frame(old, new) = new⁻¹ · old
/// (cell/offset.hpp): the new tool tip then reaches the taught poses. (To keep the flange path
/// and write the points for UTOOL = new instead, use reexpress.) Checks the selection first
/// (check_selection with FrameScope::OneUtool): Error(NotFound) for filters that match nothing,
/// Error(Ambiguous) for points of several tools without selection.all_frames (nothing is edited
/// then, as for shift).
EditReport tool_shift(Program& program, const Pose& right, const PointSelection& selection = {});

/// Re-expresses each selected Cartesian point in UF new_uframe / UT new_utool (Eq. 6, 12;
/// cellframe::reexpress): the robot pose stays the same, the numbers and the stored UF/UT
/// change. Throws, before anything is edited, Error(OutOfRange) for frame numbers outside the
/// table — new_uframe / new_utool, and the UF / UT of a selected point (a program may use UT 24;
/// the table holds the standard UFRAME[0..9] and UTOOL[0..10], and re-expressing needs the
/// frame's value) — and Error(NotFound) for filters that match nothing (check_selection with
/// FrameScope::Any).
EditReport reexpress(Program& program, int new_uframe, int new_utool, const FrameTable& frames,
                     const PointSelection& selection = {});

// ---- transfer to another cell ----------------------------------------------------------------

/// The offset a cell transfer applied to the points of one user frame.
struct UframeOffset {
    int uframe = 0;  ///< the UF number
    /// Oc = (baseA_T_uf)⁻¹ · baseB_T_baseA · baseA_T_uf (Eq. 24, cell_frame_offset): the points of
    /// this UF became Oc · P (before any tool correction on the right).
    Pose offset;
};

/// What fanuc::transfer did to a program.
struct CellTransferEdit {
    EditReport report;    ///< one entry per group of every position, as edit_points
    FrameTable frames_b;  ///< the frame table cell B's controller needs (transfer_points' frames)
    /// The user frames whose points moved by a frame offset, ascending, each with its Oc: with
    /// TransferMode::ShiftPoints every UF a transferred (Changed or Unchanged) point is taught in;
    /// with RewriteFrames only UF 0 (the UFs ≥ 1 keep their points and move in frames_b instead).
    std::vector<UframeOffset> uframe_offsets;
};

/// Converts a program taught in cell A for an identical cell B in place (chapter §5, Eq. 22–24;
/// `cellframe ls transfer`): every selected Cartesian point as cellframe::transfer_points (cell/
/// cell_transfer.hpp) with cell A's frame table `frames_a`, the transform between the robot bases
/// baseB_T_baseA = baseB_T_fixture · (baseA_T_fixture)⁻¹ (Eq. 22: cell_base_transform of the
/// fixture measured in both cells, or align_cells), the frame policy `mode` and the tool policy
/// `tools`; robot_b_tools are the tool frames taught on robot B (tool numbers not listed are the
/// same on both robots). Executed in cell B with the returned frames_b, each converted point puts
/// robot B's real tool where robot A's was relative to the fixture: at baseB_T_baseA · UF_A · P_A
/// in B's base (mm). UF/UT numbers, CONFIG, extended axes and comments are kept; joint points are
/// left as they are (EditStatus::Joint: converting them needs the robots' kinematics, see
/// transfer_to_robot). frames_a must hold every UF and UT the selected points use (a frame never
/// set is the identity, as on a new controller); with ShiftPoints, uframe_offsets lists the UFs
/// used, so that a caller can check it gave each of them. Throws as transfer_points:
/// Error(OutOfRange) for a UF/UT number of a point or a tool number of robot B outside the table,
/// Error(Duplicate) for a tool of robot B listed twice (robot B's tools are checked before
/// any point is edited); Error(NotFound) before anything is edited for filters that match no point
/// (check_selection with FrameScope::Any: points of several UFs are no question here, each moves by
/// its own UF's offset); and as edit_points.
[[nodiscard]] CellTransferEdit transfer(Program& program, const FrameTable& frames_a, const Pose& baseB_T_baseA,
                                        TransferMode mode, ToolTransfer tools,
                                        std::span<const RobotTool> robot_b_tools = {},
                                        const PointSelection& selection = {});

// ---- calibrated robots -----------------------------------------------------------------------

/// Compensates the Cartesian points of a program for an identified robot (chapter §5;
/// `cellframe ls compensate`): each selected Cartesian group-1 point is replaced by its filtered
/// value (cellframe::compensate in the point's CONFIG; same UF/UT, CONFIG of q*). Joint points are
/// left as they are (they are what the robot executes). Only group 1 is edited when
/// selection.groups is empty. For programs whose Cartesian values are the intended real poses
/// (offline programs, converted programs); points taught by jogging this robot are right already.
/// Throws Error(NotFound) before anything is edited when the caller's filters (with the group-1
/// default) match no point (check_selection with FrameScope::Any: each point is compensated through
/// its own UF and UT, so several frames are no question); then as cellframe::compensate (the message
/// names the point) and edit_points.
EditReport compensate(Program& program, const Calibration& calibration, const Robot& robot, const FrameTable& frames,
                      PointSelection selection = {}, const CompensationOptions& options = {});

/// Converts a program of robot A for robot B in place (chapter §5, each robot with its identified
/// kinematics): every selected group-1 Cartesian point as cellframe::transfer_to_robot, every joint
/// point as cellframe::transfer_joints_to_robot with the tool UT[joint_utool] (A's value from frames_a, B's from
/// options.robot_b_tools or the same). `frames_b` receives the frame table B's controller needs.
/// Throws Error(NotFound) for filters that match no point, as compensate; Error(InvalidArgument) for a joint
/// point without 6 joints, and as cellframe::transfer_to_robot and edit_points.
EditReport transfer_to_robot(Program& program, const CalibratedRobot& a, const CalibratedRobot& b,
                             const FrameTable& frames_a, const Pose& baseB_T_baseA, FrameTable& frames_b,
                             const RobotTransferOptions& options = {}, int joint_utool = 0,
                             PointSelection selection = {});

// ---- joint points and extended axes (src/fanuc/ls_joint_edit.cpp) ----------------------------
//
// shift, tool_shift and transfer with a robot model convert the joint points of the robot's
// motion group through its kinematics, and move extended axes by offsets of their own. A joint
// point is edited as the Cartesian points around it (docs/fanuc-ls.md, "Joint points and extended
// axes"): its pose uf_T_tool = (base_T_uf)⁻¹ · base_T_flange(q) · flange_T_tool, with the UF and UT
// numbers written with the point in /POS, receives the same edit, and the new joints are the
// inverse-kinematics solution nearest the original joints (each joint in the turn nearest its
// original value, so the turn numbers of J1, J4, J6 are kept: they step by one only where a joint
// passes ±180°, e.g. J6 taught at 180.000, by a move no larger than the edit asks for), which must
// keep the point's CONFIG letters (flip, elbow, front/back), stay within the joint limits and not
// come nearer a singularity than the thresholds. Points that cannot be solved so refuse the whole
// edit (nothing is changed) unless JointEditOptions::skip_unsolved leaves them as they are,
// reported with the statuses Unreachable, JointLimit, Singular and ConfigChanged.

/// An offset of one axis value of one motion group, added to the value as written (mm or deg, as
/// the file gives the axis's unit): `GP1:E1=+100` moves the E1 (a rail, say) of GP1 by 100 mm.
struct AxisOffset {
    /// Which values: the extended axes E1..E3 (of a Cartesian or a joint group) or the joints
    /// J1..J9 of a joint group that the robot model does not drive (a positioner, a rail group).
    enum class Kind { Extended, Joint };
    int group = 1;  ///< GP number, 1..5
    Kind kind = Kind::Extended;
    int index = 1;        ///< 1..3 for E, 1..9 for J
    double offset = 0.0;  ///< added to the value, in the axis's unit
    /// The unit the offset is meant in; when given, an axis written in the other unit is refused.
    std::optional<AxisUnit> unit;
    friend bool operator==(const AxisOffset&, const AxisOffset&) = default;
};

/// Parses an axis offset "[GPk:]AXIS=VALUE[UNIT]": AXIS E1..E3 or J1..J9, VALUE a signed decimal
/// number (mm or deg), UNIT optional "mm" or "deg"; blanks allowed around the parts; GP1 when no
/// group is given. Examples: "E1=+100", "GP2:J1=-90deg", "GP3:E1 = 12.5 mm". Throws
/// Error(InvalidArgument) for anything else (saying which part is wrong and the form expected).
[[nodiscard]] AxisOffset parse_axis_offset(std::string_view text);

/// "GP1:E1=+100.000" (the unit appended when given: "GP2:J1=-90.000deg").
[[nodiscard]] std::string to_string(const AxisOffset& offset);

/// How joint points and extended axes take part in an edit.
struct JointEditOptions {
    /// The kinematic model of the arm of robot_group; without it, that group's joint points are
    /// left as they are (EditStatus::Joint) by every edit that moves the arm.
    std::optional<Robot> robot;
    int robot_group = 1;  ///< the motion group the robot model drives (GP1 in most programs)
    /// UFRAME / UTOOL values for the joint points (shift: base_T_uf of every UF ≠ 0 a converted
    /// joint point is taught in; tool_shift: flange_T_tool of every UT ≠ 0; the other frame cancels
    /// out of each edit, see shift). A frame never set is the identity, as on a new controller:
    /// JointEditReport::uframes_used / utools_used list the frames taken from here. Not used by
    /// transfer (it has cell A's frame table). Without a table, a joint point that needs a frame
    /// ≠ 0 refuses the edit.
    std::optional<FrameTable> frames;
    /// "Too near a singularity" for a converted point (only a point that becomes singular, i.e.
    /// whose original joints were not within the thresholds, is refused).
    SingularityThresholds singularity{};
    /// Leave the joint points that cannot be solved as they are (reported with their status)
    /// instead of refusing the whole edit.
    bool skip_unsolved = false;
    /// The extended axes of robot_group do not carry the arm (a servo gun, an axis beside the
    /// arm): its joint points with extended axes may be converted with the arm's base as UF 0.
    /// Without it such points refuse the edit, because an integrated rail moves the arm's base,
    /// which the robot model does not describe.
    bool arm_base_fixed = false;
    /// Offsets of extended axes and of the joints of other groups, applied to every selected,
    /// taught group (Cartesian and joint) that has the axis; at most one per group and axis.
    std::vector<AxisOffset> axis_offsets;
};

/// What an edit did to one joint group (every joint group edit_points passes on).
struct JointEditEntry {
    int point = 0;
    int group = 1;
    EditStatus status = EditStatus::Joint;  ///< as in the EditReport
    std::string reason;                     ///< why it was left as is (empty for Changed / Unchanged)
    std::vector<double> joints_before;      ///< J1..Jn as read (deg / mm)
    std::vector<double> joints_after;       ///< J1..Jn after the edit (as before when left as is)
    std::vector<double> extended_axes_before, extended_axes_after;
    /// Converted points (robot_group): the flange in the robot's base before (forward kinematics
    /// of the original joints) and the edited flange pose solved for (also for a point left as is).
    std::optional<Xyzwpr> base_T_flange_before, base_T_flange_after;
    std::optional<Config> config;  ///< converted points: CONFIG of the original joints
    /// Converted and written points: CONFIG of the new joints (the letters of `config`; a turn
    /// number differs only where a joint passed ±180°).
    std::optional<Config> config_after;
};

/// The groups one axis offset moved.
struct AxisOffsetResult {
    AxisOffset offset;
    std::optional<AxisUnit> unit;  ///< the axis's unit as written in the program
    std::size_t moved = 0;         ///< groups whose value changed
    std::vector<int> points;       ///< their point numbers, in file order
};

/// An EditReport (one entry per group of every position, the joint groups with their final
/// status) with the details of the joint points and the axis offsets.
struct JointEditReport : EditReport {
    std::vector<JointEditEntry> joints;  ///< in file order
    std::vector<AxisOffsetResult> axes;  ///< one per JointEditOptions::axis_offsets, in that order
    std::vector<int> uframes_used;       ///< UF numbers taken from JointEditOptions::frames, ascending
    std::vector<int> utools_used;        ///< UT numbers taken from JointEditOptions::frames, ascending
    /// Number of joint entries with this status.
    [[nodiscard]] std::size_t count_joints(EditStatus status) const noexcept;
};

/// shift (Eq. 15) of the Cartesian points as shift(program, offset, selection), and of the joint
/// points of options.robot_group through options.robot: base_T_flange' = base_T_uf · offset ·
/// (base_T_uf)⁻¹ · base_T_flange(q) (the UT cancels: uf_T_tool' = offset · uf_T_tool at the same
/// tool), solved back as described above; then options.axis_offsets. An offset that is exactly
/// the identity moves no arm (joint points need no model). Throws, before anything is changed:
/// Error(InvalidArgument) for a malformed options field (robot_group outside 1..5, an axis offset
/// that is out of range, a joint offset of robot_group or of a group with Cartesian points
/// selected, a unit that differs from the file's), Error(Duplicate) for two offsets of one axis,
/// Error(NotFound) for an axis offset no selected point has and for a joint point in a UF ≠ 0
/// without options.frames, Error(SizeMismatch) for a joint point of robot_group that is not 6
/// joints in deg, Error(InvalidArgument) for one with extended axes (see arm_base_fixed),
/// Error(OutOfRange) for a frame number outside the table, and the code of the first unsolved
/// point (Unreachable, JointLimit, Singular; Unreachable for ConfigChanged) with every unsolved
/// point listed, unless skip_unsolved; then as shift.
JointEditReport shift(Program& program, const Pose& offset, const PointSelection& selection,
                      const JointEditOptions& options);

/// tool_shift (Eq. 10) of the Cartesian points, and of the joint points of options.robot_group:
/// base_T_flange' = base_T_flange(q) · flange_T_tool · right · (flange_T_tool)⁻¹ with the UT of the
/// point (the UF cancels); then options.axis_offsets. Throws as the shift overload (a UT ≠ 0 needs
/// options.frames).
JointEditReport tool_shift(Program& program, const Pose& right, const PointSelection& selection,
                           const JointEditOptions& options);

/// fanuc::transfer with its joint points: what transfer does to a program, and the report.
struct CellTransferJointEdit {
    JointEditReport report;
    FrameTable frames_b;                       ///< as CellTransferEdit::frames_b
    std::vector<UframeOffset> uframe_offsets;  ///< as CellTransferEdit::uframe_offsets (Cartesian points)
};

/// transfer (Eq. 22–24) of the Cartesian points, and of the joint points of options.robot_group
/// (robot B is the same model as robot A): robot B's real tool goes where robot A's was,
/// baseB_T_flange' = baseB_T_baseA · baseA_T_flange(q) · UT_A · (UT_B)⁻¹, UT_A from frames_a and
/// UT_B from robot_b_tools (the same tool when not listed, which then cancels). A joint point does
/// not depend on the UFs, so `mode` does not change it; `tools` neither (robot B's real tool is the
/// one listed either way). options.frames is not used. Then options.axis_offsets. Throws as
/// transfer and as the shift overload.
[[nodiscard]] CellTransferJointEdit transfer(Program& program, const FrameTable& frames_a, const Pose& baseB_T_baseA,
                                             TransferMode mode, ToolTransfer tools,
                                             std::span<const RobotTool> robot_b_tools, const PointSelection& selection,
                                             const JointEditOptions& options);

}  // namespace cellframe::fanuc
