#pragma once
// CSV output of the commands whose result is a table (docs/cli.md, "CSV files"): `ls info --csv`
// (the points), `ik --csv` (the solutions), `vision grid --csv` (the dots with their residuals),
// `teach tool --csv` (the touches' residuals), `calibrate --csv` (the parameters), `calibrate plan
// --csv` (the poses), `cell align --csv` (the points' residuals);
// `workcell export --csv` and `calibrate plan -o` write their own. Comma-separated, a header line of
// lower-case names, '.' decimals, numbers in full precision (the shortest decimal that reads back
// to the same double), the fields that hold text from files quoted when needed and made terminal-safe.

#include <string>
#include <string_view>

namespace cellframe::cli {

/// A text field: printable (terminal-safe) and, when it holds a comma, a quote, a line end or blanks
/// at either end, in double quotes with its quotes doubled (RFC 4180).
[[nodiscard]] std::string csv_text(std::string_view s);

/// A number in full precision: the shortest decimal that reads back to the same double (1.5, 0.1,
/// 12.689541569825018), as std::to_chars writes it.
[[nodiscard]] std::string csv_number(double v);

/// Refuses (UsageError) --csv with --json: one format on stdout.
void refuse_csv_with_json(bool csv, bool json);

}  // namespace cellframe::cli
