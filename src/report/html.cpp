// A self-contained HTML document (report/html.hpp).

#include <cellframe/core/error.hpp>
#include <cellframe/report/html.hpp>
#include <cellframe/report/svg.hpp>
#include <cellframe/version.hpp>

#include <algorithm>
#include <cctype>
#include <string>
#include <utility>

namespace cellframe::report {

namespace {

/// The style sheet: print-friendly, system fonts only (nothing fetched).
constexpr std::string_view style =
    R"(body{font-family:system-ui,-apple-system,"Segoe UI",Roboto,"DejaVu Sans",Arial,sans-serif;margin:24px auto;max-width:1340px;padding:0 16px;color:#1a1a1a;line-height:1.4}
h1{font-size:1.6em;margin:0 0 .4em}h2{font-size:1.25em;margin:1.6em 0 .5em;border-bottom:1px solid #ccc}
p{margin:.5em 0}dl.facts{display:grid;grid-template-columns:max-content auto;gap:2px 16px;margin:.5em 0}
dl.facts dt{font-weight:600}dl.facts dd{margin:0;font-family:ui-monospace,"DejaVu Sans Mono",monospace;overflow-wrap:anywhere}
.warnings{border-left:5px solid #D55E00;background:#fdf1e9;padding:6px 12px;margin:.8em 0}
.warnings h3{margin:.2em 0;font-size:1em;color:#8a3c00}.warnings li{margin:.2em 0}
figure{margin:.6em 0;display:inline-block;vertical-align:top}figcaption{font-size:.9em;color:#444;max-width:600px}
.row{display:flex;flex-wrap:wrap;gap:16px}.row>figure{max-width:calc(50% - 8px);min-width:320px}svg.plot{max-width:100%;height:auto;border:1px solid #e0e0e0}
.scroll,.long-table{overflow-x:auto;max-width:100%}table.data{border-collapse:collapse;font-size:.9em;margin:.6em 0}
table.data caption{text-align:left;font-weight:600;padding:4px 0}
table.data th,table.data td{border:1px solid #ccc;padding:2px 6px}table.data th{background:#f0f0f0}
table.data td.num{text-align:right;font-variant-numeric:tabular-nums;font-family:ui-monospace,"DejaVu Sans Mono",monospace}
.long-table .chunk{content-visibility:auto;contain-intrinsic-size:auto 10500px}
table.long{table-layout:fixed;margin:0;font-family:ui-monospace,"DejaVu Sans Mono",monospace}table.long td{overflow:hidden;white-space:nowrap;text-overflow:ellipsis}table.data tr.warn td{background:#fbe3d4}table.data tr.muted td{color:#666}
footer{margin-top:2em;font-size:.8em;color:#666}
@media print{body{margin:0;max-width:none}h2{break-after:avoid}figure,tr{break-inside:avoid}}
)";

std::string anchor(std::string_view heading) {
    std::string id;
    for (char c : heading) {
        const auto u = static_cast<unsigned char>(c);
        if (std::isalnum(u)) {
            id += static_cast<char>(std::tolower(u));
        } else if (!id.empty() && id.back() != '-') {
            id += '-';
        }
    }
    while (!id.empty() && id.back() == '-') id.pop_back();
    return id.empty() ? "section" : id;
}

/// Tables longer than this are written in chunks of chunk_rows rows, each a table of its own that
/// the browser lays out only when it is scrolled into view (CSS content-visibility; containment
/// does not apply to a <tbody>), with fixed column widths: a 100,000-row table then opens in
/// seconds instead of minutes.
constexpr std::size_t big_table_rows = 2000;
constexpr std::size_t chunk_rows = 500;

/// Appends `text` escaped (escape_xml), without a copy for the usual text that needs none.
void append_escaped(std::string& out, std::string_view text) {
    for (const char c : text) {
        const auto u = static_cast<unsigned char>(c);
        if (u < 0x20 || u >= 0x7F || c == '&' || c == '<' || c == '>' || c == '"' || c == '\'') {
            out += escape_xml(text);
            return;
        }
    }
    out += text;
}

}  // namespace

std::string render_html(const Table& t) {
    std::string out;
    std::size_t cells = 0;
    for (const auto& r : t.rows) cells += r.size();
    out.reserve(256 + cells * 24);
    std::vector<bool> numeric(t.header.size(), false);
    for (std::size_t c : t.numeric)
        if (c < numeric.size()) numeric[c] = true;
    // a table with an id aligns its numeric columns by one rule (no class on each of maybe a
    // million cells); the end tags </td> and </tr> are optional in HTML and left out
    const bool by_rule = !t.id.empty() && !t.numeric.empty();
    if (by_rule) {
        out += "<style>";
        bool first = true;
        for (std::size_t c = 0; c < numeric.size(); ++c) {
            if (!numeric[c]) continue;
            out += (first ? "#" : ",#") + escape_xml(t.id) + " td:nth-child(" + std::to_string(c + 1) + ")";
            first = false;
        }
        out +=
            "{text-align:right;font-variant-numeric:tabular-nums;font-family:ui-monospace,\"DejaVu Sans "
            "Mono\",monospace}</style>";
    }
    const bool long_table = t.rows.size() > big_table_rows;
    // a long table: chunks of chunk_rows rows, each its own table in a block the browser lays out
    // only when it scrolls into view (content-visibility), with the same fixed column widths
    // (in ch of the monospace font) so that the chunks line up as one table
    std::string chunk_open;
    if (long_table) {
        std::vector<std::size_t> width(t.header.size(), 4);
        for (const auto& row : t.rows)
            for (std::size_t c = 0; c < row.size() && c < width.size(); ++c)
                width[c] = std::max(width[c], std::min<std::size_t>(row[c].size(), 60));
        std::size_t total = 0;
        std::string cols = "<colgroup>";
        for (std::size_t w : width) {
            cols += "<col style=\"width:" + std::to_string(w + 2) + "ch\">";
            total += w + 2;
        }
        cols += "</colgroup>";
        chunk_open = "<div class=\"chunk\"><table class=\"data long\" style=\"width:" + std::to_string(total) +
                     "ch\">" + cols + "<tbody>";
        out += "<div class=\"long-table\"";
        if (!t.id.empty()) out += " id=\"" + escape_xml(t.id) + "\"";
        out += "><table class=\"data long\" style=\"width:" + std::to_string(total) + "ch\">" + cols;
    } else {
        // in a box of its own that scrolls sideways when the table is wider than the window
        out += "<div class=\"scroll\"><table class=\"data\"";
        if (!t.id.empty()) out += " id=\"" + escape_xml(t.id) + "\"";
        out += ">";
    }
    if (!t.caption.empty()) out += "<caption>" + escape_xml(t.caption) + "</caption>";
    out += "<thead><tr>";
    for (const std::string& h : t.header) out += "<th>" + escape_xml(h) + "</th>";
    out += "</tr></thead>";
    out += long_table ? "</table>" + chunk_open : std::string("<tbody>");
    for (std::size_t i = 0; i < t.rows.size(); ++i) {
        const auto& row = t.rows[i];
        if (row.size() > t.header.size()) {
            detail::fail(ErrorCode::SizeMismatch, "table '", t.caption, "': row ", i + 1, " has ", row.size(),
                         " cells, the header ", t.header.size(), " columns: give at most one cell per column");
        }
        if (i < t.row_class.size() && !t.row_class[i].empty()) {
            out += "<tr class=\"" + escape_xml(t.row_class[i]) + "\">";
        } else {
            out += "<tr>";
        }
        for (std::size_t c = 0; c < row.size(); ++c) {
            out += numeric[c] && !by_rule ? "<td class=\"num\">" : "<td>";
            append_escaped(out, row[c]);
        }
        if ((i & 63u) == 63u) out += '\n';  // short lines for viewers and diffs
        if (long_table && (i + 1) % chunk_rows == 0 && i + 1 < t.rows.size())
            out += "</tbody></table></div>\n" + chunk_open;
    }
    out += long_table ? "</tbody></table></div></div>\n" : "</tbody></table></div>\n";
    return out;
}

Document::Document(std::string title) : title_(std::move(title)) {}

void Document::section(std::string_view heading) {
    body_ += "<h2 id=\"" + anchor(heading) + "\">" + escape_xml(heading) + "</h2>\n";
}

void Document::paragraph(std::string_view text) { body_ += "<p>" + escape_xml(text) + "</p>\n"; }

void Document::warnings(const std::vector<std::string>& warnings, std::string_view heading) {
    if (warnings.empty()) return;
    body_ += "<div class=\"warnings\"><h3>" + escape_xml(heading) + "</h3><ul>";
    for (const std::string& w : warnings) body_ += "<li>" + escape_xml(w) + "</li>";
    body_ += "</ul></div>\n";
}

void Document::facts(const std::vector<std::pair<std::string, std::string>>& items) {
    if (items.empty()) return;
    body_ += "<dl class=\"facts\">";
    for (const auto& [k, v] : items) body_ += "<dt>" + escape_xml(k) + "</dt><dd>" + escape_xml(v) + "</dd>";
    body_ += "</dl>\n";
}

void Document::table(const Table& table) { body_ += render_html(table); }

void Document::figure(std::string svg, std::string_view caption) {
    ++figure_count_;
    body_ += "<figure>" + svg;
    if (!caption.empty()) body_ += "<figcaption>" + escape_xml(caption) + "</figcaption>";
    body_ += "</figure>\n";
}

void Document::figures(std::string svg_a, std::string_view caption_a, std::string svg_b, std::string_view caption_b) {
    body_ += "<div class=\"row\">";
    figure(std::move(svg_a), caption_a);
    figure(std::move(svg_b), caption_b);
    body_ += "</div>\n";
}

std::string Document::html() const {
    std::string out;
    out.reserve(body_.size() + style.size() + 512);
    out += "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n";
    out += "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n";
    out += "<meta name=\"generator\" content=\"cellframe " + std::string(version()) + "\">\n";
    out += "<title>" + escape_xml(title_) + "</title>\n<style>\n";
    out += style;
    out += "</style>\n</head>\n<body>\n<h1>" + escape_xml(title_) + "</h1>\n";
    out += body_;
    out += "<footer>Written by cellframe " + std::string(version()) +
           ". A self-contained file: no script, and nothing is fetched from anywhere.</footer>\n</body>\n</html>\n";
    return out;
}

}  // namespace cellframe::report
