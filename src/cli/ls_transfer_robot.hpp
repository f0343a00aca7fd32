#pragma once
// `cellframe ls transfer --calibration-a A.json --calibration-b B.json`: a program of calibrated
// robot A converted for calibrated robot B (chapter §5, Eq. 22-24 with each robot's identified
// kinematics; calibration/robot_transfer.hpp). ls_transfer.cpp parses the options the cell
// transfer shares (alignment, --uframe-a, --tool-a, --tool-b, the point selection, the output) and
// hands them here (ls_transfer_robot.cpp).

#include <cellframe/cell/cell_transfer.hpp>
#include <cellframe/fanuc/ls.hpp>
#include <cellframe/fanuc/ls_edit.hpp>
#include <cellframe/frames/frame_table.hpp>

#include <set>
#include <string>
#include <vector>

#include "alignment.hpp"
#include "common.hpp"

namespace cellframe::cli {

/// What `ls transfer` hands to the robot-to-robot transfer.
struct CalibratedTransferInput {
    std::string file;                          ///< the program of robot A (read already)
    std::string calibration_a, calibration_b;  ///< --calibration-a, --calibration-b
    std::string robot;                         ///< --robot, or empty: the preset the files name
    FrameTable frames_a;                       ///< --uframe-a, --tool-a
    std::set<int> utools_given;                ///< UT numbers given with --tool-a
    std::vector<RobotTool> tools_b;            ///< --tool-b
    Alignment alignment;                       ///< base_B_T_base_A and how it was found
    fanuc::PointSelection selection;           ///< group 1 unless --group
    bool skip_unsolved = false, json = false, brief = false;
};

/// Converts `program` (read from input.file) for robot B and writes it as `out` / `o` say, printing
/// the report (text or JSON). Every selected group-1 point of robot A: a Cartesian point through
/// cellframe::transfer_to_robot (what it really does on A, the cell transfer, compensation on B), a
/// joint point through cellframe::transfer_joints_to_robot. A point robot B cannot reach (out of
/// reach, beyond a joint limit, the identified model not converging) is reported and nothing is
/// written (Error, exit 2) unless skip_unsolved, which keeps it as it is and writes the others.
void run_calibrated_transfer(fanuc::Program& program, const CalibratedTransferInput& input,
                             const std::filesystem::path& out, const OutputOptions& o);

}  // namespace cellframe::cli
