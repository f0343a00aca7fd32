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
    json::object_t o;  // placed in order, as to_json(Xyzwpr)
    o.reserve(7);
    o.emplace_back("point", e.point);
    o.emplace_back("comment", p != nullptr && p->comment ? json(utf8(*p->comment)) : json(nullptr));
    o.emplace_back("group", e.group);
    o.emplace_back("status", std::string(fanuc::to_string(e.status)));
    if (!e.reason.empty()) o.emplace_back("reason", e.reason);
    if (e.before) o.emplace_back("before", to_json(*e.before));
    if (e.after) o.emplace_back("after", to_json(*e.after));
    return json(std::move(o));
}

}  // namespace

json to_json(const fanuc::EditEntry& e, const fanuc::Program& program) {
    return entry_json(e, program.find_position(e.point));
}

namespace {

json summary_json(const fanuc::EditReport& r) {
    json summary = json::object();
    for (fanuc::EditStatus s : all_edit_statuses) summary[std::string(fanuc::to_string(s))] = r.count(s);
    return summary;
}

}  // namespace

namespace {

/// `s` as dump() writes a JSON string (no ASCII escaping, invalid UTF-8 replaced): printable
/// ASCII without '"' and '\\' as it is, anything else through the library.
void append_json_string(std::string& out, std::string_view s) {
    const bool plain = std::all_of(s.begin(), s.end(), [](char c) {
        const auto u = static_cast<unsigned char>(c);
        return u >= 0x20 && u < 0x7f && c != '"' && c != '\\';
    });
    if (plain) {
        out.append(1, '"').append(s).append(1, '"');
    } else {
        out += json(std::string(s)).dump(-1, ' ', false, json::error_handler_t::replace);
    }
}

/// `v` as dump() writes a double: the shortest round-trip digits of nlohmann/json's own
/// to_chars ("1.0", "-72.46", "1e-05"), "null" when not finite.
void append_json_number(std::string& out, double v) {
    if (!std::isfinite(v)) {
        out += "null";
        return;
    }
    std::array<char, 64> buffer{};
    char* end = nlohmann::detail::to_chars(buffer.data(), buffer.data() + buffer.size(), v);
    out.append(buffer.data(), end);
}

void append_json_xyzwpr(std::string& out, const Xyzwpr& v) {
    constexpr std::string_view pad = "\n        ";
    out += "{";
    const std::array<std::pair<const char*, double>, 6> members{
        {{"\"x\": ", v.x}, {"\"y\": ", v.y}, {"\"z\": ", v.z}, {"\"w\": ", v.w}, {"\"p\": ", v.p}, {"\"r\": ", v.r}}};
    for (std::size_t i = 0; i < members.size(); ++i) {
        out += i == 0 ? pad : std::string_view(",\n        ");
        out += members[i].first;
        append_json_number(out, members[i].second);
    }
    out += "\n      }";
}

/// entry_json(e, p) as dump(2) writes it as an element of the document's "entries" (four spaces
/// in), without building the json value: 100,000 entries of twelve numbers each.
void append_entry_json(std::string& out, const fanuc::EditEntry& e, const fanuc::Position* p) {
    out += "    {\n      \"point\": ";
    out += std::to_string(e.point);
    out += ",\n      \"comment\": ";
    if (p != nullptr && p->comment) {
        append_json_string(out, utf8(*p->comment));
    } else {
        out += "null";
    }
    out += ",\n      \"group\": ";
    out += std::to_string(e.group);
    out += ",\n      \"status\": ";
    append_json_string(out, fanuc::to_string(e.status));
    if (!e.reason.empty()) {
        out += ",\n      \"reason\": ";
        append_json_string(out, e.reason);
    }
    if (e.before) {
        out += ",\n      \"before\": ";
        append_json_xyzwpr(out, *e.before);
    }
    if (e.after) {
        out += ",\n      \"after\": ";
        append_json_xyzwpr(out, *e.after);
    }
    out += "\n    }";
}

}  // namespace

void print_report_json(const json& head, const fanuc::EditReport& r, const fanuc::Program& program) {
    if (!head.is_object() || head.empty() || head.contains("summary") || head.contains("entries")) {
        print_json(merge(head, to_json(r, program)));
        return;
    }
    json first = head;
    first["summary"] = summary_json(r);
    std::string text = first.dump(2, ' ', false, json::error_handler_t::replace);
    text.resize(text.size() - 2);  // the closing "\n}" (the document continues)
    text += ",\n  \"entries\": ";
    if (r.entries.empty()) {
        text += "[]";
    } else {
        // each entry written as dump(2) would place it (entry_json's members, in order, numbers by
        // the library's own formatting), printed in blocks: building a json value per entry and
        // dumping it was most of the command's time (docs/performance.md)
        constexpr std::size_t block_size = 1 << 16;
        const PositionIndex index(program);
        text += "[\n";
        for (std::size_t i = 0; i < r.entries.size(); ++i) {
            if (i > 0) text += ",\n";
            append_entry_json(text, r.entries[i], index.find(r.entries[i].point));
            if (text.size() >= block_size) {
                std::cout << text;
                text.clear();
            }
        }
        text += "\n  ]";
    }
    text += "\n}\n";
    std::cout << text;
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

json to_json(const fanuc::MotionTarget& t) {
    json offsets = json::array();
    for (const auto& off : t.offsets) offsets.push_back(utf8(offset_text(off)));
    return {{"position", utf8(t.position.text)},
            {"kind", t.position.kind == fanuc::PositionRef::Kind::Point ? "P" : "PR"},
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
