// JSON output of the `cellframe` commands (see json.hpp).

#include "json.hpp"

#include <cellframe/cell/cell_transfer.hpp>
#include <cellframe/core/pose.hpp>
#include <cellframe/core/warning.hpp>
#include <cellframe/fanuc/ls.hpp>
#include <cellframe/fanuc/ls_edit.hpp>
#include <cellframe/teach/fit_frame.hpp>
#include <cellframe/teach/teach.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <iostream>
#include <string>
#include <string_view>
#include <utility>

#include "ls_common.hpp"

namespace cellframe::cli {

using namespace std::string_view_literals;

std::string utf8(std::string_view bytes) {
    // valid UTF-8? (lead byte and continuation bytes; enough to keep JSON well-formed)
    bool valid = true;
    for (std::size_t i = 0; i < bytes.size() && valid;) {
        const auto c = static_cast<unsigned char>(bytes[i]);
        std::size_t n = 0;
        if (c < 0x80)
            n = 0;
        else if (c >= 0xC2 && c <= 0xDF)
            n = 1;
        else if (c >= 0xE0 && c <= 0xEF)
            n = 2;
        else if (c >= 0xF0 && c <= 0xF4)
            n = 3;
        else
            valid = false;
        if (valid && i + n >= bytes.size() && n > 0) valid = false;
        for (std::size_t k = 1; valid && k <= n; ++k) {
            if ((static_cast<unsigned char>(bytes[i + k]) & 0xC0) != 0x80) valid = false;
        }
        i += n + 1;
    }
    if (valid) return std::string(bytes);
    std::string out;
    out.reserve(bytes.size() + 8);
    for (char ch : bytes) {
        const auto c = static_cast<unsigned char>(ch);
        if (c < 0x80) {
            out.push_back(ch);
        } else {
            out.push_back(static_cast<char>(0xC0 | (c >> 6)));
            out.push_back(static_cast<char>(0x80 | (c & 0x3F)));
        }
    }
    return out;
}

json merge(json head, json tail) {
    for (auto& [key, value] : tail.items()) head[key] = std::move(value);
    return head;
}

void print_json(const json& j) { std::cout << j.dump(2, ' ', false, json::error_handler_t::replace) << "\n"; }

// ---- core --------------------------------------------------------------------------------------

json to_json(const Xyzwpr& v) {
    // the members placed in order (an initializer list goes through an array per member): this
    // runs twice per point of an edit report
    json::object_t o;
    o.reserve(6);
    o.emplace_back("x", v.x);
    o.emplace_back("y", v.y);
    o.emplace_back("z", v.z);
    o.emplace_back("w", v.w);
    o.emplace_back("p", v.p);
    o.emplace_back("r", v.r);
    return json(std::move(o));
}

json to_json(const Pose& T) {
    json m = json::array();
    const Eigen::Matrix4d M = T.matrix();
    for (int r = 0; r < 4; ++r) m.push_back({M(r, 0), M(r, 1), M(r, 2), M(r, 3)});
    return {{"xyzwpr", to_json(T.xyzwpr())}, {"matrix", m}};
}

json to_json(const Eigen::Vector3d& v) { return json::array({v.x(), v.y(), v.z()}); }

json to_json(const Warning& w) { return {{"kind", std::string(to_string(w.kind))}, {"message", w.message}}; }

json to_json(const std::vector<Warning>& ws) {
    json out = json::array();
    for (const Warning& w : ws) out.push_back(to_json(w));
    return out;
}

// ---- teach -------------------------------------------------------------------------------------

json to_json(const FrameFit& fit) {
    return {{"pose", to_json(fit.pose)},
            {"residual_mm", fit.residual_mm},
            {"rms_mm", fit.rms_mm},
            {"max_mm", fit.max_mm},
            {"frame_spread_mm", to_json(fit.frame_spread_mm)},
            {"warnings", to_json(fit.warnings)}};
}

json to_json(const FrameFit& fit, const std::vector<std::string>& point_names, std::string_view pose_key) {
    json points = json::array();
    for (std::size_t i = 0; i < fit.residual_mm.size(); ++i) {
        points.push_back({{"name", utf8(point_names.at(i))},
                          {"residual_mm", fit.residual_mm[i]},
                          {"residual_vector_mm", to_json(fit.residuals[i])}});
    }
    return {{std::string(pose_key), to_json(fit.pose)},
            {"points", points},
            {"rms_mm", fit.rms_mm},
            {"max_mm", fit.max_mm},
            {"frame_spread_mm", to_json(fit.frame_spread_mm)},
            {"warnings", to_json(fit.warnings)}};
}

json to_json(const TouchResidual& r) {
    return {{"residual_mm", r.residual_mm},
            {"residual_vector_mm", to_json(r.base_r_mm)},
            {"deleted_residual_mm", r.deleted_residual_mm ? json(*r.deleted_residual_mm) : json(nullptr)},
            {"outlier", r.outlier}};
}

json to_json(const ToolOrientationFit& o) {
    return {{"second_axis", o.method == SixPointMethod::XZ ? "Z" : "Y"},
            {"direction_angle_deg", o.direction_angle_deg},
            {"x_move_mm", o.x_move_mm},
            {"second_move_mm", o.second_move_mm}};
}

json to_json(const ToolFit& fit, const std::vector<std::string>& touch_names) {
    json touches = json::array();
    for (std::size_t i = 0; i < fit.touches.size(); ++i) {
        touches.push_back(merge({{"name", utf8(touch_names.at(i))}}, to_json(fit.touches[i])));
    }
    json j = {{"flange_T_tool", to_json(fit.flange_T_tool)},
              {"reference_point", to_json(fit.base_p_reference)},
              {"touches", touches},
              {"rms_mm", fit.rms_mm},
              {"max_mm", fit.max_mm},
              {"sigma_mm", fit.sigma_mm},
              {"dof", fit.dof},
              {"tcp_sigma_mm", to_json(fit.tcp_sigma_mm)},
              {"reference_sigma_mm", to_json(fit.reference_sigma_mm)},
              {"condition_number", fit.condition_number},
              {"max_relative_rotation_deg", fit.max_relative_rotation_deg},
              {"weakest_rotation_deg", fit.weakest_rotation_deg},
              {"weakest_axis_flange", to_json(fit.weakest_axis_flange)},
              {"warnings", to_json(fit.warnings)}};
    if (fit.orientation) j["orientation"] = to_json(*fit.orientation);
    return j;
}

json to_json(const UserFrameFit& fit, const std::vector<std::string>& names,
             const std::vector<Eigen::Vector3d>& points) {
    json p = json::array();
    for (std::size_t i = 0; i < points.size(); ++i) p.push_back({{"name", names.at(i)}, {"point", to_json(points[i])}});
    return {{"base_T_uf", to_json(fit.base_T_uf)},    {"points", p},
            {"xy_angle_deg", fit.xy_angle_deg},       {"x_distance_mm", fit.x_distance_mm},
            {"y_distance_mm", fit.y_distance_mm},     {"origin_height_mm", fit.origin_height_mm},
            {"origin_shift_mm", fit.origin_shift_mm}, {"warnings", to_json(fit.warnings)}};
}

// ---- cell --------------------------------------------------------------------------------------

json to_json(const CellAlignment& a) {
    return {{"baseB_T_baseA", to_json(a.baseB_T_baseA)},
            {"fixture_in_a", to_json(a.fixture_in_a)},
            {"fixture_in_b", to_json(a.fixture_in_b)},
            {"sigma_mm", a.sigma_mm}};
}

// ---- fanuc -------------------------------------------------------------------------------------

namespace {

/// to_json of an entry whose position (nullptr when the program has none) is already looked up.
json entry_json(const fanuc::EditEntry& e, const fanuc::Position* p) {
    // (print_report_json writes the entries as text; this is for the other commands)
    json j = json::object();
    j["point"] = e.point;
    j["comment"] = p != nullptr && p->comment ? json(utf8(*p->comment)) : json(nullptr);
    j["group"] = e.group;
    j["status"] = std::string(fanuc::to_string(e.status));
    if (!e.reason.empty()) j["reason"] = e.reason;
    if (e.before) j["before"] = to_json(*e.before);
    if (e.after) j["after"] = to_json(*e.after);
    return j;
}

}  // namespace

json to_json(const fanuc::EditEntry& e, const fanuc::Program& program) {
    return entry_json(e, program.find_position(e.point));
}

namespace {

json summary_json(const fanuc::EditReport& r) {
    json summary = json::object();
    const StatusCounts n(r);
    for (fanuc::EditStatus s : all_edit_statuses) summary[std::string(fanuc::to_string(s))] = n[s];
    return summary;
}

}  // namespace

namespace {

/// Printable ASCII without '"' and '\\': what dump() writes as it is.
bool plain_json_text(std::string_view s) noexcept {
    return std::all_of(s.begin(), s.end(), [](char c) {
        const auto u = static_cast<unsigned char>(c);
        return u >= 0x20 && u < 0x7f && c != '"' && c != '\\';
    });
}

/// `s` as dump() writes a JSON string (no ASCII escaping, invalid UTF-8 replaced): plain text
/// (plain_json_text) as it is, anything else through the library.
void append_json_string(StdoutBuffer& out, std::string_view s) {
    if (plain_json_text(s)) {
        out << "\""sv << s << "\""sv;
    } else {
        out << json(std::string(s)).dump(-1, ' ', false, json::error_handler_t::replace);
    }
}

/// A string from a file (a comment) as to_json writes it: utf8(s) as dump() writes it.
void append_json_file_text(StdoutBuffer& out, std::string_view s) {
    if (plain_json_text(s)) {
        out << "\""sv << s << "\""sv;  // ASCII: utf8(s) == s
    } else {
        append_json_string(out, utf8(s));
    }
}

/// `v` as dump() writes a double: the shortest round-trip digits of nlohmann/json's own
/// to_chars ("1.0", "-72.46", "1e-05"), "null" when not finite.
void append_json_number(StdoutBuffer& out, double v) {
    if (!std::isfinite(v)) {
        out << "null";
        return;
    }
    // nlohmann's to_chars writes at most 24 characters ("-1.7976931348623157e+308")
    out.put(64, [v](char* first) { return nlohmann::detail::to_chars(first, first + 64, v); });
}

/// to_json(Xyzwpr) as the value of a member of an element of a top-level array ("entries",
/// "joint_points"): its members eight spaces in.
void append_json_xyzwpr(StdoutBuffer& out, const Xyzwpr& v) {
    out << "{\n        \"x\": "sv;
    append_json_number(out, v.x);
    out << ",\n        \"y\": "sv;
    append_json_number(out, v.y);
    out << ",\n        \"z\": "sv;
    append_json_number(out, v.z);
    out << ",\n        \"w\": "sv;
    append_json_number(out, v.w);
    out << ",\n        \"p\": "sv;
    append_json_number(out, v.p);
    out << ",\n        \"r\": "sv;
    append_json_number(out, v.r);
    out << "\n      }"sv;
}

/// A json array of doubles (a std::vector<double> member) at the place of append_json_xyzwpr.
void append_json_numbers(StdoutBuffer& out, const std::vector<double>& v) {
    if (v.empty()) {
        out << "[]"sv;
        return;
    }
    out << "["sv;
    for (std::size_t i = 0; i < v.size(); ++i) {
        out << (i == 0 ? "\n        "sv : ",\n        "sv);
        append_json_number(out, v[i]);
    }
    out << "\n      ]"sv;
}

/// entry_json(e, p) as dump(2) writes it as an element of the document's "entries" (four spaces
/// in), without building the json value: 100,000 entries of twelve numbers each.
void append_entry_json(StdoutBuffer& out, const fanuc::EditEntry& e, const fanuc::Position* p) {
    out << "    {\n      \"point\": "sv << e.point << ",\n      \"comment\": "sv;
    if (p != nullptr && p->comment) {
        append_json_file_text(out, *p->comment);
    } else {
        out << "null"sv;
    }
    out << ",\n      \"group\": "sv << e.group << ",\n      \"status\": "sv;
    append_json_string(out, fanuc::to_string(e.status));
    if (!e.reason.empty()) {
        out << ",\n      \"reason\": "sv;
        append_json_string(out, e.reason);
    }
    if (e.before) {
        out << ",\n      \"before\": "sv;
        append_json_xyzwpr(out, *e.before);
    }
    if (e.after) {
        out << ",\n      \"after\": "sv;
        append_json_xyzwpr(out, *e.after);
    }
    out << "\n    }"sv;
}

/// to_json(e) as dump(2) writes it as an element of the document's "joint_points", without
/// building the json value (one point in twenty of a program is a joint point).
void append_joint_entry_json(StdoutBuffer& out, const fanuc::JointEditEntry& e) {
    out << "    {\n      \"point\": " << e.point << ",\n      \"group\": " << e.group << ",\n      \"status\": ";
    append_json_string(out, fanuc::to_string(e.status));
    if (!e.reason.empty()) {
        out << ",\n      \"reason\": ";
        append_json_string(out, e.reason);
    }
    out << ",\n      \"joints_before\": ";
    append_json_numbers(out, e.joints_before);
    out << ",\n      \"joints_after\": ";
    append_json_numbers(out, e.joints_after);
    out << ",\n      \"extended_axes_before\": ";
    append_json_numbers(out, e.extended_axes_before);
    out << ",\n      \"extended_axes_after\": ";
    append_json_numbers(out, e.extended_axes_after);
    if (e.base_T_flange_before) {
        out << ",\n      \"base_T_flange_before\": ";
        append_json_xyzwpr(out, *e.base_T_flange_before);
    }
    if (e.base_T_flange_after) {
        out << ",\n      \"base_T_flange_after\": ";
        append_json_xyzwpr(out, *e.base_T_flange_after);
    }
    if (e.config) {
        out << ",\n      \"config\": ";
        append_json_string(out, e.config->to_string());
    }
    if (e.config_after) {
        out << ",\n      \"config_after\": ";
        append_json_string(out, e.config_after->to_string());
    }
    out << "\n    }";
}

/// An array of the document's top level (two spaces in) of `n` elements, each written by
/// `element(out, i)` as dump(2) places it (four spaces in).
template <typename Element>
void append_top_level_array(StdoutBuffer& out, std::size_t n, Element&& element) {
    if (n == 0) {
        out << "[]";
        return;
    }
    out << "[\n";
    for (std::size_t i = 0; i < n; ++i) {
        if (i > 0) out << ",\n";
        element(out, i);
    }
    out << "\n  ]";
}

}  // namespace

void print_report_json(const json& head, const fanuc::EditReport& r, const fanuc::Program& program,
                       const std::vector<fanuc::JointEditEntry>* joint_points) {
    constexpr std::string_view joints_member = "\n  \"joint_points\": null";
    if (!head.is_object() || head.empty() || head.contains("summary") || head.contains("entries") ||
        (joint_points != nullptr && (!head.contains("joint_points") || !head["joint_points"].is_null()))) {
        json whole = merge(head, to_json(r, program));
        if (joint_points != nullptr) {
            json joints = json::array();
            for (const auto& e : *joint_points) joints.push_back(to_json(e));
            whole["joint_points"] = std::move(joints);
        }
        print_json(whole);
        return;
    }
    json first = head;
    first["summary"] = summary_json(r);
    const std::string text = first.dump(2, ' ', false, json::error_handler_t::replace);
    // the document continues after it: without the closing "\n}"
    std::string_view rest = std::string_view(text).substr(0, text.size() - 2);
    StdoutBuffer out;
    if (joint_points != nullptr) {
        // the placeholder's line: a top-level member (two spaces in, after a line break; a string
        // never holds a raw line break), whose value is written in its place
        const std::size_t at = rest.find(joints_member);
        const std::size_t value_at = at + joints_member.size() - 4;  // "null"
        out << rest.substr(0, value_at);
        append_top_level_array(out, joint_points->size(),
                               [&](StdoutBuffer& o, std::size_t i) { append_joint_entry_json(o, (*joint_points)[i]); });
        rest = rest.substr(value_at + 4);
    }
    out << rest << ",\n  \"entries\": ";
    // each entry written as dump(2) would place it (entry_json's members, in order, numbers by the
    // library's own formatting), straight into the output: building a json value per entry and
    // dumping it was most of the command's time (docs/performance.md)
    const PositionIndex index(program);
    append_top_level_array(out, r.entries.size(), [&](StdoutBuffer& o, std::size_t i) {
        append_entry_json(o, r.entries[i], index.find(r.entries[i].point));
    });
    out << "\n}\n";
}

json to_json(const fanuc::EditReport& r, const fanuc::Program& program) {
    json summary = summary_json(r);
    json entries = json::array();
    const PositionIndex index(program);
    for (const fanuc::EditEntry& e : r.entries) entries.push_back(entry_json(e, index.find(e.point)));
    json j = json::object();  // moved in, not copied: the entries of a large program are most of the document
    j["summary"] = std::move(summary);
    j["entries"] = std::move(entries);
    return j;
}

json to_json(const fanuc::ActiveFrame& f, const fanuc::Program& program) {
    switch (f.state) {
        case fanuc::ActiveFrame::State::NotSet: return {{"state", "not_set"}};
        case fanuc::ActiveFrame::State::Number:
            return {{"state", "number"},
                    {"number", f.number},
                    {"set_at_line", f.set_at_line},
                    {"set_by", utf8(fanuc::set_by_text(program, f))}};
        case fanuc::ActiveFrame::State::Unknown:
            return {
                {"state", "unknown"}, {"set_at_line", f.set_at_line}, {"set_by", utf8(fanuc::set_by_text(program, f))}};
    }
    return nullptr;
}

namespace {

json axes_json(const std::vector<fanuc::AxisValue>& axes) {
    json out = json::array();
    for (const auto& a : axes) out.push_back({{"value", a.value}, {"unit", unit_text(a.unit)}});
    return out;
}

}  // namespace

json to_json(const fanuc::PositionGroup& g) {
    json x = {{"group", g.group},
              {"representation", g.representation == fanuc::Representation::Joint ? "joint" : "cartesian"},
              {"taught", g.taught},
              {"uframe", g.uframe ? json(*g.uframe) : json(nullptr)},
              {"utool", g.utool ? json(*g.utool) : json(nullptr)},
              {"line", g.source_line}};
    if (g.taught && g.representation == fanuc::Representation::Cartesian) {
        if (g.has_config) x["config"] = utf8(g.config_text);
        x["xyzwpr"] = to_json(g.xyzwpr);
    }
    if (g.taught && g.representation == fanuc::Representation::Joint) x["joints"] = axes_json(g.joints);
    if (g.taught) x["extended_axes"] = axes_json(g.extended_axes);
    if (!g.name_prefix.empty()) x["name_prefix"] = g.name_prefix;
    return x;
}

json to_json(const fanuc::Position& p) {
    json groups = json::array();
    for (const auto& g : p.groups) groups.push_back(to_json(g));
    return {{"number", p.number},
            {"comment", p.comment ? json(utf8(*p.comment)) : json(nullptr)},
            {"line", p.source_line},
            {"groups", groups}};
}

namespace {

/// "P", "PR" or "PAL": the "kind" of a motion target.
const char* position_kind(fanuc::PositionRef::Kind kind) {
    switch (kind) {
        case fanuc::PositionRef::Kind::Point: return "P";
        case fanuc::PositionRef::Kind::Register: return "PR";
        case fanuc::PositionRef::Kind::Palletizing: return "PAL";
    }
    return "P";
}

}  // namespace

json to_json(const fanuc::MotionTarget& t) {
    json offsets = json::array();
    for (const auto& off : t.offsets) offsets.push_back(utf8(offset_text(off)));
    return {{"position", utf8(t.position.text)},
            {"kind", position_kind(t.position.kind)},
            {"index", t.position.index ? json(*t.position.index) : json(nullptr)},
            {"offsets", offsets}};
}

json to_json(const fanuc::Instruction& ins, const fanuc::Program& program, const std::vector<int>& groups) {
    json targets = json::array();
    for (const auto& t : ins.motion->targets) targets.push_back(to_json(t));
    json frames = json::object();
    for (int g : groups) {
        const auto gi = static_cast<std::size_t>(g - 1);
        frames["GP" + std::to_string(g)] = {{"uframe", to_json(ins.uframe[gi], program)},
                                            {"utool", to_json(ins.utool[gi], program)}};
    }
    return {{"line", ins.source_line},
            {"number", ins.number ? json(*ins.number) : json(nullptr)},
            {"type", std::string(1, static_cast<char>(ins.motion->type))},
            {"incremental", ins.motion->incremental},
            {"targets", targets},
            {"active_frames", frames}};
}

json to_json(const fanuc::FrameMismatch& m, const fanuc::Program& program) {
    return {{"line", program.instructions[m.instruction].source_line},
            {"point", m.point},
            {"group", m.group},
            {"frame", m.uframe ? "uframe" : "utool"},
            {"point_frame", m.point_frame},
            {"active_frame", m.active_frame}};
}

json to_json(const fanuc::GroupSummary& g, const std::vector<int>& uframes, const std::vector<int>& utools) {
    json pairs = json::array();
    for (const auto& [uf, ut] : g.frames) pairs.push_back({{"uframe", uf}, {"utool", ut}});
    return {{"group", g.group},         {"points", g.cartesian + g.joint + g.untaught},
            {"cartesian", g.cartesian}, {"joint", g.joint},
            {"untaught", g.untaught},   {"uframes", uframes},
            {"utools", utools},         {"frames", pairs}};
}

json to_json(const fanuc::ProgramSummary& s, const fanuc::Program& program) {
    json j = {{"total", s.motions}};
    const auto counts = count_motion_types(program);
    j["J"] = counts[0];
    j["L"] = counts[1];
    j["C"] = counts[2];
    j["A"] = counts[3];
    j["to_register"] = s.register_motions;
    j["to_palletizing"] = s.palletizing_motions;
    j["with_offset"] = s.offset_motions;
    j["with_tool_offset"] = s.tool_offset_motions;
    j["with_vision_offset"] = s.vision_offset_motions;
    j["incremental"] = s.incremental_motions;
    return j;
}

// ---- fanuc: joint points and extended axes ----------------------------------------------------

json to_json(const fanuc::JointEditEntry& e) {
    json j = {{"point", e.point}, {"group", e.group}, {"status", std::string(fanuc::to_string(e.status))}};
    if (!e.reason.empty()) j["reason"] = e.reason;
    j["joints_before"] = e.joints_before;
    j["joints_after"] = e.joints_after;
    j["extended_axes_before"] = e.extended_axes_before;
    j["extended_axes_after"] = e.extended_axes_after;
    if (e.base_T_flange_before) j["base_T_flange_before"] = to_json(*e.base_T_flange_before);
    if (e.base_T_flange_after) j["base_T_flange_after"] = to_json(*e.base_T_flange_after);
    if (e.config) j["config"] = e.config->to_string();
    if (e.config_after) j["config_after"] = e.config_after->to_string();
    return j;
}

json to_json(const fanuc::AxisOffsetResult& a) {
    std::string axis = fanuc::to_string(a.offset);
    axis = axis.substr(0, axis.find('='));
    return {{"axis", axis},
            {"offset", a.offset.offset},
            {"unit", a.offset.unit ? json(unit_text(*a.offset.unit)) : json(nullptr)},
            {"axis_unit", a.unit ? json(unit_text(*a.unit)) : json(nullptr)},
            {"moved", a.moved},
            {"points", a.points}};
}

}  // namespace cellframe::cli
