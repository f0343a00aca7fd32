// --report FILE.html (report_output.hpp).

#include "report_output.hpp"

#include <cellframe/core/error.hpp>
#include <cellframe/fanuc/ls.hpp>
#include <cellframe/version.hpp>

#include <system_error>

#include "common.hpp"

namespace cellframe::cli {

void add_report_option(CLI::App& sub, std::string& path) {
    sub.add_option("--report", path,
                   "Also write a self-contained HTML report (plots, tables, warnings; no script, nothing fetched) "
                   "to this file, atomically; an existing file needs --force")
        ->type_name("FILE.html");
}

void check_report_path(const std::string& path, bool force, const std::vector<std::filesystem::path>& other_files) {
    namespace fs = std::filesystem;
    if (path.empty()) return;
    for (const fs::path& other : other_files) {
        if (other.empty()) continue;
        std::error_code e1, e2;
        const fs::path a = fs::weakly_canonical(path, e1), b = fs::weakly_canonical(other, e2);
        if (!e1 && !e2 && a == b) {
            throw UsageError(message("--report ", path,
                                     " is also the command's input or output file: give the report "
                                     "a name of its own, such as REPORT.html"));
        }
    }
    const fanuc::OutputTarget t = fanuc::inspect_output(path);
    if (t.kind == fanuc::OutputTarget::Kind::Directory || t.kind == fanuc::OutputTarget::Kind::Other ||
        t.kind == fanuc::OutputTarget::Kind::DanglingLink) {
        throw UsageError(message("--report ", path, ": it is ", t.kind_name, ": give the name of a regular file"));
    }
    if (t.kind == fanuc::OutputTarget::Kind::Regular && !force) {
        throw UsageError(message("--report ", path, " exists: give --force to replace it, or another name"));
    }
    if (t.kind == fanuc::OutputTarget::Kind::Regular && t.hard_links > 1) {
        throw UsageError(message("--report ", path, " has ", t.hard_links,
                                 " hard links: replacing it would leave the other names with the old file; give "
                                 "another name"));
    }
}

std::string write_report(const std::string& path, const std::string& html, bool force) {
    fanuc::WriteOptions w;
    w.allow_overwrite_existing = force;
    w.allow_replace_read_only = force;
    try {
        const fanuc::WriteResult r = fanuc::write_text(html, path, w);
        return "Report written to " + r.written.string() + ".";
    } catch (const Error& e) {
        if (e.code() != ErrorCode::InvalidArgument) throw;
        const fanuc::OutputTarget t = fanuc::inspect_output(path);
        if (!force && t.kind != fanuc::OutputTarget::Kind::New) {
            throw UsageError(message("--report ", path,
                                     " already exists: another program created it while this one was writing, and it "
                                     "was not replaced; pass --force to replace it, or choose another name"));
        }
        if (t.kind == fanuc::OutputTarget::Kind::Regular && t.read_only) {
            throw UsageError(message("--report ", path, " is read-only: pass --force to replace it"));
        }
        throw;
    }
}

report::ReportInfo report_info(const std::string& command, const std::string& input) {
    report::ReportInfo info;
    info.facts.emplace_back("command", "cellframe " + command);
    if (!input.empty()) info.facts.emplace_back("input", input);
    return info;
}

}  // namespace cellframe::cli
