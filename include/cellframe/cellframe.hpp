#pragma once
/// \file cellframe.hpp
/// Umbrella header: everything cellframe offers, layer by layer (docs/architecture.md). Each
/// header includes only headers of its own layer or of the layers before it.

// core: errors, tolerances, number format, warnings, poses, vendor conventions, the version
#include "cellframe/core/conventions.hpp"
#include "cellframe/core/error.hpp"
#include "cellframe/core/format.hpp"
#include "cellframe/core/pose.hpp"
#include "cellframe/core/tolerances.hpp"
#include "cellframe/core/warning.hpp"
#include "cellframe/version.hpp"

// frames: robot points, CONFIG, the frame table UTOOL/UFRAME, position registers
#include "cellframe/frames/frame_table.hpp"
#include "cellframe/frames/point.hpp"

// teach: best-fit frames, UTOOL and UFRAME teaching
#include "cellframe/teach/fit_frame.hpp"
#include "cellframe/teach/teach.hpp"

// cell: offsets, vision, cell-to-cell transfer, the simulated workcell
#include "cellframe/cell/cell_transfer.hpp"
#include "cellframe/cell/offset.hpp"
#include "cellframe/cell/vision.hpp"
#include "cellframe/cell/workcell.hpp"

// kinematics: robot model and IK, DH chains, representation, presets, motion
#include "cellframe/kinematics/dh_chain.hpp"
#include "cellframe/kinematics/motion.hpp"
#include "cellframe/kinematics/representation.hpp"
#include "cellframe/kinematics/robot.hpp"
#include "cellframe/kinematics/robot_file.hpp"
#include "cellframe/kinematics/robots.hpp"

// calibration: identification, pose planning, compensation, robot-to-robot transfer
#include "cellframe/calibration/calibrated_frames.hpp"
#include "cellframe/calibration/calibration.hpp"
#include "cellframe/calibration/compensation.hpp"
#include "cellframe/calibration/pose_planning.hpp"
#include "cellframe/calibration/robot_transfer.hpp"

// fanuc: .LS programs, read, write, query and edit
#include "cellframe/fanuc/ls.hpp"
#include "cellframe/fanuc/ls_edit.hpp"
#include "cellframe/fanuc/ls_representation.hpp"

// report: self-contained HTML reports with SVG plots
#include "cellframe/report/html.hpp"
#include "cellframe/report/reports.hpp"
#include "cellframe/report/svg.hpp"
