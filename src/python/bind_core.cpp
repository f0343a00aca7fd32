// Vendor conventions (core/conventions.hpp), robot points, CONFIG, position registers and the frame
// table (frames/point.hpp, frames/frame_table.hpp). Kinematics and motion are in
// bind_core_kinematics.cpp, the .LS programs in bind_core_ls.cpp.

#include <cellframe/core/conventions.hpp>
#include <cellframe/core/format.hpp>
#include <cellframe/core/pose.hpp>
#include <cellframe/core/warning.hpp>
#include <cellframe/frames/frame_table.hpp>
#include <cellframe/frames/point.hpp>

#include <pybind11/numpy.h>
#include <pybind11/operators.h>
#include <pybind11/stl.h>

#include <string>
#include <vector>

#include "bind_core_parts.hpp"
#include "bindings.hpp"
#include "convert.hpp"

namespace cellframe::python {

namespace {

/// Binds a vendor struct of plain double fields: keyword constructor, fields, iteration, repr,
/// equality, pickling, and the pair from_<vendor>(v) / to_<vendor>(T).
template <typename V, std::size_t N>
void bind_vendor(py::module_& m, const char* cls, const char* doc, const std::array<const char*, N>& names,
                 const std::array<double V::*, N>& fields, const std::array<const char*, N>& units,
                 Pose (*from)(const V&), V (*to)(const Pose&), const char* from_name, const char* from_doc,
                 const char* to_name, const char* to_doc) {
    py::class_<V> c(m, cls, doc);
    c.def(py::init([names, fields](const py::args& args, const py::kwargs& kwargs) {
              V v{};
              if (args.size() > N) {
                  throw Error(ErrorCode::SizeMismatch, std::string("too many values: expected at most ") +
                                                           std::to_string(N) + " (" + names[0] + ", ...)");
              }
              std::array<bool, N> set{};
              for (std::size_t i = 0; i < args.size(); ++i) {
                  v.*fields[i] = args[i].template cast<double>();
                  set[i] = true;
              }
              for (auto [key, value] : kwargs) {
                  const std::string k = key.template cast<std::string>();
                  std::size_t i = 0;
                  while (i < N && k != names[i]) ++i;
                  if (i == N) throw Error(ErrorCode::InvalidArgument, "unknown field '" + k + "'");
                  if (set[i]) throw Error(ErrorCode::Duplicate, "field '" + k + "' given twice");
                  v.*fields[i] = value.template cast<double>();
                  set[i] = true;
              }
              return v;
          }),
          "Positional values in the order of the fields, or keywords; missing ones are the defaults.");
    for (std::size_t i = 0; i < N; ++i) c.def_readwrite(names[i], fields[i], units[i]);
    c.def("__iter__", [fields](const V& v) {
        py::list l;
        for (std::size_t i = 0; i < N; ++i) l.append(v.*fields[i]);
        return py::iter(l);
    });
    c.def("__len__", [](const V&) { return N; });
    c.def("__getitem__", [fields](const V& v, py::ssize_t i) {
        if (i < 0) i += static_cast<py::ssize_t>(N);
        if (i < 0 || i >= static_cast<py::ssize_t>(N)) throw py::index_error("index out of range");
        return v.*fields[static_cast<std::size_t>(i)];
    });
    c.def(py::self == py::self);
    c.def("__repr__", [cls, names, fields](const V& v) {
        std::string s = std::string(cls) + "(";
        for (std::size_t i = 0; i < N; ++i)
            s += (i ? ", " : "") + std::string(names[i]) + "=" + format_number(v.*fields[i], 6);
        return s + ")";
    });
    c.def(py::pickle(
        [fields](const V& v) {
            py::list l;
            for (std::size_t i = 0; i < N; ++i) l.append(v.*fields[i]);
            return py::tuple(l);
        },
        [fields](const py::tuple& t) {
            if (t.size() != N) throw Error(ErrorCode::SizeMismatch, "pickled state of the wrong size");
            V v{};
            for (std::size_t i = 0; i < N; ++i) v.*fields[i] = t[i].template cast<double>();
            return v;
        }));
    m.def(from_name, from, py::arg("v"), from_doc);
    m.def(to_name, to, py::arg("T"), to_doc);
}

}  // namespace

void bind_core(py::module_& m) {
    // ---- core/conventions.hpp -----------------------------------------------------------------
    bind_vendor<KukaXyzabc, 6>(
        m, "KukaXyzabc", "KUKA KRL FRAME/POS/E6POS: X Y Z mm, A B C deg, R = Rz(A)·Ry(B)·Rx(C).",
        {"x", "y", "z", "a", "b", "c"},
        {&KukaXyzabc::x, &KukaXyzabc::y, &KukaXyzabc::z, &KukaXyzabc::a, &KukaXyzabc::b, &KukaXyzabc::c},
        {"mm", "mm", "mm", "deg, about Z (first)", "deg, about Y (middle)", "deg, about X (last)"}, &from_kuka,
        &to_kuka, "from_kuka", "Pose from KUKA X Y Z A B C (mm, deg), R = Rz(A)·Ry(B)·Rx(C).", "to_kuka",
        "KUKA X Y Z A B C of a pose: A, C in (-180, 180], B in [-90, 90]; numerically A = r, B = p, C = w.");
    bind_vendor<AbbPose, 7>(
        m, "AbbPose", "ABB RAPID pos + orient: X Y Z mm and the unit quaternion q1..q4 = (w, x, y, z).",
        {"x", "y", "z", "q1", "q2", "q3", "q4"},
        {&AbbPose::x, &AbbPose::y, &AbbPose::z, &AbbPose::q1, &AbbPose::q2, &AbbPose::q3, &AbbPose::q4},
        {"mm", "mm", "mm", "w, scalar part", "x", "y", "z"}, &from_abb, &to_abb, "from_abb",
        "Pose from ABB pos + orient; the quaternion must have norm 1 within the library's tolerance (InvalidArgument "
        "gives the norm found).",
        "to_abb", "ABB pos + orient of a pose: q1 >= 0.");
    bind_vendor<YaskawaPose, 6>(
        m, "YaskawaPose", "Yaskawa Motoman X Y Z mm, Rx Ry Rz deg, R = Rz(Rz)·Ry(Ry)·Rx(Rx) (as FANUC W P R).",
        {"x", "y", "z", "rx", "ry", "rz"},
        {&YaskawaPose::x, &YaskawaPose::y, &YaskawaPose::z, &YaskawaPose::rx, &YaskawaPose::ry, &YaskawaPose::rz},
        {"mm", "mm", "mm", "deg", "deg", "deg"}, &from_yaskawa, &to_yaskawa, "from_yaskawa",
        "Pose from Yaskawa X Y Z Rx Ry Rz.", "to_yaskawa", "Yaskawa X Y Z Rx Ry Rz of a pose (= FANUC w, p, r).");
    bind_vendor<StaubliPose, 6>(
        m, "StaubliPose", "Stäubli VAL3 trsf: x y z mm, rx ry rz deg, R = Rx(rx)·Ry(ry)·Rz(rz).",
        {"x", "y", "z", "rx", "ry", "rz"},
        {&StaubliPose::x, &StaubliPose::y, &StaubliPose::z, &StaubliPose::rx, &StaubliPose::ry, &StaubliPose::rz},
        {"mm", "mm", "mm", "deg", "deg", "deg"}, &from_staubli, &to_staubli, "from_staubli",
        "Pose from Stäubli x y z rx ry rz.", "to_staubli", "Stäubli x y z rx ry rz of a pose.");
    bind_vendor<UrPose, 6>(
        m, "UrPose", "Universal Robots p[x, y, z, rx, ry, rz]: position in METRES, rotation vector in RADIANS.",
        {"x_m", "y_m", "z_m", "rx_rad", "ry_rad", "rz_rad"},
        {&UrPose::x_m, &UrPose::y_m, &UrPose::z_m, &UrPose::rx_rad, &UrPose::ry_rad, &UrPose::rz_rad},
        {"m", "m", "m", "rad", "rad", "rad"}, &from_ur, &to_ur, "from_ur",
        "Pose from a URScript pose (m, rotation vector in rad).", "to_ur",
        "URScript pose of a pose: metres, rotation vector with angle in [0, pi].");
    bind_vendor<KawasakiXyzoat, 6>(
        m, "KawasakiXyzoat", "Kawasaki AS XYZOAT: X Y Z mm, O A T deg, R = Rz(O)·Ry(A)·Rz(T).",
        {"x", "y", "z", "o", "a", "t"},
        {&KawasakiXyzoat::x, &KawasakiXyzoat::y, &KawasakiXyzoat::z, &KawasakiXyzoat::o, &KawasakiXyzoat::a,
         &KawasakiXyzoat::t},
        {"mm", "mm", "mm", "deg", "deg", "deg"}, &from_kawasaki, &to_kawasaki, "from_kawasaki",
        "Pose from Kawasaki X Y Z O A T.", "to_kawasaki", "Kawasaki X Y Z O A T of a pose: A in [0, 180].");
    bind_vendor<MitsubishiXyzabc, 6>(
        m, "MitsubishiXyzabc",
        "Mitsubishi MELFA X Y Z mm, A B C deg, R = Rz(C)·Ry(B)·Rx(A) (letters opposite to KUKA's).",
        {"x", "y", "z", "a", "b", "c"},
        {&MitsubishiXyzabc::x, &MitsubishiXyzabc::y, &MitsubishiXyzabc::z, &MitsubishiXyzabc::a, &MitsubishiXyzabc::b,
         &MitsubishiXyzabc::c},
        {"mm", "mm", "mm", "deg, about X", "deg, about Y", "deg, about Z"}, &from_mitsubishi, &to_mitsubishi,
        "from_mitsubishi", "Pose from Mitsubishi X Y Z A B C.", "to_mitsubishi",
        "Mitsubishi X Y Z A B C of a pose (= FANUC w, p, r).");
    bind_vendor<DoosanPose, 6>(
        m, "DoosanPose", "Doosan posx: X Y Z mm, A B C deg, R = Rz(A)·Ry(B)·Rz(C).", {"x", "y", "z", "a", "b", "c"},
        {&DoosanPose::x, &DoosanPose::y, &DoosanPose::z, &DoosanPose::a, &DoosanPose::b, &DoosanPose::c},
        {"mm", "mm", "mm", "deg", "deg", "deg"}, &from_doosan, &to_doosan, "from_doosan",
        "Pose from Doosan X Y Z A B C.", "to_doosan", "Doosan X Y Z A B C of a pose: B in [0, 180].");

    // ---- frames/point.hpp ---------------------------------------------------------------------
    py::enum_<Wrist>(m, "Wrist", "Wrist flip of FANUC CONFIG: N (NoFlip) or F (Flip).")
        .value("NoFlip", Wrist::NoFlip)
        .value("Flip", Wrist::Flip);
    py::enum_<Elbow>(m, "Elbow", "Elbow of FANUC CONFIG: U (Up) or D (Down).")
        .value("Up", Elbow::Up)
        .value("Down", Elbow::Down);
    py::enum_<Arm>(m, "Arm", "Arm of FANUC CONFIG: T (Front, 'toward') or B (Back).")
        .value("Front", Arm::Front)
        .value("Back", Arm::Back);
    m.attr("max_turn_number") = max_turn_number;
    m.attr("max_joints") = max_joints;
    m.attr("max_utool") = max_utool;
    m.attr("max_uframe") = max_uframe;

    py::class_<Config>(m, "Config",
                       "FANUC configuration of a Cartesian point: flip, elbow, front/back and three turn numbers (of "
                       "J1, J4, J6). Text form as in .LS files: 'N U T, 0, 0, 0'.")
        .def(py::init<>(), "'N U T, 0, 0, 0'.")
        .def(py::init([](const std::string& text) { return Config::parse(text); }), py::arg("text"),
             "Parses a CONFIG string (as Config.parse).")
        .def(py::init([](Wrist w, Elbow e, Arm a, const std::array<int, 3>& turns) {
                 Config c;
                 c.wrist = w;
                 c.elbow = e;
                 c.arm = a;
                 c.turns = turns;
                 return c;
             }),
             py::arg("wrist"), py::arg("elbow"), py::arg("arm"), py::arg("turns") = std::array<int, 3>{0, 0, 0})
        .def_static("parse", &Config::parse, py::arg("text"),
                    "Parses 'N U T, 0, 0, 0', 'F D B, 1, 0, -1', 'NUT, 0, 0, 0', 'NUT 000', 'N U T 0 0 0' (quotes and "
                    "blanks ignored). Raises cellframe.Error MalformedConfig saying where and what was expected.")
        .def_readwrite("wrist", &Config::wrist)
        .def_readwrite("elbow", &Config::elbow)
        .def_readwrite("arm", &Config::arm)
        .def_readwrite("turns", &Config::turns, "Turn numbers of J1, J4, J6 (a list of 3 ints).")
        .def("to_string", &Config::to_string, "'N U T, 0, 0, 0', as FANUC writes it in /POS.")
        .def("__str__", &Config::to_string)
        .def("__repr__", [](const Config& c) { return "Config('" + c.to_string() + "')"; })
        .def(py::self == py::self)
        .def("__hash__", [](const Config& c) { return py::hash(py::str(c.to_string())); })
        .def(py::pickle([](const Config& c) { return c.to_string(); },
                        [](const std::string& s) { return Config::parse(s); }));

    py::class_<CartesianPoint>(m, "CartesianPoint",
                               "A taught Cartesian robot point (Eq. 11): uf_T_tool, the pose of UT[utool] in "
                               "UF[uframe], with CONFIG, extended axes (deg or mm) and a comment. UF 0 is the base "
                               "frame R, UT 0 the flange.")
        .def(py::init([](const Pose& uf_T_tool, int uframe, int utool, const Config& config,
                         const py::object& extended_axes, const std::string& comment) {
                 CartesianPoint p;
                 p.uf_T_tool = uf_T_tool;
                 p.uframe = uframe;
                 p.utool = utool;
                 p.config = config;
                 if (!extended_axes.is_none()) p.extended_axes = vector_any(extended_axes, "extended_axes");
                 p.comment = comment;
                 validate(p);
                 return p;
             }),
             py::arg("uf_T_tool") = Pose(), py::arg("uframe") = 0, py::arg("utool") = 0, py::arg("config") = Config(),
             py::arg("extended_axes") = py::none(), py::arg("comment") = "")
        .def_readwrite("uf_T_tool", &CartesianPoint::uf_T_tool)
        .def_readwrite("uframe", &CartesianPoint::uframe)
        .def_readwrite("utool", &CartesianPoint::utool)
        .def_readwrite("config", &CartesianPoint::config)
        .def_readwrite("extended_axes", &CartesianPoint::extended_axes)
        .def_readwrite("comment", &CartesianPoint::comment)
        .def("__repr__",
             [](const CartesianPoint& p) {
                 return "CartesianPoint(" + format_xyzwpr(p.uf_T_tool.xyzwpr()) + ", UF " + std::to_string(p.uframe) +
                        ", UT " + std::to_string(p.utool) + ", '" + p.config.to_string() + "')";
             })
        .def(py::pickle(
            [](const CartesianPoint& p) {
                return py::make_tuple(p.uf_T_tool, p.uframe, p.utool, p.config, p.extended_axes, p.comment);
            },
            [](const py::tuple& t) {
                if (t.size() != 6) throw Error(ErrorCode::SizeMismatch, "CartesianPoint: pickled state is not 6 items");
                CartesianPoint p;
                p.uf_T_tool = t[0].cast<Pose>();
                p.uframe = t[1].cast<int>();
                p.utool = t[2].cast<int>();
                p.config = t[3].cast<Config>();
                p.extended_axes = t[4].cast<std::vector<double>>();
                p.comment = t[5].cast<std::string>();
                validate(p);
                return p;
            }));

    py::class_<JointPoint>(m, "JointPoint",
                           "A joint point: J1..Jn as the controller shows them (deg rotary, mm linear), extended axes "
                           "and a comment.")
        .def(py::init([](const py::handle& joints, const py::object& extended_axes, const std::string& comment) {
                 JointPoint p;
                 p.joints = vector_any(joints, "joints");
                 if (!extended_axes.is_none()) p.extended_axes = vector_any(extended_axes, "extended_axes");
                 p.comment = comment;
                 validate(p);
                 return p;
             }),
             py::arg("joints"), py::arg("extended_axes") = py::none(), py::arg("comment") = "")
        .def_readwrite("joints", &JointPoint::joints)
        .def_readwrite("extended_axes", &JointPoint::extended_axes)
        .def_readwrite("comment", &JointPoint::comment)
        .def("__repr__",
             [](const JointPoint& p) {
                 std::string s = "JointPoint([";
                 for (std::size_t i = 0; i < p.joints.size(); ++i) s += (i ? ", " : "") + format_number(p.joints[i], 3);
                 return s + "])";
             })
        .def(py::pickle([](const JointPoint& p) { return py::make_tuple(p.joints, p.extended_axes, p.comment); },
                        [](const py::tuple& t) {
                            if (t.size() != 3)
                                throw Error(ErrorCode::SizeMismatch, "JointPoint: pickled state is not 3 items");
                            JointPoint p;
                            p.joints = t[0].cast<std::vector<double>>();
                            p.extended_axes = t[1].cast<std::vector<double>>();
                            p.comment = t[2].cast<std::string>();
                            validate(p);
                            return p;
                        }));
    m.def("validate", py::overload_cast<const JointPoint&>(&validate), py::arg("point"),
          "Checks a joint point: 1..9 joints, finite, within ±1e6. Raises InvalidArgument, NonFinite, OutOfRange.");
    m.def("validate", py::overload_cast<const CartesianPoint&>(&validate), py::arg("point"),
          "Checks a Cartesian point: translation within ±1e6 mm, extended axes finite.");

    // ---- frames/frame_table.hpp ---------------------------------------------------------------
    py::class_<PositionRegister>(m, "PositionRegister",
                                 "A position register PR[x]: Cartesian (x y z w p r with CONFIG, no frame of its own: "
                                 "read in the active UF/UT) or joint.")
        .def(py::init<>(), "An empty register: Cartesian zeros.")
        .def_static(
            "cartesian",
            [](const Pose& value, const Config& config, const py::object& extended_axes) {
                std::vector<double> e;
                if (!extended_axes.is_none()) e = vector_any(extended_axes, "extended_axes");
                return PositionRegister::cartesian(value, config, e);
            },
            py::arg("value"), py::arg("config") = Config(), py::arg("extended_axes") = py::none(),
            "A Cartesian register holding `value` (numbers only; no frame attached).")
        .def_static(
            "joint", [](const JointPoint& j) { return PositionRegister::joint(j); }, py::arg("joints"),
            "A joint register (validated).")
        .def_property_readonly("is_cartesian", &PositionRegister::is_cartesian)
        .def_property_readonly("pose", &PositionRegister::pose, "The Cartesian value (WrongKind for a joint register).")
        .def_property_readonly("config", &PositionRegister::config, "CONFIG (WrongKind for a joint register).")
        .def_property_readonly("extended_axes", &PositionRegister::extended_axes)
        .def_property_readonly("joints", &PositionRegister::joints, "The joint value (WrongKind for a Cartesian one).")
        .def("read_in", &PositionRegister::read_in, py::arg("active_uframe"), py::arg("active_utool"),
             "The Cartesian register read as a robot point in the active frames (chapter §2.2).")
        .def(py::pickle(
            [](const PositionRegister& r) {
                if (r.is_cartesian()) return py::make_tuple(true, r.pose(), r.config(), r.extended_axes());
                return py::make_tuple(false, r.joints());
            },
            [](const py::tuple& t) {
                if (t.size() == 4 && t[0].cast<bool>()) {
                    return PositionRegister::cartesian(t[1].cast<Pose>(), t[2].cast<Config>(),
                                                       t[3].cast<std::vector<double>>());
                }
                if (t.size() == 2 && !t[0].cast<bool>()) return PositionRegister::joint(t[1].cast<JointPoint>());
                throw Error(ErrorCode::SizeMismatch, "PositionRegister: pickled state is not a register's");
            }));

    py::class_<FrameTable>(m, "FrameTable",
                           "The controller's frame table: UFRAME[1..9] (base_T_uf) and UTOOL[1..10] (flange_T_tool). "
                           "UF 0 is the base frame R and UT 0 the flange, both the identity and fixed; frames not set "
                           "are the identity.")
        .def(py::init<>())
        .def(py::init([](const py::dict& uframes, const py::dict& utools) {
                 FrameTable t;
                 for (auto [k, v] : uframes) t.set_uframe(k.cast<int>(), pose_of(v, "uframes value"));
                 for (auto [k, v] : utools) t.set_utool(k.cast<int>(), pose_of(v, "utools value"));
                 return t;
             }),
             py::arg("uframes") = py::dict(), py::arg("utools") = py::dict(),
             "From {number: Pose} dictionaries: FrameTable(uframes={1: O}, utools={1: T}).")
        .def("uframe", &FrameTable::uframe, py::arg("i"), "base_T_uf of UF[i], i in 0..9 (OutOfRange otherwise).")
        .def("utool", &FrameTable::utool, py::arg("k"), "flange_T_tool of UT[k], k in 0..10.")
        .def("set_uframe", py::overload_cast<int, const Pose&>(&FrameTable::set_uframe), py::arg("i"),
             py::arg("base_T_uf"), "UFRAME[i] = base_T_uf, i in 1..9.")
        .def("set_uframe", py::overload_cast<int, const PositionRegister&>(&FrameTable::set_uframe), py::arg("i"),
             py::arg("pr"), "UFRAME[i] = PR[x] (Table 4).")
        .def("set_utool", py::overload_cast<int, const Pose&>(&FrameTable::set_utool), py::arg("k"),
             py::arg("flange_T_tool"), "UTOOL[k] = flange_T_tool, k in 1..10.")
        .def("set_utool", py::overload_cast<int, const PositionRegister&>(&FrameTable::set_utool), py::arg("k"),
             py::arg("pr"), "UTOOL[k] = PR[x].")
        .def(py::pickle(
            [](const FrameTable& t) {
                py::list uf;
                py::list ut;
                for (int i = 1; i <= max_uframe; ++i) uf.append(t.uframe(i));
                for (int k = 1; k <= max_utool; ++k) ut.append(t.utool(k));
                return py::make_tuple(uf, ut);
            },
            [](const py::tuple& s) {
                if (s.size() != 2) throw Error(ErrorCode::SizeMismatch, "FrameTable: pickled state is not 2 lists");
                const auto uf = s[0].cast<std::vector<Pose>>();
                const auto ut = s[1].cast<std::vector<Pose>>();
                if (uf.size() != max_uframe || ut.size() != max_utool)
                    throw Error(ErrorCode::SizeMismatch, "FrameTable: pickled state has the wrong number of frames");
                FrameTable t;
                for (int i = 1; i <= max_uframe; ++i) t.set_uframe(i, uf[static_cast<std::size_t>(i - 1)]);
                for (int k = 1; k <= max_utool; ++k) t.set_utool(k, ut[static_cast<std::size_t>(k - 1)]);
                return t;
            }))
        .def("__copy__", [](const FrameTable& t) { return t; })
        .def("__deepcopy__", [](const FrameTable& t, const py::object&) { return t; })
        .def("__repr__", [](const FrameTable& t) {
            std::string s = "FrameTable(";
            bool any = false;
            for (int i = 1; i <= max_uframe; ++i) {
                if (t.uframe(i).is_near(Pose(), 0.0, 0.0)) continue;
                s += std::string(any ? ", " : "") + "UF" + std::to_string(i) + "=[" +
                     format_xyzwpr(t.uframe(i).xyzwpr()) + "]";
                any = true;
            }
            for (int k = 1; k <= max_utool; ++k) {
                if (t.utool(k).is_near(Pose(), 0.0, 0.0)) continue;
                s += std::string(any ? ", " : "") + "UT" + std::to_string(k) + "=[" +
                     format_xyzwpr(t.utool(k).xyzwpr()) + "]";
                any = true;
            }
            return s + ")";
        });

    m.def("tool_in_base", &tool_in_base, py::arg("point"), py::arg("frames"),
          "base_T_tool of a Cartesian point: base_T_uf · uf_T_tool (Eq. 11-12).");
    m.def("flange_in_base", &flange_in_base, py::arg("point"), py::arg("frames"),
          "base_T_flange of a Cartesian point: base_T_uf · uf_T_tool · (flange_T_tool)⁻¹ (Eq. 12).");
    m.def("point_at", &point_at, py::arg("base_T_flange"), py::arg("uframe"), py::arg("utool"), py::arg("frames"),
          py::arg("config") = Config(),
          "The robot point recorded with the flange at base_T_flange while UF[uframe] and UT[utool] are active "
          "(Eq. 12): uf_T_tool = (base_T_uf)⁻¹ · base_T_flange · flange_T_tool.");
    m.def(
        "reexpress", &reexpress, py::arg("point"), py::arg("new_uframe"), py::arg("new_utool"), py::arg("frames"),
        "The same robot pose expressed with another UF/UT pair (Eq. 6 and 12): the flange stays, the numbers change.");
    m.def("lpos", &lpos, py::arg("base_T_flange"), py::arg("active_uframe"), py::arg("active_utool"), py::arg("frames"),
          py::arg("config") = Config(),
          "PR[x] = LPOS: the current position in the active UF/UT as a Cartesian register.");

    bind_core_kinematics(m);
    bind_core_ls(m);
}

void bind_core_late(py::module_& m) {
    // ---- core/warning.hpp ---------------------------------------------------------------------
    if (!py::detail::get_type_info(typeid(WarningKind))) {
        py::enum_<WarningKind>(m, "WarningKind", "What kind of non-fatal finding a Warning reports.")
            .value("PoorCondition", WarningKind::PoorCondition)
            .value("LargeResidual", WarningKind::LargeResidual)
            .value("Outlier", WarningKind::Outlier)
            .value("NotPerpendicular", WarningKind::NotPerpendicular)
            .value("RotatedDirectionPose", WarningKind::RotatedDirectionPose)
            .value("ExactFit", WarningKind::ExactFit)
            .value("NotExcited", WarningKind::NotExcited)
            .value("BeyondLimits", WarningKind::BeyondLimits);
        py::class_<Warning>(
            m, "Warning",
            "A non-fatal finding, as data: its kind and a sentence saying what was found, the limit and "
            "what to do.")
            .def_readonly("kind", &Warning::kind)
            .def_readonly("message", &Warning::message)
            .def("__repr__",
                 [](const Warning& w) { return "Warning(" + std::string(to_string(w.kind)) + ": " + w.message + ")"; });
    }

    bind_core_ls_late(m);
}

}  // namespace cellframe::python
