// The submodule cellframe.fanuc: FANUC .LS programs read (fanuc/ls.hpp), inspected, edited
// (fanuc/ls_edit.hpp: shift, tool_shift, reexpress, transfer, edit_points), converted between
// representations (fanuc/ls_representation.hpp) and written atomically (write_ls).

#include <cellframe/cell/cell_transfer.hpp>
#include <cellframe/core/format.hpp>
#include <cellframe/fanuc/ls.hpp>
#include <cellframe/fanuc/ls_edit.hpp>
#include <cellframe/fanuc/ls_representation.hpp>

#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <cstring>
#include <optional>
#include <string>
#include <vector>

#include "bind_core_parts.hpp"
#include "bindings.hpp"
#include "convert.hpp"

namespace cellframe::python {

namespace {

using namespace cellframe::fanuc;

/// The bytes of a str (UTF-8, lone surrogates from to_ls_text back to their bytes) or bytes value.
std::string bytes_of(const py::handle& text, const char* what) {
    if (py::isinstance<py::bytes>(text)) return text.cast<std::string>();
    if (py::isinstance<py::str>(text)) {
        py::object b =
            py::reinterpret_steal<py::object>(PyUnicode_AsEncodedString(text.ptr(), "utf-8", "surrogateescape"));
        if (!b) throw py::error_already_set();
        return b.cast<std::string>();
    }
    throw Error(ErrorCode::InvalidArgument, std::string(what) + ": expected str or bytes, found " +
                                                std::string(py::str(text.get_type().attr("__name__"))));
}

/// Program bytes as str: UTF-8, with bytes that are not UTF-8 (a Latin-1 file) as lone surrogates
/// ('surrogateescape'), so that parse_ls(to_ls_text(p)) gives the same bytes back.
py::str text_of(const std::string& bytes) {
    PyObject* s = PyUnicode_DecodeUTF8(bytes.data(), static_cast<Py_ssize_t>(bytes.size()), "surrogateescape");
    if (!s) throw py::error_already_set();
    return py::reinterpret_steal<py::str>(s);
}

std::vector<NumberRange> numbers_of_unchecked(const py::handle& obj);

/// `numbers=` of PointSelection: a point number, a text "1-20,25", or a sequence of numbers,
/// (first, last) pairs, NumberRange and texts. Anything else (a float, None, a number beyond an
/// int, a pair of texts) is InvalidArgument naming what is accepted, never a bare cast error.
std::vector<NumberRange> numbers_of(const py::handle& obj) {
    try {
        return numbers_of_unchecked(obj);
    } catch (const py::cast_error&) {
    } catch (const py::type_error&) {
    } catch (const py::error_already_set& e) {
        if (!e.matches(PyExc_TypeError) && !e.matches(PyExc_OverflowError)) throw;
    }
    throw Error(ErrorCode::InvalidArgument,
                "numbers: expected a point number (an int within 1..2147483647), a text such as '1-20,25', or a "
                "list of those and (first, last) pairs; found " +
                    std::string(py::str(py::repr(obj))).substr(0, 80));
}

std::vector<NumberRange> numbers_of_unchecked(const py::handle& obj) {
    if (obj.is_none()) return {};
    if (py::isinstance<py::str>(obj)) return parse_point_numbers(obj.cast<std::string>());
    if (py::isinstance<py::int_>(obj)) {
        const int n = obj.cast<int>();
        return {NumberRange{n, n}};
    }
    std::vector<NumberRange> out;
    for (const py::handle item : obj) {
        if (py::isinstance<NumberRange>(item)) {
            out.push_back(item.cast<NumberRange>());
        } else if (py::isinstance<py::int_>(item)) {
            const int n = item.cast<int>();
            out.push_back({n, n});
        } else if (py::isinstance<py::str>(item)) {
            for (const auto& r : parse_point_numbers(item.cast<std::string>())) out.push_back(r);
        } else {
            const py::sequence pair = py::reinterpret_borrow<py::sequence>(item);
            if (pair.size() != 2) {
                throw Error(ErrorCode::InvalidArgument,
                            "numbers: each item is a point number, a (first, last) pair or a text such as '1-20,25'");
            }
            const NumberRange r{pair[0].cast<int>(), pair[1].cast<int>()};
            if (r.first > r.last) {
                throw Error(ErrorCode::InvalidArgument, "numbers: the range (" + std::to_string(r.first) + ", " +
                                                            std::to_string(r.last) + ") is empty: give first <= last");
            }
            out.push_back(r);
        }
    }
    return out;
}

PointSelection selection_of(const py::object& sel) {
    if (sel.is_none()) return {};
    return sel.cast<PointSelection>();
}

std::vector<RobotTool> robot_tools_of(const py::handle& obj) {
    std::vector<RobotTool> out;
    if (obj.is_none()) return out;
    if (py::isinstance<py::dict>(obj)) {
        for (auto [k, v] : py::reinterpret_borrow<py::dict>(obj))
            out.push_back({k.cast<int>(), pose_of(v, "robot_b_tools value")});
        return out;
    }
    for (const py::handle item : obj) {
        if (py::detail::get_type_info(typeid(RobotTool)) && py::isinstance<RobotTool>(item)) {
            out.push_back(item.cast<RobotTool>());
        } else {
            const py::sequence pair = py::reinterpret_borrow<py::sequence>(item);
            if (pair.size() != 2) {
                throw Error(ErrorCode::InvalidArgument,
                            "robot_b_tools: expected {utool: Pose}, or a list of RobotTool or (utool, Pose) pairs");
            }
            out.push_back({pair[0].cast<int>(), pose_of(pair[1], "robot_b_tools pose")});
        }
    }
    return out;
}

py::list axis_values(const std::vector<AxisValue>& v) {
    py::list l;
    for (const auto& a : v) l.append(a.value);
    return l;
}

/// The taught Cartesian groups GPg of a program as arrays: point numbers (N,) and x y z w p r (N, 6).
py::tuple cartesian_arrays(const Program& p, int group, const std::optional<int>& uframe) {
    std::vector<int> numbers;
    std::vector<Xyzwpr> values;
    for (const auto& pos : p.positions) {
        const PositionGroup* g = pos.group(group);
        if (!g || !g->taught || g->representation != Representation::Cartesian) continue;
        if (uframe && g->uframe != uframe) continue;
        numbers.push_back(pos.number);
        values.push_back(g->xyzwpr);
    }
    py::array_t<std::int64_t> n(static_cast<py::ssize_t>(numbers.size()));
    py::array_t<double> v = new_array({static_cast<py::ssize_t>(values.size()), 6});
    for (std::size_t i = 0; i < numbers.size(); ++i) {
        n.mutable_data()[i] = numbers[i];
        const Xyzwpr& x = values[i];
        const double row[6] = {x.x, x.y, x.z, x.w, x.p, x.r};
        std::memcpy(v.mutable_data() + 6 * i, row, sizeof row);
    }
    return py::make_tuple(n, v);
}

std::string xyzwpr_opt(const std::optional<Xyzwpr>& v) { return v ? format_xyzwpr(*v) : std::string("-"); }

}  // namespace

void bind_core_ls(py::module_& parent) {
    py::module_ m = parent.def_submodule(
        "fanuc",
        "FANUC ASCII teach-pendant programs (.LS): a lossless reader and writer and the edits of the "
        "`cellframe ls` commands (fanuc/ls.hpp, fanuc/ls_edit.hpp, fanuc/ls_representation.hpp).");

    // ---- the program model ----------------------------------------------------------------------
    py::enum_<Representation>(m, "Representation")
        .value("Cartesian", Representation::Cartesian)
        .value("Joint", Representation::Joint);
    py::enum_<AxisUnit>(m, "AxisUnit").value("Deg", AxisUnit::Deg).value("Mm", AxisUnit::Mm);

    py::class_<PositionGroup>(m, "PositionGroup",
                              "The values of one motion group GPk of a position. Setting xyzwpr (or joints) changes "
                              "the point; to_ls_text regenerates only changed groups.")
        .def_readonly("group", &PositionGroup::group, "GP number, 1..5")
        .def_readwrite("uframe", &PositionGroup::uframe, "UF number; None when written 'F' (untaught)")
        .def_readwrite("utool", &PositionGroup::utool, "UT number; None when written 'F'")
        .def_readonly("representation", &PositionGroup::representation)
        .def_readonly("taught", &PositionGroup::taught)
        .def_readwrite("config", &PositionGroup::config)
        .def_readonly("has_config", &PositionGroup::has_config)
        .def_readonly("config_text", &PositionGroup::config_text, "the CONFIG text as found")
        .def_readonly("config_parsed", &PositionGroup::config_parsed,
                      "False when config_text is not a CONFIG cellframe reads (e.g. a 4-axis robot's 'N, 0'): "
                      "config is then the default and edits keep the text as found")
        .def_readwrite("xyzwpr", &PositionGroup::xyzwpr, "Cartesian: X Y Z mm, W P R deg (uf_T_tool, Eq. 11)")
        .def_property(
            "joints", [](const PositionGroup& g) { return axis_values(g.joints); },
            [](PositionGroup& g, const py::handle& v) {
                const std::vector<double> q = vector_any(v, "joints");
                if (q.size() != g.joints.size()) {
                    throw Error(ErrorCode::SizeMismatch, "joints: the group has " + std::to_string(g.joints.size()) +
                                                             " joints, " + std::to_string(q.size()) + " given");
                }
                for (std::size_t i = 0; i < q.size(); ++i) g.joints[i].value = q[i];
            },
            "Joint: J1..Jn (deg or mm) as a list")
        .def_property_readonly(
            "extended_axes", [](const PositionGroup& g) { return axis_values(g.extended_axes); }, "E1..E3 as a list")
        .def_property_readonly(
            "pose", [](const PositionGroup& g) { return Pose::from_xyzwpr(g.xyzwpr); },
            "uf_T_tool as a Pose (Cartesian)")
        .def("__repr__", [](const PositionGroup& g) {
            std::string s = "PositionGroup(GP" + std::to_string(g.group) + ", ";
            if (!g.taught) return s + "untaught)";
            s += "UF " + (g.uframe ? std::to_string(*g.uframe) : std::string("F")) + ", UT " +
                 (g.utool ? std::to_string(*g.utool) : std::string("F")) + ", ";
            if (g.representation == Representation::Cartesian)
                return s + format_xyzwpr(g.xyzwpr) + ", '" + (g.config_parsed ? g.config.to_string() : g.config_text) +
                       "')";
            for (std::size_t i = 0; i < g.joints.size(); ++i)
                s += (i ? " " : "") + std::string("J") + std::to_string(i + 1) + " " + format_number(g.joints[i].value);
            return s + ")";
        });

    py::class_<Position>(m, "Position", "A position P[n] of /POS with its groups.")
        .def_readonly("number", &Position::number)
        .def_readwrite("comment", &Position::comment)
        .def_property_readonly(
            "groups", [](Position& p) -> std::vector<PositionGroup>& { return p.groups; },
            py::return_value_policy::reference_internal)
        .def(
            "group", [](Position& p, int gp) { return p.group(gp); }, py::arg("gp") = 1,
            py::return_value_policy::reference_internal, "The group GPk, or None.")
        .def("__repr__", [](const Position& p) {
            return "Position(P[" + std::to_string(p.number) + "], " + std::to_string(p.groups.size()) + " group(s))";
        });

    py::class_<FrameMismatch>(m, "FrameMismatch",
                              "A motion whose P[n] was taught in another UF or UT than the active one.")
        .def_readonly("instruction", &FrameMismatch::instruction)
        .def_readonly("point", &FrameMismatch::point)
        .def_readonly("group", &FrameMismatch::group)
        .def_readonly("uframe", &FrameMismatch::uframe, "True: the UF differs; False: the UT")
        .def_readonly("point_frame", &FrameMismatch::point_frame)
        .def_readonly("active_frame", &FrameMismatch::active_frame);
    py::class_<GroupSummary>(m, "GroupSummary")
        .def_readonly("group", &GroupSummary::group)
        .def_readonly("cartesian", &GroupSummary::cartesian)
        .def_readonly("joint", &GroupSummary::joint)
        .def_readonly("untaught", &GroupSummary::untaught)
        .def_readonly("frames", &GroupSummary::frames, "(UF, UT) pairs of the taught positions");
    py::class_<ProgramSummary>(m, "ProgramSummary", "What `cellframe ls info` shows.")
        .def_readonly("positions", &ProgramSummary::positions)
        .def_readonly("groups", &ProgramSummary::groups)
        .def_readonly("instructions", &ProgramSummary::instructions)
        .def_readonly("motions", &ProgramSummary::motions)
        .def_readonly("register_motions", &ProgramSummary::register_motions)
        .def_readonly("palletizing_motions", &ProgramSummary::palletizing_motions,
                      "motions to a palletizing point PAL_n[...] (taught in /APPL)")
        .def_readonly("offset_motions", &ProgramSummary::offset_motions)
        .def_readonly("tool_offset_motions", &ProgramSummary::tool_offset_motions)
        .def_readonly("vision_offset_motions", &ProgramSummary::vision_offset_motions)
        .def_readonly("incremental_motions", &ProgramSummary::incremental_motions)
        .def_readonly("unused_points", &ProgramSummary::unused_points)
        .def_readonly("undefined_points", &ProgramSummary::undefined_points)
        .def_readonly("frame_mismatches", &ProgramSummary::frame_mismatches);

    py::class_<Program>(m, "Program",
                        "A FANUC .LS program, every byte kept: written back unchanged it is byte-identical. Read with "
                        "read_ls / parse_ls; edits change it in place (copy it first to keep the original).")
        .def_readonly("name", &Program::name, "program name from /PROG")
        .def_readonly("subtype", &Program::subtype)
        .def_readonly("source_name", &Program::source_name)
        .def_property_readonly("source_path", [](const Program& p) { return p.source_path.string(); })
        .def_property_readonly(
            "positions", [](Program& p) -> std::vector<Position>& { return p.positions; },
            py::return_value_policy::reference_internal, "The positions of /POS in file order (live references).")
        .def(
            "position",
            [](Program& p, int n) -> Position& {
                Position* pos = p.find_position(n);
                if (!pos) throw Error(ErrorCode::NotFound, "P[" + std::to_string(n) + "] is not in the program");
                return *pos;
            },
            py::arg("number"), py::return_value_policy::reference_internal, "P[number] (NotFound when absent).")
        .def_property_readonly("point_numbers",
                               [](const Program& p) {
                                   std::vector<int> v;
                                   for (const auto& pos : p.positions) v.push_back(pos.number);
                                   return v;
                               })
        .def_property_readonly("instruction_count", [](const Program& p) { return p.instructions.size(); })
        .def_property_readonly(
            "instructions",
            [](const Program& p) {
                std::vector<std::string> v;
                for (const auto& i : p.instructions) v.emplace_back(instruction_text(p, i));
                return v;
            },
            "The text of each /MN instruction after 'n:', as found (bytes decoded as UTF-8 with replacement).")
        .def(
            "cartesian_point",
            [](const Program& p, int n, int gp) {
                const Position* pos = p.find_position(n);
                if (!pos) throw Error(ErrorCode::NotFound, "P[" + std::to_string(n) + "] is not in the program");
                const PositionGroup* g = pos->group(gp);
                if (!g) throw Error(ErrorCode::NotFound, "P[" + std::to_string(n) + "] has no GP" + std::to_string(gp));
                return to_cartesian_point(*pos, *g);
            },
            py::arg("number"), py::arg("group") = 1,
            "The CartesianPoint of P[number] GPk (WrongKind for a joint group, InvalidArgument for an untaught one).")
        .def(
            "joint_point",
            [](const Program& p, int n, int gp) {
                const Position* pos = p.find_position(n);
                if (!pos) throw Error(ErrorCode::NotFound, "P[" + std::to_string(n) + "] is not in the program");
                const PositionGroup* g = pos->group(gp);
                if (!g) throw Error(ErrorCode::NotFound, "P[" + std::to_string(n) + "] has no GP" + std::to_string(gp));
                return to_joint_point(*pos, *g);
            },
            py::arg("number"), py::arg("group") = 1, "The JointPoint of P[number] GPk.")
        .def("cartesian_arrays", &cartesian_arrays, py::arg("group") = 1, py::arg("uframe") = py::none(),
             "The taught Cartesian points of GPk as (numbers (N,), xyzwpr (N, 6)) numpy arrays, optionally of one UF.")
        .def("summary", &summarize, "Counts, frames used, motions and findings (as `cellframe ls info`).")
        .def("comment", &program_comment, "The /ATTR COMMENT without quotes, or None.")
        .def("attribute", &attribute_value, py::arg("canonical_key"), "The value of an /ATTR entry, or None.")
        .def("to_ls_text", [](const Program& p) { return text_of(to_ls_text(p)); })
        .def(
            "copy", [](const Program& p) { return p; }, "An independent copy.")
        .def(py::pickle([](const Program& p) { return py::make_tuple(py::bytes(to_ls_text(p)), p.source_name); },
                        [](const py::tuple& t) {
                            if (t.size() != 2)
                                throw Error(ErrorCode::SizeMismatch, "Program: pickled state is not 2 items");
                            return parse_ls(t[0].cast<std::string>(), t[1].cast<std::string>());
                        }))
        .def("__copy__", [](const Program& p) { return p; })
        .def("__deepcopy__", [](const Program& p, const py::object&) { return p; })
        .def("__repr__", [](const Program& p) {
            return "Program('" + p.name + "', " + std::to_string(p.positions.size()) + " positions, " +
                   std::to_string(p.instructions.size()) + " instructions)";
        });

    m.def(
        "parse_ls",
        [](const py::handle& text, const std::string& name) {
            return parse_ls(bytes_of(text, "parse_ls(text)"), name);
        },
        py::arg("text"), py::arg("name_for_errors") = "<text>",
        "Parses .LS text (str or bytes). Raises cellframe.Error ParseError 'name:line:column: ...' for text that "
        "cannot be a controller's file.");
    m.def(
        "read_ls", [](const std::filesystem::path& path) { return read_ls(path); }, py::arg("path"),
        "Reads and parses the .LS file (never writes). Raises IoError, ParseError, ResourceLimit (> 256 MiB).");
    m.def(
        "to_ls_text", [](const Program& p) { return text_of(to_ls_text(p)); }, py::arg("program"),
        "The program as .LS text (str; bytes that are not UTF-8 come back as lone surrogates, so parse_ls of it "
        "gives the same bytes): byte-identical for an unchanged program.");
    m.def(
        "to_ls_bytes", [](const Program& p) { return py::bytes(to_ls_text(p)); }, py::arg("program"),
        "The program as .LS bytes, exactly as write_ls writes them.");
    py::class_<WriteResult>(m, "WriteResult", "What write_ls did.")
        .def_property_readonly("written", [](const WriteResult& r) { return r.written.string(); })
        .def_property_readonly("link", [](const WriteResult& r) { return r.link.string(); })
        .def_readonly("replaced", &WriteResult::replaced);
    m.def(
        "write_ls",
        [](const Program& p, const std::filesystem::path& path, bool input, bool existing, bool read_only) {
            WriteOptions o;
            o.allow_overwrite_input = input;
            o.allow_overwrite_existing = existing;
            o.allow_replace_read_only = read_only;
            return write_ls(p, path, o);
        },
        py::arg("program"), py::arg("path"), py::arg("allow_overwrite_input") = false,
        py::arg("allow_overwrite_existing") = true, py::arg("allow_replace_read_only") = false,
        "Writes the program atomically (temporary file, fsync, rename; docs/cli.md 'Write protocol'). Refuses the "
        "input file unless allow_overwrite_input, an existing file unless allow_overwrite_existing, a read-only one "
        "unless allow_replace_read_only, and directories, devices, dangling links, files with several hard links.");
    m.def("format_ls_number", &format_ls_number, py::arg("value"),
          "A value as FANUC prints it in /POS: 3 decimals, leading zero dropped ('.215', '-.063').");

    // ---- selections and reports -----------------------------------------------------------------
    py::class_<NumberRange>(m, "NumberRange", "An inclusive range of point numbers.")
        .def(py::init([](int a, int b) {
                 return NumberRange{a, b};
             }),
             py::arg("first"), py::arg("last"))
        .def_readwrite("first", &NumberRange::first)
        .def_readwrite("last", &NumberRange::last)
        .def("__eq__", [](const NumberRange& a, const NumberRange& b) { return a == b; })
        .def("__repr__", [](const NumberRange& r) {
            return "NumberRange(" + std::to_string(r.first) + ", " + std::to_string(r.last) + ")";
        });
    m.def("parse_point_numbers", &parse_point_numbers, py::arg("text"),
          "Parses '1-20,25' into NumberRange values (InvalidArgument for '3-1', '1,,2', 'x').");

    py::class_<PointSelection>(m, "PointSelection",
                               "Which groups of which positions an edit touches; empty/None means all. A filter that "
                               "matches nothing is refused (NotFound), so a typo never gives an unchanged copy.")
        .def(py::init([](const std::vector<int>& groups, std::optional<int> uframe, std::optional<int> utool,
                         const py::object& numbers, bool inc, bool prefixed, bool all_frames) {
                 PointSelection s;
                 s.groups = groups;
                 s.uframe = uframe;
                 s.utool = utool;
                 s.numbers = numbers_of(numbers);
                 s.include_incremental = inc;
                 s.include_prefixed_names = prefixed;
                 s.all_frames = all_frames;
                 return s;
             }),
             py::arg("groups") = std::vector<int>{}, py::arg("uframe") = py::none(), py::arg("utool") = py::none(),
             py::arg("numbers") = py::none(), py::arg("include_incremental") = false,
             py::arg("include_prefixed_names") = false, py::arg("all_frames") = false,
             "numbers: '1-20,25', an int, or a list of ints, (first, last) pairs or NumberRange.")
        .def_readwrite("groups", &PointSelection::groups)
        .def_readwrite("uframe", &PointSelection::uframe)
        .def_readwrite("utool", &PointSelection::utool)
        .def_readwrite("numbers", &PointSelection::numbers)
        .def_readwrite("include_incremental", &PointSelection::include_incremental)
        .def_readwrite("include_prefixed_names", &PointSelection::include_prefixed_names)
        .def_readwrite("all_frames", &PointSelection::all_frames)
        .def("matches", &PointSelection::matches, py::arg("position"), py::arg("group"))
        .def("filtered", &PointSelection::filtered);
    py::enum_<FrameScope>(m, "FrameScope")
        .value("Any", FrameScope::Any)
        .value("OneUframe", FrameScope::OneUframe)
        .value("OneUtool", FrameScope::OneUtool);
    m.def(
        "check_selection",
        [](const Program& p, const py::object& sel, FrameScope scope) { check_selection(p, selection_of(sel), scope); },
        py::arg("program"), py::arg("selection") = py::none(), py::arg("scope") = FrameScope::Any,
        "The checks before an edit: NotFound for filters that match nothing, Ambiguous for points in several UFs "
        "(UTs) under OneUframe (OneUtool) without all_frames.");

    py::enum_<EditStatus>(m, "EditStatus", "What an edit did to one group of one position.")
        .value("Changed", EditStatus::Changed)
        .value("Unchanged", EditStatus::Unchanged)
        .value("Joint", EditStatus::Joint)
        .value("Untaught", EditStatus::Untaught)
        .value("NotSelected", EditStatus::NotSelected)
        .value("Incremental", EditStatus::Incremental)
        .value("PrefixedNames", EditStatus::PrefixedNames)
        .value("Unreachable", EditStatus::Unreachable)
        .value("JointLimit", EditStatus::JointLimit)
        .value("Singular", EditStatus::Singular)
        .value("ConfigChanged", EditStatus::ConfigChanged);
    py::class_<EditEntry>(m, "EditEntry", "One line of an edit report.")
        .def_readonly("point", &EditEntry::point)
        .def_readonly("group", &EditEntry::group)
        .def_readonly("status", &EditEntry::status)
        .def_readonly("reason", &EditEntry::reason)
        .def_readonly("before", &EditEntry::before, "Xyzwpr before (Changed / Unchanged), else None")
        .def_readonly("after", &EditEntry::after, "Xyzwpr after (Changed / Unchanged), else None")
        .def("__repr__", [](const EditEntry& e) {
            return "EditEntry(P[" + std::to_string(e.point) + "] GP" + std::to_string(e.group) + " " +
                   std::string(to_string(e.status)) + ": " + xyzwpr_opt(e.before) + " -> " + xyzwpr_opt(e.after) + ")";
        });
    py::class_<EditReport>(m, "EditReport", "What an edit did: one entry per group of every position, in file order.")
        .def_readonly("entries", &EditReport::entries)
        .def("count", &EditReport::count, py::arg("status"), "Number of entries with this status.")
        .def_property_readonly(
            "changed",
            [](const EditReport& r) {
                std::vector<EditEntry> v;
                for (const auto& e : r.entries)
                    if (e.status == EditStatus::Changed) v.push_back(e);
                return v;
            },
            "The entries whose values changed.")
        .def("__len__", [](const EditReport& r) { return r.entries.size(); })
        .def("__repr__", [](const EditReport& r) {
            return "EditReport(" + std::to_string(r.entries.size()) + " entries, " +
                   std::to_string(r.count(EditStatus::Changed)) + " changed)";
        });

    // ---- joint points and extended axes ----------------------------------------------------------
    py::class_<AxisOffset> axis(m, "AxisOffset", "An offset of one axis value of one motion group ('GP1:E1=+100').");
    py::enum_<AxisOffset::Kind>(axis, "Kind")
        .value("Extended", AxisOffset::Kind::Extended)
        .value("Joint", AxisOffset::Kind::Joint);
    axis.def(py::init<>())
        .def_readwrite("group", &AxisOffset::group)
        .def_readwrite("kind", &AxisOffset::kind)
        .def_readwrite("index", &AxisOffset::index)
        .def_readwrite("offset", &AxisOffset::offset)
        .def_readwrite("unit", &AxisOffset::unit)
        .def("__str__", [](const AxisOffset& a) { return fanuc::to_string(a); })
        .def("__repr__", [](const AxisOffset& a) { return "AxisOffset('" + fanuc::to_string(a) + "')"; });
    m.def("parse_axis_offset", &parse_axis_offset, py::arg("text"),
          "Parses '[GPk:]AXIS=VALUE[UNIT]', e.g. 'E1=+100', 'GP2:J1=-90deg'.");
    py::class_<JointEditOptions>(m, "JointEditOptions", "How joint points and extended axes take part in an edit.")
        .def(
            py::init([](std::optional<Robot> robot, int group, std::optional<FrameTable> frames,
                        const SingularityThresholds& sing, bool skip, bool fixed, const std::vector<AxisOffset>& axes) {
                JointEditOptions o;
                o.robot = std::move(robot);
                o.robot_group = group;
                o.frames = std::move(frames);
                o.singularity = sing;
                o.skip_unsolved = skip;
                o.arm_base_fixed = fixed;
                o.axis_offsets = axes;
                return o;
            }),
            py::arg("robot") = py::none(), py::arg("robot_group") = 1, py::arg("frames") = py::none(),
            py::arg("singularity") = SingularityThresholds{}, py::arg("skip_unsolved") = false,
            py::arg("arm_base_fixed") = false, py::arg("axis_offsets") = std::vector<AxisOffset>{})
        .def_readwrite("robot", &JointEditOptions::robot)
        .def_readwrite("robot_group", &JointEditOptions::robot_group)
        .def_readwrite("frames", &JointEditOptions::frames)
        .def_readwrite("singularity", &JointEditOptions::singularity)
        .def_readwrite("skip_unsolved", &JointEditOptions::skip_unsolved)
        .def_readwrite("arm_base_fixed", &JointEditOptions::arm_base_fixed)
        .def_readwrite("axis_offsets", &JointEditOptions::axis_offsets);
    py::class_<JointEditEntry>(m, "JointEditEntry", "What an edit did to one joint group.")
        .def_readonly("point", &JointEditEntry::point)
        .def_readonly("group", &JointEditEntry::group)
        .def_readonly("status", &JointEditEntry::status)
        .def_readonly("reason", &JointEditEntry::reason)
        .def_readonly("joints_before", &JointEditEntry::joints_before)
        .def_readonly("joints_after", &JointEditEntry::joints_after)
        .def_readonly("extended_axes_before", &JointEditEntry::extended_axes_before)
        .def_readonly("extended_axes_after", &JointEditEntry::extended_axes_after)
        .def_readonly("base_T_flange_before", &JointEditEntry::base_T_flange_before)
        .def_readonly("base_T_flange_after", &JointEditEntry::base_T_flange_after)
        .def_readonly("config", &JointEditEntry::config)
        .def_readonly("config_after", &JointEditEntry::config_after);
    py::class_<AxisOffsetResult>(m, "AxisOffsetResult", "The groups one axis offset moved.")
        .def_readonly("offset", &AxisOffsetResult::offset)
        .def_readonly("unit", &AxisOffsetResult::unit)
        .def_readonly("moved", &AxisOffsetResult::moved)
        .def_readonly("points", &AxisOffsetResult::points);
    py::class_<JointEditReport, EditReport>(m, "JointEditReport",
                                            "An EditReport with the joint points and axis offsets.")
        .def_readonly("joints", &JointEditReport::joints)
        .def_readonly("axes", &JointEditReport::axes)
        .def_readonly("uframes_used", &JointEditReport::uframes_used)
        .def_readonly("utools_used", &JointEditReport::utools_used)
        .def("count_joints", &JointEditReport::count_joints, py::arg("status"));

    // ---- the edits --------------------------------------------------------------------------------
    m.def(
        "edit_points",
        [](Program& p, const py::object& sel, const CartesianEdit& cart, const std::optional<JointEdit>& joint) {
            return edit_points(p, selection_of(sel), cart, joint ? *joint : JointEdit{});
        },
        py::arg("program"), py::arg("selection"), py::arg("cartesian"), py::arg("joint") = py::none(),
        "Applies cartesian(CartesianPoint) -> CartesianPoint to every selected, taught Cartesian group (and joint("
        "JointPoint) -> JointPoint to joint groups when given), in place. A result that prints like the input keeps "
        "its bytes; a changed orientation is written nearest the values as read.");
    m.def(
        "shift",
        [](Program& p, const py::handle& offset, const py::object& sel,
           const std::optional<JointEditOptions>& options) -> py::object {
            const Pose O = pose_of(offset, "offset");
            if (options) return py::cast(shift(p, O, selection_of(sel), *options));
            return py::cast(shift(p, O, selection_of(sel)));
        },
        py::arg("program"), py::arg("offset"), py::arg("selection") = py::none(), py::arg("options") = py::none(),
        "Frame offset (chapter Eq. 15, FANUC 'Offset'; `cellframe ls shift`), in place: uf_T_tool' = offset @ "
        "uf_T_tool for each selected Cartesian point in its own UF. The identity leaves the file byte-identical. "
        "Raises NotFound for filters that match nothing, Ambiguous for points of several UFs without "
        "selection.all_frames (nothing edited then). With options (a robot) the joint points move too "
        "(JointEditReport).");
    m.def(
        "tool_shift",
        [](Program& p, const py::handle& right, const py::object& sel,
           const std::optional<JointEditOptions>& options) -> py::object {
            const Pose R = pose_of(right, "right");
            if (options) return py::cast(tool_shift(p, R, selection_of(sel), *options));
            return py::cast(tool_shift(p, R, selection_of(sel)));
        },
        py::arg("program"), py::arg("right"), py::arg("selection") = py::none(), py::arg("options") = py::none(),
        "Right multiplication (chapter Eq. 10, 'Tool_Offset'; `cellframe ls tool-shift`), in place: uf_T_tool' = "
        "uf_T_tool @ right. For a changed tool right = tool_offset_in_tool_frame(old, new) = new⁻¹ @ old.");
    m.def(
        "reexpress",
        [](Program& p, int uf, int ut, const FrameTable& frames, const py::object& sel) {
            return fanuc::reexpress(p, uf, ut, frames, selection_of(sel));
        },
        py::arg("program"), py::arg("new_uframe"), py::arg("new_utool"), py::arg("frames"),
        py::arg("selection") = py::none(),
        "Re-expresses each selected Cartesian point in UF new_uframe / UT new_utool (Eq. 6, 12), in place: the robot "
        "pose stays, the numbers and the stored UF/UT change.");

    py::class_<UframeOffset>(m, "UframeOffset", "The offset a cell transfer applied to the points of one UF.")
        .def_readonly("uframe", &UframeOffset::uframe)
        .def_readonly("offset", &UframeOffset::offset);
    py::class_<CellTransferEdit>(m, "CellTransferEdit", "What fanuc.transfer did.")
        .def_readonly("report", &CellTransferEdit::report)
        .def_readonly("frames_b", &CellTransferEdit::frames_b, "the frame table cell B's controller needs")
        .def_readonly("uframe_offsets", &CellTransferEdit::uframe_offsets);
    py::class_<CellTransferJointEdit>(m, "CellTransferJointEdit", "What fanuc.transfer did, with joint points.")
        .def_readonly("report", &CellTransferJointEdit::report)
        .def_readonly("frames_b", &CellTransferJointEdit::frames_b)
        .def_readonly("uframe_offsets", &CellTransferJointEdit::uframe_offsets);
    m.def(
        "transfer",
        [](Program& p, const FrameTable& frames_a, const py::handle& baseB_T_baseA, TransferMode mode,
           ToolTransfer tools, const py::object& robot_b_tools, const py::object& sel,
           const std::optional<JointEditOptions>& options) -> py::object {
            const Pose X = pose_of(baseB_T_baseA, "baseB_T_baseA");
            const std::vector<RobotTool> rt = robot_tools_of(robot_b_tools);
            if (options) return py::cast(fanuc::transfer(p, frames_a, X, mode, tools, rt, selection_of(sel), *options));
            return py::cast(fanuc::transfer(p, frames_a, X, mode, tools, rt, selection_of(sel)));
        },
        py::arg("program"), py::arg("frames_a"), py::arg("baseB_T_baseA"), py::arg("mode"), py::arg("tools"),
        py::arg("robot_b_tools") = py::none(), py::arg("selection") = py::none(), py::arg("options") = py::none(),
        "Converts a program taught in cell A for an identical cell B, in place (chapter §5, Eq. 22-24; `cellframe ls "
        "transfer`). mode: cellframe.TransferMode.ShiftPoints or RewriteFrames; tools: cellframe.ToolTransfer."
        "KeepToolValues or UseTaughtTools; robot_b_tools: {utool: flange_T_tool} taught on robot B. Returns "
        "CellTransferEdit (report, frames_b, uframe_offsets).");

    // ---- representation of a whole program ------------------------------------------------------
    py::class_<RepresentationOptions>(m, "RepresentationOptions", "How to_joint / to_cartesian treat the points.")
        .def(py::init([](int group, const SingularityThresholds& s, bool skip, bool fixed) {
                 RepresentationOptions o;
                 o.robot_group = group;
                 o.singularity = s;
                 o.skip_unsolved = skip;
                 o.arm_base_fixed = fixed;
                 return o;
             }),
             py::arg("robot_group") = 1, py::arg("singularity") = SingularityThresholds{},
             py::arg("skip_unsolved") = false, py::arg("arm_base_fixed") = false)
        .def_readwrite("robot_group", &RepresentationOptions::robot_group)
        .def_readwrite("singularity", &RepresentationOptions::singularity)
        .def_readwrite("skip_unsolved", &RepresentationOptions::skip_unsolved)
        .def_readwrite("arm_base_fixed", &RepresentationOptions::arm_base_fixed);
    py::class_<ConvertedPoint>(m, "ConvertedPoint", "One group a representation conversion looked at.")
        .def_readonly("point", &ConvertedPoint::point)
        .def_readonly("group", &ConvertedPoint::group)
        .def_readonly("status", &ConvertedPoint::status)
        .def_readonly("reason", &ConvertedPoint::reason)
        .def_readonly("uframe", &ConvertedPoint::uframe)
        .def_readonly("utool", &ConvertedPoint::utool)
        .def_readonly("xyzwpr", &ConvertedPoint::xyzwpr)
        .def_readonly("joints", &ConvertedPoint::joints)
        .def_readonly("config", &ConvertedPoint::config)
        .def_readonly("base_T_flange", &ConvertedPoint::base_T_flange);
    py::class_<RepresentationReport, EditReport>(m, "RepresentationReport", "What a conversion did.")
        .def_readonly("points", &RepresentationReport::points)
        .def_readonly("uframes_used", &RepresentationReport::uframes_used)
        .def_readonly("utools_used", &RepresentationReport::utools_used)
        .def("count_points", &RepresentationReport::count_points, py::arg("status"));
    m.def(
        "to_joint",
        [](Program& p, const Robot& r, const FrameTable& f, const py::object& sel, const RepresentationOptions& o) {
            return fanuc::to_joint(p, r, f, selection_of(sel), o);
        },
        py::arg("program"), py::arg("robot"), py::arg("frames"), py::arg("selection") = py::none(),
        py::arg("options") = RepresentationOptions{},
        "Cartesian → joint for a whole program, in place (`cellframe ls to-joint`): each selected Cartesian point of "
        "the robot's group solved in its CONFIG.");
    m.def(
        "to_cartesian",
        [](Program& p, const Robot& r, const FrameTable& f, const py::object& sel, const RepresentationOptions& o) {
            return fanuc::to_cartesian(p, r, f, selection_of(sel), o);
        },
        py::arg("program"), py::arg("robot"), py::arg("frames"), py::arg("selection") = py::none(),
        py::arg("options") = RepresentationOptions{},
        "Joint → Cartesian for a whole program, in place (`cellframe ls to-cartesian`).");
}

void bind_core_ls_late(py::module_& m) {
    // The cell-transfer types belong to the application bindings (bind_apps*.cpp); when they have
    // not registered them, they are registered here with the same names, so that fanuc.transfer works.
    if (!py::detail::get_type_info(typeid(TransferMode))) {
        py::enum_<TransferMode>(m, "TransferMode", "How the converted points relate to cell B's user frames.")
            .value("ShiftPoints", TransferMode::ShiftPoints)
            .value("RewriteFrames", TransferMode::RewriteFrames);
    }
    if (!py::detail::get_type_info(typeid(ToolTransfer))) {
        py::enum_<ToolTransfer>(m, "ToolTransfer", "Where the tool difference between the two robots goes.")
            .value("KeepToolValues", ToolTransfer::KeepToolValues)
            .value("UseTaughtTools", ToolTransfer::UseTaughtTools);
    }
    if (!py::detail::get_type_info(typeid(RobotTool))) {
        py::class_<RobotTool>(m, "RobotTool", "A tool frame as taught on robot B for the tool number utool.")
            .def(py::init([](int utool, const Pose& T) {
                     return RobotTool{utool, T};
                 }),
                 py::arg("utool"), py::arg("flange_T_tool"))
            .def_readwrite("utool", &RobotTool::utool)
            .def_readwrite("flange_T_tool", &RobotTool::flange_T_tool);
    }
}

}  // namespace cellframe::python
