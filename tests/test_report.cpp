// The reports of report/reports.hpp: an edited program (points before and after on their pixels,
// decimation said and the table whole, the points that did not move and why), teaching,
// calibration, offsets and cell alignment; every page self-contained.

#include <cellframe/calibration/calibration.hpp>
#include <cellframe/core/error.hpp>
#include <cellframe/core/format.hpp>
#include <cellframe/fanuc/ls.hpp>
#include <cellframe/fanuc/ls_edit.hpp>
#include <cellframe/report/reports.hpp>
#include <cellframe/teach/fit_frame.hpp>
#include <cellframe/teach/teach.hpp>

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <regex>
#include <string>

#include "cellframe_test.hpp"
#include "sim_teach.hpp"

namespace cellframe {
namespace {

std::size_t count_of(const std::string& text, const std::string& what) {
    std::size_t n = 0;
    for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + what.size())) ++n;
    return n;
}

::testing::AssertionResult self_contained(const std::string& text) {
    static const char* forbidden[] = {"<script", "http:",   "https:",  "url(",   "@import", "src=",        "href=",
                                      "<link",   "<iframe", "<object", "<embed", "<img",    "javascript:", "xlink:"};
    for (const char* f : forbidden) {
        if (text.find(f) != std::string::npos) return ::testing::AssertionFailure() << "found \"" << f << "\"";
    }
    return ::testing::AssertionSuccess();
}

/// The text of the element with id="id" up to its closing tag.
std::string element(const std::string& html, const std::string& id, const std::string& tag) {
    const std::size_t a = html.find("id=\"" + id + "\"");
    EXPECT_NE(a, std::string::npos) << id;
    const std::size_t b = html.find("</" + tag + ">", a);
    return html.substr(a, b - a);
}

/// Pixel centre of the marker whose tooltip is `title` in `svg` (circle cx/cy, else data-cx/cy).
Eigen::Vector2d centre(const std::string& svg, const std::string& title) {
    const std::size_t t = svg.find("<title>" + title + "</title>");
    EXPECT_NE(t, std::string::npos) << title;
    const std::size_t start = svg.rfind('<', svg.rfind(" c", t) == std::string::npos ? t : t - 1);
    const std::string el = svg.substr(svg.rfind("<", svg.rfind("\"", t)), t - svg.rfind("<", svg.rfind("\"", t)));
    (void)start;
    std::smatch mx, my;
    const std::regex rx("(?:cx|data-cx)=\"([-0-9.]+)\""), ry("(?:cy|data-cy)=\"([-0-9.]+)\"");
    EXPECT_TRUE(std::regex_search(el, mx, rx)) << el;
    EXPECT_TRUE(std::regex_search(el, my, ry)) << el;
    return {std::stod(mx[1].str()), std::stod(my[1].str())};
}

/// A program of `n` Cartesian points in UF 1 (a seeded spiral), then a joint point, an untaught
/// point and a point of UF 2; one L motion per point.
std::string make_program(int n, std::uint64_t seed, std::vector<Xyzwpr>& values) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(-800.0, 800.0);
    std::string mn = "/MN\n   1:  UFRAME_NUM=1 ;\n   2:  UTOOL_NUM=1 ;\n";
    std::string pos = "/POS\n";
    int line = 3;
    const auto cart = [](int p, int uf, const Xyzwpr& v, const std::string& comment = {}) {
        return "P[" + std::to_string(p) + (comment.empty() ? "" : ":\"" + comment + "\"") +
               "]{\n   GP1:\n\tUF : " + std::to_string(uf) +
               ", UT : 1,\t\tCONFIG : 'N U T, 0, 0, 0',\n\tX = " + fanuc::format_ls_field(v.x) +
               "  mm,\tY = " + fanuc::format_ls_field(v.y) + "  mm,\tZ = " + fanuc::format_ls_field(v.z) +
               "  mm,\n\tW = " + fanuc::format_ls_field(v.w) + " deg,\tP = " + fanuc::format_ls_field(v.p) +
               " deg,\tR = " + fanuc::format_ls_field(v.r) + " deg\n};\n";
    };
    for (int i = 1; i <= n; ++i) {
        const Xyzwpr v{std::round(u(rng) * 1000) / 1000,
                       std::round(u(rng) * 1000) / 1000,
                       std::round(u(rng) * 1000) / 1000 + 1000,
                       180,
                       0,
                       0};
        values.push_back(v);
        pos += cart(i, 1, v, i == 1 ? "<b>&evil" : "");
        mn += std::to_string(line++) + ":L P[" + std::to_string(i) + "] 500mm/sec FINE    ;\n";
    }
    pos += "P[" + std::to_string(n + 1) +
           "]{\n   GP1:\n\tUF : 1, UT : 1,\n\tJ1=     0.000 deg,\tJ2=     0.000 deg,\tJ3=     0.000 deg,\n\tJ4=     "
           "0.000 deg,\tJ5=   -90.000 deg,\tJ6=     0.000 deg\n};\n";
    pos += "P[" + std::to_string(n + 2) +
           "]{\n   GP1:\n\tUF : F, UT : F,\t\tCONFIG : 'N U T, 0, 0, 0',\n\tX = ********  mm,\tY = ********  "
           "mm,\tZ = ********  mm,\n\tW = ******** deg,\tP = ******** deg,\tR = ******** deg\n};\n";
    pos += cart(n + 3, 2, {10, 20, 30, 180, 0, 0});
    for (int k = n + 1; k <= n + 3; ++k)
        mn += std::to_string(line++) + ":J P[" + std::to_string(k) + "] 100% FINE    ;\n";
    return "/PROG  BIGREP\n/ATTR\nDEFAULT_GROUP\t= 1,*,*,*,*;\n" + mn + pos + "/END\n";
}

TEST(ReportProgramEdit, PointsLandOnTheirPixelsAndEveryChangeIsListed) {
    std::vector<Xyzwpr> before;
    fanuc::Program prog = fanuc::parse_ls(make_program(30, 11, before), "BIGREP.LS");
    const Pose offset = Pose::from_xyzwpr({12.5, -40, 3, 0, 0, 15});
    fanuc::PointSelection sel;
    sel.uframe = 1;
    const fanuc::EditReport rep = fanuc::shift(prog, offset, sel);
    report::ProgramEditOptions opt;
    opt.edit = "frame offset P' = O * P in UF 1";
    opt.offset = offset;
    const std::string html = report::program_edit_report(prog, rep, {"", {{"input", "BIGREP.LS"}}}, opt);
    EXPECT_TRUE(self_contained(html));
    // one table row per entry, plus the header row
    const std::string table = element(html, "changes", "table");
    EXPECT_EQ(count_of(table, "<tr"), rep.entries.size() + 1);
    // the comment with markup is escaped, never markup
    EXPECT_EQ(html.find("<b>&"), std::string::npos);
    // the top view: the pixel of each point is an affine map of its X, Y with one scale (mm per px)
    const std::string top = element(html, "edit-top", "svg");
    const Eigen::Vector2d a0 = centre(top, "P[1] after");
    const Eigen::Vector3d p0 = offset * Eigen::Vector3d(before[0].x, before[0].y, before[0].z);
    const Eigen::Vector2d a1 = centre(top, "P[2] after");
    const Eigen::Vector3d p1 = offset * Eigen::Vector3d(before[1].x, before[1].y, before[1].z);
    const double scale = (a1.x() - a0.x()) / (p1.x() - p0.x());
    EXPECT_GT(scale, 0);
    for (int i = 0; i < 30; ++i) {
        const Eigen::Vector3d q(before[static_cast<std::size_t>(i)].x, before[static_cast<std::size_t>(i)].y,
                                before[static_cast<std::size_t>(i)].z);
        const Eigen::Vector3d qa = offset * q;
        const Eigen::Vector2d b = centre(top, "P[" + std::to_string(i + 1) + "] before");
        const Eigen::Vector2d c = centre(top, "P[" + std::to_string(i + 1) + "] after");
        // before: as read; after: the shifted point (X right, Y up), both on the same map
        EXPECT_NEAR(b.x() - a0.x(), scale * (q.x() - p0.x()), 0.02) << i;
        EXPECT_NEAR(b.y() - a0.y(), -scale * (q.y() - p0.y()), 0.02) << i;
        EXPECT_NEAR(c.x() - a0.x(), scale * (qa.x() - p0.x()), 0.02) << i;
        EXPECT_NEAR(c.y() - a0.y(), -scale * (qa.y() - p0.y()), 0.02) << i;
    }
    // the side view: Z up
    const std::string side = element(html, "edit-side", "svg");
    const Eigen::Vector2d s0 = centre(side, "P[1] after"), s1 = centre(side, "P[2] after");
    const double sscale = (s1.x() - s0.x()) / (p1.x() - p0.x());
    EXPECT_NEAR(s1.y() - s0.y(), -sscale * (p1.z() - p0.z()), 0.02);
    // the summary counts positions and position groups, each by its name
    EXPECT_NE(html.find("The program has 33 positions; the edit considered 33 position groups (one per point and "
                        "motion group GPk): 30 moved"),
              std::string::npos);
    // the points that did not move, and why
    const std::string why = element(html, "not-moved", "table");
    EXPECT_NE(why.find("Joint"), std::string::npos);
    EXPECT_NE(why.find("NotSelected"), std::string::npos);
    EXPECT_NE(html.find("1 point of another user frame is in other coordinates"), std::string::npos);
    // the motion path in order: one polyline through the 30 points
    EXPECT_NE(top.find("data-name=\"path (after)\" data-count=\"30\""), std::string::npos);
    // the UF's axes
    EXPECT_NE(top.find(">UF 1 (origin)<"), std::string::npos);
    EXPECT_NE(top.find(">y<"), std::string::npos);
    EXPECT_EQ(html.find("point drawn"), std::string::npos);  // nothing decimated
}

TEST(ReportProgramEdit, UntaughtPointsAreSaidSo) {
    fanuc::Program prog = fanuc::read_ls(std::filesystem::path(CELLFRAME_TEST_DATA_DIR) / "ls" / "untaught.ls");
    const fanuc::EditReport rep = fanuc::shift(prog, Pose::from_xyzwpr({1, 0, 0, 0, 0, 0}));
    const std::string html = report::program_edit_report(prog, rep, {});
    const std::string why = element(html, "not-moved", "table");
    EXPECT_NE(why.find("Untaught"), std::string::npos);
    EXPECT_NE(why.find("untaught (******** values or UF/UT F)"), std::string::npos);
}

TEST(ReportProgramEdit, LargeProgramsAreDecimatedInTheDrawingOnlyAndSaySo) {
    std::vector<Xyzwpr> before;
    fanuc::Program prog = fanuc::parse_ls(make_program(2500, 3, before), "BIGREP.LS");
    fanuc::PointSelection sel;
    sel.uframe = 1;
    const fanuc::EditReport rep = fanuc::shift(prog, Pose::from_xyzwpr({1, 2, 3, 0, 0, 0}), sel);
    report::ProgramEditOptions opt;
    opt.max_drawn_points = 500;
    const std::string html = report::program_edit_report(prog, rep, {}, opt);
    EXPECT_NE(html.find("every 5th point drawn (2500 in the largest series); the table lists all"), std::string::npos);
    const std::string top = element(html, "edit-top", "svg");
    EXPECT_NE(top.find("data-name=\"after\" data-count=\"500\""), std::string::npos);
    // a long table comes in chunks (each its own table, laid out when scrolled to): every row is there
    const std::string changes = element(html, "changes", "div></div");
    EXPECT_EQ(count_of(changes, "<tr"), rep.entries.size() + 1);
    EXPECT_EQ(count_of(changes, "<div class=\"chunk\">"), (rep.entries.size() + 499) / 500);
    EXPECT_NE(changes.find("<td>2500<td>1<td>Changed"), std::string::npos);
    opt.max_drawn_points = 0;
    EXPECT_CELLFRAME_ERROR((void)report::program_edit_report(prog, rep, {}, opt), ErrorCode::InvalidArgument,
                           {"max_drawn_points is 0"});
}

TEST(ReportTeach, ToolReportShowsEveryTouchAgainstTheLimit) {
    std::mt19937_64 rng(5);
    const Pose tool = Pose::from_xyzwpr({10, -5, 180, 0, 0, 0});
    const Eigen::Vector3d ref(800, 100, 300);
    std::vector<Pose> touches = testing::touches_for(tool, ref, testing::chapter_orientations(rng, 6));
    touches[3] =
        Pose::from_rotation_translation(touches[3].rotation(), touches[3].translation() + Eigen::Vector3d(0.9, 0, 0));
    TeachTolerances tol;
    const ToolFit fit = teach_tool_points(touches, tol);
    const std::vector<std::string> names = {"a", "b", "c", "d<x>", "e", "f"};
    const std::string html = report::tool_teach_report(touches, fit, tol, {"UTOOL 3", {}}, names);
    EXPECT_TRUE(self_contained(html));
    EXPECT_NE(html.find("<title>UTOOL 3</title>"), std::string::npos);
    const std::string bars = element(html, "residuals", "svg");
    EXPECT_EQ(count_of(bars, "<rect x="), 6u + 1u);  // 6 bars and the plot frame
    EXPECT_NE(bars.find("limit 0.50 mm"), std::string::npos);
    EXPECT_NE(html.find("d&lt;x&gt;"), std::string::npos);
    EXPECT_FALSE(fit.warnings.empty());
    EXPECT_NE(html.find("class=\"warnings\""), std::string::npos);
    EXPECT_EQ(count_of(element(html, "touch-table", "table"), "<tr"), 7u);
    EXPECT_CELLFRAME_ERROR((void)report::tool_teach_report(std::span(touches).first(5), fit, tol, {}),
                           ErrorCode::SizeMismatch, {"5 touch poses", "6 touches"});
}

TEST(ReportTeach, FrameReportsThreePointAndFit) {
    const Eigen::Vector3d o(1000, 0, 200), x(1200, 0, 200), y(1000, 150, 200);
    const UserFrameFit fit = teach_user_frame_three_point(o, x, y);
    const std::vector<Eigen::Vector3d> pts = {o, x, y};
    const std::string html = report::frame_teach_report(pts, fit, {});
    EXPECT_TRUE(self_contained(html));
    EXPECT_NE(html.find("+X point"), std::string::npos);
    EXPECT_NE(element(html, "frame-top", "svg").find(">UF (origin)<"), std::string::npos);

    const std::vector<Eigen::Vector3d> frame = {{0, 0, 0}, {100, 0, 0}, {0, 100, 0}, {100, 100, 0}};
    std::vector<Eigen::Vector3d> measured;
    const Pose T = Pose::from_xyzwpr({500, 200, 100, 0, 0, 30});
    for (const auto& p : frame) measured.push_back(T * p);
    measured[2].z() += 2.5;
    const FitFrameOptions fo;
    const FrameFit ff = fit_frame(frame, measured, fo);
    const std::string h2 = report::frame_fit_report(frame, measured, ff, fo, {});
    EXPECT_TRUE(self_contained(h2));
    std::size_t beyond = 0;
    for (double r : ff.residual_mm) beyond += r > fo.residual_warn_mm ? 1u : 0u;
    EXPECT_GE(beyond, 1u);
    EXPECT_EQ(count_of(element(h2, "point-table", "table"), "class=\"warn\""), beyond);
}

Calibration made_up_calibration(std::size_t poses) {
    Calibration c;
    c.robot_name = "LR Mate 200iD";
    std::mt19937_64 rng(2);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (std::size_t i = 0; i < poses; ++i) {
        c.nominal.stats.error_mm.push_back(1.0 + 2.0 * u(rng));
        c.residual_mm.push_back(0.05 + 0.1 * u(rng));
    }
    c.parameters = {
        {"J2 a", ParameterKind::LinkLength, 2, 0, 0, false, 260, 260.31, 0.02, ParameterStatus::Identified, ""},
        {"J3 beta", ParameterKind::ParallelTwist, 3, 0, 0, true, 0, 0.01, 0.001, ParameterStatus::Identified, ""},
        {"J6 d", ParameterKind::JointDistance, 6, 0, 0, false, 80, 80, 0, ParameterStatus::Unidentifiable,
         "same as the target z"},
        {"J1 theta", ParameterKind::JointOffset, 1, 0, 0, true, 0, 0, 0, ParameterStatus::NotExcited,
         "J1 hardly moves in these poses"}};
    c.estimated = {0, 1};
    c.correlation = {2, {1.0, 0.93, 0.93, 1.0}};
    c.observability = {0.1, 0.01, 0.5, 0.02, {3, 1}, poses * 3};
    c.warnings = {{WarningKind::NotExcited, "J1 theta: not excited"}};
    return c;
}

TEST(ReportCalibration, BarsSortedHistogramsParametersAndHeatMap) {
    const Calibration c = made_up_calibration(24);
    report::ValidationSet v;
    v.after.error_mm = {0.1, 0.2, 0.15};
    v.names = {"v1", "v2", "v3"};
    const std::string html = report::calibration_report(c, {}, {}, v);
    EXPECT_TRUE(self_contained(html));
    const std::string bars = element(html, "pose-errors", "svg");
    // sorted by the error before: the before bars' heights decrease left to right
    std::regex re("<rect x=\"([-0-9.]+)\" y=\"([-0-9.]+)\" width=\"([-0-9.]+)\" height=\"([-0-9.]+)\"><title>pose");
    std::vector<double> heights;
    const std::string before_group = bars.substr(bars.find("data-name=\"before\""));
    const std::string only_before = before_group.substr(0, before_group.find("</g>"));
    for (auto it = std::sregex_iterator(only_before.begin(), only_before.end(), re); it != std::sregex_iterator(); ++it)
        heights.push_back(std::stod((*it)[4].str()));
    ASSERT_EQ(heights.size(), 24u);
    for (std::size_t i = 1; i < heights.size(); ++i) EXPECT_LE(heights[i], heights[i - 1] + 0.011);
    EXPECT_NE(html.find("id=\"error-histogram\""), std::string::npos);
    EXPECT_NE(html.find("id=\"validation-errors\""), std::string::npos);
    const std::string params = element(html, "parameters", "table");
    EXPECT_NE(params.find("Unidentifiable"), std::string::npos);
    EXPECT_NE(params.find("NotExcited"), std::string::npos);
    EXPECT_NE(element(html, "correlation", "svg").find("0.93"), std::string::npos);
    EXPECT_NE(element(html, "observability", "table").find("O4"), std::string::npos);
    EXPECT_CELLFRAME_ERROR((void)report::calibration_report(c, {}, std::vector<std::string>{"a"}),
                           ErrorCode::SizeMismatch, {"1 names for 24 pose"});
}

TEST(ReportOffsetAndAlignment, FramesAndResiduals) {
    const Pose O = Pose::from_xyzwpr({5, -3, 0, 0, 0, 4});
    const report::NamedFrame frames[] = {{"reference part", Pose::from_xyzwpr({100, 50, 0, 0, 0, 0})},
                                         {"found part", O * Pose::from_xyzwpr({100, 50, 0, 0, 0, 0})}};
    const std::string html = report::offset_report(O, "in UF_cal: P' = O * P", frames, {}, {}, {});
    EXPECT_TRUE(self_contained(html));
    EXPECT_NE(element(html, "frames-top", "svg").find(">found part (origin)<"), std::string::npos);

    const std::vector<Eigen::Vector3d> frame = {{0, 0, 0}, {400, 0, 0}, {0, 300, 0}, {0, 0, 200}};
    std::vector<Eigen::Vector3d> measured;
    for (const auto& p : frame) measured.push_back(Pose::from_xyzwpr({1500, -300, 200, 0, 0, 15}) * p);
    measured[1].x() += 0.3;
    const FrameFit ff = fit_frame(frame, measured);
    const report::ResidualSet sets[] = {report::residual_set("fixture in cell A", ff, {"F1", "F2", "F3", "F4"})};
    const std::string h2 = report::alignment_report(Pose::from_xyzwpr({10, 20, 0, 0, 0, 1}), sets, {}, {});
    EXPECT_TRUE(self_contained(h2));
    EXPECT_NE(h2.find(">base A (origin)<"), std::string::npos);
    EXPECT_NE(h2.find("id=\"residuals-1\""), std::string::npos);
    EXPECT_NE(h2.find(">F2<"), std::string::npos);
}

TEST(ReportWrite, WriteTextFollowsTheWriteProtocol) {
    namespace fs = std::filesystem;
    const fs::path dir = fs::temp_directory_path() / ("cellframe_report_write_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    const fs::path out = dir / "r.html";
    fanuc::WriteOptions keep;
    keep.allow_overwrite_existing = false;
    const fanuc::WriteResult w = fanuc::write_text("<p>one</p>", out, keep);
    EXPECT_EQ(w.written, out);
    EXPECT_FALSE(w.replaced);
    EXPECT_CELLFRAME_ERROR((void)fanuc::write_text("<p>two</p>", out, keep), ErrorCode::InvalidArgument,
                           {"exists", "allow_overwrite_existing"});
    EXPECT_TRUE(fanuc::write_text("<p>two</p>", out).replaced);
    std::ifstream f(out);
    EXPECT_EQ(std::string(std::istreambuf_iterator<char>(f), {}), "<p>two</p>");
    EXPECT_CELLFRAME_ERROR((void)fanuc::write_text("x", dir), ErrorCode::IoError, {"it is a directory"});
    std::size_t files = 0;
    for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++files;
    EXPECT_EQ(files, 1u);  // no temporary left behind
    fs::remove_all(dir);
}

}  // namespace
}  // namespace cellframe
