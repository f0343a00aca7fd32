#pragma once
// Shared pieces of the `cellframe` command-line tool: the command groups, messages, option value
// parsing, CSV input, number formatting as a pendant shows it and the output-file policy. (JSON
// output is json.hpp; what the `ls` subcommands share is ls_common.hpp.)
//
// Exit codes (docs/cli.md): 0 done, 1 usage error (UsageError, or a CLI11 parse error), 2 input
// error (cellframe::Error from reading or validating input, and failures writing the output).

#include <CLI/CLI.hpp>

#include <Eigen/Core>

#include <cellframe/core/error.hpp>
#include <cellframe/core/format.hpp>
#include <cellframe/core/pose.hpp>
#include <cellframe/fanuc/ls.hpp>

#include <cstddef>
#include <filesystem>
#include <functional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace cellframe::cli {

/// A mistake on the command line (exit code 1). The message says what was given and what is expected.
class UsageError : public std::runtime_error {
public:
    explicit UsageError(const std::string& message) : std::runtime_error(message) {}
};

/// The action a parsed subcommand runs (set by the subcommand's CLI11 callback, run after parsing
/// so that exceptions leave CLI11 alone).
using Action = std::function<void()>;

/// Registers the `ls` command and its subcommands (ls_common.cpp).
void add_ls_commands(CLI::App& app, Action& action);
/// Registers `convert` (convert.cpp).
void add_convert_command(CLI::App& app, Action& action);
/// Registers `teach` and its subcommands (teach.cpp).
void add_teach_commands(CLI::App& app, Action& action);
/// Registers `robot list|show`, `fk` and `ik` (robot_commands.cpp).
void add_robot_commands(CLI::App& app, Action& action);
/// Registers `help [TOPIC...]` (help.cpp); after every other command, which it lists.
void add_help_command(CLI::App& app, Action& action);
/// Registers `vision offset` (vision.cpp).
void add_vision_commands(CLI::App& app, Action& action);
/// Registers `calibrate` and `calibrate plan` (calibrate.cpp).
void add_calibrate_commands(CLI::App& app, Action& action);
/// Registers `cell align` (cell.cpp).
void add_cell_commands(CLI::App& app, Action& action);
/// Registers `workcell calibrate|export` (workcell.cpp).
void add_workcell_commands(CLI::App& app, Action& action);

// ---- messages -----------------------------------------------------------------------------------

/// The pieces written one after the other with stream formatting (so a double prints with up to
/// 6 significant digits: 2.5 as "2.5"); for numbers with fixed decimals pass format_number(v).
template <typename... Args>
[[nodiscard]] std::string message(const Args&... args) {
    std::ostringstream os;
    (os << ... << args);
    return os.str();
}

/// Throws Error(code, message(args...)): an input error (exit code 2).
template <typename... Args>
[[noreturn]] void fail(ErrorCode code, const Args&... args) {
    throw Error(code, message(args...));
}

// ---- usage errors (main.cpp) --------------------------------------------------------------------

/// "cellframe ls shift": the command the user was in (the deepest subcommand parsed so far).
[[nodiscard]] std::string command_path(const CLI::App& root);

/// The message of a CLI11 parse error, worded like the tool's other usage errors (main prints it
/// after "cellframe: usage error: "). An argument no command took comes first, whatever CLI11
/// threw (a misspelt option also leaves its option's requirement unmet):
///   unknown option '--ofset' (did you mean '--offset'?)
///   unknown command 'shfit' (did you mean 'shift'?)
///   unknown option '--frobnicate': 'cellframe ls shift' has no such option
///   unexpected argument 'b.ls': 'cellframe ls shift' takes one FILE
/// then a missing required option or argument ("missing --new-tool X,Y,Z,W,P,R: the re-taught
/// ..."), an option without its value, a value CLI11 could not convert; anything else CLI11's text.
/// Suggestions are the options (subcommands) of the command the user was in within the
/// edit distance of similar_names.
[[nodiscard]] std::string usage_error_text(const CLI::App& root, const CLI::ParseError& error);

/// After a successful parse: an option-like argument ("-x", "--xyz", not a negative number) left
/// over by a command that accepts extra values (convert takes its numbers so), as the message of
/// usage_error_text; empty when there is none.
[[nodiscard]] std::string unknown_extra_option(const CLI::App& root);

/// The optimal-string-alignment distance between a and b, ASCII case ignored: the fewest
/// insertions, deletions, substitutions and swaps of two neighbouring characters that turn one
/// into the other ("ofset" → "offset" 1, "shfit" → "shift" 1).
[[nodiscard]] std::size_t edit_distance(std::string_view a, std::string_view b);

/// The candidates nearest to `typed` (compared without leading dashes): those at the smallest
/// edit distance when it is at most 2 (at most 1 for a word of up to 3 characters), else the one
/// candidate `typed` begins (at least 3 characters); empty when nothing is that close.
[[nodiscard]] std::vector<std::string> similar_names(std::string_view typed,
                                                     const std::vector<std::string>& candidates);

// ---- option values ------------------------------------------------------------------------------

/// Numbers separated by commas and/or blanks ("1.2,-0.8,0" or "1.2 -0.8 0"), decimal point '.'.
/// Throws UsageError naming `what` for anything that is not a finite number.
[[nodiscard]] std::vector<double> parse_number_list(std::string_view text, std::string_view what);

/// Six numbers X,Y,Z,W,P,R (mm, deg) as a pose (FANUC W P R). Throws UsageError naming `option`.
[[nodiscard]] Pose parse_xyzwpr_option(std::string_view text, std::string_view option);

/// "N=X,Y,Z,W,P,R" as (N, pose). Throws UsageError naming `option`; for N outside lowest..highest
/// the message gives the range and `why` (what holds the frame, e.g. the frame table's size).
[[nodiscard]] std::pair<int, Pose> parse_numbered_pose_option(std::string_view text, std::string_view option,
                                                              int lowest, int highest, std::string_view why = {});

/// A comma-separated list of integers ("1,2") for --group. Throws UsageError.
[[nodiscard]] std::vector<int> parse_int_list(std::string_view text, std::string_view option, int lowest, int highest);

// ---- CSV input ---------------------------------------------------------------------------------

/// What the columns of a CSV file hold, as its header line declares it (names case-insensitive,
/// an optional first column `name` or `label` for the row labels; docs/cli.md, "CSV files"):
enum class CsvKind {
    Point,         ///< `x,y,z` (or `mx,my,mz`): a point in R, mm
    Pose,          ///< `x,y,z,w,p,r`: a pose, mm and deg (FANUC W,P,R)
    PointPair,     ///< `fx,fy,fz,mx,my,mz`: a point in a frame (or fixture), then as measured in R, mm
    JointsPoint,   ///< `j1,...,j6,mx,my,mz`: joints (deg) and a target measured by a 3D device, mm
    JointsLength,  ///< `j1,...,j6,length`: joints (deg) and a cable length (DynaCal), mm
    GridDot,       ///< `u,v,vx,vy`: a grid dot seen at pixel (u, v), at (vx, vy) mm on the sheet (Vis); GridDot
    GridTouch,     ///< `vx,vy,x,y,z`: a grid dot at (vx, vy) mm on the sheet, touched at (x, y, z) mm in R; GridTouch
    JointsTargetPoint,   ///< `j1,...,j6,target,mx,my,mz`: as JointsPoint, with the number (1, 2, ...) of the target
                         ///< measured
    JointsTargetLength,  ///< `j1,...,j6,target,length`: as JointsLength, with the number of the target the cable holds
};

/// "poses x,y,z,w,p,r (mm, deg)": the kind and its header, for messages.
[[nodiscard]] std::string csv_kind_text(CsvKind kind);

/// A layout a command reads: the kind, and whether a file without a header line is read as it
/// (false where a file of that many numbers per row could as well be another kind: 6 numbers are a
/// pose or a point pair, so point pairs must say so in their header).
struct CsvLayout {
    CsvKind kind = CsvKind::Point;
    bool without_header = true;
};

/// The limits of a CSV file (docs/cli.md): a file beyond one is refused, Error(OutOfRange), before
/// more of it is read.
struct CsvLimits {
    std::size_t max_rows = 1'000'000;                     ///< data rows (comments and the header not counted)
    std::size_t max_line_bytes = 4096;                    ///< bytes in one line (a row of 7 numbers takes ~150)
    std::size_t max_file_bytes = std::size_t{256} << 20;  ///< bytes in the whole file (256 MiB)
};

/// One data row of a CSV file: its 1-based line, an optional label (a non-numeric first field),
/// and its numbers.
struct CsvRow {
    std::size_t line = 0;
    std::string label;
    std::vector<double> values;
};

/// A CSV file as read: its kind (from the header, or from the number of columns), the dialect
/// found and the data rows.
struct CsvFile {
    CsvKind kind = CsvKind::Point;
    bool header = false;   ///< the kind came from a header line
    char separator = ',';  ///< ',' (fields separated by commas and/or blanks) or ';'
    char decimal = '.';    ///< '.' or ',' (the decimal comma, only in a ';'-separated file)
    std::vector<CsvRow> rows;
};

/// Reads a CSV file of numbers (docs/cli.md, "CSV files") for `what` (the command or option that
/// reads it, "teach tool", "--points-b", for messages), taking one of `layouts`.
///
/// Dialect, detected per file from its first line that is not blank or a comment: with a ';' in it
/// the fields are separated by ';' and a number may use a decimal comma (`origin;800,5;-250,3`
/// is 800.5, -250.3), otherwise by ',' and/or blanks or tabs with the decimal point '.'. One
/// decimal mark per file. Refused with file:line:column and what to do: a line of the other
/// separator; in a decimal-comma file a '.' in a number (it could be a thousands separator);
/// in a ','-file a ',' between two digits on a line whose fields are separated by blanks or tabs
/// (decimal commas, "800,5 -250,3": no longer read as twice as many numbers).
///
/// Layout: blank lines and lines starting with '#' are skipped. A first line without any number
/// is the header: its column names declare the kind (CsvKind); unknown names, or a kind not in
/// `layouts`, are refused naming what the file holds and what `what` takes. Without a header the
/// number of columns decides, among the layouts with without_header; a count that matches only a
/// layout that needs a header is refused ("6 numbers per row without a header: ..."). A row may
/// start with one non-numeric field, its label ("P1,1000,0,300,..."); every row has the numbers
/// of the kind. Throws Error(IoError) when the file cannot be read, Error(ParseError)
/// "file:line:column: ..." for a malformed or ambiguous file, Error(WrongKind) for a file of a kind
/// `what` does not take, Error(OutOfRange) beyond `limits`.
[[nodiscard]] CsvFile read_csv(const std::filesystem::path& path, const std::vector<CsvLayout>& layouts,
                               std::string_view what, std::string_view columns_help, const CsvLimits& limits = {});

/// A name for row i of a CSV file in messages and reports: its label, else "row i (line n)".
[[nodiscard]] std::string row_name(const CsvRow& row, std::size_t index);

/// The names of all rows (row_name of each).
[[nodiscard]] std::vector<std::string> row_names(const std::vector<CsvRow>& rows);

// ---- formatting --------------------------------------------------------------------------------

/// format_number(v, decimals) right-aligned in `width` characters.
[[nodiscard]] std::string num_w(double v, int width, int decimals = 3);

/// "X   550.000  Y     0.000  Z   300.000  W  180.000  P    0.000  R   90.000" (mm, deg): a pose
/// as a pendant shows it, format_number of each value right-aligned in a column.
[[nodiscard]] std::string xyzwpr_text(const Xyzwpr& v, int decimals = 3);

/// The most characters write_number(first, v, width, decimals) writes.
[[nodiscard]] constexpr std::size_t number_max_chars(int width) {
    return width > static_cast<int>(format_number_max_chars) ? static_cast<std::size_t>(width)
                                                             : format_number_max_chars;
}

/// num_w(v, width, decimals) written to `first`, which has room for number_max_chars(width)
/// characters; returns the end (no string per value, for listings).
char* write_number(char* first, double v, int width, int decimals = 3) noexcept;

/// The most characters write_xyzwpr_text(first, v, decimals) writes.
[[nodiscard]] constexpr std::size_t xyzwpr_text_max_chars(int decimals = 3) {
    return 6 * (4 + number_max_chars(decimals + 6));
}

/// xyzwpr_text(v, decimals) written to `first`, which has room for xyzwpr_text_max_chars(decimals)
/// characters; returns the end.
char* write_xyzwpr_text(char* first, const Xyzwpr& v, int decimals = 3) noexcept;

/// "X  1050.000  Y  -120.000  Z   310.000": a point (mm), each value right-aligned in 9 characters.
[[nodiscard]] std::string point_text(const Eigen::Vector3d& p);

/// Pads or leaves `s` to at least `width` characters (left-aligned).
[[nodiscard]] std::string pad(std::string s, std::size_t width);

// ---- plausibility of number options -------------------------------------------------------------

/// A CLI11 check for an option taking one number in `unit` ("mm", "deg"): refuses a value that is
/// not a finite number, negative unless allow_negative, or whose magnitude exceeds `limit`, the
/// library's plausibility limit named `limit_name` (tol::max_length_mm, tol::max_angle_deg), as a
/// usage error "--min-move: 1e300 mm is beyond the plausibility limit of ±1e+06 mm
/// (tol::max_length_mm): check the value and its unit (mm)". Add it to every option whose double
/// goes into the library unchecked (tolerances).
[[nodiscard]] CLI::Validator plausible_number(double limit, std::string_view unit, std::string_view limit_name,
                                              bool allow_negative = true);

// ---- terminal safety ---------------------------------------------------------------------------

/// Text from a file or the command line made safe for a terminal, for every human-readable output
/// (JSON escapes by itself): bytes that are not valid UTF-8 are read as ISO-8859-1, as json.hpp's
/// utf8() reads them (German controllers write that), and every control character is shown as an
/// escape instead of being sent to the terminal: a C0 byte (0x00-0x1F, tab and line breaks
/// included) or DEL as "\x1B", "\x09", "\x7F", a C1 control (U+0080-U+009F, which some terminals
/// obey as ESC sequences) as "\u009B", a bidirectional control (U+202A-U+202E, U+2066-U+2069,
/// which reorder the text shown around them) as "\u202E". With keep_line_breaks, '\n' stays (a multi-line message).
/// Everything else, a backslash included, is kept as it is: the output is for reading, not parsing.
[[nodiscard]] std::string printable(std::string_view text, bool keep_line_breaks = false);

// ---- output files ------------------------------------------------------------------------------

/// Where an editing command writes: -o OUT, --in-place (the input itself), or --dry-run.
struct OutputOptions {
    std::string out;
    bool in_place = false;
    bool dry_run = false;
    bool force = false;
};

/// Adds -o/--output, --in-place, --dry-run and --force to an editing subcommand.
void add_output_options(CLI::App& sub, OutputOptions& opts);

/// Checks the output choice before anything is read: exactly one of -o, --in-place, --dry-run;
/// -o naming the input file is refused unless --in-place; an existing other file is refused
/// unless --force; a device, FIFO, socket, dangling symbolic link or a file with several hard
/// links is refused (as OUT or, with --in-place, as the input), --force or not; a read-only file
/// needs --force. Returns the path to write (empty for --dry-run). Throws UsageError.
[[nodiscard]] std::filesystem::path resolve_output(const std::filesystem::path& input, const OutputOptions& opts);

/// Writes the program atomically (fanuc::write_ls, docs/cli.md "Write protocol") to `out`,
/// allowing the input only for --in-place and a read-only file only for --force. A file that
/// appeared under a new OUT while writing is refused with a UsageError naming --force.
fanuc::WriteResult write_program(const fanuc::Program& program, const std::filesystem::path& out,
                                 const OutputOptions& opts);

}  // namespace cellframe::cli
