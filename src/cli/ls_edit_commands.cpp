// `cellframe ls shift|tool-shift` (docs/cli.md), and what every editing `ls` subcommand shares:
// the point selection options and the edit report (declared in ls_common.hpp).

#include <cellframe/cell/offset.hpp>
#include <cellframe/core/pose.hpp>
#include <cellframe/fanuc/ls.hpp>
#include <cellframe/fanuc/ls_edit.hpp>
#include <cellframe/frames/frame_table.hpp>

#include <exception>
#include <functional>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <string_view>
#include <thread>
#include <utility>

#include "common.hpp"
#include "json.hpp"
#include "ls_common.hpp"
#include "ls_robot.hpp"
#include "progress.hpp"
#include "report_output.hpp"

namespace cellframe::cli {

using fanuc::EditEntry;
using fanuc::EditReport;
using fanuc::EditStatus;
using fanuc::PointSelection;
using fanuc::Program;

// ---- point selection ----------------------------------------------------------------------------

void add_selection_options(CLI::App& sub, SelectionOptions& s, fanuc::FrameScope scope) {
    sub.add_option("--points", s.points, "Only these point numbers, e.g. 1-20,25 (default: all)")->type_name("LIST");
    sub.add_option("--group", s.groups, "Only these motion groups, e.g. 1 or 1,2 (default: all)")->type_name("GP");
    s.uframe_opt = sub.add_option("--uframe", s.uframe,
                                  "Only points taught in this user frame (UF number as the program writes it)")
                       ->type_name("N");
    s.utool_opt =
        sub.add_option("--utool", s.utool, "Only points taught with this tool (UT number as the program writes it)")
            ->type_name("N");
    sub.add_flag("--include-incremental", s.include_incremental,
                 "Also edit points used by INC motions (their values are increments; skipped by default)");
    sub.add_flag("--include-rx-names", s.include_prefixed,
                 "Also edit groups written with RX..RR names (meaning undocumented; skipped by default)");
    if (scope == fanuc::FrameScope::OneUframe) {
        sub.add_flag("--all-frames", s.all_frames,
                     "Apply the same offset in every UF the selected points use (without it, points in several UFs "
                     "are refused: a moved fixture is one UF, give --uframe N)");
    } else if (scope == fanuc::FrameScope::OneUtool) {
        sub.add_flag("--all-frames", s.all_frames,
                     "Apply the same tool correction to the points of every UT selected (without it, points of "
                     "several tools are refused: a changed tool is one UT, give --utool N)");
    }
}

namespace {

/// A --uframe / --utool value: any number the program may use, but not a negative one.
int frame_number_option(int value, const char* option, const char* frame) {
    if (value < 0) {
        throw UsageError(message(option, " ", value, ": ", frame,
                                 " numbers are 0 or more; 'cellframe ls info FILE' lists the ones the program uses"));
    }
    return value;
}

/// "--points 200-210 --uframe 4": the selection options as given.
std::string selection_options_text(const SelectionOptions& s) {
    std::string out;
    auto add = [&](const std::string& piece) { out += (out.empty() ? "" : " ") + piece; };
    if (!s.points.empty()) add("--points " + s.points);
    if (!s.groups.empty()) add("--group " + s.groups);
    if (s.uframe_opt != nullptr && s.uframe_opt->count() > 0) add("--uframe " + std::to_string(s.uframe));
    if (s.utool_opt != nullptr && s.utool_opt->count() > 0) add("--utool " + std::to_string(s.utool));
    return out;
}

std::string join_set(const std::set<int>& s) { return s.empty() ? std::string("none") : join_ints(s); }

/// "UF 0 (12 points), UF 1 (40), UF 3 (2)".
std::string frame_counts(const std::map<int, std::size_t>& counts, const char* frame) {
    std::string out;
    for (const auto& [n, count] : counts) {
        out += message(out.empty() ? "" : ", ", frame, " ", n, " (", count,
                       out.empty() ? (count == 1 ? " point" : " points") : "", ")");
    }
    return out;
}

}  // namespace

PointSelection make_selection(const SelectionOptions& s) {
    PointSelection sel;
    if (!s.groups.empty()) sel.groups = parse_int_list(s.groups, "--group", 1, fanuc::max_motion_groups);
    if (s.uframe_opt != nullptr && s.uframe_opt->count() > 0)
        sel.uframe = frame_number_option(s.uframe, "--uframe", "UF");
    if (s.utool_opt != nullptr && s.utool_opt->count() > 0) sel.utool = frame_number_option(s.utool, "--utool", "UT");
    if (!s.points.empty()) sel.numbers = parse_points_option(s.points);
    sel.include_incremental = s.include_incremental;
    sel.include_prefixed_names = s.include_prefixed;
    sel.all_frames = s.all_frames;
    return sel;
}

bool is_selection_error(const Error& e) noexcept {
    return e.code() == ErrorCode::NotFound || e.code() == ErrorCode::Ambiguous;
}

void check_selection(const Program& prog, const SelectionOptions& options, const PointSelection& sel,
                     fanuc::FrameScope scope) {
    const fanuc::SelectionSummary s = fanuc::summarize_selection(prog, sel);
    if (sel.filtered() && s.matched == 0) {
        const std::string given = selection_options_text(options);
        if (s.positions == 0) fail(ErrorCode::NotFound, given, " matches no point: ", prog.name, " has no positions");
        fail(ErrorCode::NotFound, given, " matches no point of ", prog.name, ": the program holds ", s.positions,
             s.positions == 1 ? " position" : " positions", ", P[", s.first_point, "] to P[", s.last_point, "], in UF ",
             join_set(s.uframes), " with UT ", join_set(s.utools), ", groups GP", join_set(s.groups),
             "; 'cellframe ls info FILE' lists them");
    }
    if (sel.all_frames) return;
    if (scope == fanuc::FrameScope::OneUframe && s.edited_uframes.size() > 1) {
        fail(ErrorCode::Ambiguous, "the selected points lie in ", s.edited_uframes.size(),
             " user frames: ", frame_counts(s.edited_uframes, "UF"),
             "; a moved fixture is one UF: give --uframe N, or --all-frames to apply the same offset in each");
    }
    if (scope == fanuc::FrameScope::OneUtool && s.edited_utools.size() > 1) {
        fail(ErrorCode::Ambiguous, "the selected points use ", s.edited_utools.size(),
             " tools: ", frame_counts(s.edited_utools, "UT"),
             "; a changed tool is one UT: give --utool N, or --all-frames to apply the same correction with each");
    }
}

// ---- edit reports -------------------------------------------------------------------------------

namespace {

std::string_view status_word(EditStatus s) {
    switch (s) {
        case EditStatus::Changed: return "changed";
        case EditStatus::Unchanged: return "unchanged";
        case EditStatus::Joint: return "left as is (joint)";
        case EditStatus::Untaught: return "left as is (untaught)";
        case EditStatus::NotSelected: return "not selected";
        case EditStatus::Incremental: return "left as is (INC)";
        case EditStatus::PrefixedNames: return "left as is (RX..RR names)";
        case EditStatus::Unreachable: return "left as is (unreachable)";
        case EditStatus::JointLimit: return "left as is (joint limit)";
        case EditStatus::Singular: return "left as is (singular)";
        case EditStatus::ConfigChanged: return "left as is (configuration change)";
    }
    return "?";
}

std::string summary_line(const EditReport& r) {
    std::ostringstream os;
    const StatusCounts n(r);
    os << n[EditStatus::Changed] << " changed, " << n[EditStatus::Unchanged]
       << " unchanged (the shifted values print as before)";
    const std::pair<EditStatus, const char*> rest[] = {
        {EditStatus::Joint, "joint (left as is)"},
        {EditStatus::Untaught, "untaught (left as is)"},
        {EditStatus::Incremental, "used by INC motions (left as is)"},
        {EditStatus::PrefixedNames, "with RX..RR names (left as is)"},
        {EditStatus::Unreachable, "unreachable (left as is)"},
        {EditStatus::JointLimit, "beyond a joint limit (left as is)"},
        {EditStatus::Singular, "singular (left as is)"},
        {EditStatus::ConfigChanged, "changing configuration (left as is)"},
        {EditStatus::NotSelected, "not selected"}};
    for (const auto& [st, text] : rest) {
        if (n[st] > 0) os << ", " << n[st] << " " << text;
    }
    return os.str();
}

}  // namespace

void print_report(const Program& prog, const EditReport& r, bool brief) {
    StdoutBuffer out;
    if (!brief) {
        // written straight into the buffer, numbers and names included: a 100,000-point report is
        // 20 MB of text
        const PositionIndex index(prog);
        for (const EditEntry& e : r.entries) {
            out << "  ";
            append_point_name(out, index.find(e.point), e.point, 18);
            out << " GP" << e.group << "  " << status_word(e.status);
            if (e.status == EditStatus::Changed || e.status == EditStatus::Unchanged) {
                out << "\n";
                if (e.before) (out << "      before  ").xyzwpr(*e.before) << "\n";
                if (e.after && e.status == EditStatus::Changed) (out << "      after   ").xyzwpr(*e.after) << "\n";
            } else if (e.status != EditStatus::NotSelected && !e.reason.empty()) {
                out << ": " << printable(e.reason) << "\n";
            } else {
                out << "\n";
            }
        }
    }
    out << "Points: " << summary_line(r) << "\n";
}

std::set<int> edited_frames(const Program& prog, const EditReport& r, bool uframe) {
    std::set<int> out;
    const PositionIndex index(prog);
    std::optional<int> last;  // a set insert only when the number changes: long runs share a frame
    for (const EditEntry& e : r.entries) {
        if (e.status != EditStatus::Changed) continue;
        const auto* p = index.find(e.point);
        const auto* g = p != nullptr ? p->group(e.group) : nullptr;
        if (g == nullptr) continue;
        const auto& n = uframe ? g->uframe : g->utool;
        if (n && n != last) out.insert(*n);
        if (n) last = n;
    }
    return out;
}

std::string join_ints(const std::set<int>& s, const char* sep) {
    std::string out;
    for (int v : s) out += (out.empty() ? "" : sep) + std::to_string(v);
    return out;
}

void note_nothing_changed(const EditReport& r) {
    if (const StatusCounts n(r); n[EditStatus::Changed] == 0 && n[EditStatus::Unchanged] == 0) {
        std::cerr << "cellframe: note: no point was selected and taught in Cartesian form, nothing changed; check "
                     "--points, --group, --uframe and --utool\n";
    }
}

MotionsNotEdited motions_not_edited(const Program& prog) {
    MotionsNotEdited m;
    std::set<std::string_view> seen;  // operand texts already listed (PR and PAL texts never coincide)
    for (const auto& ins : prog.instructions) {
        if (!ins.motion) continue;
        bool reg = false, pal = false;
        for (const auto& t : ins.motion->targets) {
            const auto kind = t.position.kind;
            if (kind == fanuc::PositionRef::Kind::Point) continue;
            const bool is_pal = kind == fanuc::PositionRef::Kind::Palletizing;
            (is_pal ? pal : reg) = true;
            if (is_pal && t.position.index) m.palletizings.insert(*t.position.index);
            if (seen.insert(t.position.text).second)
                (is_pal ? m.pallet_points : m.registers).push_back(t.position.text);
        }
        m.to_register += reg ? 1 : 0;
        m.to_palletizing += pal ? 1 : 0;
    }
    return m;
}

json to_json(const MotionsNotEdited& m) {
    const auto texts = [](const std::vector<std::string>& v) {
        json out = json::array();
        for (const auto& t : v) out.push_back(utf8(t));
        return out;
    };
    return {{"to_register", {{"motions", m.to_register}, {"targets", texts(m.registers)}}},
            {"to_palletizing",
             {{"motions", m.to_palletizing}, {"targets", texts(m.pallet_points)}, {"palletizing", m.palletizings}}}};
}

namespace {

/// "PR[1], PR[5]": at most four operands, then ", ...".
std::string operands_text(const std::vector<std::string>& v) {
    constexpr std::size_t most = 4;
    std::string out;
    for (std::size_t i = 0; i < v.size() && i < most; ++i) out += (i == 0 ? "" : ", ") + printable(v[i]);
    if (v.size() > most) out += ", ...";
    return out;
}

}  // namespace

void note_motions_not_edited(const MotionsNotEdited& m, std::string_view edited) {
    const auto motions = [](std::size_t n) { return message(n, n == 1 ? " motion goes" : " motions go"); };
    if (m.to_palletizing > 0) {
        const bool one = m.pallet_points.size() == 1;
        std::string where;
        for (int n : m.palletizings) where += (where.empty() ? " " : ", ") + message("Palletizing[", n, "]");
        std::cerr << "cellframe: note: " << motions(m.to_palletizing)
                  << (one ? " to a palletizing point (" : " to palletizing points (") << operands_text(m.pallet_points)
                  << (one ? ") whose position is" : ") whose positions are") << " in /APPL" << where << ": "
                  << (one ? "it was" : "they were") << " not " << edited
                  << "; change the pallet's points on the controller or re-teach them\n";
    }
    if (m.to_register > 0) {
        const bool one = m.registers.size() == 1;
        std::cerr << "cellframe: note: " << motions(m.to_register)
                  << (one ? " to a position register (" : " to position registers (") << operands_text(m.registers)
                  << (one ? "): its value is" : "): their values are") << " on the controller, not in the program, and "
                  << (one ? "was" : "were") << " not " << edited << "\n";
    }
}

std::string finish_output(const Program& prog, const std::filesystem::path& out, const OutputOptions& o) {
    if (o.dry_run) return "Dry run: nothing written.";
    const fanuc::WriteResult r = write_program(prog, out, o);
    // the file written is the link's target when OUT (or the input) is a symbolic link
    std::string how = o.in_place ? "in place" : "";
    if (!r.link.empty()) how += (how.empty() ? "" : ", ") + std::string("through the link ") + r.link.string();
    return "Written to " + r.written.string() + (how.empty() ? "" : " (" + how + ")") + ".";
}

json output_json(const std::filesystem::path& out, const OutputOptions& o) {
    if (o.dry_run) return nullptr;
    return out.string();
}

namespace {

// ---- ls shift and ls tool-shift --------------------------------------------------------------------

/// What distinguishes `ls shift` from `ls tool-shift` in run_frame_edit.
struct FrameEdit {
    std::string command;                                     ///< "ls shift", for the JSON report
    fanuc::FrameScope scope = fanuc::FrameScope::OneUframe;  ///< the frames the selection must stay in
    /// The library's edit (it checks the selection itself, fanuc::check_selection).
    std::function<fanuc::JointEditReport(Program&, const PointSelection&, const RobotSetup&)> edit;
    json json_head;                                        ///< the JSON report's members after "output"
    std::function<std::string(const Program&)> text_head;  ///< the text report's first lines
    /// The stderr note when --all-frames let the edit span several UFs (UTs), given their numbers.
    std::function<std::string(const std::set<int>&)> several_frames_note;
    std::string edited;                      ///< what the edit did to the points, for the notes: "shifted"
    std::string report;                      ///< --report FILE.html (empty: none)
    report::ProgramEditOptions report_what;  ///< the edit in words and its offset, for the report
};

/// Reads the program, edits it (a refusal of the selection worded with the options), writes it
/// and prints the report: the flow `ls shift` and `ls tool-shift` share.
void run_frame_edit(const std::string& file, const SelectionOptions& sel_options, const OutputOptions& out_options,
                    const RobotOptions& robot_options, bool as_json, bool brief, const FrameEdit& e) {
    const PointSelection sel = make_selection(sel_options);
    const std::filesystem::path out = resolve_output(file, out_options);
    check_report_path(e.report, out_options.force, {file, out});
    const RobotSetup robot = prepare_robot(robot_options);

    Progress progress;
    progress.stage("reading " + file);
    Program& prog = keep_until_exit(fanuc::read_ls(file));  // not freed: the process ends
    progress.stage("shifting the points of " + file);
    fanuc::JointEditReport r;
    try {
        r = e.edit(prog, sel, robot);
    } catch (const Error& error) {
        // reword the library's refusal with the options given (the program is scanned again only then)
        if (is_selection_error(error)) check_selection(prog, sel_options, sel, e.scope);
        throw;
    }
    // the report first: nothing is written if it cannot be made
    const std::string html = e.report.empty()
                                 ? std::string()
                                 : report::program_edit_report(prog, r, report_info(e.command, file), e.report_what);
    const std::set<int> frames = edited_frames(prog, r, e.scope == fanuc::FrameScope::OneUframe);
    const MotionsNotEdited not_edited = motions_not_edited(prog);
    const auto print_result = [&] {
        if (as_json) {
            json head = {{"command", e.command}, {"input", file}, {"output", output_json(out, out_options)}};
            if (!e.report.empty()) head["report"] = e.report;
            head = merge(merge(head, e.json_head), robot_json(r, robot, false));
            head["motions_not_edited"] = to_json(not_edited);
            // the joint points written by print_report_json as text, in the place robot_json leaves
            print_report_json(head, r, prog, &r.joints);
        } else {
            std::cout << e.text_head(prog);
            print_report(prog, r, brief);
            print_robot_report(prog, r, robot, brief);
        }
    };
    std::string written;
    std::string report_written;
    const auto write_html = [&] {
        if (!e.report.empty()) report_written = write_report(e.report, html, out_options.force);
    };
    if (out_options.dry_run) {
        written = finish_output(prog, out, out_options);
        write_html();
        progress.done();
        print_result();
    } else {
        // the program is written on a second thread while the report is formatted into memory
        // (both only read the program); the report is printed once the program is written, and not
        // at all when the write fails, as when one ran after the other
        progress.stage("writing " + out.string());
        std::exception_ptr write_error;
        std::thread writer([&] {
            try {
                written = finish_output(prog, out, out_options);
            } catch (...) {
                write_error = std::current_exception();
            }
        });
        std::stringbuf held(std::ios::out);
        std::streambuf* const real = std::cout.rdbuf(&held);
        try {
            print_result();
        } catch (...) {
            std::cout.rdbuf(real);
            writer.join();
            throw;
        }
        std::cout.rdbuf(real);
        writer.join();
        if (write_error) std::rethrow_exception(write_error);
        write_html();
        progress.done();
        std::cout << held.view();
    }
    if (!as_json) std::cout << printable(written) << "\n";
    if (!report_written.empty()) std::cerr << "cellframe: " << printable(report_written) << "\n";
    if (frames.size() > 1) std::cerr << "cellframe: note: " << e.several_frames_note(frames) << "\n";
    note_nothing_changed(r);
    note_motions_not_edited(not_edited, e.edited);
}

// ---- ls shift -----------------------------------------------------------------------------------

struct ShiftOptions {
    std::string file, offset, old_frame, new_frame, report;
    bool inverse = false, json = false, brief = false;
    SelectionOptions sel;
    OutputOptions out;
    RobotOptions robot;
};

void run_shift(const ShiftOptions& o) {
    Pose O;
    std::string how;
    if (!o.offset.empty()) {
        if (!o.old_frame.empty() || !o.new_frame.empty()) {
            throw UsageError("give either --offset, or --old-frame with --new-frame, not both");
        }
        O = parse_xyzwpr_option(o.offset, "--offset");
        how = "offset";
    } else if (!o.old_frame.empty() && !o.new_frame.empty()) {
        O = frame_offset(parse_xyzwpr_option(o.old_frame, "--old-frame"),
                         parse_xyzwpr_option(o.new_frame, "--new-frame"));
        how = "old and new frame";
    } else if (!o.robot.axis_offsets.empty()) {
        how = "axis offsets only";
    } else {
        throw UsageError(
            "no offset given: pass --offset X,Y,Z,W,P,R (the fixture's motion in the points' UF), or "
            "--old-frame and --new-frame (the UF before and after the fixture moved, in R), or only --axis-offset to "
            "move extended axes");
    }
    if (o.inverse) O = O.inverse();
    FrameEdit e;
    e.command = "ls shift";
    e.scope = fanuc::FrameScope::OneUframe;
    e.edit = [&](Program& prog, const PointSelection& sel, const RobotSetup& robot) {
        return robot_shift(prog, O, sel, robot, o.old_frame);
    };
    e.json_head = {{"offset", to_json(O)}, {"inverse", o.inverse}};
    e.text_head = [&](const Program& prog) {
        return message("Shift ", printable(prog.name), " (", printable(o.file), ") by O = ", xyzwpr_text(O.xyzwpr()),
                       "\n  from the ", how, o.inverse ? ", inverted" : "",
                       "; P' = O * P in each point's own UF (FANUC Offset, Eq. 15)\n");
    };
    e.several_frames_note = [](const std::set<int>& ufs) {
        return "--all-frames: the same offset was applied in UF " + join_ints(ufs, " and UF ");
    };
    e.edited = "shifted";
    e.report = o.report;
    e.report_what.edit = "frame offset P' = O * P in each point's own UF (from the " + how + ")";
    e.report_what.offset = O;
    run_frame_edit(o.file, o.sel, o.out, o.robot, o.json, o.brief, e);
}

// ---- ls tool-shift ------------------------------------------------------------------------------

struct ToolShiftOptions {
    std::string file, old_tool, new_tool, report;
    bool json = false, brief = false;
    SelectionOptions sel;
    OutputOptions out;
    RobotOptions robot;
};

void run_tool_shift(const ToolShiftOptions& o) {
    const Pose old_tool = parse_xyzwpr_option(o.old_tool, "--old-tool");
    const Pose new_tool = parse_xyzwpr_option(o.new_tool, "--new-tool");
    const Pose X = tool_offset_in_tool_frame(old_tool, new_tool);
    FrameEdit e;
    e.command = "ls tool-shift";
    e.scope = fanuc::FrameScope::OneUtool;
    e.edit = [&](Program& prog, const PointSelection& sel, const RobotSetup& robot) {
        return robot_tool_shift(prog, X, sel, robot, old_tool);
    };
    e.json_head = {{"old_tool", to_json(old_tool)},
                   {"new_tool", to_json(new_tool)},
                   {"tool_frame_shift", to_json(X)},
                   {"flange_motion", to_json(tool_offset(old_tool, new_tool))}};
    e.text_head = [&](const Program& prog) {
        return message("Tool shift ", printable(prog.name), " (", printable(o.file), ")\n  old tool  ",
                       xyzwpr_text(old_tool.xyzwpr()), "\n  new tool  ", xyzwpr_text(new_tool.xyzwpr()),
                       "\n  P' = P * new^-1 * old = P * (", xyzwpr_text(X.xyzwpr()),
                       ")\n  UTOOL keeps the old values; the new tool tip reaches where the old tip was (Eq. 9-10)\n");
    };
    e.several_frames_note = [](const std::set<int>& uts) {
        return "--all-frames: the points of UT " + join_ints(uts, " and UT ") +
               " were all rewritten for the same tool change";
    };
    e.edited = "rewritten for the new tool";
    e.report = o.report;
    e.report_what.edit = "tool shift P' = P * new^-1 * old in each point's tool frame";
    e.report_what.offset = X;
    run_frame_edit(o.file, o.sel, o.out, o.robot, o.json, o.brief, e);
}

}  // namespace

void add_ls_edit_commands(CLI::App& ls, Action& action) {
    // shift
    {
        auto o = std::make_shared<ShiftOptions>();
        CLI::App* s = ls.add_subcommand(
            "shift",
            "Shift points by a user frame offset O (a moved fixture): P' = O * P for each selected Cartesian point, in "
            "the point's own UF (FANUC Offset, Eq. 15). UF/UT numbers, CONFIG and joint points stay as they are. "
            "--offset 0,0,0,0,0,0 reproduces the file byte for byte.");
        s->add_option("FILE", o->file, "The .LS program (never modified without --in-place)")->required();
        s->add_option(
             "--offset", o->offset,
             "The offset O = uf_T_uf' as X,Y,Z,W,P,R (mm, deg): the fixture's motion expressed in the points' UF")
            ->type_name("X,Y,Z,W,P,R");
        s->add_option("--old-frame", o->old_frame,
                      "Instead of --offset: the UF before the move, in R (X,Y,Z,W,P,R); O = old^-1 * new")
            ->type_name("X,Y,Z,W,P,R");
        s->add_option("--new-frame", o->new_frame, "With --old-frame: the UF re-taught after the move, in R")
            ->type_name("X,Y,Z,W,P,R");
        s->add_flag("--inverse", o->inverse, "Apply O^-1 instead (undoes a shift by O)");
        add_selection_options(*s, o->sel, fanuc::FrameScope::OneUframe);
        add_robot_options(*s, o->robot, RobotEditKind::Shift);
        add_output_options(*s, o->out);
        add_report_option(*s, o->report);
        s->add_flag("--brief", o->brief, "Print the summary only, not every point");
        s->add_flag("--json", o->json, "Print the report as JSON");
        s->footer(
            "Selection: the points to shift must lie in one UF (a moved fixture is one UF): give --uframe N, or "
            "--all-frames to apply the same offset in each UF; a selection that matches no point is an error.\n"
            "Example: cellframe ls shift PICK.LS --offset 1.2,-0.8,0,0,0,0.3 --uframe 1 -o PICK_MOVED.LS\n"
            "         cellframe ls shift PICK.LS --offset 1.2,-0.8,0,0,0,0.3 --uframe 1 --dry-run --report shift.html");
        s->callback([&action, o] { action = [o] { run_shift(*o); }; });
    }
    // tool-shift
    {
        auto o = std::make_shared<ToolShiftOptions>();
        CLI::App* s = ls.add_subcommand(
            "tool-shift",
            "Rewrite points for a bent or replaced tool (the tool-offset utility, Eq. 9-10). UTOOL[k] on the "
            "controller "
            "keeps the OLD values; each selected Cartesian point becomes P' = P * new^-1 * old, so that the NEW tool's "
            "tip reaches exactly where the old tool's tip was when the point was taught (the flange moves by "
            "old * new^-1). Points keep their UT number. (If you load the re-taught values into UTOOL[k] instead, the "
            "points need no change.)");
        s->add_option("FILE", o->file, "The .LS program (never modified without --in-place)")->required();
        s->add_option("--old-tool", o->old_tool,
                      "The tool frame the points were taught with, flange_T_tool X,Y,Z,W,P,R (mm, deg)")
            ->required()
            ->type_name("X,Y,Z,W,P,R");
        s->add_option("--new-tool", o->new_tool,
                      "The re-taught (bent or replaced) tool frame, flange_T_tool X,Y,Z,W,P,R")
            ->required()
            ->type_name("X,Y,Z,W,P,R");
        add_selection_options(*s, o->sel, fanuc::FrameScope::OneUtool);
        add_robot_options(*s, o->robot, RobotEditKind::ToolShift);
        add_output_options(*s, o->out);
        add_report_option(*s, o->report);
        s->add_flag("--brief", o->brief, "Print the summary only, not every point");
        s->add_flag("--json", o->json, "Print the report as JSON");
        s->footer(
            "Selection: the points must use one tool (a changed tool is one UT): give --utool N, or --all-frames "
            "to correct the points of every UT selected; a selection that matches no point is an error.\n"
            "Example: cellframe ls tool-shift PICK.LS --old-tool 0,0,200,0,0,0 --new-tool 1.5,-0.7,198.2,0,0,0.5 "
            "--utool 1 -o PICK_NEW_TOOL.LS");
        s->callback([&action, o] { action = [o] { run_tool_shift(*o); }; });
    }
}

}  // namespace cellframe::cli
