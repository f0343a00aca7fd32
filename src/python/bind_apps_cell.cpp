// Offsets (cell/offset.hpp), vision (cell/vision.hpp) and cell transfer (cell/cell_transfer.hpp).

#include <cellframe/cell/cell_transfer.hpp>
#include <cellframe/cell/offset.hpp>
#include <cellframe/cell/vision.hpp>

#include <pybind11/stl.h>

#include <string>
#include <vector>

#include "bind_apps.hpp"
#include "convert.hpp"

namespace cellframe::python {

namespace {

void bind_offsets(py::module_& m) {
    m.def("tool_offset", &tool_offset, py::arg("flange_T_tool_old"), py::arg("flange_T_tool_new"),
          "The flange motion D = flange_T_flange' that compensates a bent or replaced tool (Eq. 9–10): "
          "D = old @ new.inverse(), so base_T_flange @ D @ new == base_T_flange @ old. (The chapter's printed Eq. 10 "
          "is D.inverse().)");
    m.def("tool_offset_in_tool_frame", &tool_offset_in_tool_frame, py::arg("flange_T_tool_old"),
          py::arg("flange_T_tool_new"),
          "The same compensation as a shift in the tool frame, new.inverse() @ old: the value for Tool_Offset,PR[x] "
          "while the controller still holds the OLD tool values.");
    m.def("convert_tool", &convert_tool, py::arg("point"), py::arg("flange_T_flange_moved"), py::arg("new_utool"),
          py::arg("frames"),
          "The tool-offset utility (Eq. 10): the point rewritten for UT new_utool with the flange moved by D "
          "(tool_offset). CONFIG, extended axes and comment kept. Raises cellframe.Error OutOfRange for frame numbers "
          "outside the table, NonFinite for non-finite extended axes.");
    m.def("apply_tool_offset", &apply_tool_offset, py::arg("point"), py::arg("pr"),
          "Tool_Offset,PR[x] (Table 3): uf_T_tool' = uf_T_tool @ PR; the register's extended axes added. Raises "
          "WrongKind for a joint register, SizeMismatch for mismatched extended axes.");
    m.def("apply_tool_offset_condition", &apply_tool_offset_condition, py::arg("point"), py::arg("pr"),
          py::arg("condition_utool"), py::arg("frames"),
          "TOOL_OFFSET_CONDITION PR[x], UTOOL[k] then Tool_offset on a point taught with UT j: the shift expressed "
          "in tool frame k. Raises OutOfRange, WrongKind, SizeMismatch.");
    m.def("frame_offset", &frame_offset, py::arg("base_T_uf_old"), py::arg("base_T_uf_new"),
          "The frame offset O = uf_T_uf' of a moved fixture (Eq. 14–15): O = old.inverse() @ new, so "
          "base_T_uf_old @ O @ P == base_T_uf_new @ P.");
    m.def("express_offset", &express_offset, py::arg("a_T_a_moved"), py::arg("base_T_a"), py::arg("base_T_b"),
          "An offset expressed in frame a re-expressed in frame b: b_T_a @ a_T_a' @ a_T_b (the same motion in R).");
    m.def("shift_point", &shift_point, py::arg("point"), py::arg("uf_T_uf_moved"),
          "The frame offset as a program instruction (Eq. 15, Offset): P' = O @ P, same UF/UT, CONFIG, extended axes "
          "and comment.");
    m.def(
        "shift_points",
        [](const std::vector<CartesianPoint>& points, const Pose& O) {
            std::vector<CartesianPoint> out;
            out.reserve(points.size());
            for (const auto& p : points) out.push_back(shift_point(p, O));
            return out;
        },
        py::arg("points"), py::arg("uf_T_uf_moved"), "shift_point for each point of a list.");
    m.def("convert_frame", &convert_frame, py::arg("point"), py::arg("uf_T_uf_moved"), py::arg("new_uframe"),
          py::arg("frames"),
          "The frame offset as a system utility (Eq. 14): the shifted pose in R kept and re-expressed in UF "
          "new_uframe. Raises OutOfRange for frame numbers outside the table.");

    py::enum_<CartesianOffsetMode>(
        m, "CartesianOffsetMode",
        "How a Cartesian offset register combines with a Cartesian point: Frame, P' = PR @ P "
        "($OFFSET_CART = TRUE); Componentwise, x y z w p r added ($OFFSET_CART = FALSE).")
        .value("Frame", CartesianOffsetMode::Frame)
        .value("Componentwise", CartesianOffsetMode::Componentwise);
    m.def("apply_offset",
          py::overload_cast<const CartesianPoint&, const PositionRegister&, CartesianOffsetMode>(&apply_offset),
          py::arg("point"), py::arg("pr"), py::arg("mode"),
          "J P[n] ... Offset,PR[x] for a Cartesian point and register, read in the point's user frame (Frame: PR @ P; "
          "Componentwise: xyzwpr added). Raises WrongKind for a joint register, SizeMismatch for extended axes.");
    m.def("apply_offset", py::overload_cast<const JointPoint&, const PositionRegister&>(&apply_offset),
          py::arg("point"), py::arg("pr"),
          "Offset,PR[x] for a joint point and a joint register: added joint by joint. Raises WrongKind, SizeMismatch, "
          "NonFinite.");
    m.def("apply_offset_condition", &apply_offset_condition, py::arg("point"), py::arg("pr"),
          py::arg("condition_uframe"), py::arg("frames"), py::arg("mode"),
          "OFFSET CONDITION PR[x], UFRAME[j] then Offset on a point of UF i: the offset expressed in UF j. Raises "
          "OutOfRange, WrongKind, SizeMismatch.");
}

void bind_vision(py::module_& m) {
    py::class_<Vision2d>(m, "Vision2d",
                         "A 2D vision measurement in the vision frame Vis: x, y (mm), roll (deg about Vis z).")
        .def(py::init([](double x, double y, double roll) {
                 return Vision2d{x, y, roll};
             }),
             py::arg("x") = 0.0, py::arg("y") = 0.0, py::arg("roll") = 0.0)
        .def_readwrite("x", &Vision2d::x, "mm")
        .def_readwrite("y", &Vision2d::y, "mm")
        .def_readwrite("roll", &Vision2d::roll, "deg, about the Vis z axis")
        .def("__repr__", [](const Vision2d& v) {
            return "Vision2d(x=" + std::to_string(v.x) + ", y=" + std::to_string(v.y) +
                   ", roll=" + std::to_string(v.roll) + ")";
        });
    m.def("vision_pose", &vision_pose, py::arg("measurement"), py::arg("z_mm") = 0.0, py::arg("w_deg") = 0.0,
          py::arg("p_deg") = 0.0,
          "vis_T_obj from a 2D measurement plus what a 2D camera cannot see (z mm, tilt w, p deg): "
          "Pose.from_xyzwpr(x, y, z, w, p, roll). Raises NonFinite, OutOfRange.");
    m.def("fixed_camera_offset", py::overload_cast<const Pose&, const Pose&>(&fixed_camera_offset),
          py::arg("vis_T_obj_ref"), py::arg("vis_T_obj_found"),
          "The vision offset of a fixed camera whose Vis coincides with UF_cal (Eq. 16): Ov = found @ ref.inverse(); "
          "every point P taught in UF_cal on the reference part, shifted to Ov @ P, is on the found part. (Eq. 17 as "
          "printed gives the identity.)");
    m.def("fixed_camera_offset",
          py::overload_cast<const Pose&, const Pose&, const Pose&, const Pose&>(&fixed_camera_offset),
          py::arg("vis_T_obj_ref"), py::arg("vis_T_obj_found"), py::arg("base_T_ufcal"), py::arg("base_T_uf"),
          "The same offset for points taught in another user frame base_T_uf.");
    m.def("camera_on_flange", &camera_on_flange, py::arg("base_T_flange_at_calibration"), py::arg("base_T_ufcal"),
          "Where the vision frame sits on the flange (Eq. 18): flange_T_vis = base_T_flange_at_calibration.inverse() "
          "@ base_T_ufcal.");
    py::class_<CameraSnap>(m, "CameraSnap",
                           "One snap: the flange pose when the picture was taken and the part found in Vis.")
        .def(py::init([](const Pose& f, const Pose& o) {
                 return CameraSnap{f, o};
             }),
             py::arg("base_T_flange"), py::arg("vis_T_obj"))
        .def_readwrite("base_T_flange", &CameraSnap::base_T_flange)
        .def_readwrite("vis_T_obj", &CameraSnap::vis_T_obj);
    m.def("object_in_base", &object_in_base, py::arg("flange_T_vis"), py::arg("snap"),
          "The part in R seen by a camera on the flange: snap.base_T_flange @ flange_T_vis @ snap.vis_T_obj.");
    m.def("mobile_camera_offset", &mobile_camera_offset, py::arg("flange_T_vis"), py::arg("ref"), py::arg("found"),
          py::arg("base_T_uf"),
          "The vision offset of a camera on the flange for points taught in base_T_uf: the part's motion from the "
          "reference snap to the found snap (each at any robot pose) expressed in that frame (Eq. 19–20 "
          "generalised).");
    m.def("gripper_camera_offset", &gripper_camera_offset, py::arg("base_T_vis"), py::arg("ref"), py::arg("found"),
          py::arg("flange_T_tool"),
          "The part located in the gripper by a fixed camera (base_T_vis): the shift S in the tool frame for "
          "Tool_Offset,PR[x]; every point P taught for the reference grip, shifted to P @ S, puts the found part "
          "where the reference part was put.");

    py::enum_<FindStatus>(m, "FindStatus", "Outcome of a vision Snap & Find.")
        .value("Found", FindStatus::Found)
        .value("NotFound", FindStatus::NotFound)
        .value("LowScore", FindStatus::LowScore)
        .value("CameraError", FindStatus::CameraError)
        .value("Timeout", FindStatus::Timeout);
    py::class_<FindResult>(m, "FindResult",
                           "The result of one find: a status, and the part pose only when found (reading it from a "
                           "failed find raises FindFailed: a failed find never yields a stale offset).")
        .def_static("found", &FindResult::found, py::arg("vis_T_obj"), py::arg("score") = 100.0,
                    "A successful find with a score in [0, 100] %. Raises NonFinite, InvalidArgument.")
        .def_static("failed", &FindResult::failed, py::arg("status"), py::arg("reason"),
                    "A failed find with the vision system's reason. Raises InvalidArgument for status Found.")
        .def_property_readonly("status", &FindResult::status)
        .def_property_readonly("is_found", &FindResult::is_found)
        .def_property_readonly("score", &FindResult::score, "match score (%), 0 for a failed find")
        .def_property_readonly("reason", &FindResult::reason)
        .def_property_readonly("vis_T_obj", &FindResult::vis_T_obj,
                               "the part found; raises cellframe.Error FindFailed when the find failed")
        .def_property_readonly("register_value", &FindResult::register_value,
                               "Table 6 indicator register: 1 found, 2 NotFound, 3 LowScore, 4 CameraError, 5 Timeout");
    m.def("snap_from", &snap_from, py::arg("base_T_flange"), py::arg("find"),
          "A CameraSnap from a find result. Raises FindFailed when the find failed.");
    m.def("vision_offset", &vision_offset, py::arg("vis_T_obj_ref"), py::arg("find"),
          "Table 6 lines 1–4 for a fixed camera: fixed_camera_offset(ref, find.vis_T_obj). Raises FindFailed.");
    m.def(
        "apply_vision_offset",
        [](const Pose& ref, const FindResult& find, int ufcal, const std::vector<CartesianPoint>& points,
           const FrameTable& frames) { return apply_vision_offset(ref, find, ufcal, points, frames); },
        py::arg("vis_T_obj_ref"), py::arg("find"), py::arg("ufcal"), py::arg("points"), py::arg("frames"),
        "Table 6 as a whole for a fixed camera: the find's offset applied as OFFSET CONDITION PR[x], UFRAME[ufcal] "
        "to every point, whatever its UF. Raises FindFailed before shifting anything, OutOfRange.");

    py::class_<PixelFind>(m, "PixelFind",
                          "A pattern found in the image: origin (u, v pixels) and the direction of its x axis, "
                          "angle_deg from +u towards +v.")
        .def(py::init([](double u, double v, double a) {
                 return PixelFind{u, v, a};
             }),
             py::arg("u") = 0.0, py::arg("v") = 0.0, py::arg("angle_deg") = 0.0)
        .def_readwrite("u", &PixelFind::u)
        .def_readwrite("v", &PixelFind::v)
        .def_readwrite("angle_deg", &PixelFind::angle_deg);
    py::class_<GridCalibration>(m, "GridCalibration",
                                "The pixel → vision frame mapping of a calibrated camera (plane homography), with its "
                                "residual on each dot (mm).")
        .def_property_readonly(
            "vis_H_pixel", [](const GridCalibration& g) { return np_matrix<3>(g.vis_H_pixel); },
            "[x y 1] ∝ H @ [u v 1], numpy (3, 3)")
        .def_property_readonly(
            "residual_mm", [](const GridCalibration& g) { return np_values(g.residual_mm); },
            "|mapped pixel − position in Vis| per dot (mm)")
        .def_readonly("rms_mm", &GridCalibration::rms_mm)
        .def_readonly("max_mm", &GridCalibration::max_mm)
        .def_readonly("mm_per_pixel", &GridCalibration::mm_per_pixel,
                      "size of one pixel on the sheet at the dots' centroid")
        .def_readonly("angles_reversed", &GridCalibration::angles_reversed,
                      "True when image angles turn the opposite way to roll about Vis z")
        .def_readonly("min_dot_weight", &GridCalibration::min_dot_weight)
        .def_readonly("warnings", &GridCalibration::warnings)
        .def(
            "to_vis",
            [](const GridCalibration& g, const ArrayLike& pixel) -> py::object {
                auto a = as_float_array(pixel, "pixel");
                if (a.ndim() == 1) return np_vec2(g.to_vis(vector2(pixel, "pixel")));
                const auto px = points2(pixel, "pixels", "u, v in pixels");
                py::array_t<double> out(std::vector<py::ssize_t>{static_cast<py::ssize_t>(px.size()), 2});
                double* d = out.mutable_data();
                for (std::size_t i = 0; i < px.size(); ++i) {
                    const Eigen::Vector2d v = g.to_vis(px[i]);
                    d[2 * i] = v.x();
                    d[2 * i + 1] = v.y();
                }
                return out;
            },
            py::arg("pixel"),
            "The position in Vis (x, y mm) of a pixel (2,) or of pixels (N, 2). Raises NonFinite, OutOfRange (beyond "
            "the pixel limit or the horizon of the grid plane).")
        .def("measure", &GridCalibration::measure, py::arg("find"),
             "The Vision2d (x, y, roll) in Vis of a PixelFind. Raises as to_vis.");
    m.def(
        "calibrate_grid",
        [](const ArrayLike& pixels, const ArrayLike& vis_p) {
            const auto px = points2(pixels, "pixels", "u, v in pixels");
            const auto vp = points2(vis_p, "vis_p", "x, y in mm on the grid sheet");
            if (px.size() != vp.size()) {
                throw Error(ErrorCode::SizeMismatch,
                            "calibrate_grid: " + std::to_string(px.size()) + " pixels but " +
                                std::to_string(vp.size()) +
                                " sheet positions; give one of each per dot, in the same order");
            }
            std::vector<GridDot> dots;
            for (std::size_t i = 0; i < px.size(); ++i) dots.push_back({px[i], vp[i]});
            return calibrate_grid(dots);
        },
        py::arg("pixels"), py::arg("vis_p"),
        "Grid calibration (Fig. 5): the homography mapping pixels (N, 2: u right, v down) onto the grid sheet (the "
        "vision frame Vis, vis_p (N, 2) in mm), normalised DLT (Hartley & Zisserman Alg. 4.2). Returns a "
        "GridCalibration. Raises TooFewInputs (< 4 dots), NonFinite, OutOfRange, CoincidentPoints, CollinearPoints, "
        "InvalidArgument, SizeMismatch.");

    py::class_<VisionFrameCheck>(m, "VisionFrameCheck", "How far the vision frame lies from UF_cal (§3.2).")
        .def_readonly("ufcal_T_vis", &VisionFrameCheck::ufcal_T_vis)
        .def_readonly("origin_offset_mm", &VisionFrameCheck::origin_offset_mm)
        .def_readonly("angle_deg", &VisionFrameCheck::angle_deg)
        .def_readonly("in_plane_x_mm", &VisionFrameCheck::in_plane_x_mm)
        .def_readonly("in_plane_y_mm", &VisionFrameCheck::in_plane_y_mm)
        .def_readonly("height_mm", &VisionFrameCheck::height_mm)
        .def_readonly("in_plane_rotation_deg", &VisionFrameCheck::in_plane_rotation_deg)
        .def_readonly("tilt_deg", &VisionFrameCheck::tilt_deg)
        .def_readonly("fit", &VisionFrameCheck::fit, "FrameFit with pose = base_T_vis");
    m.def(
        "check_vision_frame",
        [](const Pose& base_T_ufcal, const ArrayLike& vis_p, const ArrayLike& base_p, const FitFrameOptions& options) {
            const auto v = points2(vis_p, "vis_p", "x, y in mm on the grid sheet");
            const auto b = points3(base_p, "base_p");
            if (v.size() != b.size()) {
                throw Error(ErrorCode::SizeMismatch, "check_vision_frame: " + std::to_string(v.size()) +
                                                         " sheet positions but " + std::to_string(b.size()) +
                                                         " touches; give one touch per dot, in the same order");
            }
            std::vector<GridTouch> touches;
            for (std::size_t i = 0; i < v.size(); ++i) touches.push_back({v[i], b[i]});
            return check_vision_frame(base_T_ufcal, touches, options);
        },
        py::arg("base_T_ufcal"), py::arg("vis_p"), py::arg("base_p"), py::arg("options") = FitFrameOptions{},
        "Where the vision frame (the grid sheet) lies relative to UF_cal taught on the same grid: touched dots, "
        "their sheet positions vis_p (N, 2, mm) and the pointer tip base_p (N, 3, mm in R). Returns a "
        "VisionFrameCheck. Raises as fit_frame, and SizeMismatch.");
}

void bind_cell_transfer(py::module_& m) {
    m.def("cell_base_transform", &cell_base_transform, py::arg("baseA_T_fixture"), py::arg("baseB_T_fixture"),
          "The transform between the robot bases of two cells sharing a fixture (Eq. 22): baseB_T_baseA = "
          "baseB_T_fixture @ baseA_T_fixture.inverse().");
    m.def("cell_frame_offset", &cell_frame_offset, py::arg("baseA_T_uf"), py::arg("baseB_T_baseA"),
          "The offset of a user frame between the cells (Eq. 24 under Eq. 23): Oc = baseA_T_uf.inverse() @ "
          "baseB_T_baseA @ baseA_T_uf; P_B = Oc @ P_A with the same UF values.");
    py::class_<CellAlignment>(m, "CellAlignment",
                              "The fixture measured in both cells and the transform between the bases.")
        .def_readonly("baseB_T_baseA", &CellAlignment::baseB_T_baseA, "Eq. 22")
        .def_readonly("fixture_in_a", &CellAlignment::fixture_in_a, "FrameFit, pose = baseA_T_fixture")
        .def_readonly("fixture_in_b", &CellAlignment::fixture_in_b, "FrameFit, pose = baseB_T_fixture")
        .def_readonly("sigma_mm", &CellAlignment::sigma_mm, "measurement noise per coordinate from both fits (mm)")
        .def(
            "transfer_sigma_mm",
            [](const CellAlignment& a, const ArrayLike& p, double s) {
                return a.transfer_sigma_mm(vector3(p, "baseA_p"), s);
            },
            py::arg("baseA_p"), py::arg("measurement_sigma_mm"),
            "1σ (mm) of a point of cell A transferred to cell B caused by alignment noise of measurement_sigma_mm per "
            "coordinate. Raises NonFinite, InvalidArgument.")
        .def("rotation_sigma_deg", &CellAlignment::rotation_sigma_deg, py::arg("measurement_sigma_mm"),
             "1σ (deg) of the rotation of baseB_T_baseA caused by alignment noise.")
        .def_property_readonly("fixture_centroid", [](const CellAlignment& a) { return np_vec3(a.fixture_centroid); })
        .def_property_readonly("rotation_information_inv",
                               [](const CellAlignment& a) { return np_matrix<3>(a.rotation_information_inv); })
        .def_readonly("point_count", &CellAlignment::point_count);
    m.def(
        "align_cells",
        [](const ArrayLike& fixture_points, const ArrayLike& a, const ArrayLike& b, const FitFrameOptions& options) {
            return align_cells(points3(fixture_points, "fixture_points"), points3(a, "baseA_points"),
                               points3(b, "baseB_points"), options);
        },
        py::arg("fixture_points"), py::arg("baseA_points"), py::arg("baseB_points"),
        py::arg("options") = FitFrameOptions{},
        "Measures the common fixture in both cells (points (N, 3) mm: on the fixture drawing, measured in base A, "
        "measured in base B) and returns a CellAlignment with baseB_T_baseA (Eq. 22). Raises SizeMismatch, "
        "TooFewInputs, NonFinite, CoincidentPoints, CollinearPoints, InvalidArgument.");
    py::enum_<TransferMode>(m, "TransferMode", "How the converted points relate to cell B's user frames.")
        .value("ShiftPoints", TransferMode::ShiftPoints, "Eq. 23–24: UFRAMEs keep cell A's values; points move")
        .value("RewriteFrames", TransferMode::RewriteFrames, "points keep their numbers; UFRAMEs rewritten");
    py::enum_<ToolTransfer>(m, "ToolTransfer", "Where the tool difference between the two robots goes.")
        .value("KeepToolValues", ToolTransfer::KeepToolValues,
               "UTOOLs keep cell A's values; points absorb the difference")
        .value("UseTaughtTools", ToolTransfer::UseTaughtTools, "UTOOLs get the values taught on robot B");
    py::class_<RobotTool>(m, "RobotTool", "A tool frame as taught on robot B for tool number utool.")
        .def(py::init([](int utool, const Pose& t) {
                 return RobotTool{utool, t};
             }),
             py::arg("utool"), py::arg("flange_T_tool"))
        .def_readwrite("utool", &RobotTool::utool)
        .def_readwrite("flange_T_tool", &RobotTool::flange_T_tool);
    py::class_<CellTransfer>(m, "CellTransfer", "The converted program for cell B.")
        .def_readonly("points", &CellTransfer::points, "list of CartesianPoint")
        .def_readonly("frames", &CellTransfer::frames, "the FrameTable cell B needs")
        .def_property_readonly(
            "shift_mm", [](const CellTransfer& t) { return np_values(t.shift_mm); },
            "how far each point's tool tip moved in its UF (mm)");
    m.def(
        "transfer_points",
        [](const std::vector<CartesianPoint>& points_a, const FrameTable& frames_a, const Pose& baseB_T_baseA,
           TransferMode mode, ToolTransfer tools, const std::vector<RobotTool>& robot_b_tools) {
            return transfer_points(points_a, frames_a, baseB_T_baseA, mode, tools, robot_b_tools);
        },
        py::arg("points_a"), py::arg("frames_a"), py::arg("baseB_T_baseA"), py::arg("mode"), py::arg("tools"),
        py::arg("robot_b_tools") = std::vector<RobotTool>{},
        "Converts cell A's Cartesian points for cell B (§5): frames per mode, tools per tools. Each converted point, "
        "executed in cell B with the returned frame table, puts robot B's real tool tip at baseB_T_baseA @ UF_A @ P_A. "
        "Raises OutOfRange, Duplicate, NonFinite.");
}

}  // namespace

void bind_apps_cell(py::module_& m) {
    bind_offsets(m);
    bind_vision(m);
    bind_cell_transfer(m);
}

}  // namespace cellframe::python
