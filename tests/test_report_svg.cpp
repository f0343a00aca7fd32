// Plots and documents of report/svg.hpp and report/html.hpp: a value lands on its pixel, every
// text is escaped, nothing refers to anything outside the file.

#include <cellframe/core/error.hpp>
#include <cellframe/report/html.hpp>
#include <cellframe/report/svg.hpp>

#include <gtest/gtest.h>

#include <random>
#include <regex>
#include <string>

#include "cellframe_test.hpp"

namespace cellframe {
namespace {

using report::Plot;

/// The attribute `name` of the first element of `svg` whose tooltip is `title`.
double attribute_of(const std::string& svg, const std::string& tag, const std::string& title, const std::string& name) {
    const std::string tip = "<title>" + title + "</title>";
    const std::size_t t = svg.find(tip);
    EXPECT_NE(t, std::string::npos) << title;
    const std::size_t start = svg.rfind("<" + tag, t);
    const std::string element = svg.substr(start, t - start);
    const std::regex re(" " + name + "=\"([-0-9.]+)\"");
    std::smatch m;
    EXPECT_TRUE(std::regex_search(element, m, re)) << element;
    return std::stod(m[1].str());
}

/// Every way a page can fetch something or run code.
::testing::AssertionResult self_contained(const std::string& text) {
    static const char* forbidden[] = {"<script", "http:",   "https:",  "url(",   "@import", "src=",        "href=",
                                      "<link",   "<iframe", "<object", "<embed", "<img",    "javascript:", "xlink:"};
    for (const char* f : forbidden) {
        if (text.find(f) != std::string::npos) return ::testing::AssertionFailure() << "found \"" << f << "\"";
    }
    return ::testing::AssertionSuccess();
}

TEST(ReportSvg, PointLandsOnItsPixel) {
    // fixed limits: 0..100 across the plot area, -50..50 up
    Plot p;
    p.title = "t";
    p.x = {"X", "mm", 0.0, 100.0};
    p.y = {"Y", "mm", -50.0, 50.0};
    p.series.push_back({"a",
                        {{0, -50}, {100, 50}, {25, 0}},
                        report::SeriesStyle::Points,
                        report::Marker::Circle,
                        1,
                        {"p0", "p1", "p2"}});
    const report::PlotFrame f = report::plot_frame(p);
    const std::string svg = report::render_svg(p);
    // the corners of the data range are the corners of the plot area
    EXPECT_NEAR(attribute_of(svg, "circle", "p0", "cx"), f.left, 0.005);
    EXPECT_NEAR(attribute_of(svg, "circle", "p0", "cy"), f.top + f.height, 0.005);
    EXPECT_NEAR(attribute_of(svg, "circle", "p1", "cx"), f.left + f.width, 0.005);
    EXPECT_NEAR(attribute_of(svg, "circle", "p1", "cy"), f.top, 0.005);
    EXPECT_NEAR(attribute_of(svg, "circle", "p2", "cx"), f.left + 0.25 * f.width, 0.005);
    EXPECT_NEAR(attribute_of(svg, "circle", "p2", "cy"), f.top + 0.5 * f.height, 0.005);
    EXPECT_EQ(f.x_ticks.front(), 0.0);
    EXPECT_EQ(f.x_ticks.back(), 100.0);
}

TEST(ReportSvg, RandomPointsLandOnTheirPixelsWithAutomaticRanges) {
    std::mt19937_64 rng(16);
    std::uniform_real_distribution<double> u(-2000.0, 2000.0);
    for (int trial = 0; trial < 50; ++trial) {
        for (bool equal : {false, true}) {
            Plot p;
            p.title = "random";
            p.x = {"X", "mm", std::nullopt, std::nullopt};
            p.y = {"Z", "mm", std::nullopt, std::nullopt};
            p.equal_scale = equal;
            report::Series s{"s", {}, report::SeriesStyle::Points, report::Marker::Circle, 2, {}};
            const double scale = std::pow(10.0, trial % 5 - 2);
            for (int i = 0; i < 7; ++i) {
                s.points.emplace_back(u(rng) * scale, u(rng) * scale * 0.3);
                s.labels.push_back("q" + std::to_string(i));
            }
            p.series.push_back(s);
            const report::PlotFrame f = report::plot_frame(p);
            const std::string svg = report::render_svg(p);
            for (int i = 0; i < 7; ++i) {
                const Eigen::Vector2d d = s.points[static_cast<std::size_t>(i)];
                // x linear in the data: (px - left) / width == (x - min) / (max - min)
                const double cx = attribute_of(svg, "circle", "q" + std::to_string(i), "cx");
                const double cy = attribute_of(svg, "circle", "q" + std::to_string(i), "cy");
                EXPECT_NEAR(cx, f.left + (d.x() - f.x_min) / (f.x_max - f.x_min) * f.width, 0.006);
                EXPECT_NEAR(cy, f.top + (f.y_max - d.y()) / (f.y_max - f.y_min) * f.height, 0.006);
                // inside the plot area
                EXPECT_GE(cx, f.left - 0.006);
                EXPECT_LE(cx, f.left + f.width + 0.006);
                EXPECT_GE(cy, f.top - 0.006);
                EXPECT_LE(cy, f.top + f.height + 0.006);
            }
            if (equal) {  // one mm is as many pixels on both axes
                EXPECT_NEAR((f.x_max - f.x_min) / f.width, (f.y_max - f.y_min) / f.height, 1e-9 * (f.x_max - f.x_min));
            }
        }
    }
}

TEST(ReportSvg, BarsStartAtZeroAndReachTheirValue) {
    Plot p = report::bar_chart("bars", {"a", "b", "c"}, {{"v", {1.0, 2.5, 4.0}, 1}}, {"error", "mm", 0.0, 5.0});
    const report::PlotFrame f = report::plot_frame(p);
    const std::string svg = report::render_svg(p);
    const double zero = f.top + f.height;
    for (auto [name, value] : {std::pair{"a", 1.0}, {"b", 2.5}, {"c", 4.0}}) {
        const std::string title = std::string(name) + ": " + format_number(value) + " mm";
        const double y = attribute_of(svg, "rect", title, "y");
        const double h = attribute_of(svg, "rect", title, "height");
        EXPECT_NEAR(y + h, zero, 0.011);
        EXPECT_NEAR(h, value / 5.0 * f.height, 0.011);
    }
    EXPECT_NE(svg.find(">error (mm)<"), std::string::npos);  // axis label with unit
}

TEST(ReportSvg, HistogramCountsEveryValueOnce) {
    std::vector<double> v;
    for (int i = 0; i < 100; ++i) v.push_back(i * 0.01);
    const Plot p = report::histogram("h", {{"a", v, 1}}, {"error", "mm", std::nullopt, std::nullopt}, 10);
    ASSERT_EQ(p.bars.size(), 1u);
    double total = 0;
    for (double h : p.bars[0].height) total += h;
    EXPECT_EQ(total, 100.0);
    EXPECT_EQ(p.bars[0].left.front(), 0.0);
    EXPECT_CELLFRAME_ERROR((void)report::histogram("h", {{"a", v, 1}}, {}, 0), ErrorCode::InvalidArgument, {"0 bins"});
}

TEST(ReportSvg, RefusesNonFiniteAndBadSizes) {
    Plot p;
    p.title = "bad";
    p.series.push_back({"s", {{0, std::nan("")}}, report::SeriesStyle::Points, report::Marker::Circle, 1, {}});
    EXPECT_CELLFRAME_ERROR((void)report::render_svg(p), ErrorCode::NonFinite, {"plot 'bad'", "NaN", "must be finite"});
    p.series.clear();
    p.width = 50;
    EXPECT_CELLFRAME_ERROR((void)report::render_svg(p), ErrorCode::InvalidArgument, {"50 x 400 px", "at least 120"});
    p.width = 640;
    p.x = {"X", "mm", 5.0, 5.0};
    EXPECT_CELLFRAME_ERROR((void)report::render_svg(p), ErrorCode::InvalidArgument,
                           {"from 5.000 to 5.000", "below the maximum"});
    EXPECT_CELLFRAME_ERROR((void)report::bar_chart("b", {"a"}, {{"v", {1.0, 2.0}, 1}}, {}), ErrorCode::SizeMismatch,
                           {"2 values for 1 categories"});
    report::HeatMap hm{"h", {"a", "b"}, {1, 0, 0}, -1, 1, ""};
    EXPECT_CELLFRAME_ERROR((void)report::render_svg(hm), ErrorCode::SizeMismatch, {"3 values for 2 labels"});
}

TEST(ReportSvg, HeatColoursAreTheScaleEnds) {
    EXPECT_EQ(report::heat_colour(-1, -1, 1), "#0072B2");
    EXPECT_EQ(report::heat_colour(0, -1, 1), "#FFFFFF");
    EXPECT_EQ(report::heat_colour(1, -1, 1), "#D55E00");
    EXPECT_EQ(report::heat_colour(7, -1, 1), "#D55E00");  // clamped
    const std::string svg =
        report::render_svg(report::HeatMap{"c", {"J1 a", "J2 <b>"}, {1, -0.5, -0.5, 1}, -1, 1, "hm"});
    EXPECT_NE(svg.find("J2 &lt;b&gt;"), std::string::npos);
    EXPECT_EQ(svg.find("<b>"), std::string::npos);
}

TEST(ReportEscape, EveryMarkupCharacterAndBadByte) {
    EXPECT_EQ(report::escape_xml("a<b>&\"c'"), "a&lt;b&gt;&amp;&quot;c&#39;");
    EXPECT_EQ(report::escape_xml("tab\tnl\n"), "tab\tnl\n");
    EXPECT_EQ(report::escape_xml(std::string("x\x01y\x7f", 4)), "x\xEF\xBF\xBDy\xEF\xBF\xBD");
    EXPECT_EQ(report::escape_xml("Gr\xC3\xBC\xC3\x9F"), "Gr\xC3\xBC\xC3\x9F");              // valid UTF-8 kept
    EXPECT_EQ(report::escape_xml("\xFC"), "\xEF\xBF\xBD");                                  // Latin-1 ü: not UTF-8
    EXPECT_EQ(report::escape_xml("\xC0\xAF"), "\xEF\xBF\xBD\xEF\xBF\xBD");                  // overlong '/'
    EXPECT_EQ(report::escape_xml("\xED\xA0\x80"), "\xEF\xBF\xBD\xEF\xBF\xBD\xEF\xBF\xBD");  // surrogate
    EXPECT_EQ(report::escape_xml("\xC2\x85"), "\xEF\xBF\xBD\xEF\xBF\xBD");                  // C1 control NEL
    EXPECT_EQ(report::escape_xml("\xE2\x82"), "\xEF\xBF\xBD\xEF\xBF\xBD");                  // truncated
    const std::string three = "\xEF\xBF\xBD\xEF\xBF\xBD\xEF\xBF\xBD";
    EXPECT_EQ(report::escape_xml("A\xE2\x80\xAE"
                                 "B"),
              "A" + three + "B");                                   // U+202E right-to-left override
    EXPECT_EQ(report::escape_xml("\xE2\x81\xA6"), three);           // U+2066 left-to-right isolate
    EXPECT_EQ(report::escape_xml("\xE2\x80\x94"), "\xE2\x80\x94");  // U+2014 em dash kept
    // random bytes: the result never holds a raw markup character or a control
    std::mt19937_64 rng(7);
    for (int i = 0; i < 2000; ++i) {
        std::string s;
        for (int k = 0; k < 16; ++k) s += static_cast<char>(rng() & 0xFF);
        const std::string e = report::escape_xml(s);
        for (char c : e) {
            EXPECT_NE(c, '<');
            EXPECT_NE(c, '>');
            EXPECT_NE(c, '"');
            EXPECT_FALSE(static_cast<unsigned char>(c) < 0x20 && c != '\t' && c != '\n');
        }
    }
}

TEST(ReportHtml, DocumentEscapesEveryTextAndIsSelfContained) {
    const std::string evil = "<script>alert('x')</script> <img src=http://example.com/a.png> & url(http://x)";
    report::Document doc(evil);
    doc.section(evil);
    doc.paragraph(evil);
    doc.facts({{evil, evil}});
    doc.warnings({evil});
    report::Table t;
    t.caption = evil;
    t.header = {evil, "n"};
    t.rows = {{evil, "1.000"}};
    t.numeric = {1};
    t.row_class = {"warn\" onclick=\"x"};
    doc.table(t);
    Plot p;
    p.title = evil;
    p.x = {evil, evil, std::nullopt, std::nullopt};
    p.series.push_back({evil, {{1, 2}}, report::SeriesStyle::LinesPoints, report::Marker::Square, 3, {evil}});
    p.arrows.push_back({{0, 0}, {1, 1}, evil, 6});
    p.rules.push_back({1.5, evil, false, 6, true});
    p.note = evil;
    p.categories = {};
    doc.figure(report::render_svg(p), evil);
    const std::string html = doc.html();
    // the URLs are in the text, escaped: no element or attribute could fetch them
    EXPECT_EQ(html.find("<script"), std::string::npos);
    EXPECT_EQ(html.find("<img"), std::string::npos);
    EXPECT_NE(html.find("&lt;img src=http://example.com/a.png&gt;"), std::string::npos);
    EXPECT_NE(html.find("&lt;script&gt;"), std::string::npos);
    EXPECT_EQ(html.find("onclick=\"x"), std::string::npos);
    EXPECT_EQ(html.rfind("<!DOCTYPE html>", 0), 0u);
    EXPECT_NE(html.find("<meta charset=\"utf-8\">"), std::string::npos);
}

TEST(ReportHtml, PageRefersToNothingOutside) {
    report::Document doc("Plain page");
    doc.paragraph("text");
    doc.figure(report::render_svg(report::bar_chart("b", {"a", "b"}, {{"v", {1, 2}, 1}}, {"e", "mm", 0.0, {}})), "c");
    doc.figure(report::render_svg(report::HeatMap{"c", {"a", "b"}, {1, 0, 0, 1}, -1, 1, ""}));
    EXPECT_TRUE(self_contained(doc.html()));
}

TEST(ReportHtml, TableRowLongerThanHeaderIsRefused) {
    report::Table t;
    t.header = {"a"};
    t.rows = {{"1", "2"}};
    EXPECT_CELLFRAME_ERROR((void)report::render_html(t), ErrorCode::SizeMismatch, {"row 1 has 2 cells", "1 columns"});
}

TEST(ReportSvg, PaletteIsOkabeIto) {
    EXPECT_EQ(report::okabe_ito[1], "#E69F00");
    EXPECT_EQ(report::okabe_ito[5], "#0072B2");
    EXPECT_EQ(report::series_colour(0), "#E69F00");
    EXPECT_EQ(report::series_colour(6), "#000000");
}

}  // namespace
}  // namespace cellframe
