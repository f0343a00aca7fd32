#pragma once
// --report FILE.html: the HTML report a command writes next to its other output (docs/cli.md,
// "Reports"; the pages themselves are cellframe::report's, docs/reports.md).

#include <cellframe/report/reports.hpp>

#include <CLI/CLI.hpp>

#include <filesystem>
#include <string>
#include <vector>

namespace cellframe::cli {

/// Adds --report FILE.html to `sub`.
void add_report_option(CLI::App& sub, std::string& path);

/// Checks --report before anything is read (nothing to do when `path` is empty): a directory,
/// device, FIFO, socket, dangling link or a file with several hard links is refused, an existing
/// file unless `force`, and a name that is one of `other_files` (the command's input or output)
/// always. Throws UsageError.
void check_report_path(const std::string& path, bool force, const std::vector<std::filesystem::path>& other_files = {});

/// Writes `html` to `path` atomically (fanuc::write_text, docs/cli.md "Write protocol"),
/// replacing an existing file only when `force`; returns "Report written to PATH.".
std::string write_report(const std::string& path, const std::string& html, bool force);

/// The facts at the top of a report: the command and its input.
[[nodiscard]] report::ReportInfo report_info(const std::string& command, const std::string& input);

}  // namespace cellframe::cli
