// Plots as SVG text (report/svg.hpp): the frame of a plot, its axes and ticks, series, bars,
// arrows, rules, and heat maps.

#include <cellframe/core/error.hpp>
#include <cellframe/core/format.hpp>
#include <cellframe/report/svg.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <utility>

namespace cellframe::report {

namespace {

constexpr double margin_left = 78;      // px: tick labels and the y-axis label
constexpr double margin_right = 24;     // px
constexpr double margin_top = 52;       // px: title and legend
constexpr double margin_bottom = 58;    // px: tick labels and the x-axis label
constexpr double category_margin = 70;  // px more under a bar chart's rotated category names
constexpr std::size_t max_category_labels = 40;
constexpr double min_picture_px = 120;

/// A number in an SVG attribute: 2 decimals (1/100 px).
std::string px(double v) { return format_number(v, 2); }

void check_finite(double v, std::string_view what, std::string_view plot) {
    if (!std::isfinite(v))
        detail::fail(ErrorCode::NonFinite, "plot '", plot, "': ", what, " is ", format_number(v),
                     ": every plotted value must be finite; drop it or fix its source");
}

/// Tick step: 1, 2 or 5 × 10^k so that `span` holds about `target` steps.
double nice_step(double span, double target) {
    const double raw = span / target;
    const double p = std::pow(10.0, std::floor(std::log10(raw)));
    const double f = raw / p;
    const double m = f < 1.5 ? 1.0 : f < 3.5 ? 2.0 : f < 7.5 ? 5.0 : 10.0;
    return m * p;
}

/// Decimals that show a tick step exactly (0 for steps ≥ 1).
int decimals_for(double step) {
    if (step >= 1.0) return 0;
    return std::clamp(static_cast<int>(std::ceil(-std::log10(step) - 1e-9)), 0, 6);
}

struct Range {
    double lo = std::numeric_limits<double>::infinity();
    double hi = -std::numeric_limits<double>::infinity();
    void add(double v) {
        lo = std::min(lo, v);
        hi = std::max(hi, v);
    }
    [[nodiscard]] bool empty() const { return lo > hi; }
};

/// Widens [lo, hi] to tick multiples; returns the ticks.
std::vector<double> ticks_for(double& lo, double& hi, double target, bool fixed) {
    if (hi - lo <= 0) {
        const double pad = std::max(std::abs(lo) * 0.1, 1.0);
        lo -= pad;
        hi += pad;
    }
    const double step = nice_step(hi - lo, target);
    if (!fixed) {
        lo = std::floor(lo / step + 1e-9) * step;
        hi = std::ceil(hi / step - 1e-9) * step;
    }
    std::vector<double> t;
    const double first = std::ceil(lo / step - 1e-9) * step;
    for (int i = 0; i < 1000; ++i) {
        const double v = first + i * step;
        if (v > hi + step * 1e-9) break;
        t.push_back(std::abs(v) < step * 1e-9 ? 0.0 : v);
    }
    return t;
}

std::string axis_title(const Axis& a) { return a.unit.empty() ? a.label : a.label + " (" + a.unit + ")"; }

std::string colour(std::size_t i) { return std::string(okabe_ito[i % okabe_ito.size()]); }

void append_marker(std::string& out, Marker m, const Eigen::Vector2d& p, const std::string& c, std::string_view tip) {
    const std::string x = px(p.x());
    const std::string y = px(p.y());
    std::string close = "/>";
    if (!tip.empty()) close = "><title>" + escape_xml(tip) + "</title></";
    switch (m) {
        case Marker::Circle:
            out += "<circle cx=\"" + x + "\" cy=\"" + y + "\" r=\"3.5\" fill=\"" + c + "\"";
            out += tip.empty() ? "/>" : close + "circle>";
            break;
        case Marker::Square:
            out += "<rect class=\"marker\" x=\"" + px(p.x() - 3.2) + "\" y=\"" + px(p.y() - 3.2) +
                   "\" width=\"6.4\" height=\"6.4\" fill=\"" + c + "\" data-cx=\"" + x + "\" data-cy=\"" + y + "\"";
            out += tip.empty() ? "/>" : close + "rect>";
            break;
        case Marker::Triangle:
        case Marker::Diamond:
        case Marker::Cross: {
            std::string d;
            if (m == Marker::Triangle) {
                d = "M" + px(p.x()) + " " + px(p.y() - 4.5) + "L" + px(p.x() + 4) + " " + px(p.y() + 3) + "L" +
                    px(p.x() - 4) + " " + px(p.y() + 3) + "Z";
            } else if (m == Marker::Diamond) {
                d = "M" + px(p.x()) + " " + px(p.y() - 4.5) + "L" + px(p.x() + 4.5) + " " + y + "L" + px(p.x()) + " " +
                    px(p.y() + 4.5) + "L" + px(p.x() - 4.5) + " " + y + "Z";
            } else {
                d = "M" + px(p.x() - 4) + " " + px(p.y() - 4) + "L" + px(p.x() + 4) + " " + px(p.y() + 4) + "M" +
                    px(p.x() - 4) + " " + px(p.y() + 4) + "L" + px(p.x() + 4) + " " + px(p.y() - 4);
            }
            const bool cross = m == Marker::Cross;
            out += "<path class=\"marker\" d=\"" + d + "\" data-cx=\"" + x + "\" data-cy=\"" + y + "\" " +
                   (cross ? "fill=\"none\" stroke=\"" + c + "\" stroke-width=\"1.8\"" : "fill=\"" + c + "\"");
            out += tip.empty() ? "/>" : close + "path>";
            break;
        }
        case Marker::None: break;
    }
}

void append_text(std::string& out, double x, double y, std::string_view text, std::string_view attrs = {}) {
    out += "<text x=\"" + px(x) + "\" y=\"" + px(y) + "\"";
    if (!attrs.empty()) {
        out += " ";
        out += attrs;
    }
    out += ">" + escape_xml(text) + "</text>";
}

}  // namespace

std::string_view series_colour(std::size_t i) noexcept {
    static constexpr std::array<std::size_t, 7> order = {1, 2, 3, 5, 6, 7, 0};
    return okabe_ito[order[i % order.size()]];
}

std::string escape_xml(std::string_view text) {
    std::string out;
    out.reserve(text.size());
    const auto* s = reinterpret_cast<const unsigned char*>(text.data());
    const std::size_t n = text.size();
    constexpr std::string_view replacement = "\xEF\xBF\xBD";  // U+FFFD
    for (std::size_t i = 0; i < n;) {
        const unsigned char c = s[i];
        if (c < 0x80) {
            switch (c) {
                case '&': out += "&amp;"; break;
                case '<': out += "&lt;"; break;
                case '>': out += "&gt;"; break;
                case '"': out += "&quot;"; break;
                case '\'': out += "&#39;"; break;
                default:
                    if ((c < 0x20 && c != '\t' && c != '\n') || c == 0x7F) {
                        out += replacement;
                    } else {
                        out += static_cast<char>(c);
                    }
            }
            ++i;
            continue;
        }
        // a UTF-8 sequence: its length from the lead byte, then the continuation bytes, no
        // overlong forms, no surrogates, nothing above U+10FFFF
        std::size_t len = 0;
        std::uint32_t cp = 0;
        if (c >= 0xC2 && c <= 0xDF) {
            len = 2;
            cp = c & 0x1Fu;
        } else if (c >= 0xE0 && c <= 0xEF) {
            len = 3;
            cp = c & 0x0Fu;
        } else if (c >= 0xF0 && c <= 0xF4) {
            len = 4;
            cp = c & 0x07u;
        }
        bool ok = len > 0 && i + len <= n;
        for (std::size_t k = 1; ok && k < len; ++k) {
            if ((s[i + k] & 0xC0u) != 0x80u) {
                ok = false;
            } else {
                cp = (cp << 6) | (s[i + k] & 0x3Fu);
            }
        }
        if (ok) {
            const std::uint32_t min_cp = len == 2 ? 0x80u : len == 3 ? 0x800u : 0x10000u;
            ok = cp >= min_cp && cp <= 0x10FFFFu && !(cp >= 0xD800u && cp <= 0xDFFFu);
            // C1 controls are invisible and may act on a terminal: replaced as C0
            ok = ok && !(cp >= 0x80u && cp <= 0x9Fu);
            // bidirectional controls (U+202A..U+202E embeddings and overrides, U+2066..U+2069
            // isolates) reorder the text around them: a name could show as another
            ok = ok && !(cp >= 0x202Au && cp <= 0x202Eu) && !(cp >= 0x2066u && cp <= 0x2069u);
        }
        if (ok) {
            out.append(text.substr(i, len));
            i += len;
        } else {
            out += replacement;
            ++i;
        }
    }
    return out;
}

Eigen::Vector2d PlotFrame::pixel(const Eigen::Vector2d& data) const noexcept {
    return {left + (data.x() - x_min) / (x_max - x_min) * width, top + (y_max - data.y()) / (y_max - y_min) * height};
}

PlotFrame plot_frame(const Plot& plot) {
    if (!(plot.width >= min_picture_px) || !(plot.height >= min_picture_px)) {
        detail::fail(ErrorCode::InvalidArgument, "plot '", plot.title, "': the picture is ",
                     format_number(plot.width, 0), " x ", format_number(plot.height, 0), " px; give at least ",
                     format_number(min_picture_px, 0), " px each way, so that the axes and labels fit");
    }
    for (const Axis* a : {&plot.x, &plot.y}) {
        if (a->min) check_finite(*a->min, "an axis minimum", plot.title);
        if (a->max) check_finite(*a->max, "an axis maximum", plot.title);
        if (a->min && a->max && !(*a->min < *a->max)) {
            detail::fail(ErrorCode::InvalidArgument, "plot '", plot.title, "': axis '", a->label, "' goes from ",
                         format_number(*a->min), " to ", format_number(*a->max),
                         ": give a minimum below the maximum, or no limits to use the data's range");
        }
    }
    Range rx, ry;
    for (const Series& s : plot.series) {
        for (const Eigen::Vector2d& p : s.points) {
            check_finite(p.x(), "an x value of series '" + s.name + "'", plot.title);
            check_finite(p.y(), "a y value of series '" + s.name + "'", plot.title);
            rx.add(p.x());
            ry.add(p.y());
        }
    }
    for (const BarSeries& b : plot.bars) {
        if (b.left.size() != b.right.size() || b.left.size() != b.height.size()) {
            detail::fail(ErrorCode::SizeMismatch, "plot '", plot.title, "': bars '", b.name, "' have ", b.left.size(),
                         " left edges, ", b.right.size(), " right edges and ", b.height.size(),
                         " heights: give one of each per bar");
        }
        for (std::size_t i = 0; i < b.left.size(); ++i) {
            check_finite(b.left[i], "a bar edge of '" + b.name + "'", plot.title);
            check_finite(b.right[i], "a bar edge of '" + b.name + "'", plot.title);
            check_finite(b.height[i], "a bar height of '" + b.name + "'", plot.title);
            rx.add(b.left[i]);
            rx.add(b.right[i]);
            ry.add(b.height[i]);
            ry.add(0.0);
        }
    }
    for (const Arrow& a : plot.arrows) {
        for (const Eigen::Vector2d& p : {a.from, a.to}) {
            check_finite(p.x(), "an arrow end", plot.title);
            check_finite(p.y(), "an arrow end", plot.title);
            rx.add(p.x());
            ry.add(p.y());
        }
    }
    for (const Rule& r : plot.rules) {
        check_finite(r.value, "the value of rule '" + r.label + "'", plot.title);
        (r.vertical ? rx : ry).add(r.value);
    }
    if (!plot.categories.empty()) {
        rx.add(-0.5);
        rx.add(static_cast<double>(plot.categories.size()) - 0.5);
    }
    if (rx.empty()) rx = {0.0, 1.0};
    if (ry.empty()) ry = {0.0, 1.0};

    PlotFrame f;
    const bool category_labels = !plot.categories.empty() && plot.categories.size() <= max_category_labels;
    f.left = margin_left;
    f.top = margin_top;
    f.width = plot.width - margin_left - margin_right;
    f.height = plot.height - margin_top - margin_bottom - (category_labels ? category_margin : 0.0);
    if (f.height < 40) f.height = 40;
    double xlo = plot.x.min.value_or(rx.lo), xhi = plot.x.max.value_or(rx.hi);
    double ylo = plot.y.min.value_or(ry.lo), yhi = plot.y.max.value_or(ry.hi);
    if (plot.equal_scale) {
        // the same mm per pixel on both axes: widen the narrower span about its centre
        if (xhi - xlo <= 0) {
            xlo -= 1;
            xhi += 1;
        }
        if (yhi - ylo <= 0) {
            ylo -= 1;
            yhi += 1;
        }
        const double pad = 0.10;  // a margin around the points, so that markers and labels at the edge show whole
        const double sx = (xhi - xlo) * (1 + 2 * pad) / f.width;
        const double sy = (yhi - ylo) * (1 + 2 * pad) / f.height;
        const double s = std::max(sx, sy);
        const double cx = 0.5 * (xlo + xhi), cy = 0.5 * (ylo + yhi);
        xlo = cx - 0.5 * s * f.width;
        xhi = cx + 0.5 * s * f.width;
        ylo = cy - 0.5 * s * f.height;
        yhi = cy + 0.5 * s * f.height;
        f.x_ticks = ticks_for(xlo, xhi, f.width / 90, true);
        f.y_ticks = ticks_for(ylo, yhi, f.height / 60, true);
    } else if (!plot.categories.empty()) {
        f.y_ticks = ticks_for(ylo, yhi, 6, plot.y.min && plot.y.max);
    } else {
        f.x_ticks = ticks_for(xlo, xhi, std::max(3.0, f.width / 90), plot.x.min && plot.x.max);
        f.y_ticks = ticks_for(ylo, yhi, std::max(3.0, f.height / 60), plot.y.min && plot.y.max);
    }
    f.x_min = xlo;
    f.x_max = xhi;
    f.y_min = ylo;
    f.y_max = yhi;
    return f;
}

std::string render_svg(const Plot& plot) {
    const PlotFrame f = plot_frame(plot);
    std::string out;
    std::size_t points = 0;
    for (const Series& s : plot.series) points += s.points.size();
    out.reserve(2048 + points * 90);
    out += "<svg class=\"plot\" width=\"" + px(plot.width) + "\" height=\"" + px(plot.height) + "\" viewBox=\"0 0 " +
           px(plot.width) + " " + px(plot.height) + "\" role=\"img\"";
    if (!plot.id.empty()) out += " id=\"" + escape_xml(plot.id) + "\"";
    out += " font-family=\"sans-serif\" font-size=\"13\"><title>" + escape_xml(plot.title) + "</title>";
    out += "<rect width=\"100%\" height=\"100%\" fill=\"#ffffff\"/>";
    append_text(out, f.left, 20, plot.title, "font-size=\"15\" font-weight=\"bold\"");

    // legend: one entry per named series, in a row under the title
    double lx = f.left;
    const auto legend = [&](std::string_view name, std::size_t c, Marker m, bool bar) {
        if (name.empty()) return;
        const std::string col = colour(c);
        if (!bar && m == Marker::None) {
            out += "<line x1=\"" + px(lx - 2) + "\" y1=\"36\" x2=\"" + px(lx + 11) + "\" y2=\"36\" stroke=\"" + col +
                   "\" stroke-width=\"2\"/>";
        } else if (bar) {
            out += "<rect x=\"" + px(lx) + "\" y=\"31\" width=\"10\" height=\"10\" fill=\"" + col + "\"/>";
        } else {
            append_marker(out, m, {lx + 5, 36}, col, {});
        }
        append_text(out, lx + 14, 41, name);
        lx += 30 + 7.2 * static_cast<double>(name.size());
    };
    out += "<g class=\"legend\">";
    for (const Series& s : plot.series) legend(s.name, s.colour, s.marker, false);
    for (const BarSeries& b : plot.bars) legend(b.name, b.colour, Marker::Square, true);
    out += "</g>";

    // grid, ticks and axis labels
    const double right = f.left + f.width, bottom = f.top + f.height;
    out += "<g class=\"axes\" stroke=\"#d9d9d9\" stroke-width=\"1\">";
    for (double t : f.x_ticks) {
        const double x = f.pixel({t, f.y_min}).x();
        out += "<line x1=\"" + px(x) + "\" y1=\"" + px(f.top) + "\" x2=\"" + px(x) + "\" y2=\"" + px(bottom) + "\"/>";
    }
    for (double t : f.y_ticks) {
        const double y = f.pixel({f.x_min, t}).y();
        out += "<line x1=\"" + px(f.left) + "\" y1=\"" + px(y) + "\" x2=\"" + px(right) + "\" y2=\"" + px(y) + "\"/>";
    }
    out += "</g><rect x=\"" + px(f.left) + "\" y=\"" + px(f.top) + "\" width=\"" + px(f.width) + "\" height=\"" +
           px(f.height) + "\" fill=\"none\" stroke=\"#333333\"/>";
    out += "<g class=\"ticks\">";
    const int xd = f.x_ticks.size() > 1 ? decimals_for(f.x_ticks[1] - f.x_ticks[0]) : 0;
    const int yd = f.y_ticks.size() > 1 ? decimals_for(f.y_ticks[1] - f.y_ticks[0]) : 0;
    for (double t : f.x_ticks)
        append_text(out, f.pixel({t, f.y_min}).x(), bottom + 17, format_number(t, xd), "text-anchor=\"middle\"");
    for (double t : f.y_ticks)
        append_text(out, f.left - 6, f.pixel({f.x_min, t}).y() + 4.5, format_number(t, yd), "text-anchor=\"end\"");
    const bool category_labels = !plot.categories.empty() && plot.categories.size() <= max_category_labels;
    if (category_labels) {
        for (std::size_t i = 0; i < plot.categories.size(); ++i) {
            const Eigen::Vector2d p = f.pixel({static_cast<double>(i), f.y_min});
            out += "<text x=\"" + px(p.x()) + "\" y=\"" + px(bottom + 12) +
                   "\" text-anchor=\"end\" transform=\"rotate(-50 " + px(p.x()) + " " + px(bottom + 12) + ")\">" +
                   escape_xml(plot.categories[i]) + "</text>";
        }
    }
    out += "</g>";
    const double x_label_y = plot.height - (plot.note.empty() ? 12 : 28);
    append_text(out, f.left + f.width / 2, x_label_y, axis_title(plot.x),
                "class=\"axis-label\" text-anchor=\"middle\"");
    out += "<text class=\"axis-label\" text-anchor=\"middle\" transform=\"translate(18 " + px(f.top + f.height / 2) +
           ") rotate(-90)\">" + escape_xml(axis_title(plot.y)) + "</text>";
    if (!plot.note.empty())
        append_text(out, f.left, plot.height - 8, plot.note, "class=\"note\" font-style=\"italic\"");

    // the data, clipped to the plot area
    out += "<g class=\"data\">";
    for (const BarSeries& b : plot.bars) {
        out += "<g class=\"bars\" data-name=\"" + escape_xml(b.name) + "\" fill=\"" + colour(b.colour) + "\"";
        if (b.opacity < 1.0) out += " fill-opacity=\"" + format_number(b.opacity, 2) + "\"";
        out += ">";
        for (std::size_t i = 0; i < b.left.size(); ++i) {
            const Eigen::Vector2d a = f.pixel({b.left[i], std::max(b.height[i], 0.0)});
            const Eigen::Vector2d c = f.pixel({b.right[i], std::min(b.height[i], 0.0)});
            out += "<rect x=\"" + px(a.x()) + "\" y=\"" + px(a.y()) + "\" width=\"" + px(c.x() - a.x()) +
                   "\" height=\"" + px(c.y() - a.y()) + "\"";
            if (i < b.labels.size() && !b.labels[i].empty()) {
                out += "><title>" + escape_xml(b.labels[i]) + "</title></rect>";
            } else {
                out += "/>";
            }
        }
        out += "</g>";
    }
    for (const Rule& r : plot.rules) {
        const std::string c = colour(r.colour);
        const std::string dash = r.dashed ? " stroke-dasharray=\"6 4\"" : "";
        if (r.vertical) {
            const double x = f.pixel({r.value, 0}).x();
            out += "<line class=\"rule\" x1=\"" + px(x) + "\" y1=\"" + px(f.top) + "\" x2=\"" + px(x) + "\" y2=\"" +
                   px(bottom) + "\" stroke=\"" + c + "\" stroke-width=\"1.5\"" + dash + "/>";
            append_text(out, x + 4, f.top + 14, r.label, "fill=\"" + c + "\"");
        } else {
            const double y = f.pixel({0, r.value}).y();
            out += "<line class=\"rule\" x1=\"" + px(f.left) + "\" y1=\"" + px(y) + "\" x2=\"" + px(right) +
                   "\" y2=\"" + px(y) + "\" stroke=\"" + c + "\" stroke-width=\"1.5\"" + dash + "/>";
            append_text(out, right - 4, y - 5, r.label, "text-anchor=\"end\" fill=\"" + c + "\"");
        }
    }
    for (const Series& s : plot.series) {
        const std::string c = colour(s.colour);
        out += "<g class=\"series\" data-name=\"" + escape_xml(s.name) + "\" data-count=\"" +
               std::to_string(s.points.size()) + "\">";
        if ((s.style == SeriesStyle::Lines || s.style == SeriesStyle::LinesPoints) && s.points.size() > 1) {
            out += "<polyline fill=\"none\" stroke=\"" + c + "\" stroke-width=\"1.4\" points=\"";
            for (std::size_t i = 0; i < s.points.size(); ++i) {
                const Eigen::Vector2d p = f.pixel(s.points[i]);
                if (i) out += ' ';
                out += px(p.x()) + "," + px(p.y());
            }
            out += "\"/>";
        }
        if (s.style != SeriesStyle::Lines) {
            for (std::size_t i = 0; i < s.points.size(); ++i) {
                append_marker(out, s.marker, f.pixel(s.points[i]), c,
                              i < s.labels.size() ? std::string_view(s.labels[i]) : std::string_view());
            }
        }
        out += "</g>";
    }
    for (const Arrow& a : plot.arrows) {
        const Eigen::Vector2d p = f.pixel(a.from), q = f.pixel(a.to);
        const std::string c = colour(a.colour);
        out += "<g class=\"arrow\"><line x1=\"" + px(p.x()) + "\" y1=\"" + px(p.y()) + "\" x2=\"" + px(q.x()) +
               "\" y2=\"" + px(q.y()) + "\" stroke=\"" + c + "\" stroke-width=\"2.2\"/>";
        const Eigen::Vector2d d = q - p;
        const double len = d.norm();
        if (len > 1e-9) {
            const Eigen::Vector2d u = d / len, n(-u.y(), u.x());
            const double head = std::min(10.0, 0.5 * len);
            const Eigen::Vector2d b1 = q - head * u + 0.45 * head * n, b2 = q - head * u - 0.45 * head * n;
            out += "<path d=\"M" + px(q.x()) + " " + px(q.y()) + "L" + px(b1.x()) + " " + px(b1.y()) + "L" +
                   px(b2.x()) + " " + px(b2.y()) + "Z\" fill=\"" + c + "\"/>";
            append_text(out, q.x() + 8 * u.x() - 4, q.y() + 8 * u.y() + 5, a.label,
                        "fill=\"" + c + "\" font-weight=\"bold\"");
        } else {
            // an axis along the line of sight: a ring around the origin (its label beside it)
            out += "<circle cx=\"" + px(q.x()) + "\" cy=\"" + px(q.y()) + "\" r=\"7\" fill=\"none\" stroke=\"" + c +
                   "\" stroke-width=\"1.5\"/>";
            append_text(out, q.x() + 8, q.y() + 14, a.label, "fill=\"" + c + "\" font-weight=\"bold\"");
        }
        out += "</g>";
    }
    out += "</g></svg>";
    return out;
}

Plot bar_chart(std::string title, std::vector<std::string> categories, std::vector<BarGroup> series, Axis value_axis) {
    Plot p;
    p.title = std::move(title);
    p.y = std::move(value_axis);
    const std::size_t n = categories.size();
    const double group = 0.8;
    const double w = series.empty() ? group : group / static_cast<double>(series.size());
    for (std::size_t k = 0; k < series.size(); ++k) {
        const BarGroup& g = series[k];
        if (g.values.size() != n) {
            detail::fail(ErrorCode::SizeMismatch, "bar chart '", p.title, "': series '", g.name, "' has ",
                         g.values.size(), " values for ", n, " categories: give one value per category");
        }
        BarSeries b;
        b.name = g.name;
        b.colour = g.colour;
        for (std::size_t i = 0; i < n; ++i) {
            const double l = static_cast<double>(i) - group / 2 + w * static_cast<double>(k);
            b.left.push_back(l);
            b.right.push_back(l + w);
            b.height.push_back(g.values[i]);
            b.labels.push_back(categories[i] + ": " + format_number(g.values[i], 3) +
                               (p.y.unit.empty() ? "" : " " + p.y.unit));
        }
        p.bars.push_back(std::move(b));
    }
    p.x.label = "";
    p.categories = std::move(categories);
    return p;
}

Plot histogram(std::string title, std::vector<BarGroup> series, Axis value_axis, std::size_t bins) {
    if (bins == 0) {
        detail::fail(ErrorCode::InvalidArgument, "histogram '", title, "': 0 bins: give at least 1");
    }
    Range r;
    for (const BarGroup& g : series) {
        for (double v : g.values) {
            check_finite(v, "a value of '" + g.name + "'", title);
            r.add(v);
        }
    }
    if (r.empty()) r = {0.0, 1.0};
    if (r.lo >= 0) r.lo = 0;
    if (r.hi <= r.lo) r.hi = r.lo + 1;
    const double width = (r.hi - r.lo) / static_cast<double>(bins);
    Plot p;
    p.title = std::move(title);
    p.x = std::move(value_axis);
    p.y = {"count", "", 0.0, std::nullopt};
    for (const BarGroup& g : series) {
        std::vector<double> count(bins, 0.0);
        for (double v : g.values) {
            const auto i = static_cast<std::size_t>(std::clamp((v - r.lo) / width, 0.0, static_cast<double>(bins) - 1));
            count[std::min(i, bins - 1)] += 1;
        }
        BarSeries b;
        b.name = g.name;
        b.colour = g.colour;
        b.opacity = series.size() > 1 ? 0.55 : 1.0;
        for (std::size_t i = 0; i < bins; ++i) {
            const double lo = r.lo + width * static_cast<double>(i);
            b.left.push_back(lo);
            b.right.push_back(lo + width);
            b.height.push_back(count[i]);
            b.labels.push_back(g.name + ": " + format_number(count[i], 0) + " in " + format_number(lo, 3) + " .. " +
                               format_number(lo + width, 3) + (p.x.unit.empty() ? "" : " " + p.x.unit));
        }
        p.bars.push_back(std::move(b));
    }
    double top = 1;
    for (const BarSeries& b : p.bars)
        for (double h : b.height) top = std::max(top, h);
    p.y.max = std::ceil(top * 1.1);
    return p;
}

std::string heat_colour(double value, double min, double max) {
    // blue #0072B2 at min, white at the middle, vermillion #D55E00 at max (Okabe–Ito)
    double t = std::isfinite(value) ? (value - min) / (max - min) : 0.5;
    t = std::clamp(t, 0.0, 1.0);
    const auto mix = [](int a, int b, double s) { return static_cast<int>(std::lround(a + (b - a) * s)); };
    int r, g, b;
    if (t < 0.5) {
        const double s = t / 0.5;
        r = mix(0x00, 0xFF, s);
        g = mix(0x72, 0xFF, s);
        b = mix(0xB2, 0xFF, s);
    } else {
        const double s = (t - 0.5) / 0.5;
        r = mix(0xFF, 0xD5, s);
        g = mix(0xFF, 0x5E, s);
        b = mix(0xFF, 0x00, s);
    }
    static constexpr char hex[] = "0123456789ABCDEF";
    std::string out = "#";
    for (int c : {r, g, b}) {
        out += hex[(c >> 4) & 0xF];
        out += hex[c & 0xF];
    }
    return out;
}

std::string render_svg(const HeatMap& map) {
    const std::size_t n = map.labels.size();
    if (map.values.size() != n * n) {
        detail::fail(ErrorCode::SizeMismatch, "heat map '", map.title, "': ", map.values.size(), " values for ", n,
                     " labels: give labels.size()² values, row-major");
    }
    if (!(map.min < map.max)) {
        detail::fail(ErrorCode::InvalidArgument, "heat map '", map.title, "': the scale goes from ",
                     format_number(map.min), " to ", format_number(map.max), ": give min below max");
    }
    std::size_t longest = 4;
    for (const std::string& l : map.labels) longest = std::max(longest, l.size());
    const double label_px = 8.0 * static_cast<double>(std::min<std::size_t>(longest, 24)) + 10;
    const double cell = n <= 14 ? 38.0 : std::max(10.0, 520.0 / static_cast<double>(n));
    const double left = label_px, top = 40 + label_px;
    const double side = cell * static_cast<double>(n);
    const double width = left + side + 90, height = top + side + 20;
    std::string out;
    out += "<svg class=\"plot heatmap\" width=\"" + px(width) + "\" height=\"" + px(height) + "\" viewBox=\"0 0 " +
           px(width) + " " + px(height) + "\" role=\"img\"";
    if (!map.id.empty()) out += " id=\"" + escape_xml(map.id) + "\"";
    out += " font-family=\"sans-serif\" font-size=\"13\"><title>" + escape_xml(map.title) + "</title>";
    out += "<rect width=\"100%\" height=\"100%\" fill=\"#ffffff\"/>";
    append_text(out, 8, 20, map.title, "font-size=\"15\" font-weight=\"bold\"");
    out += "<g class=\"cells\">";
    for (std::size_t i = 0; i < n; ++i) {
        for (std::size_t j = 0; j < n; ++j) {
            const double v = map.values[i * n + j];
            const double x = left + cell * static_cast<double>(j), y = top + cell * static_cast<double>(i);
            out += "<rect x=\"" + px(x) + "\" y=\"" + px(y) + "\" width=\"" + px(cell) + "\" height=\"" + px(cell) +
                   "\" fill=\"" + heat_colour(v, map.min, map.max) + "\" stroke=\"#ffffff\"><title>" +
                   escape_xml(map.labels[i] + " / " + map.labels[j] + ": " + format_number(v, 3)) + "</title></rect>";
            if (n <= 14) {
                append_text(out, x + cell / 2, y + cell / 2 + 4, format_number(v, 2),
                            "text-anchor=\"middle\" font-size=\"11\"");
            }
        }
    }
    out += "</g><g class=\"labels\">";
    const double font = std::min(13.0, cell * 0.9);
    const std::string fs = "font-size=\"" + format_number(font, 1) + "\"";
    for (std::size_t i = 0; i < n; ++i) {
        const double c = cell * (static_cast<double>(i) + 0.5);
        append_text(out, left - 4, top + c + font / 3, map.labels[i], "text-anchor=\"end\" " + fs);
        out += "<text x=\"" + px(left + c) + "\" y=\"" + px(top - 4) + "\" " + fs + " transform=\"rotate(-60 " +
               px(left + c) + " " + px(top - 4) + ")\">" + escape_xml(map.labels[i]) + "</text>";
    }
    out += "</g><g class=\"scale\">";
    const double sx = left + side + 20;
    for (int k = 0; k < 20; ++k) {
        const double v = map.max - (map.max - map.min) * (k + 0.5) / 20.0;
        out += "<rect x=\"" + px(sx) + "\" y=\"" + px(top + side * k / 20.0) + "\" width=\"16\" height=\"" +
               px(side / 20.0 + 0.5) + "\" fill=\"" + heat_colour(v, map.min, map.max) + "\"/>";
    }
    append_text(out, sx + 20, top + 10, format_number(map.max, 1));
    append_text(out, sx + 20, top + side / 2 + 4, format_number(0.5 * (map.min + map.max), 1));
    append_text(out, sx + 20, top + side, format_number(map.min, 1));
    out += "</g></svg>";
    return out;
}

}  // namespace cellframe::report
