// CSV output (csv_out.hpp).

#include "csv_out.hpp"

#include <array>
#include <charconv>
#include <string>
#include <string_view>

#include "common.hpp"

namespace cellframe::cli {

std::string csv_text(std::string_view s) {
    const std::string p = printable(s);
    const bool quote =
        p.find_first_of(",\"\r\n") != std::string::npos || (!p.empty() && (p.front() == ' ' || p.back() == ' '));
    if (!quote) return p;
    std::string out = "\"";
    for (char c : p) {
        if (c == '"') out += '"';
        out += c;
    }
    return out + "\"";
}

std::string csv_number(double v) {
    std::array<char, 40> buf{};
    const auto r = std::to_chars(buf.data(), buf.data() + buf.size(), v);  // the shortest that reads back
    return std::string(buf.data(), r.ptr);
}

void refuse_csv_with_json(bool csv, bool json) {
    if (csv && json) throw UsageError("give only one of --csv and --json");
}

}  // namespace cellframe::cli
