#pragma once
/// \file report/svg.hpp
/// Plots as SVG text, for the HTML reports (report/html.hpp, report/reports.hpp) and for anyone
/// who embeds the same pictures: scatter, lines, bars and histograms on labelled axes with units,
/// and heat maps. Sizes are CSS pixels; text is 13 px or more so that a plot printed at its width
/// on A4 paper stays legible. Colours come from the Okabe–Ito palette (Okabe & Ito, "Color
/// Universal Design", 2008), which readers with any common colour vision deficiency tell apart,
/// and every series also has its own marker shape, so that a grey print keeps them apart. Every
/// text is escaped (escape_xml): names from files can never open a tag. Nothing refers to an
/// external resource (no font, image or script).

#include <Eigen/Core>

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace cellframe::report {

/// The Okabe–Ito palette, in its published order: black, orange, sky blue, bluish green, yellow,
/// blue, vermillion, reddish purple. Series take colours 1, 2, 3, 5, 6, 7, 0 in turn (yellow, hard
/// to see on white, last): series_colour(i).
inline constexpr std::array<std::string_view, 8> okabe_ito = {"#000000", "#E69F00", "#56B4E9", "#009E73",
                                                              "#F0E442", "#0072B2", "#D55E00", "#CC79A7"};

/// The colour of the i-th series (cycling through the palette, yellow last).
[[nodiscard]] std::string_view series_colour(std::size_t i) noexcept;

/// `text` with & < > " ' replaced by their character references, C0 control characters other
/// than tab and line feed, DEL, C1 controls and the bidirectional controls (U+202A..U+202E,
/// U+2066..U+2069: they reorder the text shown around them) replaced by U+FFFD (one per byte), and
/// bytes that are not valid UTF-8 replaced by U+FFFD (each), so that any text read from a file may go into an HTML or
/// SVG document as text or as an attribute value. Never throws (but std::bad_alloc).
[[nodiscard]] std::string escape_xml(std::string_view text);

/// An axis: its label and unit, shown as "label (unit)", and optionally fixed limits (otherwise
/// the data's range, widened to round tick values).
struct Axis {
    std::string label;
    std::string unit;  ///< "mm", "deg", "" for a count
    std::optional<double> min;
    std::optional<double> max;
};

/// The marker drawn at each point of a series.
enum class Marker { Circle, Square, Triangle, Diamond, Cross, None };

/// How a series is drawn.
enum class SeriesStyle {
    Points,       ///< markers only
    Lines,        ///< a polyline through the points in order
    LinesPoints,  ///< both
};

/// A named set of points (data units) drawn in one colour and marker.
struct Series {
    std::string name;  ///< shown in the legend; empty: not in the legend
    std::vector<Eigen::Vector2d> points;
    SeriesStyle style = SeriesStyle::Points;
    Marker marker = Marker::Circle;
    std::size_t colour = 0;  ///< index into okabe_ito
    /// Optional text per point, shown as the SVG tooltip (<title>) of its marker (escaped).
    std::vector<std::string> labels;
};

/// An arrow from `from` to `to` (data units) with a label at its head, e.g. a frame axis.
struct Arrow {
    Eigen::Vector2d from = Eigen::Vector2d::Zero();
    Eigen::Vector2d to = Eigen::Vector2d::Zero();
    std::string label;
    std::size_t colour = 0;
};

/// A horizontal (or vertical) line across the plot at `value`, e.g. a tolerance.
struct Rule {
    double value = 0.0;
    std::string label;
    bool vertical = false;
    std::size_t colour = 6;  ///< vermillion
    bool dashed = true;
};

/// Rectangles from the axis (y = 0) to `height`, between `left` and `right` (data units): the
/// bars of a bar chart or a histogram.
struct BarSeries {
    std::string name;
    std::vector<double> left, right, height;
    std::size_t colour = 0;
    double opacity = 1.0;             ///< < 1 for overlapping histograms
    std::vector<std::string> labels;  ///< tooltip per bar (optional)
};

/// A plot: axes, series, bars, arrows, rules. Bar charts name their categories (one per integer
/// x = 0, 1, ..., drawn under the axis when there are at most 40 of them).
struct Plot {
    std::string title;
    Axis x, y;
    std::vector<Series> series;
    std::vector<BarSeries> bars;
    std::vector<Arrow> arrows;
    std::vector<Rule> rules;
    std::vector<std::string> categories;  ///< category names of a bar chart (x = index)
    /// Same scale on both axes (mm per pixel), for views of points in space.
    bool equal_scale = false;
    double width = 600;   ///< px, whole picture (two fit side by side on a 1280 px page)
    double height = 400;  ///< px, whole picture
    std::string note;     ///< a line under the plot, e.g. "every 10th point drawn"
    std::string id;       ///< the svg element's id (escaped); empty: none
};

/// Where the plot area lies in the picture and what it shows: the mapping of data to pixels.
struct PlotFrame {
    double left = 0, top = 0, width = 0, height = 0;    ///< the plot area, px
    double x_min = 0, x_max = 1, y_min = 0, y_max = 1;  ///< the data range shown
    std::vector<double> x_ticks, y_ticks;
    /// The pixel (SVG user units, y down) of a data point.
    [[nodiscard]] Eigen::Vector2d pixel(const Eigen::Vector2d& data) const noexcept;
};

/// The frame render_svg(plot) uses: margins for the labels, then the ranges of every point, bar,
/// arrow and rule (or the axes' fixed limits) widened to round tick values (1, 2, 5 × 10^k), and
/// for equal_scale widened so that one mm is as many pixels on both axes. An empty plot shows
/// 0..1. Throws Error(NonFinite) for a non-finite value, Error(InvalidArgument) for a width or
/// height below 120 px or an axis with min ≥ max.
[[nodiscard]] PlotFrame plot_frame(const Plot& plot);

/// The plot as an <svg> element for inclusion in HTML (no XML declaration and no namespace attribute: HTML gives it),
/// with class "plot", each series in a <g class="series"> holding <circle>/<rect>/<path> markers whose centres are
/// PlotFrame::pixel of the data, with 2 decimals. Throws as plot_frame.
[[nodiscard]] std::string render_svg(const Plot& plot);

/// A bar chart of `series` (each a value per category, same length as `categories`), grouped
/// side by side per category. Throws Error(SizeMismatch) when a series' length differs from the
/// number of categories.
struct BarGroup {
    std::string name;
    std::vector<double> values;
    std::size_t colour = 0;
};
[[nodiscard]] Plot bar_chart(std::string title, std::vector<std::string> categories, std::vector<BarGroup> series,
                             Axis value_axis);

/// A histogram of each series over common bins (`bins` bins from the smallest to the largest
/// value of all series, or from 0 when all are ≥ 0), drawn overlapping with opacity 0.55. The y
/// axis counts values. Throws Error(InvalidArgument) for bins == 0 and Error(NonFinite) for a
/// non-finite value.
[[nodiscard]] Plot histogram(std::string title, std::vector<BarGroup> series, Axis value_axis, std::size_t bins = 20);

/// A square matrix as coloured cells, e.g. a correlation matrix: `values` row-major, size
/// labels.size()², coloured from blue (min) through white to vermillion (max) — a diverging
/// scale that stays readable with colour vision deficiencies — with the value written in each
/// cell when there are at most 14 rows. Throws Error(SizeMismatch) when values.size() is not
/// labels.size()², Error(InvalidArgument) for min ≥ max.
struct HeatMap {
    std::string title;
    std::vector<std::string> labels;
    std::vector<double> values;
    double min = -1.0;
    double max = 1.0;
    std::string id;
};
[[nodiscard]] std::string render_svg(const HeatMap& map);

/// The colour ("#rrggbb") of `value` on the heat map's scale (clamped to [min, max]).
[[nodiscard]] std::string heat_colour(double value, double min, double max);

}  // namespace cellframe::report
