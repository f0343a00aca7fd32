// The reports of report/reports.hpp: an edited program, teaching, calibration, vision offsets and
// cell alignments, each a Document of plots, tables and warnings.

#include <cellframe/core/error.hpp>
#include <cellframe/core/format.hpp>
#include <cellframe/report/html.hpp>
#include <cellframe/report/reports.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <string>
#include <unordered_map>
#include <utility>

namespace cellframe::report {

namespace {

// colours (indices into okabe_ito)
constexpr std::size_t black = 0, orange = 1, sky_blue = 2, green = 3, blue = 5, vermillion = 6, purple = 7;

Eigen::Vector2d project(const Eigen::Vector3d& p, View v) {
    switch (v) {
        case View::Top: return {p.x(), p.y()};
        case View::Side: return {p.x(), p.z()};
        case View::Front: return {p.y(), p.z()};
    }
    return {p.x(), p.y()};
}

Axis axis_of(View v, bool horizontal) {
    static constexpr const char* names[3][2] = {{"X", "Y"}, {"X", "Z"}, {"Y", "Z"}};
    return {names[static_cast<int>(v)][horizontal ? 0 : 1], "mm", std::nullopt, std::nullopt};
}

std::string view_name(View v) {
    switch (v) {
        case View::Top: return "top view (X-Y)";
        case View::Side: return "side view (X-Z)";
        case View::Front: return "front view (Y-Z)";
    }
    return "view";
}

/// The axes of a frame as three arrows of length `len` in view `v`, labelled x, y, z at their
/// tips, and its origin as a marker named in the legend (the `index`-th frame of the view: its
/// own marker and colour).
void add_frame_arrows(Plot& plot, const NamedFrame& f, View v, double len, std::size_t index = 0) {
    const Eigen::Vector3d o = f.T.translation();
    const std::size_t colours[3] = {vermillion, green, blue};
    const char* axes[3] = {"x", "y", "z"};
    for (int k = 0; k < 3; ++k) {
        const Eigen::Vector3d tip = o + len * f.T.rotation().col(k);
        Arrow a;
        a.from = project(o, v);
        a.to = project(tip, v);
        a.label = axes[k];
        a.colour = colours[k];
        plot.arrows.push_back(std::move(a));
    }
    static constexpr Marker markers[] = {Marker::Diamond, Marker::Square, Marker::Circle, Marker::Triangle};
    static constexpr std::size_t origin_colours[] = {black, purple, orange, sky_blue};
    plot.series.push_back({f.name.empty() ? "origin" : f.name + " (origin)",
                           {project(o, v)},
                           SeriesStyle::Points,
                           markers[index % 4],
                           origin_colours[index % 4],
                           {f.name}});
}

double extent_of(const std::vector<Eigen::Vector3d>& pts) {
    if (pts.empty()) return 0.0;
    Eigen::Vector3d lo = pts[0], hi = pts[0];
    for (const auto& p : pts) {
        lo = lo.cwiseMin(p);
        hi = hi.cwiseMax(p);
    }
    return (hi - lo).maxCoeff();
}

double axis_length(double extent) { return std::max(50.0, 0.2 * extent); }

std::string mm(double v, int d = 3) { return format_number(v, d) + " mm"; }
std::string deg(double v, int d = 3) { return format_number(v, d) + " deg"; }

std::string xyzwpr_text(const Xyzwpr& v) {
    return "X " + format_number(v.x) + "  Y " + format_number(v.y) + "  Z " + format_number(v.z) + "  W " +
           format_number(v.w) + "  P " + format_number(v.p) + "  R " + format_number(v.r);
}

std::vector<std::string> warning_texts(const std::vector<Warning>& ws) {
    std::vector<std::string> out;
    for (const Warning& w : ws) out.push_back(std::string(to_string(w.kind)) + ": " + w.message);
    return out;
}

Document start(const ReportInfo& info, std::string default_title) {
    Document doc(info.title.empty() ? std::move(default_title) : info.title);
    doc.facts(info.facts);
    return doc;
}

void check_names(std::span<const std::string> names, std::size_t n, std::string_view what) {
    if (!names.empty() && names.size() != n) {
        detail::fail(ErrorCode::SizeMismatch, "report: ", names.size(), " names for ", n, " ", what,
                     ": give one name per ", what, " or none");
    }
}

std::string name_of(std::span<const std::string> names, std::size_t i, std::string_view prefix) {
    if (i < names.size() && !names[i].empty()) return names[i];
    return std::string(prefix) + " " + std::to_string(i + 1);
}

/// Residual bars (one per input) against a limit line, in input order.
Plot residual_bars(std::string title, const std::vector<std::string>& names, const std::vector<double>& values,
                   double limit_mm, std::string limit_label) {
    Plot p =
        bar_chart(std::move(title), names, {{"residual", values, sky_blue}}, {"residual", "mm", 0.0, std::nullopt});
    if (limit_mm > 0) p.rules.push_back({limit_mm, std::move(limit_label), false, vermillion, true});
    p.bars[0].name.clear();
    return p;
}

}  // namespace

Plot frame_view(std::string title, std::span<const NamedFrame> frames, View view, double axis_mm) {
    std::vector<Eigen::Vector3d> origins;
    for (const NamedFrame& f : frames) origins.push_back(f.T.translation());
    const double len = axis_mm > 0 ? axis_mm : axis_length(extent_of(origins));
    Plot p;
    p.title = std::move(title);
    p.x = axis_of(view, true);
    p.y = axis_of(view, false);
    p.equal_scale = true;
    for (std::size_t i = 0; i < frames.size(); ++i) add_frame_arrows(p, frames[i], view, len, i);
    return p;
}

// ---- program edits -----------------------------------------------------------------------------

namespace {

/// Why a group did not move, in words for the summary.
std::string not_moved_reason(fanuc::EditStatus s) {
    using fanuc::EditStatus;
    switch (s) {
        case EditStatus::Unchanged: return "edited, but the values print the same";
        case EditStatus::Joint: return "joint representation (J1..J6): not edited without a robot model";
        case EditStatus::Untaught: return "untaught (******** values or UF/UT F)";
        case EditStatus::NotSelected:
            return "not selected (outside the point range, the group or the frame: e.g. another UF)";
        case EditStatus::Incremental: return "used by an INC motion (an increment, not a pose)";
        case EditStatus::PrefixedNames: return "RX..RR names (meaning unknown, left alone)";
        case EditStatus::Unreachable: return "the edited pose is out of the robot's reach";
        case EditStatus::JointLimit: return "the solution is beyond a joint limit";
        case EditStatus::Singular: return "the solution is nearer a singularity than the thresholds";
        case EditStatus::ConfigChanged: return "the solution has other CONFIG letters";
        case EditStatus::Changed: return "moved";
    }
    return "?";
}

struct Drawn {
    std::vector<Eigen::Vector3d> before, after, still;
    std::vector<std::string> before_labels, after_labels, still_labels;
};

void decimate(std::vector<Eigen::Vector3d>& pts, std::vector<std::string>& labels, std::size_t stride) {
    if (stride <= 1) return;
    std::size_t k = 0;
    for (std::size_t i = 0; i < pts.size(); i += stride, ++k) {
        pts[k] = pts[i];
        labels[k] = std::move(labels[i]);
    }
    pts.resize(k);
    labels.resize(k);
}

}  // namespace

std::string program_edit_report(const fanuc::Program& edited, const fanuc::EditReport& report, const ReportInfo& info,
                                const ProgramEditOptions& options) {
    using fanuc::EditStatus;
    if (options.max_drawn_points == 0) {
        detail::fail(ErrorCode::InvalidArgument,
                     "program report: max_drawn_points is 0: give at least 1 (the table always lists every point)");
    }
    // the groups of the edited program by (point, group): one pass
    std::unordered_map<long long, const fanuc::PositionGroup*> groups;
    groups.reserve(edited.positions.size() * 2);
    const auto key = [](int point, int group) { return static_cast<long long>(point) * 8 + group; };
    for (const fanuc::Position& pos : edited.positions)
        for (const fanuc::PositionGroup& g : pos.groups) groups.emplace(key(pos.number, g.group), &g);
    const auto group_of = [&](const fanuc::EditEntry& e) -> const fanuc::PositionGroup* {
        const auto it = groups.find(key(e.point, e.group));
        return it == groups.end() ? nullptr : it->second;
    };

    // the UF to draw: as asked, else that of most changed points
    int uf = 0;
    if (options.uframe) {
        uf = *options.uframe;
    } else {
        std::map<int, std::size_t> count;
        for (const fanuc::EditEntry& e : report.entries) {
            if (e.status != EditStatus::Changed) continue;
            const fanuc::PositionGroup* g = group_of(e);
            if (g && g->uframe) ++count[*g->uframe];
        }
        std::size_t best = 0;
        for (const auto& [u, n] : count)
            if (n > best) {
                best = n;
                uf = u;
            }
    }

    Drawn d;
    std::map<EditStatus, std::vector<int>> not_moved;
    std::size_t other_frame = 0, moved = 0;
    double max_move = 0.0;
    for (const fanuc::EditEntry& e : report.entries) {
        const fanuc::PositionGroup* g = group_of(e);
        if (e.status == EditStatus::Changed) ++moved;
        if (e.status != EditStatus::Changed) not_moved[e.status].push_back(e.point);
        if (!g || g->representation != fanuc::Representation::Cartesian || !g->taught || e.group != 1) continue;
        if (!g->uframe || *g->uframe != uf) {
            ++other_frame;
            continue;
        }
        const std::string label = "P[" + std::to_string(e.point) + "]";
        if (e.before && e.after) {
            const Eigen::Vector3d b(e.before->x, e.before->y, e.before->z), a(e.after->x, e.after->y, e.after->z);
            max_move = std::max(max_move, (a - b).norm());
            d.before.push_back(b);
            d.before_labels.push_back(label + " before");
            d.after.push_back(a);
            d.after_labels.push_back(label + " after");
        } else {
            d.still.emplace_back(g->xyzwpr.x, g->xyzwpr.y, g->xyzwpr.z);
            d.still_labels.push_back(label + ": " + std::string(fanuc::to_string(e.status)));
        }
    }

    // the motion path: the P[n] targets of the motion instructions in order, where drawn
    std::unordered_map<int, Eigen::Vector3d> drawn_after;
    for (const fanuc::EditEntry& e : report.entries) {
        if (e.group != 1) continue;
        const fanuc::PositionGroup* g = group_of(e);
        if (!g || g->representation != fanuc::Representation::Cartesian || !g->taught || !g->uframe || *g->uframe != uf)
            continue;
        drawn_after.emplace(e.point, Eigen::Vector3d(g->xyzwpr.x, g->xyzwpr.y, g->xyzwpr.z));
    }
    std::vector<Eigen::Vector3d> path;
    for (const fanuc::Instruction& ins : edited.instructions) {
        if (!ins.motion || ins.motion->incremental) continue;
        for (const fanuc::MotionTarget& t : ins.motion->targets) {
            if (t.position.kind != fanuc::PositionRef::Kind::Point || !t.position.index) continue;
            const auto it = drawn_after.find(*t.position.index);
            if (it != drawn_after.end()) path.push_back(it->second);
        }
    }

    const std::size_t largest = std::max({d.before.size(), d.still.size(), path.size()});
    const std::size_t stride = (largest + options.max_drawn_points - 1) / options.max_drawn_points;
    std::string note;
    if (stride > 1) {
        note = "every " + std::to_string(stride) + "th point drawn (" + std::to_string(largest) +
               " in the largest series); the table lists all";
        decimate(d.before, d.before_labels, stride);
        decimate(d.after, d.after_labels, stride);
        decimate(d.still, d.still_labels, stride);
        std::vector<std::string> none(path.size());
        decimate(path, none, stride);
    }

    std::vector<Eigen::Vector3d> all = d.before;
    all.insert(all.end(), d.after.begin(), d.after.end());
    all.insert(all.end(), d.still.begin(), d.still.end());
    const double len = axis_length(extent_of(all));
    const auto view = [&](View v) {
        Plot p;
        p.title = "UF " + std::to_string(uf) + ", " + view_name(v);
        p.x = axis_of(v, true);
        p.y = axis_of(v, false);
        p.equal_scale = true;
        p.note = note;
        p.id = std::string("edit-") + (v == View::Top ? "top" : "side");
        const auto series = [&](std::string name, const std::vector<Eigen::Vector3d>& pts,
                                const std::vector<std::string>& labels, SeriesStyle style, Marker m, std::size_t c) {
            Series s;
            s.name = std::move(name);
            s.style = style;
            s.marker = m;
            s.colour = c;
            s.points.reserve(pts.size());
            for (const auto& q : pts) s.points.push_back(project(q, v));
            s.labels = labels;
            p.series.push_back(std::move(s));
        };
        series("path (after)", path, {}, SeriesStyle::Lines, Marker::None, sky_blue);
        series("before", d.before, d.before_labels, SeriesStyle::Points, Marker::Circle, orange);
        series("after", d.after, d.after_labels, SeriesStyle::Points, Marker::Triangle, blue);
        series("did not move", d.still, d.still_labels, SeriesStyle::Points, Marker::Cross, black);
        add_frame_arrows(p, {"UF " + std::to_string(uf), Pose::identity()}, v, len);
        return render_svg(p);
    };

    Document doc = start(info, "Program edit: " + edited.name);
    if (!options.edit.empty() || options.offset) {
        std::vector<std::pair<std::string, std::string>> f;
        if (!options.edit.empty()) f.emplace_back("edit", options.edit);
        if (options.offset) {
            f.emplace_back("offset (X Y Z mm, W P R deg)", xyzwpr_text(options.offset->xyzwpr()));
            f.emplace_back("offset size", mm(options.offset->translation().norm()) + ", " +
                                              deg(rotation_distance_deg(*options.offset, Pose::identity())));
        }
        doc.facts(f);
    }
    doc.section("Summary");
    // a position has one group per motion group (GP1..GP5): count both, so that a two-group program reads right
    const auto plural = [](std::size_t n, const char* one, const char* many) {
        return std::to_string(n) + " " + (n == 1 ? one : many);
    };
    doc.paragraph("The program has " + plural(edited.positions.size(), "position", "positions") + "; the edit " +
                  "considered " + plural(report.entries.size(), "position group", "position groups") +
                  " (one per point and motion group GPk): " + std::to_string(moved) + " moved (largest move " +
                  mm(max_move) + "), " + std::to_string(report.entries.size() - moved) + " did not.");
    {
        Table t;
        t.caption = "Points that did not move, and why";
        t.header = {"status", "groups", "why", "points"};
        t.numeric = {1};
        t.id = "not-moved";
        for (const auto& [status, pts] : not_moved) {
            std::string list;
            const std::size_t shown = std::min<std::size_t>(pts.size(), 40);
            for (std::size_t i = 0; i < shown; ++i) list += (i ? ", " : "") + std::to_string(pts[i]);
            if (shown < pts.size())
                list += ", ... (" + std::to_string(pts.size() - shown) + " more in the table below)";
            t.rows.push_back(
                {std::string(fanuc::to_string(status)), std::to_string(pts.size()), not_moved_reason(status), list});
        }
        if (t.rows.empty()) {
            doc.paragraph("Every point moved.");
        } else {
            doc.table(t);
        }
    }
    doc.section("Points before and after");
    doc.paragraph(
        "Group 1 Cartesian points of UF " + std::to_string(uf) +
        " in that frame's coordinates (mm), with its axes at its origin; the line is the motion path "
        "through the points after the edit, in the order of the motion instructions." +
        (other_frame ? " " + std::to_string(other_frame) +
                           (other_frame == 1 ? " point of another user frame is" : " points of other user frames are") +
                           " in other coordinates and not drawn (see the table)."
                     : std::string()));
    doc.figures(view(View::Top), "Top view: X right, Y up (mm).", view(View::Side), "Side view: X right, Z up (mm).");

    doc.section("Every change");
    Table t;
    t.caption = "One row per group of every position, in file order (X Y Z mm, W P R deg)";
    t.header = {"point",    "GP",       "status",   "UF",         "UT",      "X before", "Y before",
                "Z before", "W before", "P before", "R before",   "X after", "Y after",  "Z after",
                "W after",  "P after",  "R after",  "moved (mm)", "reason"};
    t.numeric = {0, 1, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17};
    t.id = "changes";
    t.rows.reserve(report.entries.size());
    t.row_class.reserve(report.entries.size());
    for (const fanuc::EditEntry& e : report.entries) {
        const fanuc::PositionGroup* g = group_of(e);
        std::vector<std::string> row;
        row.reserve(19);
        row.push_back(std::to_string(e.point));
        row.push_back(std::to_string(e.group));
        row.push_back(std::string(fanuc::to_string(e.status)));
        row.push_back(g && g->uframe ? std::to_string(*g->uframe) : "F");
        row.push_back(g && g->utool ? std::to_string(*g->utool) : "F");
        for (const std::optional<Xyzwpr>* v : {&e.before, &e.after}) {
            if (*v) {
                for (double x : {(*v)->x, (*v)->y, (*v)->z, (*v)->w, (*v)->p, (*v)->r}) row.push_back(format_number(x));
            } else {
                for (int k = 0; k < 6; ++k) row.emplace_back();
            }
        }
        if (e.before && e.after) {
            row.push_back(format_number(
                Eigen::Vector3d(e.after->x - e.before->x, e.after->y - e.before->y, e.after->z - e.before->z).norm()));
        } else {
            row.emplace_back();
        }
        row.push_back(e.reason);
        t.rows.push_back(std::move(row));
        t.row_class.push_back(e.status == EditStatus::Changed ? "" : "muted");
    }
    doc.table(t);
    return doc.html();
}

// ---- teaching ------------------------------------------------------------------------------------

std::string tool_teach_report(std::span<const Pose> base_T_flange, const ToolFit& fit,
                              const TeachTolerances& tolerances, const ReportInfo& info,
                              std::span<const std::string> names) {
    const std::size_t n = base_T_flange.size();
    if (fit.touches.size() != n) {
        detail::fail(ErrorCode::SizeMismatch, "tool report: ", n, " touch poses for a fit of ", fit.touches.size(),
                     " touches: give the poses the fit was made from");
    }
    check_names(names, n, "touch");
    std::vector<Eigen::Vector3d> flange, tips;
    std::vector<std::string> labels, tip_labels, bar_names;
    std::vector<double> residual;
    for (std::size_t i = 0; i < n; ++i) {
        flange.push_back(base_T_flange[i].translation());
        tips.push_back(base_T_flange[i] * fit.flange_T_tool.translation());
        labels.push_back(name_of(names, i, "touch") + ": flange");
        tip_labels.push_back(name_of(names, i, "touch") + ": tool tip, residual " + mm(fit.touches[i].residual_mm));
        bar_names.push_back(name_of(names, i, "touch"));
        residual.push_back(fit.touches[i].residual_mm);
    }
    const auto view = [&](View v) {
        Plot p;
        p.title = "Touches, " + view_name(v) + " of R";
        p.x = axis_of(v, true);
        p.y = axis_of(v, false);
        p.equal_scale = true;
        p.id = std::string("touches-") + (v == View::Top ? "top" : "side");
        Series f{"flange", {}, SeriesStyle::Points, Marker::Square, orange, labels};
        Series t{"tool tip", {}, SeriesStyle::Points, Marker::Circle, blue, tip_labels};
        for (std::size_t i = 0; i < n; ++i) {
            f.points.push_back(project(flange[i], v));
            t.points.push_back(project(tips[i], v));
            // the tool from each flange to its tip
            p.series.push_back(
                {"", {project(flange[i], v), project(tips[i], v)}, SeriesStyle::Lines, Marker::None, sky_blue, {}});
        }
        p.series.push_back(std::move(f));
        p.series.push_back(std::move(t));
        p.series.push_back({"reference point",
                            {project(fit.base_p_reference, v)},
                            SeriesStyle::Points,
                            Marker::Diamond,
                            vermillion,
                            {"the fitted reference point"}});
        return render_svg(p);
    };
    Document doc = start(info, "Tool (UTOOL) taught from " + std::to_string(n) + " touches");
    doc.section("Result");
    const Xyzwpr tcp = fit.flange_T_tool.xyzwpr();
    doc.facts(
        {{"UTOOL (X Y Z mm, W P R deg)", xyzwpr_text(tcp)},
         {"TCP 1σ along flange x, y, z", format_vector(fit.tcp_sigma_mm) + " mm"},
         {"reference point in R", format_vector(fit.base_p_reference) + " mm"},
         {"residuals",
          "RMS " + mm(fit.rms_mm) + ", max " + mm(fit.max_mm) + " (limit " + mm(tolerances.residual_warn_mm) + ")"},
         {"σ per coordinate", mm(fit.sigma_mm) + " (" + std::to_string(fit.dof) + " degrees of freedom)"},
         {"rotation between the touches",
          "largest " + deg(fit.max_relative_rotation_deg, 1) + ", weakest axis " + deg(fit.weakest_rotation_deg, 1) +
              " (limits " + deg(tolerances.min_rotation_deg, 1) + ", " + deg(tolerances.min_axis_spread_deg, 1) + ")"},
         {"condition number", format_number(fit.condition_number, 2) + " (warning above " +
                                  format_number(tolerances.condition_warn, 1) + ")"}});
    doc.warnings(warning_texts(fit.warnings));
    if (fit.warnings.empty()) doc.paragraph("No warnings: the touches agree within the limits.");
    doc.section("Touches");
    doc.figures(view(View::Top), "Top view of R: flange positions (squares), tool tips (circles) and the fitted point.",
                view(View::Side), "Side view of R: the tool drawn from the flange to its tip at each touch.");
    Plot bars = residual_bars("Residual per touch", bar_names, residual, tolerances.residual_warn_mm,
                              "limit " + mm(tolerances.residual_warn_mm, 2));
    bars.id = "residuals";
    doc.figure(render_svg(bars), "How far each touch's tool tip is from the fitted reference point (mm).");
    Table t;
    t.caption = "Touches (flange poses in R; residuals in mm)";
    t.header = {"touch", "X", "Y", "Z", "W", "P", "R", "residual", "leave-one-out", "outlier"};
    t.numeric = {1, 2, 3, 4, 5, 6, 7, 8};
    t.id = "touch-table";
    for (std::size_t i = 0; i < n; ++i) {
        const Xyzwpr v = base_T_flange[i].xyzwpr();
        const TouchResidual& r = fit.touches[i];
        t.rows.push_back({name_of(names, i, "touch"), format_number(v.x), format_number(v.y), format_number(v.z),
                          format_number(v.w), format_number(v.p), format_number(v.r), format_number(r.residual_mm),
                          r.deleted_residual_mm ? format_number(*r.deleted_residual_mm) : "", r.outlier ? "yes" : ""});
        t.row_class.push_back(r.outlier || r.residual_mm > tolerances.residual_warn_mm ? "warn" : "");
    }
    doc.table(t);
    return doc.html();
}

namespace {

/// The points and the frame in top and side views of R.
std::pair<std::string, std::string> frame_views(const std::vector<Eigen::Vector3d>& pts,
                                                const std::vector<std::string>& labels, const Pose& base_T_uf) {
    std::vector<Eigen::Vector3d> all = pts;
    all.push_back(base_T_uf.translation());
    const double len = axis_length(extent_of(all));
    const auto view = [&](View v) {
        Plot p;
        p.title = "Taught points and the frame, " + view_name(v) + " of R";
        p.x = axis_of(v, true);
        p.y = axis_of(v, false);
        p.equal_scale = true;
        p.id = std::string("frame-") + (v == View::Top ? "top" : "side");
        Series s{"points", {}, SeriesStyle::Points, Marker::Circle, orange, labels};
        for (const auto& q : pts) s.points.push_back(project(q, v));
        p.series.push_back(std::move(s));
        add_frame_arrows(p, {"UF", base_T_uf}, v, len);
        return render_svg(p);
    };
    return {view(View::Top), view(View::Side)};
}

}  // namespace

std::string frame_teach_report(std::span<const Eigen::Vector3d> base_p_points, const UserFrameFit& fit,
                               const ReportInfo& info, std::span<const std::string> names) {
    const std::size_t n = base_p_points.size();
    check_names(names, n, "point");
    static constexpr const char* three[] = {"orient origin", "+X point", "+Y point"};
    static constexpr const char* four[] = {"orient origin", "+X point", "+Y point", "system origin"};
    std::vector<Eigen::Vector3d> pts(base_p_points.begin(), base_p_points.end());
    std::vector<std::string> labels;
    for (std::size_t i = 0; i < n; ++i) {
        std::string role = n == 3 ? three[i] : n == 4 ? four[i] : "point " + std::to_string(i + 1);
        labels.push_back(i < names.size() && !names[i].empty() ? names[i] + " (" + role + ")" : role);
    }
    Document doc = start(info, "User frame (UFRAME) taught from " + std::to_string(n) + " points");
    doc.section("Result");
    std::vector<std::pair<std::string, std::string>> f = {
        {"UFRAME (X Y Z mm, W P R deg)", xyzwpr_text(fit.base_T_uf.xyzwpr())},
        {"angle between the taught X and Y directions", deg(fit.xy_angle_deg) + " (90 when perpendicular)"},
        {"orient origin to +X point", mm(fit.x_distance_mm)},
        {"orient origin to +Y point", mm(fit.y_distance_mm)}};
    if (n == 4) {
        f.emplace_back("system origin off the taught plane", mm(fit.origin_height_mm));
        f.emplace_back("system origin from the orient origin", mm(fit.origin_shift_mm));
    }
    doc.facts(f);
    doc.paragraph(
        "Three or four points determine the frame exactly: there are no residuals to check, so the "
        "distances and the angle above are the check (a touch on the wrong feature shows there).");
    doc.warnings(warning_texts(fit.warnings));
    doc.section("Points");
    auto [top, side] = frame_views(pts, labels, fit.base_T_uf);
    doc.figures(std::move(top), "Top view of R: the taught points and the frame's x (vermillion), y (green), z (blue).",
                std::move(side), "Side view of R.");
    Table t;
    t.caption = "Taught points in R (mm)";
    t.header = {"point", "X", "Y", "Z"};
    t.numeric = {1, 2, 3};
    t.id = "point-table";
    for (std::size_t i = 0; i < n; ++i)
        t.rows.push_back({labels[i], format_number(pts[i].x()), format_number(pts[i].y()), format_number(pts[i].z())});
    doc.table(t);
    return doc.html();
}

std::string frame_fit_report(std::span<const Eigen::Vector3d> frame_points,
                             std::span<const Eigen::Vector3d> base_p_measured, const FrameFit& fit,
                             const FitFrameOptions& options, const ReportInfo& info,
                             std::span<const std::string> names) {
    const std::size_t n = base_p_measured.size();
    if (frame_points.size() != n || fit.residual_mm.size() != n) {
        detail::fail(ErrorCode::SizeMismatch, "frame fit report: ", frame_points.size(), " frame points, ", n,
                     " measured points and ", fit.residual_mm.size(),
                     " residuals: give the points the fit was made from");
    }
    check_names(names, n, "point");
    std::vector<Eigen::Vector3d> pts(base_p_measured.begin(), base_p_measured.end());
    std::vector<std::string> labels;
    for (std::size_t i = 0; i < n; ++i)
        labels.push_back(name_of(names, i, "point") + ": residual " + mm(fit.residual_mm[i]));
    Document doc = start(info, "User frame (UFRAME) fitted to " + std::to_string(n) + " points");
    doc.section("Result");
    doc.facts(
        {{"UFRAME (X Y Z mm, W P R deg)", xyzwpr_text(fit.pose.xyzwpr())},
         {"residuals",
          "RMS " + mm(fit.rms_mm) + ", max " + mm(fit.max_mm) + " (limit " + mm(options.residual_warn_mm) + ")"},
         {"spread of the frame points", format_vector(fit.frame_spread_mm, 1) + " mm (rms along principal axes)"}});
    doc.warnings(warning_texts(fit.warnings));
    doc.section("Points");
    auto [top, side] = frame_views(pts, labels, fit.pose);
    doc.figures(std::move(top), "Top view of R: the measured points and the fitted frame.", std::move(side),
                "Side view of R.");
    std::vector<std::string> bar_names;
    for (std::size_t i = 0; i < n; ++i) bar_names.push_back(name_of(names, i, "point"));
    Plot bars = residual_bars("Residual per point", bar_names, fit.residual_mm, options.residual_warn_mm,
                              "limit " + mm(options.residual_warn_mm, 2));
    bars.id = "residuals";
    doc.figure(render_svg(bars), "Measured minus fitted position of each point (mm).");
    Table t;
    t.caption = "Points: in the frame, measured in R, residual (mm)";
    t.header = {"point", "frame x", "frame y", "frame z", "X", "Y", "Z", "residual"};
    t.numeric = {1, 2, 3, 4, 5, 6, 7};
    t.id = "point-table";
    for (std::size_t i = 0; i < n; ++i) {
        t.rows.push_back({name_of(names, i, "point"), format_number(frame_points[i].x()),
                          format_number(frame_points[i].y()), format_number(frame_points[i].z()),
                          format_number(pts[i].x()), format_number(pts[i].y()), format_number(pts[i].z()),
                          format_number(fit.residual_mm[i])});
        t.row_class.push_back(fit.residual_mm[i] > options.residual_warn_mm ? "warn" : "");
    }
    doc.table(t);
    return doc.html();
}

// ---- calibration -----------------------------------------------------------------------------

std::string calibration_report(const Calibration& cal, const ReportInfo& info, std::span<const std::string> pose_names,
                               const std::optional<ValidationSet>& validation) {
    const std::size_t n = cal.residual_mm.size();
    check_names(pose_names, n, "pose");
    const std::vector<double>& before = cal.nominal.stats.error_mm;
    const bool have_before = before.size() == n;
    Document doc = start(info, "Calibration of " + (cal.robot_name.empty() ? std::string("a robot") : cal.robot_name));
    doc.section("Accuracy");
    std::vector<std::pair<std::string, std::string>> f = {
        {"poses",
         std::to_string(n) + (cal.kind == MeasurementKind::Position ? " measured positions" : " cable lengths")},
        {"before (nominal model)", "mean " + mm(cal.nominal.stats.mean_mm) + ", RMS " + mm(cal.nominal.stats.rms_mm) +
                                       ", max " + mm(cal.nominal.stats.max_mm)},
        {"after (identified model)", "mean " + mm(cal.mean_mm) + ", RMS " + mm(cal.rms_mm) + ", max " + mm(cal.max_mm)},
        {"σ per measured coordinate", mm(cal.sigma_mm, 4)},
        {"iterations", std::to_string(cal.iterations)}};
    if (validation) {
        f.emplace_back("validation poses (after)",
                       std::to_string(validation->after.error_mm.size()) + ": mean " + mm(validation->after.mean_mm) +
                           ", RMS " + mm(validation->after.rms_mm) + ", max " + mm(validation->after.max_mm));
    }
    doc.facts(f);
    doc.warnings(warning_texts(cal.warnings));

    // error per pose, sorted by the error before (largest first)
    std::vector<std::size_t> order(n);
    std::iota(order.begin(), order.end(), std::size_t{0});
    const std::vector<double>& key = have_before ? before : cal.residual_mm;
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return key[a] > key[b]; });
    std::vector<std::string> cats;
    std::vector<double> sb, sa;
    for (std::size_t i : order) {
        cats.push_back(name_of(pose_names, i, "pose"));
        if (have_before) sb.push_back(before[i]);
        sa.push_back(cal.residual_mm[i]);
    }
    std::vector<BarGroup> groups;
    if (have_before) groups.push_back({"before", sb, orange});
    groups.push_back({"after", sa, blue});
    Plot bars = bar_chart("Error per calibration pose, sorted by the error before", cats, groups,
                          {"error", "mm", 0.0, std::nullopt});
    bars.width = 1000;
    bars.id = "pose-errors";
    if (cats.size() > 40)
        bars.note = std::to_string(cats.size()) + " poses, largest error before first (names in the table)";
    doc.figure(render_svg(bars),
               "|predicted − measured| per pose with the nominal model (before) and the identified "
               "model (after), in mm.");
    std::vector<BarGroup> hist_groups;
    if (have_before) hist_groups.push_back({"before", before, orange});
    hist_groups.push_back({"after", cal.residual_mm, blue});
    Plot hist = histogram("Distribution of the errors", hist_groups, {"error", "mm", std::nullopt, std::nullopt});
    hist.id = "error-histogram";
    if (validation) {
        std::vector<std::string> vnames;
        const std::size_t m = validation->after.error_mm.size();
        check_names(validation->names, m, "validation pose");
        std::vector<BarGroup> vg;
        if (validation->before && validation->before->error_mm.size() == m)
            vg.push_back({"before", validation->before->error_mm, orange});
        vg.push_back({"after", validation->after.error_mm, blue});
        for (std::size_t i = 0; i < m; ++i) vnames.push_back(name_of(validation->names, i, "validation"));
        Plot vb = bar_chart("Validation poses (not used to identify)", vnames, vg, {"error", "mm", 0.0, std::nullopt});
        vb.id = "validation-errors";
        doc.figures(render_svg(hist), "Histogram of the errors of the calibration poses.", render_svg(vb),
                    "The error at poses measured apart from the calibration: the accuracy to expect.");
    } else {
        doc.figure(render_svg(hist), "Histogram of the errors of the calibration poses.");
        doc.paragraph(
            "No validation poses were given: the errors above are at the poses the model was fitted to, "
            "which flatters it. Measure a few other poses and evaluate the calibration on them.");
    }

    doc.section("Parameters");
    Table pt;
    pt.caption = "Every parameter of the error model (mm or deg)";
    pt.header = {"parameter", "unit", "nominal", "identified", "change", "1σ", "status", "reason"};
    pt.numeric = {2, 3, 4, 5};
    pt.id = "parameters";
    for (const CalibrationParameter& p : cal.parameters) {
        const bool identified = p.status == ParameterStatus::Identified;
        pt.rows.push_back({p.name, p.angle ? "deg" : "mm", format_number(p.nominal, 4), format_number(p.value, 4),
                           format_number(p.value - p.nominal, 4), identified ? format_number(p.std_dev, 4) : "",
                           std::string(to_string(p.status)), p.reason});
        pt.row_class.push_back(identified ? "" : p.status == ParameterStatus::NotExcited ? "warn" : "muted");
    }
    doc.table(pt);
    doc.paragraph(
        "Unidentifiable parameters cannot be separated from others by any pose set and stay at nominal; "
        "not excited ones (highlighted) could be identified with other poses: add poses that move the "
        "joint named in the reason.");
    if (cal.correlation.size > 0) {
        HeatMap hm;
        hm.title = "Correlation of the identified parameters";
        hm.id = "correlation";
        for (std::size_t idx : cal.estimated)
            hm.labels.push_back(idx < cal.parameters.size() ? cal.parameters[idx].name : "?");
        hm.labels.resize(cal.correlation.size);
        hm.values = cal.correlation.values;
        doc.figure(render_svg(hm),
                   "Correlation coefficients, −1 (blue) to +1 (vermillion): values near ±1 mean "
                   "the poses hardly tell the two parameters apart.");
    }
    doc.section("Observability of the pose set");
    Table ot;
    ot.caption = "Observability indices of the calibration poses (identified parameters)";
    ot.header = {"index", "value", "meaning"};
    ot.numeric = {1};
    ot.id = "observability";
    const ObservabilityIndices& o = cal.observability;
    ot.rows = {
        {"O1", format_number(o.o1, 6), "geometric mean of the singular values / √m (Borm & Menq): larger is better"},
        {"O2", format_number(o.o2, 6), "inverse condition number σ_L/σ₁ (Driels & Pathre): nearer 1 is better"},
        {"O3", format_number(o.o3, 6), "smallest singular value (Nahvi, Hollerbach & Hayward)"},
        {"O4", format_number(o.o4, 6), "noise amplification σ_L²/σ₁ (Nahvi & Hollerbach)"},
        {"equations", std::to_string(o.equations), "m, the number of measured values"}};
    doc.table(ot);

    Table rt;
    rt.caption = "Error per calibration pose (mm), in input order";
    rt.header = {"pose", "before", "after"};
    rt.numeric = {1, 2};
    rt.id = "pose-table";
    for (std::size_t i = 0; i < n; ++i)
        rt.rows.push_back({name_of(pose_names, i, "pose"), have_before ? format_number(before[i]) : "",
                           format_number(cal.residual_mm[i])});
    doc.table(rt);
    return doc.html();
}

// ---- vision and cell alignment -------------------------------------------------------------------

ResidualSet residual_set(std::string title, const FrameFit& fit, std::vector<std::string> names, double warn_mm) {
    ResidualSet r;
    r.title = std::move(title);
    r.residuals = fit.residuals;
    r.warn_mm = warn_mm;
    for (std::size_t i = 0; i < fit.residuals.size(); ++i)
        r.names.push_back(i < names.size() && !names[i].empty() ? names[i] : "point " + std::to_string(i + 1));
    return r;
}

namespace {

void residual_sections(Document& doc, std::span<const ResidualSet> sets) {
    if (sets.empty()) return;
    doc.section("Residuals of the points");
    std::size_t k = 0;
    for (const ResidualSet& s : sets) {
        if (s.names.size() != s.residuals.size()) {
            detail::fail(ErrorCode::SizeMismatch, "report: residual set '", s.title, "' has ", s.names.size(),
                         " names for ", s.residuals.size(), " residuals: give one name per point");
        }
        std::vector<double> len;
        for (const auto& r : s.residuals) len.push_back(r.norm());
        Plot bars = residual_bars("Residuals: " + s.title, s.names, len, s.warn_mm, "limit " + mm(s.warn_mm, 2));
        bars.id = "residuals-" + std::to_string(++k);
        doc.figure(render_svg(bars), "|measured − fitted| per point (mm).");
        Table t;
        t.caption = s.title + ": residual per point (mm)";
        t.id = "residual-table-" + std::to_string(k);
        t.header = {"point", "dx", "dy", "dz", "|d|"};
        t.numeric = {1, 2, 3, 4};
        for (std::size_t i = 0; i < s.residuals.size(); ++i) {
            t.rows.push_back({s.names[i], format_number(s.residuals[i].x()), format_number(s.residuals[i].y()),
                              format_number(s.residuals[i].z()), format_number(len[i])});
            t.row_class.push_back(len[i] > s.warn_mm ? "warn" : "");
        }
        doc.table(t);
    }
}

}  // namespace

std::string offset_report(const Pose& offset, std::string_view applies_in, std::span<const NamedFrame> frames,
                          std::span<const ResidualSet> residuals, const std::vector<Warning>& warnings,
                          const ReportInfo& info) {
    Document doc = start(info, "Offset");
    doc.section("The offset");
    doc.facts({{"offset (X Y Z mm, W P R deg)", xyzwpr_text(offset.xyzwpr())},
               {"translation", mm(offset.translation().norm())},
               {"rotation", deg(rotation_distance_deg(offset, Pose::identity()))},
               {"applies", std::string(applies_in)}});
    doc.warnings(warning_texts(warnings));
    Plot top = frame_view("Frames, top view (X-Y)", frames, View::Top);
    Plot side = frame_view("Frames, side view (X-Z)", frames, View::Side);
    top.id = "frames-top";
    side.id = "frames-side";
    doc.figures(render_svg(top), "Top view: each frame's x (vermillion), y (green) and z (blue) axes (mm).",
                render_svg(side), "Side view.");
    residual_sections(doc, residuals);
    return doc.html();
}

std::string alignment_report(const Pose& baseB_T_baseA, std::span<const ResidualSet> residuals,
                             const std::vector<Warning>& warnings, const ReportInfo& info) {
    Document doc = start(info, "Cell alignment");
    doc.section("Base of cell A in cell B");
    doc.facts({{"baseB_T_baseA (X Y Z mm, W P R deg)", xyzwpr_text(baseB_T_baseA.xyzwpr())},
               {"translation", mm(baseB_T_baseA.translation().norm())},
               {"rotation", deg(rotation_distance_deg(baseB_T_baseA, Pose::identity()))}});
    doc.warnings(warning_texts(warnings));
    const NamedFrame frames[] = {{"base B", Pose::identity()}, {"base A", baseB_T_baseA}};
    Plot top = frame_view("Robot bases in cell B, top view (X-Y)", frames, View::Top);
    Plot side = frame_view("Robot bases in cell B, side view (X-Z)", frames, View::Side);
    top.id = "frames-top";
    side.id = "frames-side";
    doc.figures(render_svg(top), "Top view of base B: base A's axes where cell A's robot stands relative to cell B's.",
                render_svg(side), "Side view.");
    residual_sections(doc, residuals);
    return doc.html();
}

}  // namespace cellframe::report
