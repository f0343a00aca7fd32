#pragma once
/// \file report/html.hpp
/// A self-contained HTML document: headings, paragraphs, warnings, tables and inline SVG plots,
/// with its CSS inline. No script, no font, image, style sheet or link fetched from anywhere: the
/// file reads the same offline, on a shop-floor PC, and printed. Every text given is escaped
/// (report::escape_xml), so names and comments read from files are shown, never interpreted.

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace cellframe::report {

/// A table: a caption, column headings and rows of cells (text, escaped when written). Columns
/// listed in `numeric` are right-aligned (numbers line up on their decimal point when they have
/// the same decimals).
struct Table {
    std::string caption;
    std::vector<std::string> header;
    std::vector<std::vector<std::string>> rows;
    std::vector<std::size_t> numeric;  ///< column indices
    /// Per row (optional): a CSS class of the row, "warn" (highlighted: a value beyond its limit)
    /// or "muted" (greyed: e.g. a point that did not move).
    std::vector<std::string> row_class;
    std::string id;  ///< the table element's id (escaped); empty: none
};

/// The table as an HTML <table class="data"> element (with <caption>, <thead>, <tbody>). Throws
/// Error(SizeMismatch) when a row has more cells than the header has columns.
[[nodiscard]] std::string render_html(const Table& table);

/// An HTML document built in order. Each function appends one block.
class Document {
public:
    /// A document titled `title` (the <title> and the first heading).
    explicit Document(std::string title);

    /// A second-level heading (a section) with an id derived from the text, for links.
    void section(std::string_view heading);
    /// A paragraph of text.
    void paragraph(std::string_view text);
    /// A list of warnings in words, highlighted; nothing when `warnings` is empty.
    void warnings(const std::vector<std::string>& warnings, std::string_view heading = "Warnings");
    /// A list of "name: value" facts (a definition list), e.g. the inputs of a command.
    void facts(const std::vector<std::pair<std::string, std::string>>& items);
    /// A table.
    void table(const Table& table);
    /// An SVG picture (from render_svg) inserted as it is, with a caption under it. `svg` must be
    /// what render_svg returned (it is not escaped: it is markup).
    void figure(std::string svg, std::string_view caption = {});
    /// Two pictures side by side (wrapping on a narrow page), each with its caption.
    void figures(std::string svg_a, std::string_view caption_a, std::string svg_b, std::string_view caption_b);

    /// The whole document: "<!DOCTYPE html>", <head> with the charset, the title and the style
    /// sheet, and the blocks in order, ending with a line naming the cellframe version.
    [[nodiscard]] std::string html() const;

private:
    std::string title_;
    std::string body_;
    std::size_t figure_count_ = 0;
};

}  // namespace cellframe::report
