// `cellframe vision offset` (docs/cli.md, "Vision offsets"): the 2D vision offsets of
// cell/vision.hpp from the command line — a fixed camera, a camera on the flange with its snap
// poses, a part located in the gripper — as a position register value, optionally applied to a
// program's points through the edits of `ls shift` (P' = O·P) and `ls tool-shift` (P' = P·O).
//
// Frames (docs/vision.md): Vis, the vision frame the camera was calibrated in, coincides with the
// user frame UF_cal (--ufcal: base_T_ufcal); a find is the part's pattern frame in Vis
// (vis_T_obj); a snap pose is the flange when the picture was taken (base_T_flange); the offset
// frame (--offset-frame: base_T_uf) is the user frame of the taught points.

#include <Eigen/LU>
#include <cellframe/cell/vision.hpp>
#include <cellframe/core/error.hpp>
#include <cellframe/core/format.hpp>
#include <cellframe/core/pose.hpp>
#include <cellframe/fanuc/ls.hpp>
#include <cellframe/fanuc/ls_edit.hpp>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "common.hpp"
#include "csv_out.hpp"
#include "json.hpp"
#include "ls_common.hpp"
#include "report_output.hpp"

namespace cellframe::cli {

namespace {

enum class VisionMode { Fixed, Flange, Gripper };

struct VisionOffsetOptions {
    std::string mode;
    std::string reference, found;  ///< x,y,roll or X,Y,Z,W,P,R of the part in Vis
    CLI::Option* part_z_opt = nullptr;
    double part_z = 0.0;
    std::string status = "Found";
    std::string reason;
    CLI::Option* score_opt = nullptr;
    double score = 100.0;
    std::string ufcal, offset_frame, calibration_flange, flange_vis, reference_snap, found_snap, tool;
    std::string apply;
    std::string grid;    ///< --calibration: the `vision grid --json` document; finds are then pixels
    std::string report;  ///< --report FILE.html
    bool json = false, brief = false;
    SelectionOptions sel;
    OutputOptions out;
    CLI::App* sub = nullptr;
};

/// "--reference-snap" when it was given (for the refusal of options another mode needs).
bool given(const CLI::App& sub, const std::string& option) { return sub.get_option(option)->count() > 0; }

VisionMode parse_mode(const std::string& text) {
    if (text == "fixed") return VisionMode::Fixed;
    if (text == "flange") return VisionMode::Flange;
    if (text == "gripper") return VisionMode::Gripper;
    throw UsageError(message("--mode '", text,
                             "' is not a mode: fixed (a fixed camera), flange (a camera on the flange) or gripper (a "
                             "fixed camera looking at the part in the gripper)"));
}

std::string mode_name(VisionMode m) {
    switch (m) {
        case VisionMode::Fixed: return "fixed";
        case VisionMode::Flange: return "flange";
        case VisionMode::Gripper: return "gripper";
    }
    return "?";
}

FindStatus parse_status(const std::string& text) {
    std::string lower;
    for (char c : text) lower += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    for (FindStatus s : {FindStatus::Found, FindStatus::NotFound, FindStatus::LowScore, FindStatus::CameraError,
                         FindStatus::Timeout}) {
        std::string name;
        for (char c : to_string(s)) name += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
        if (name == lower) return s;
    }
    throw UsageError(message("--status '", text,
                             "' is not a find status: Found, NotFound, LowScore, CameraError or Timeout (what the "
                             "vision program reported)"));
}

/// A find as the library takes it: x,y,roll (a 2D measurement, Vision2d, completed with --part-z
/// and no tilt by vision_pose) or X,Y,Z,W,P,R (the whole vis_T_obj, e.g. of a 3D sensor). The
/// values' plausibility is the library's to refuse (Error(OutOfRange), exit 2).
Pose parse_find(const std::string& text, const std::string& option, const VisionOffsetOptions& o,
                const GridCalibration* grid = nullptr, std::optional<PixelFind>* pixels = nullptr) {
    const std::vector<double> v = parse_number_list(text, option);
    if (grid) {
        if (v.size() != 3) {
            throw UsageError(message(option, " with --calibration expects the find in the image as u,v,angle (pixels, ",
                                     "pixels, deg from +u towards +v), got ", v.size(), " numbers in \"", text,
                                     "\"; without --calibration give x,y,roll in the vision frame"));
        }
        const PixelFind f{v[0], v[1], v[2]};
        if (pixels) *pixels = f;
        return vision_pose(grid->measure(f), o.part_z, 0.0, 0.0);
    }
    if (v.size() == 3) return vision_pose(Vision2d{v[0], v[1], v[2]}, o.part_z, 0.0, 0.0);
    if (v.size() == 6) {
        if (o.part_z_opt->count() > 0) {
            throw UsageError(message(option,
                                     " gives the whole pose X,Y,Z,W,P,R: its Z is the part's height, so "
                                     "--part-z (for x,y,roll finds) does not apply; drop one of them"));
        }
        return vision_pose(Vision2d{v[0], v[1], v[5]}, v[2], v[3], v[4]);
    }
    throw UsageError(message(option,
                             " expects the find as x,y,roll (mm, mm, deg: the 2D measurement in the vision "
                             "frame) or X,Y,Z,W,P,R (mm, deg), got ",
                             v.size(), " numbers in \"", text, "\""));
}

/// A required pose option of the mode.
Pose required_pose(const std::string& value, const std::string& option, VisionMode mode, const std::string& what) {
    if (value.empty()) {
        throw UsageError(message("--mode ", mode_name(mode), " needs ", option, " X,Y,Z,W,P,R: ", what));
    }
    return parse_xyzwpr_option(value, option);
}

/// Refuses an option the mode does not use (it would be silently ignored).
void refuse_option(const VisionOffsetOptions& o, const std::string& option, VisionMode mode, const std::string& why) {
    if (given(*o.sub, option)) throw UsageError(message(option, " is not used by --mode ", mode_name(mode), ": ", why));
}

/// The inputs, the offset and what it means.
struct VisionResult {
    VisionMode mode = VisionMode::Fixed;
    Pose vis_T_obj_ref;
    std::optional<Pose> vis_T_obj_found;  ///< none for a failed find (never reached: it throws)
    std::optional<Pose> base_T_ufcal, base_T_uf, flange_T_vis, base_T_flange_cal, ref_snap, found_snap, tool;
    Pose offset;
    std::string frame;         ///< where the offset applies, in words
    std::string frame_key;     ///< "ufcal", "offset_frame" or "tool"
    bool tool_offset = false;  ///< P' = P·O (gripper) instead of P' = O·P
    /// The finds in the image (--calibration).
    std::optional<PixelFind> reference_px, found_px;
};

/// The grid calibration `vision grid --json` printed (--calibration FILE): its vis_H_pixel and
/// min_dot_weight, all GridCalibration::measure needs. Throws Error(IoError) for a file that cannot
/// be read, Error(ParseError) naming the field for anything else.
GridCalibration read_grid_calibration(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) fail(ErrorCode::IoError, "--calibration ", path, ": cannot open the file for reading: check the path");
    std::ostringstream text;
    text << in.rdbuf();
    const json j = json::parse(text.str(), nullptr, false);
    auto bad = [&](const std::string& what) {
        fail(ErrorCode::ParseError, "--calibration ", path, ": ", what,
             " (give the document of 'cellframe vision grid DOTS.csv --json > grid.json'; docs/cli.md, \"Vision "
             "offsets\")");
    };
    if (j.is_discarded()) bad("not a JSON file");
    if (!j.is_object() || !j.contains("command") || j["command"] != "vision grid") {
        bad("not the result of 'vision grid' (its \"command\" is not \"vision grid\")");
    }
    GridCalibration cal;
    if (!j.contains("vis_H_pixel") || !j["vis_H_pixel"].is_array() || j["vis_H_pixel"].size() != 3) {
        bad("field 'vis_H_pixel' must be 3 rows of 3 numbers");
    }
    for (std::size_t i = 0; i < 3; ++i) {
        const json& row = j["vis_H_pixel"][i];
        if (!row.is_array() || row.size() != 3) bad("field 'vis_H_pixel' must be 3 rows of 3 numbers");
        for (std::size_t k = 0; k < 3; ++k) {
            if (!row[k].is_number() || !std::isfinite(row[k].get<double>())) {
                bad(message("field 'vis_H_pixel[", i, "][", k, "]' must be a finite number, found ",
                            printable(row[k].dump())));
            }
            cal.vis_H_pixel(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(k)) = row[k].get<double>();
        }
    }
    if (!j.contains("min_dot_weight") || !j["min_dot_weight"].is_number() ||
        !(j["min_dot_weight"].get<double>() > 0.0) || !std::isfinite(j["min_dot_weight"].get<double>())) {
        bad("field 'min_dot_weight' must be a positive number");
    }
    cal.min_dot_weight = j["min_dot_weight"].get<double>();
    if (j.contains("mm_per_pixel") && j["mm_per_pixel"].is_number()) cal.mm_per_pixel = j["mm_per_pixel"].get<double>();
    if (j.contains("angles_reversed") && j["angles_reversed"].is_boolean()) {
        cal.angles_reversed = j["angles_reversed"].get<bool>();
    }
    return cal;
}

json pixel_json(const std::optional<PixelFind>& f) {
    return f ? json{{"u", f->u}, {"v", f->v}, {"angle_deg", f->angle_deg}} : json(nullptr);
}

VisionResult compute(const VisionOffsetOptions& o) {
    VisionResult r;
    r.mode = parse_mode(o.mode);
    const VisionMode m = r.mode;
    const FindStatus status = parse_status(o.status);

    // the options of the mode, checked before any computation
    if (o.reference.empty()) {
        throw UsageError(
            "missing --reference: the part found at setup, when the points were taught (x,y,roll or "
            "X,Y,Z,W,P,R in the vision frame)");
    }
    if (status == FindStatus::Found && o.found.empty()) {
        throw UsageError(
            "missing --found: the part found now (x,y,roll or X,Y,Z,W,P,R in the vision frame), or "
            "--status NotFound|LowScore|CameraError|Timeout for a find that failed");
    }
    if (status != FindStatus::Found && !o.found.empty()) {
        throw UsageError(message("--status ", to_string(status),
                                 " is a failed find, which has no part pose: drop --found, or --status"));
    }
    if (status != FindStatus::Found && o.score_opt->count() > 0) {
        throw UsageError(
            message("--score is the match score of a successful find; --status ", to_string(status), " has none"));
    }
    if (m != VisionMode::Flange) {
        refuse_option(o, "--calibration-flange", m, "it places a camera on the flange (--mode flange)");
        refuse_option(o, "--flange-vis", m, "it places a camera on the flange (--mode flange)");
    }
    if (m == VisionMode::Fixed) {
        refuse_option(o, "--reference-snap", m, "a fixed camera's pictures do not depend on the robot pose");
        refuse_option(o, "--found-snap", m, "a fixed camera's pictures do not depend on the robot pose");
    }
    if (m != VisionMode::Gripper) refuse_option(o, "--tool", m, "only a tool offset (--mode gripper) needs it");
    if (m == VisionMode::Gripper) {
        refuse_option(o, "--offset-frame", m, "the offset applies in the tool frame (--tool), not in a user frame");
    }

    if (!o.ufcal.empty()) r.base_T_ufcal = parse_xyzwpr_option(o.ufcal, "--ufcal");
    if (!o.offset_frame.empty()) r.base_T_uf = parse_xyzwpr_option(o.offset_frame, "--offset-frame");
    switch (m) {
        case VisionMode::Fixed:
            if (r.base_T_uf && !r.base_T_ufcal) {
                throw UsageError(
                    "--offset-frame needs --ufcal X,Y,Z,W,P,R: the offset is the part's motion in UF_cal, "
                    "re-expressed in the offset frame");
            }
            break;
        case VisionMode::Flange: {
            r.ref_snap = required_pose(o.reference_snap, "--reference-snap", m,
                                       "the flange pose (in R) when the reference picture was taken");
            r.found_snap = required_pose(o.found_snap, "--found-snap", m,
                                         "the flange pose (in R) when the picture of the find was taken");
            if (!o.flange_vis.empty()) {
                if (r.base_T_ufcal && r.base_T_uf) {
                    throw UsageError(
                        "--ufcal is not used with --flange-vis and --offset-frame: drop it, or drop "
                        "--offset-frame when the points were taught in UF_cal");
                }
                if (!o.calibration_flange.empty()) {
                    throw UsageError(
                        "give either --flange-vis (the camera's vision frame on the flange) or "
                        "--calibration-flange with --ufcal (from which it follows, Eq. 18), not both");
                }
                r.flange_T_vis = parse_xyzwpr_option(o.flange_vis, "--flange-vis");
            } else {
                if (o.calibration_flange.empty() || !r.base_T_ufcal) {
                    throw UsageError(
                        "--mode flange needs where the camera sits on the flange: --calibration-flange "
                        "X,Y,Z,W,P,R (the flange at the camera calibration, in R) with --ufcal "
                        "X,Y,Z,W,P,R (the user frame the vision frame coincided with there), or "
                        "--flange-vis X,Y,Z,W,P,R");
                }
                r.base_T_flange_cal = parse_xyzwpr_option(o.calibration_flange, "--calibration-flange");
                r.flange_T_vis = camera_on_flange(*r.base_T_flange_cal, *r.base_T_ufcal);
            }
            if (!r.base_T_uf && !r.base_T_ufcal) {
                throw UsageError(
                    "--mode flange needs the user frame of the taught points, in which the offset is "
                    "expressed: --offset-frame X,Y,Z,W,P,R (or --ufcal when they were taught in UF_cal)");
            }
            break;
        }
        case VisionMode::Gripper:
            r.base_T_ufcal = required_pose(
                o.ufcal, "--ufcal", m, "the user frame the fixed camera was calibrated in (= its vision frame), in R");
            r.ref_snap = required_pose(o.reference_snap, "--reference-snap", m,
                                       "the flange pose (in R) when the reference part was shown to the camera");
            r.found_snap = required_pose(o.found_snap, "--found-snap", m,
                                         "the flange pose (in R) when the part gripped now was shown to the camera");
            r.tool = required_pose(o.tool, "--tool", m, "the tool frame UTOOL (flange_T_tool) of the taught points");
            break;
    }

    // the library: finds, then the offset (a failed find throws FindFailed before any offset exists)
    std::optional<GridCalibration> grid;
    if (!o.grid.empty()) grid = read_grid_calibration(o.grid);
    const GridCalibration* g = grid ? &*grid : nullptr;
    r.vis_T_obj_ref = parse_find(o.reference, "--reference", o, g, &r.reference_px);
    const FindResult find = status == FindStatus::Found
                                ? FindResult::found(parse_find(o.found, "--found", o, g, &r.found_px), o.score)
                                : FindResult::failed(status, o.reason);
    r.vis_T_obj_found = find.vis_T_obj();  // throws Error(FindFailed) for a failed find
    switch (m) {
        case VisionMode::Fixed:
            r.offset = vision_offset(r.vis_T_obj_ref, find);
            if (r.base_T_uf) {
                r.offset = express_offset(r.offset, *r.base_T_ufcal, *r.base_T_uf);
                r.frame = "the offset frame (--offset-frame, the UF of the points)";
                r.frame_key = "offset_frame";
            } else {
                r.frame = "UF_cal (the user frame the camera was calibrated in, = the vision frame)";
                r.frame_key = "ufcal";
            }
            break;
        case VisionMode::Flange: {
            const CameraSnap ref{*r.ref_snap, r.vis_T_obj_ref};
            const CameraSnap now = snap_from(*r.found_snap, find);
            const bool in_ufcal = !r.base_T_uf;
            r.offset = mobile_camera_offset(*r.flange_T_vis, ref, now, in_ufcal ? *r.base_T_ufcal : *r.base_T_uf);
            r.frame = in_ufcal ? "UF_cal (--ufcal, the UF of the points)"
                               : "the offset frame (--offset-frame, the UF of the points)";
            r.frame_key = in_ufcal ? "ufcal" : "offset_frame";
            break;
        }
        case VisionMode::Gripper: {
            const CameraSnap ref{*r.ref_snap, r.vis_T_obj_ref};
            const CameraSnap now = snap_from(*r.found_snap, find);
            r.offset = gripper_camera_offset(*r.base_T_ufcal, ref, now, *r.tool);
            r.frame = "the tool frame (--tool, the UT of the points)";
            r.frame_key = "tool";
            r.tool_offset = true;
            break;
        }
    }
    return r;
}

std::string mode_title(VisionMode m) {
    switch (m) {
        case VisionMode::Fixed: return "fixed camera (chapter Eq. 16-17, 21: O = found * reference^-1, P' = O * P)";
        case VisionMode::Flange:
            return "camera on the flange (chapter Eq. 18-20: flange_T_vis = base_T_flange_cal^-1 * UF_cal)";
        case VisionMode::Gripper: return "part located in the gripper by a fixed camera (tool offset)";
    }
    return "?";
}

std::string composition(const VisionResult& r) { return r.tool_offset ? "P' = P * O" : "P' = O * P"; }

std::string instruction(const VisionResult& r) {
    return r.tool_offset ? "the value in PR[x], then Tool_Offset,PR[x] on each motion (or TOOL_OFFSET_CONDITION "
                           "PR[x],UTOOL[k]), as iRVision's Tool Offset"
                         : "the value in PR[x], then OFFSET CONDITION PR[x],UFRAME[j] and Offset on each motion, in "
                           "the frame form P' = O * P ($OFFSET_CART = TRUE), as iRVision's Fixed Frame Offset applies "
                           "with VOFFSET";
}

json optional_pose(const std::optional<Pose>& T) { return T ? to_json(*T) : json(nullptr); }

json result_json(const VisionResult& r, const VisionOffsetOptions& o) {
    const FindStatus status = parse_status(o.status);
    return {{"command", "vision offset"},
            {"mode", mode_name(r.mode)},
            {"find", {{"status", std::string(to_string(status))}, {"score", o.score}}},
            {"reference", to_json(r.vis_T_obj_ref)},
            {"found", optional_pose(r.vis_T_obj_found)},
            {"ufcal", optional_pose(r.base_T_ufcal)},
            {"offset_frame", optional_pose(r.base_T_uf)},
            {"calibration_flange", optional_pose(r.base_T_flange_cal)},
            {"flange_T_vis", optional_pose(r.flange_T_vis)},
            {"reference_snap", optional_pose(r.ref_snap)},
            {"found_snap", optional_pose(r.found_snap)},
            {"tool", optional_pose(r.tool)},
            {"offset", to_json(r.offset)},
            {"offset_kind", r.tool_offset ? "tool" : "frame"},
            {"applies_in", r.frame_key},
            {"composition", composition(r)},
            {"instruction", r.tool_offset ? "Tool_Offset,PR[x]" : "Offset,PR[x]"},
            {"grid", o.grid.empty() ? json(nullptr)
                                    : json{{"calibration", o.grid},
                                           {"reference_px", pixel_json(r.reference_px)},
                                           {"found_px", pixel_json(r.found_px)}}}};
}

std::string find_text(const Pose& T) {
    const Xyzwpr v = T.xyzwpr();
    if (v.z == 0.0 && v.w == 0.0 && v.p == 0.0) {
        return message("x ", format_number(v.x), "  y ", format_number(v.y), "  roll ", format_number(v.r));
    }
    return xyzwpr_text(v);
}

void print_result(const VisionResult& r, const VisionOffsetOptions& o) {
    std::cout << "Vision offset, " << mode_title(r.mode) << "\n";
    if (r.reference_px) {
        auto px = [](const PixelFind& f) {
            return message("u ", format_number(f.u), "  v ", format_number(f.v), "  angle ",
                           format_number(f.angle_deg));
        };
        std::cout << "  finds in the image through the grid calibration " << printable(o.grid) << ": reference "
                  << px(*r.reference_px);
        if (r.found_px) std::cout << ", found " << px(*r.found_px);
        std::cout << " (pixels, deg)\n";
    }
    std::cout << "  reference part  " << find_text(r.vis_T_obj_ref) << "   (in the vision frame, mm, deg)\n"
              << "  found part      " << find_text(*r.vis_T_obj_found) << "   (score " << format_number(o.score, 1)
              << ")\n";
    if (r.flange_T_vis)
        std::cout << "  camera on the flange (flange_T_vis)  " << xyzwpr_text(r.flange_T_vis->xyzwpr()) << "\n";
    std::cout << "PR[x] = " << xyzwpr_text(r.offset.xyzwpr()) << "   (mm, deg)\n"
              << "  " << (r.tool_offset ? "a tool offset" : "a frame offset") << " in " << r.frame << ": "
              << composition(r)
              << (r.tool_offset ? " for each point P taught with the part as it was gripped at setup\n"
                                : " for each point P taught on the reference part\n")
              << "  on the controller: " << instruction(r) << "\n";
}

void run_vision_offset(const VisionOffsetOptions& o) {
    // apply-only options without --apply would be silently ignored
    if (o.apply.empty()) {
        if (!o.out.out.empty() || o.out.in_place || o.out.dry_run || (o.out.force && o.report.empty())) {
            throw UsageError("-o, --in-place, --dry-run and --force write a program: give --apply PROG.ls");
        }
        if (!o.sel.points.empty() || !o.sel.groups.empty() || o.sel.uframe_opt->count() > 0 ||
            o.sel.utool_opt->count() > 0 || o.sel.include_incremental || o.sel.include_prefixed || o.sel.all_frames ||
            o.brief) {
            throw UsageError("the point selection options and --brief are for --apply PROG.ls");
        }
    }
    if (o.apply.empty()) check_report_path(o.report, o.out.force);
    const VisionResult r = compute(o);
    if (o.apply.empty()) {
        if (!o.report.empty()) {
            std::vector<report::NamedFrame> frames = {{"vision frame", Pose::identity()},
                                                      {"reference part", r.vis_T_obj_ref},
                                                      {"found part", *r.vis_T_obj_found}};
            report::ReportInfo info = report_info("vision offset --mode " + mode_name(r.mode), "");
            info.title = "Vision offset, " + mode_name(r.mode) + " camera";
            info.facts.emplace_back("frames drawn", "the parts in the vision frame (mm)");
            const std::string written =
                write_report(o.report,
                             report::offset_report(r.offset,
                                                   (r.tool_offset ? "a tool offset in " : "a frame offset in ") +
                                                       r.frame + ": " + composition(r),
                                                   frames, {}, {}, info),
                             o.out.force);
            std::cerr << "cellframe: " << printable(written) << "\n";
        }
        if (o.json) {
            print_json(result_json(r, o));
        } else {
            print_result(r, o);
        }
        return;
    }

    const fanuc::PointSelection sel = make_selection(o.sel);
    const std::filesystem::path out = resolve_output(o.apply, o.out);
    check_report_path(o.report, o.out.force, {o.apply, out});
    fanuc::Program prog = fanuc::read_ls(o.apply);
    const fanuc::FrameScope scope = r.tool_offset ? fanuc::FrameScope::OneUtool : fanuc::FrameScope::OneUframe;
    fanuc::EditReport report;
    try {
        report = r.tool_offset ? fanuc::tool_shift(prog, r.offset, sel) : fanuc::shift(prog, r.offset, sel);
    } catch (const Error& e) {
        if (is_selection_error(e)) check_selection(prog, o.sel, sel, scope);
        throw;
    }
    report::ProgramEditOptions what;
    what.edit =
        std::string(r.tool_offset ? "vision tool offset " : "vision frame offset ") + composition(r) + " in " + r.frame;
    what.offset = r.offset;
    const std::string html = o.report.empty() ? std::string()
                                              : report::program_edit_report(
                                                    prog, report, report_info("vision offset --apply", o.apply), what);
    const std::string written = finish_output(prog, out, o.out);
    if (!o.report.empty()) std::cerr << "cellframe: " << printable(write_report(o.report, html, o.out.force)) << "\n";
    const std::set<int> frames = edited_frames(prog, report, !r.tool_offset);
    const MotionsNotEdited not_edited = motions_not_edited(prog);
    if (o.json) {
        print_report_json(merge(result_json(r, o), {{"input", o.apply},
                                                    {"output", output_json(out, o.out)},
                                                    {"motions_not_edited", to_json(not_edited)}}),
                          report, prog);
    } else {
        print_result(r, o);
        std::cout << "Apply to " << printable(prog.name) << " (" << printable(o.apply) << "): " << composition(r)
                  << " in each point's own " << (r.tool_offset ? "UT" : "UF") << ", which must be " << r.frame << "\n";
        print_report(prog, report, o.brief);
        std::cout << written << "\n";
    }
    if (frames.size() > 1) {
        std::cerr << "cellframe: note: --all-frames: the same offset was applied in " << (r.tool_offset ? "UT " : "UF ")
                  << join_ints(frames, r.tool_offset ? " and UT " : " and UF ") << "\n";
    }
    note_nothing_changed(report);
    note_motions_not_edited(not_edited, "shifted");
}

// ---- vision grid (docs/cli.md, "Vision grid calibration") ----------------------------------------

struct VisionGridOptions {
    std::string dots, touches, ufcal;
    std::vector<std::string> finds;  ///< u,v,angle of patterns found in the image
    bool json = false;
    bool csv = false;  ///< --csv: the dots with their residuals as a table
};

/// `vision grid --csv`: one row per dot, name,u,v,vx,vy,residual_mm,residual_px (full precision).
void print_grid_csv(const std::vector<GridDot>& dots, const std::vector<std::string>& names,
                    const std::vector<double>& residual_mm, const std::vector<double>& residual_px) {
    std::cout << "name,u,v,vx,vy,residual_mm,residual_px\n";
    for (std::size_t i = 0; i < dots.size(); ++i) {
        std::cout << csv_text(names[i]) << "," << csv_number(dots[i].pixel.x()) << "," << csv_number(dots[i].pixel.y())
                  << "," << csv_number(dots[i].vis_p.x()) << "," << csv_number(dots[i].vis_p.y()) << ","
                  << csv_number(residual_mm[i]) << "," << csv_number(residual_px[i]) << "\n";
    }
}

/// The inputs and what the library made of them.
struct GridResult {
    std::vector<GridDot> dots;
    std::vector<std::string> dot_names;
    GridCalibration cal;
    std::vector<double> residual_px;  ///< |H⁻¹·sheet − pixel| per dot (pixels)
    double rms_px = 0.0, max_px = 0.0;
    std::vector<std::pair<PixelFind, Vision2d>> finds;
    std::vector<std::string> touch_names;
    std::optional<Pose> base_T_ufcal;
    std::optional<VisionFrameCheck> check;
};

GridResult compute_grid(const VisionGridOptions& o) {
    if (!o.ufcal.empty() && o.touches.empty()) {
        throw UsageError(
            "--ufcal is compared with the sheet's frame fitted to touched dots: give --touches TOUCHES.csv too, or "
            "drop --ufcal");
    }
    GridResult r;
    const CsvFile dots = read_csv(o.dots, {{CsvKind::GridDot, true}}, "vision grid",
                                  "u,v,vx,vy: the dot's centre in the image (pixels), its position on the sheet (mm)");
    for (std::size_t i = 0; i < dots.rows.size(); ++i) {
        const auto& v = dots.rows[i].values;
        r.dots.push_back(GridDot{Eigen::Vector2d(v[0], v[1]), Eigen::Vector2d(v[2], v[3])});
        r.dot_names.push_back(row_name(dots.rows[i], i));
    }
    std::vector<PixelFind> finds;
    for (const auto& f : o.finds) {
        const std::vector<double> v = parse_number_list(f, "--find");
        if (v.size() != 3) {
            throw UsageError(
                message("--find expects u,v,angle (pixels, pixels, deg from +u towards +v: a pattern "
                        "found in the image), got ",
                        v.size(), " numbers in \"", f, "\""));
        }
        finds.push_back(PixelFind{v[0], v[1], v[2]});
    }
    r.cal = calibrate_grid(r.dots);
    // the residual in the image: each sheet position mapped back by the inverse homography
    // (the library reports residuals on the sheet; this is the same misfit in pixels)
    const Eigen::Matrix3d pixel_H_vis = r.cal.vis_H_pixel.inverse();
    double sse = 0.0;
    for (const auto& d : r.dots) {
        const Eigen::Vector3d h = pixel_H_vis * Eigen::Vector3d(d.vis_p.x(), d.vis_p.y(), 1.0);
        const double e = (h.head<2>() / h.z() - d.pixel).norm();
        r.residual_px.push_back(e);
        sse += e * e;
        r.max_px = std::max(r.max_px, e);
    }
    r.rms_px = std::sqrt(sse / static_cast<double>(r.dots.size()));
    for (const auto& f : finds) r.finds.emplace_back(f, r.cal.measure(f));
    if (!o.touches.empty()) {
        const CsvFile t =
            read_csv(o.touches, {{CsvKind::GridTouch, true}}, "vision grid --touches",
                     "vx,vy,x,y,z: the dot on the sheet (mm), the pointer tip in R when it touched it (mm)");
        std::vector<GridTouch> touches;
        for (std::size_t i = 0; i < t.rows.size(); ++i) {
            const auto& v = t.rows[i].values;
            touches.push_back(GridTouch{Eigen::Vector2d(v[0], v[1]), Eigen::Vector3d(v[2], v[3], v[4])});
            r.touch_names.push_back(row_name(t.rows[i], i));
        }
        if (!o.ufcal.empty()) r.base_T_ufcal = parse_xyzwpr_option(o.ufcal, "--ufcal");
        r.check = check_vision_frame(r.base_T_ufcal.value_or(Pose()), touches);
    }
    return r;
}

json grid_json(const GridResult& r, const VisionGridOptions& o) {
    json H = json::array();
    for (int i = 0; i < 3; ++i)
        H.push_back({r.cal.vis_H_pixel(i, 0), r.cal.vis_H_pixel(i, 1), r.cal.vis_H_pixel(i, 2)});
    json dots = json::array();
    for (std::size_t i = 0; i < r.dots.size(); ++i) {
        dots.push_back({{"name", utf8(r.dot_names[i])},
                        {"u", r.dots[i].pixel.x()},
                        {"v", r.dots[i].pixel.y()},
                        {"vx", r.dots[i].vis_p.x()},
                        {"vy", r.dots[i].vis_p.y()},
                        {"residual_mm", r.cal.residual_mm[i]},
                        {"residual_px", r.residual_px[i]}});
    }
    json finds = json::array();
    for (const auto& [f, m] : r.finds) {
        finds.push_back({{"u", f.u}, {"v", f.v}, {"angle_deg", f.angle_deg}, {"x", m.x}, {"y", m.y}, {"roll", m.roll}});
    }
    json frame = nullptr;
    if (r.check) {
        const VisionFrameCheck& c = *r.check;
        frame = merge({{"input", o.touches},
                       {"ufcal", optional_pose(r.base_T_ufcal)},
                       {"ufcal_T_vis", r.base_T_ufcal ? to_json(c.ufcal_T_vis) : json(nullptr)},
                       {"origin_offset_mm", c.origin_offset_mm},
                       {"angle_deg", c.angle_deg},
                       {"in_plane_x_mm", c.in_plane_x_mm},
                       {"in_plane_y_mm", c.in_plane_y_mm},
                       {"height_mm", c.height_mm},
                       {"in_plane_rotation_deg", c.in_plane_rotation_deg},
                       {"tilt_deg", c.tilt_deg}},
                      to_json(c.fit, r.touch_names, "base_T_vis"));
        if (!r.base_T_ufcal) {
            for (const char* k : {"origin_offset_mm", "angle_deg", "in_plane_x_mm", "in_plane_y_mm", "height_mm",
                                  "in_plane_rotation_deg", "tilt_deg"}) {
                frame[k] = nullptr;
            }
        }
    }
    return {{"command", "vision grid"},
            {"input", o.dots},
            {"vis_H_pixel", H},
            {"mm_per_pixel", r.cal.mm_per_pixel},
            {"angles_reversed", r.cal.angles_reversed},
            {"min_dot_weight", r.cal.min_dot_weight},
            {"dots", dots},
            {"rms_mm", r.cal.rms_mm},
            {"max_mm", r.cal.max_mm},
            {"rms_px", r.rms_px},
            {"max_px", r.max_px},
            {"warnings", to_json(r.cal.warnings)},
            {"finds", finds},
            {"vision_frame", frame}};
}

/// A homography entry in 10 significant digits, right-aligned (its entries span many magnitudes).
std::string significant(double v) {
    std::array<char, 32> buf{};
    std::snprintf(buf.data(), buf.size(), "%17.10g", v);
    return buf.data();
}

void print_grid_warnings(const std::vector<Warning>& ws) {
    if (ws.empty()) std::cout << "  no warnings\n";
    for (const auto& w : ws) std::cout << "  WARNING " << to_string(w.kind) << ": " << printable(w.message) << "\n";
}

void print_grid(const GridResult& r, const VisionGridOptions& o) {
    const GridCalibration& c = r.cal;
    std::cout << "Grid calibration (chapter Fig. 5: pixel -> vision frame, a plane homography by the normalised "
                 "DLT), "
              << r.dots.size() << " dots from " << printable(o.dots) << "\n"
              << "  scale  " << format_number(c.mm_per_pixel, 6) << " mm/px at the dots' centroid ("
              << format_number(1.0 / c.mm_per_pixel, 4) << " px/mm)\n"
              << "  image angles " << (c.angles_reversed ? "turn opposite to" : "turn with") << " roll about Vis z ("
              << (c.angles_reversed ? "v down the image, a camera looking down" : "mirrored read-out") << ")\n"
              << "  vis_H_pixel (x y 1 ~ H * u v 1)\n";
    for (int i = 0; i < 3; ++i) {
        std::cout << "   ";
        for (int j = 0; j < 3; ++j) std::cout << " " << significant(c.vis_H_pixel(i, j));
        std::cout << "\n";
    }
    std::size_t width = 4;
    for (const auto& n : r.dot_names) width = std::max(width, printable(n).size());
    std::cout << "  " << pad("dot", width) << "         u          v        vx        vy   res mm   res px\n";
    for (std::size_t i = 0; i < r.dots.size(); ++i) {
        std::cout << "  " << pad(printable(r.dot_names[i]), width) << num_w(r.dots[i].pixel.x(), 10)
                  << num_w(r.dots[i].pixel.y(), 11) << num_w(r.dots[i].vis_p.x(), 10) << num_w(r.dots[i].vis_p.y(), 10)
                  << num_w(c.residual_mm[i], 9, 4) << num_w(r.residual_px[i], 9, 3) << "\n";
    }
    std::cout << "  residuals: RMS " << format_number(c.rms_mm, 4) << " mm (" << format_number(r.rms_px, 3)
              << " px), max " << format_number(c.max_mm, 4) << " mm (" << format_number(r.max_px, 3) << " px)\n";
    print_grid_warnings(c.warnings);
    for (const auto& [f, m] : r.finds) {
        std::cout << "Find at u " << format_number(f.u) << "  v " << format_number(f.v) << "  angle "
                  << format_number(f.angle_deg) << " -> x " << format_number(m.x) << "  y " << format_number(m.y)
                  << "  roll " << format_number(m.roll)
                  << "   (in Vis, mm, deg: a --reference/--found of vision offset)\n";
    }
    if (r.check) {
        const VisionFrameCheck& v = *r.check;
        std::cout << "Sheet frame from " << r.touch_names.size() << " touched dots (" << printable(o.touches)
                  << "), fitted in R\n"
                  << "  base_T_vis   " << xyzwpr_text(v.fit.pose.xyzwpr()) << "\n"
                  << "  touch residuals: RMS " << format_number(v.fit.rms_mm, 4) << " mm, max "
                  << format_number(v.fit.max_mm, 4) << " mm\n";
        print_grid_warnings(v.fit.warnings);
        if (r.base_T_ufcal) {
            std::cout << "  ufcal_T_vis  " << xyzwpr_text(v.ufcal_T_vis.xyzwpr())
                      << "   (the sheet in UF_cal, --ufcal)\n"
                      << "  Vis from UF_cal: origin " << format_number(v.origin_offset_mm, 4) << " mm (x "
                      << format_number(v.in_plane_x_mm, 4) << ", y " << format_number(v.in_plane_y_mm, 4) << ", height "
                      << format_number(v.height_mm, 4) << "), angle " << format_number(v.angle_deg, 4)
                      << " deg (in plane " << format_number(v.in_plane_rotation_deg, 4) << ", tilt "
                      << format_number(v.tilt_deg, 4) << ")\n";
        }
    }
}

void run_vision_grid(const VisionGridOptions& o) {
    refuse_csv_with_json(o.csv, o.json);
    const GridResult r = compute_grid(o);
    if (o.csv) {
        print_grid_csv(r.dots, r.dot_names, r.cal.residual_mm, r.residual_px);
        return;
    }
    if (o.json) {
        print_json(grid_json(r, o));
    } else {
        print_grid(r, o);
    }
}

void add_vision_grid(CLI::App& vision, Action& action) {
    auto o = std::make_shared<VisionGridOptions>();
    CLI::App* s = vision.add_subcommand(
        "grid",
        "Grid (dot sheet) calibration of a camera: the pixel -> vision frame homography from the dots' pixels and "
        "sheet positions, with the scale (mm/px) and the residual of each dot in mm and px; optionally pattern finds "
        "mapped to x,y,roll (--find) and the sheet's frame fitted to dots touched by the robot (--touches, --ufcal).");
    s->add_option("DOTS", o->dots,
                  "CSV of the grid dots, header u,v,vx,vy (name optional): pixel u (right), v (down), then the dot's "
                  "x, y on the sheet = the vision frame (mm); 4 or more dots, not on a line")
        ->required()
        ->type_name("DOTS.csv");
    s->add_option("--find", o->finds,
                  "A pattern found in the image: u,v,angle (pixels; deg from +u towards +v), mapped to x,y,roll in "
                  "Vis (repeatable)")
        ->allow_extra_args(false)
        ->type_name("u,v,angle");
    s->add_option("--touches", o->touches,
                  "CSV of dots touched with the robot's pointer, header vx,vy,x,y,z: the dot on the sheet (mm), the "
                  "tool tip in R (mm); 3 or more: the sheet's frame base_T_vis fitted with residuals")
        ->type_name("TOUCHES.csv");
    s->add_option("--ufcal", o->ufcal,
                  "With --touches: UF_cal, the user frame taught on the grid (in R); reports how far the vision frame "
                  "lies from it (ufcal_T_vis)")
        ->type_name("X,Y,Z,W,P,R");
    s->add_flag("--json", o->json, "Print JSON (full double precision)");
    s->add_flag("--csv", o->csv,
                "Print the dots with their residuals as CSV: name,u,v,vx,vy,residual_mm,residual_px (full precision)");
    s->footer(
        "Lengths mm, angles deg. Lens distortion is not modelled: it shows in the residuals. Exit 2 when the library "
        "refuses the dots (fewer than 4, on a line, duplicates); docs/cli.md, \"Vision grid calibration\".\n"
        "Example: cellframe vision grid dots.csv\n"
        "         cellframe vision grid dots.csv --find 812.5,407.25,30 --touches touches.csv --ufcal "
        "800,-50,0,0,0,0 --json");
    s->callback([&action, o] { action = [o] { run_vision_grid(*o); }; });
}

}  // namespace

void add_vision_commands(CLI::App& app, Action& action) {
    CLI::App* vision = app.add_subcommand(
        "vision", "2D vision: the offset of a found part, the grid calibration of a camera (chapter §3)");
    auto o = std::make_shared<VisionOffsetOptions>();
    CLI::App* s = vision->add_subcommand(
        "offset",
        "The vision offset of a part found by a 2D camera, as a position register value X,Y,Z,W,P,R: a fixed camera, "
        "a camera on the flange (with the snap poses), or a part located in the gripper (a tool offset). "
        "Optionally applied to a program's points (--apply PROG.ls -o OUT.ls), as ls shift / ls tool-shift do.");
    o->sub = s;
    s->add_option("--mode", o->mode,
                  "fixed: a fixed camera over the part; flange: a camera on the flange; gripper: a fixed camera "
                  "locating the part in the gripper")
        ->required()
        ->type_name("fixed|flange|gripper");
    s->add_option("--reference", o->reference,
                  "The part found at setup, when the points were taught: x,y,roll (mm, mm, deg) in the vision frame, "
                  "or X,Y,Z,W,P,R")
        ->type_name("x,y,roll");
    s->add_option("--found", o->found, "The part found now, as --reference")->type_name("x,y,roll");
    s->add_option("--calibration", o->grid,
                  "The camera's grid calibration, the JSON of 'cellframe vision grid DOTS.csv --json': --reference "
                  "and --found are then the pattern as found in the image, u,v,angle (pixels; deg from +u towards +v)")
        ->type_name("GRID.json");
    o->part_z_opt = s->add_option("--part-z", o->part_z,
                                  "The height (mm) of the part's pattern above the vision plane, for x,y,roll finds "
                                  "(default 0: the pattern on the calibration plane)")
                        ->type_name("MM");
    s->add_option("--status", o->status,
                  "The status of the find: Found (default), or NotFound, LowScore, CameraError, Timeout: a failed "
                  "find gives no offset (exit 2)")
        ->type_name("STATUS");
    s->add_option("--reason", o->reason, "With a failed --status: the reason the vision system gave")
        ->type_name("TEXT");
    o->score_opt =
        s->add_option("--score", o->score, "The match score of the find, 0..100 % (default 100)")->type_name("PERCENT");
    s->add_option("--ufcal", o->ufcal,
                  "UF_cal: the user frame the camera was calibrated in (its vision frame coincides with it), in R. "
                  "gripper: required (the fixed camera); flange: with --calibration-flange; fixed: with --offset-frame")
        ->type_name("X,Y,Z,W,P,R");
    s->add_option("--offset-frame", o->offset_frame,
                  "The user frame the points were taught in (base_T_uf), in which the offset is expressed; default "
                  "UF_cal (fixed, flange)")
        ->type_name("X,Y,Z,W,P,R");
    s->add_option(
         "--calibration-flange", o->calibration_flange,
         "flange: the flange pose (in R) at the camera calibration, where the vision frame was UF_cal (Eq. 18)")
        ->type_name("X,Y,Z,W,P,R");
    s->add_option("--flange-vis", o->flange_vis,
                  "flange: instead of --calibration-flange, the vision frame on the flange (flange_T_vis)")
        ->type_name("X,Y,Z,W,P,R");
    s->add_option("--reference-snap", o->reference_snap,
                  "flange, gripper: the flange pose (in R) when the reference picture was taken")
        ->type_name("X,Y,Z,W,P,R");
    s->add_option("--found-snap", o->found_snap,
                  "flange, gripper: the flange pose (in R) when the picture of the find was taken")
        ->type_name("X,Y,Z,W,P,R");
    s->add_option("--tool", o->tool, "gripper: the tool frame UTOOL (flange_T_tool) of the points")
        ->type_name("X,Y,Z,W,P,R");
    s->add_option(
         "--apply", o->apply,
         "Apply the offset to this .LS program's points: P' = O * P (fixed, flange, as ls shift) or P' = P * O "
         "(gripper, as ls tool-shift); never modified without --in-place")
        ->type_name("PROG.ls");
    add_selection_options(*s, o->sel, fanuc::FrameScope::Any);
    s->add_flag("--all-frames", o->sel.all_frames,
                "With --apply: apply the same offset to the points of every UF (UT for gripper) selected (without "
                "it, points of several are refused: give --uframe N or --utool N)");
    add_output_options(*s, o->out);
    add_report_option(*s, o->report);
    s->add_flag("--brief", o->brief, "With --apply: print the summary only, not every point");
    s->add_flag("--json", o->json, "Print JSON (full double precision)");
    s->footer(
        "Lengths mm, angles deg; poses X,Y,Z,W,P,R with FANUC W, P, R. A find is x,y,roll (the 2D measurement in the "
        "vision frame) or X,Y,Z,W,P,R.\n"
        "Exit 2 when the find failed (--status) or the library refuses a value; docs/cli.md, \"Vision offsets\".\n"
        "Example: cellframe vision offset --mode fixed --ufcal 800,0,0,0,0,0 --reference 100,50,0 --found "
        "103.2,48.9,1.5\n"
        "         cellframe vision offset --mode fixed --ufcal 800,0,0,0,0,0 --reference 100,50,0 --found "
        "103.2,48.9,1.5 "
        "--apply PICK.LS --uframe 1 -o PICK_FOUND.LS\n"
        "         cellframe vision grid dots.csv --json > grid.json; cellframe vision offset --mode fixed --ufcal "
        "800,0,0,0,0,0 --calibration grid.json --reference 795.85,736.47,79.66 --found 993.60,628.90,-90.88\n"
        "         cellframe vision offset --mode flange --calibration-flange 1050,180,600,180,0,10 --ufcal "
        "1085.051,211.566,440,0,0,-20 --reference-snap 1103.879,219.963,600,180,0,25 --found-snap "
        "1020.158,118.890,600,180,0,-30 --reference 59.849,28.539,60 --found -85.068,192.820,124\n"
        "         cellframe vision offset --mode gripper --ufcal 600,400,300,180,0,0 --tool 0,0,150,0,0,0 "
        "--reference-snap 603.440,402.741,450,180,0,-9 --found-snap 587.587,395.167,450,180,0,14 --reference 5,-3,12 "
        "--found -8,6,-20");
    s->callback([&action, o] { action = [o] { run_vision_offset(*o); }; });
    add_vision_grid(*vision, action);
}

}  // namespace cellframe::cli
