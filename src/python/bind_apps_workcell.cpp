// The simulated workcell of offline programming (include/cellframe/cell/workcell.hpp): devices,
// tag paths, snap helpers, the calibrations against the real cell (§4.2) and the export of tags.

#include <cellframe/cell/workcell.hpp>

#include <pybind11/stl.h>

#include <string>
#include <vector>

#include "bind_apps.hpp"
#include "convert.hpp"

namespace cellframe::python {

namespace {

DeviceGeometry geometry_from(const ArrayLike& vertices, const std::vector<std::vector<std::size_t>>& faces) {
    DeviceGeometry g;
    if (!vertices.is_none()) g.vertices = points3(vertices, "vertices");
    g.faces = faces;
    return g;
}

}  // namespace

void bind_apps_workcell(py::module_& m) {
    py::class_<DeviceGeometry>(m, "DeviceGeometry",
                               "Polygonal geometry of a device in its device frame: vertices (N, 3 mm) and faces as "
                               "vertex indices, counter-clockwise seen from outside.")
        .def(py::init(&geometry_from), py::arg("vertices") = py::none(),
             py::arg("faces") = std::vector<std::vector<std::size_t>>{})
        .def_property(
            "vertices", [](const DeviceGeometry& g) { return np_rows3(g.vertices); },
            [](DeviceGeometry& g, const ArrayLike& v) { g.vertices = points3(v, "vertices"); })
        .def_readwrite("faces", &DeviceGeometry::faces);
    py::class_<Device>(m, "Device", "A device of the workcell: its name, its frame cell_T_device (B[i]), its geometry.")
        .def_readonly("name", &Device::name)
        .def_readonly("cell_T_device", &Device::cell_T_device)
        .def_readonly("geometry", &Device::geometry);
    py::class_<Tag>(m, "Tag", "A tag point: a frame attached to a device, device_T_tag (B[i] T Tag[n]).")
        .def_readonly("name", &Tag::name)
        .def_readonly("device_T_tag", &Tag::device_T_tag);
    py::class_<TagPath>(m, "TagPath", "A tag path attached to one device, its tags in order.")
        .def_readonly("name", &TagPath::name)
        .def_readonly("device", &TagPath::device)
        .def_readonly("tags", &TagPath::tags);

    py::class_<Workcell>(m, "Workcell",
                         "A simulated workcell (§4): the robot device (base R at cell_T_base, its controller's "
                         "FrameTable), other devices and tag paths. Lookups that find nothing raise NotFound, names "
                         "used twice Duplicate. Getters return copies.")
        .def(py::init<std::string, const Pose&, FrameTable>(), py::arg("robot_name"), py::arg("cell_T_base"),
             py::arg("frames") = FrameTable{})
        .def(
            "add_device",
            [](Workcell& w, std::string name, const Pose& cell_T_device, const DeviceGeometry& g) {
                return w.add_device(std::move(name), cell_T_device, g);
            },
            py::arg("name"), py::arg("cell_T_device"), py::arg("geometry") = DeviceGeometry{},
            "Adds a device with its frame at cell_T_device; returns a copy of it. Raises InvalidArgument, Duplicate.")
        .def("device", &Workcell::device, py::arg("name"), "The device name (a copy). Raises NotFound.")
        .def("set_device_pose", &Workcell::set_device_pose, py::arg("name"), py::arg("cell_T_device"),
             "Moves a device; its tags follow. Raises NotFound.")
        .def_property_readonly(
            "devices", [](const Workcell& w) { return std::vector<Device>(w.devices().begin(), w.devices().end()); },
            "all devices, the robot device first (copies)")
        .def_property_readonly("robot", &Workcell::robot, "the robot device (a copy); its frame is the robot's base R")
        .def_property(
            "robot_frames", [](const Workcell& w) { return w.robot_frames(); },
            [](Workcell& w, const FrameTable& f) { w.robot_frames() = f; },
            "the simulated controller's FrameTable (a copy; assign a whole table to change it)")
        .def("base_T_device", &Workcell::base_T_device, py::arg("name"),
             "base_T_device = cell_T_base.inverse() @ cell_T_device. Raises NotFound.")
        .def(
            "add_path",
            [](Workcell& w, std::string name, const std::string& device) {
                return w.add_path(std::move(name), device);
            },
            py::arg("name"), py::arg("device"),
            "Step 1: a tag path attached to a device. Raises InvalidArgument, NotFound, Duplicate.")
        .def("add_tag", &Workcell::add_tag, py::arg("path"), py::arg("name"), py::arg("device_T_tag"),
             "Step 2: appends a tag with its pose in the path's device frame. Raises NotFound, InvalidArgument, "
             "Duplicate.")
        .def("set_tag_pose", &Workcell::set_tag_pose, py::arg("path"), py::arg("tag"), py::arg("device_T_tag"),
             "Step 3: sets a tag's pose in its device frame. Raises NotFound.")
        .def("path", &Workcell::path, py::arg("name"), "The path (a copy). Raises NotFound.")
        .def("tag", &Workcell::tag, py::arg("path"), py::arg("tag"), "The tag (a copy). Raises NotFound.")
        .def("base_T_tag", &Workcell::base_T_tag, py::arg("path"), py::arg("tag"),
             "A tag in the robot's base frame R: base_T_device @ device_T_tag. Raises NotFound.");

    py::enum_<Axis>(m, "Axis", "A signed axis of a tag frame.")
        .value("PlusX", Axis::PlusX)
        .value("MinusX", Axis::MinusX)
        .value("PlusY", Axis::PlusY)
        .value("MinusY", Axis::MinusY)
        .value("PlusZ", Axis::PlusZ)
        .value("MinusZ", Axis::MinusZ);
    const auto unit_x = np_vec3(Eigen::Vector3d::UnitX());
    m.def(
        "surface_tag",
        [](const ArrayLike& p, const ArrayLike& normal, Axis axis, const ArrayLike& reference) {
            return surface_tag(vector3(p, "device_p"), vector3(normal, "normal"), axis,
                               vector3(reference, "reference"));
        },
        py::arg("device_p"), py::arg("normal"), py::arg("approach_axis"), py::arg("reference") = unit_x,
        "A tag at device_p whose approach_axis is along the surface normal; the next axis (x→y→z→x) is reference "
        "projected onto the surface. Raises NonFinite, InvalidArgument (zero normal).");
    m.def(
        "snap_vertex",
        [](const DeviceGeometry& g, std::size_t v, const ArrayLike& R) {
            return snap_vertex(g, v, R.is_none() ? Eigen::Matrix3d::Identity() : matrix3(R, "device_R_tag"));
        },
        py::arg("geometry"), py::arg("vertex"), py::arg("device_R_tag") = py::none(),
        "A tag on a vertex with orientation device_R_tag (3, 3; default the device axes). Raises OutOfRange, "
        "NotRigid.");
    m.def(
        "snap_edge_midpoint",
        [](const DeviceGeometry& g, std::size_t v0, std::size_t v1, const ArrayLike& R) {
            return snap_edge_midpoint(g, v0, v1,
                                      R.is_none() ? Eigen::Matrix3d::Identity() : matrix3(R, "device_R_tag"));
        },
        py::arg("geometry"), py::arg("v0"), py::arg("v1"), py::arg("device_R_tag") = py::none(),
        "A tag at the midpoint of the edge v0–v1 (consecutive in some face). Raises OutOfRange, NotFound, NotRigid.");
    m.def(
        "snap_polygon_centre",
        [](const DeviceGeometry& g, std::size_t face, Axis axis, const ArrayLike& reference) {
            return snap_polygon_centre(g, face, axis, vector3(reference, "reference"));
        },
        py::arg("geometry"), py::arg("face"), py::arg("approach_axis"), py::arg("reference") = unit_x,
        "A tag at the area centroid of a planar face, approach_axis along its outward normal. Raises OutOfRange, "
        "TooFewInputs, CollinearPoints, InvalidArgument (non-planar).");
    m.def(
        "snap_surface",
        [](const DeviceGeometry& g, std::size_t face, const ArrayLike& near, Axis axis, const ArrayLike& reference) {
            return snap_surface(g, face, vector3(near, "device_p_near"), axis, vector3(reference, "reference"));
        },
        py::arg("geometry"), py::arg("face"), py::arg("device_p_near"), py::arg("approach_axis"),
        py::arg("reference") = unit_x,
        "A tag on a face at the projection of device_p_near. Raises as snap_polygon_centre, InvalidArgument "
        "(outside the face), NonFinite.");

    py::class_<TagTouch>(m, "TagTouch", "A real robot point uploaded for a tag (path, tag, robot_point).")
        .def(py::init([](std::string path, std::string tag, const CartesianPoint& p) {
                 return TagTouch{std::move(path), std::move(tag), p};
             }),
             py::arg("path"), py::arg("tag"), py::arg("robot_point"))
        .def_readwrite("path", &TagTouch::path)
        .def_readwrite("tag", &TagTouch::tag)
        .def_readwrite("robot_point", &TagTouch::robot_point);
    py::class_<DeviceCalibration>(m, "DeviceCalibration", "Result of calibrating a fixture device's frame.")
        .def_readonly("device", &DeviceCalibration::device)
        .def_readonly("cell_T_device_before", &DeviceCalibration::cell_T_device_before)
        .def_readonly("cell_T_device_after", &DeviceCalibration::cell_T_device_after)
        .def_readonly("fit", &DeviceCalibration::fit, "FrameFit, pose = base_T_device")
        .def_readonly("moved_mm", &DeviceCalibration::moved_mm)
        .def_readonly("rotated_deg", &DeviceCalibration::rotated_deg);
    m.def(
        "calibrate_device_frame",
        [](Workcell& cell, const std::vector<TagTouch>& touches, const FrameTable& real_frames,
           const FitFrameOptions& options) { return calibrate_device_frame(cell, touches, real_frames, options); },
        py::arg("cell"), py::arg("touches"), py::arg("real_frames"), py::arg("options") = FitFrameOptions{},
        "Calibrates the frame of the fixture device carrying the touched tags (§4.2): the device moves in `cell` "
        "(its tags follow). Raises TooFewInputs (< 3 tags), NotFound, InvalidArgument, OutOfRange, and as fit_frame.");
    py::class_<RobotToolCalibration>(m, "RobotToolCalibration", "Result of calibrating the robot device's tool.")
        .def_readonly("utool", &RobotToolCalibration::utool)
        .def_readonly("flange_T_tool_before", &RobotToolCalibration::flange_T_tool_before)
        .def_readonly("flange_T_tool_after", &RobotToolCalibration::flange_T_tool_after)
        .def_readonly("fit", &RobotToolCalibration::fit, "ToolFit of the three-point method")
        .def_readonly("moved_mm", &RobotToolCalibration::moved_mm);
    m.def("calibrate_robot_tool",
          py::overload_cast<Workcell&, int, const Pose&, const Pose&, const Pose&, const TeachTolerances&>(
              &calibrate_robot_tool),
          py::arg("cell"), py::arg("utool"), py::arg("t1"), py::arg("t2"), py::arg("t3"),
          py::arg("tolerances") = TeachTolerances{},
          "Calibrates UT[utool] of the robot device from three real touch flange poses (§4.2 with Eq. 7–8); the "
          "simulated tool's orientation is kept. Raises OutOfRange, and as teach_tool_three_point.");
    m.def("calibrate_robot_tool",
          py::overload_cast<Workcell&, int, const CartesianPoint&, const CartesianPoint&, const CartesianPoint&,
                            const FrameTable&, const TeachTolerances&>(&calibrate_robot_tool),
          py::arg("cell"), py::arg("utool"), py::arg("p1"), py::arg("p2"), py::arg("p3"), py::arg("real_frames"),
          py::arg("tolerances") = TeachTolerances{},
          "The same from three uploaded Cartesian points (any UF/UT of the real controller's real_frames).");
    m.def("user_frame_from_tags", &user_frame_from_tags, py::arg("cell"), py::arg("path"), py::arg("origin_tag"),
          py::arg("x_tag"), py::arg("y_tag"), py::arg("tolerances") = TeachTolerances{},
          "A user frame base_T_uf from three tags of a path (three-point method on their origins). Raises NotFound, "
          "and as teach_user_frame_three_point.");
    m.def("export_tags",
          py::overload_cast<const Workcell&, std::string_view, int, int, int, const Config&>(&export_tags),
          py::arg("cell"), py::arg("path"), py::arg("uframe"), py::arg("utool"), py::arg("tip_utool"),
          py::arg("config") = Config{},
          "The tags of a path as robot points in (uframe, utool): the tool frame of UT tip_utool coincides with each "
          "tag. Comments are the tag names. Raises NotFound, OutOfRange.");
    m.def("export_tags", py::overload_cast<const Workcell&, std::string_view, int, int, const Config&>(&export_tags),
          py::arg("cell"), py::arg("path"), py::arg("uframe"), py::arg("utool"), py::arg("config") = Config{},
          "export_tags with tip_utool = utool.");
}

}  // namespace cellframe::python
