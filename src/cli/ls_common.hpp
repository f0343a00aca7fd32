#pragma once
// What the `cellframe ls` subcommands share (docs/cli.md): the registration of each subcommand,
// names and text of the program model (ls_common.cpp), and the point selection options and edit
// report of the editing commands shift, tool-shift and transfer (ls_edit_commands.cpp).

#include <CLI/CLI.hpp>

#include <cellframe/fanuc/ls.hpp>
#include <cellframe/fanuc/ls_edit.hpp>

#include <algorithm>
#include <array>
#include <charconv>
#include <concepts>
#include <cstddef>
#include <filesystem>
#include <iterator>
#include <memory>
#include <set>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "common.hpp"
#include "json.hpp"

namespace cellframe::cli {

// ---- the subcommands ----------------------------------------------------------------------------

/// Registers `ls info` (ls_info.cpp).
void add_ls_info_command(CLI::App& ls, Action& action);
/// Registers `ls shift` and `ls tool-shift` (ls_edit_commands.cpp).
void add_ls_edit_commands(CLI::App& ls, Action& action);
/// Registers `ls transfer` (ls_transfer.cpp).
void add_ls_transfer_command(CLI::App& ls, Action& action);
/// Registers `ls to-joint` and `ls to-cartesian` (ls_representation.cpp).
void add_ls_representation_commands(CLI::App& ls, Action& action);
/// Registers `ls compensate` (calibrate.cpp).
void add_ls_compensate_command(CLI::App& ls, Action& action);

// ---- the program model as text (ls_common.cpp) -------------------------------------------------

/// The positions of a program by number, indexed once. A report looks a point up for each of its
/// entries, and Program::find_position scans the whole list: over a 100,000-point program that was
/// the quadratic step of `ls info` and `ls shift` (docs/performance.md). Holds pointers into
/// `program.positions`: valid while that vector is not changed.
class PositionIndex {
public:
    explicit PositionIndex(const fanuc::Program& program);
    /// P[number], the first in file order as find_position gives it, or nullptr.
    [[nodiscard]] const fanuc::Position* find(int number) const noexcept;

private:
    std::vector<std::pair<int, const fanuc::Position*>> by_number_;  ///< sorted by number, stable
    mutable std::size_t hint_ = 0;  ///< where find found the last number (lookups come in file order)
};

/// Keeps `program` until the process exits, never freeing it: the command is done with it, and
/// destroying a large model (a 100,000-point program is ~200 MB in a few million blocks) took a
/// tenth of `ls info`'s time (docs/performance.md). Held through a static pointer, so it stays
/// reachable and a leak checker does not report it. Returns the kept program:
/// `Program& prog = keep_until_exit(fanuc::read_ls(file));`.
[[nodiscard]] fanuc::Program& keep_until_exit(fanuc::Program&& program);

/// `P[2:"approach"]`, or `P[4]` for a point without a comment.
[[nodiscard]] std::string point_name(const fanuc::Program& program, int number);
/// point_name of a position at hand.
[[nodiscard]] std::string point_name(const fanuc::Position& position);
/// point_name with the lookup in `index` (for a name per entry of a report).
[[nodiscard]] std::string point_name(const PositionIndex& index, int number);

/// "Offset,PR[1]", "Tool_Offset", "VOFFSET,VR[1]": a motion option as written.
[[nodiscard]] std::string offset_text(const fanuc::MotionOffset& offset);

/// How many motion instructions of this type ('J', 'L', 'C' or 'A') the program has.
[[nodiscard]] std::size_t count_motions(const fanuc::Program& program, char type);
/// The counts of 'J', 'L', 'C' and 'A' motions in that order, in one pass over the instructions
/// (each pass over a 100,000-instruction program reads ~60 MB).
[[nodiscard]] std::array<std::size_t, 4> count_motion_types(const fanuc::Program& program);

/// "mm" or "deg".
[[nodiscard]] std::string unit_text(fanuc::AxisUnit unit);

/// The value of --points ("1-20,25") as ranges; throws UsageError "--points: ..." for anything else.
[[nodiscard]] std::vector<fanuc::NumberRange> parse_points_option(std::string_view text);

// ---- output (ls_common.cpp) ---------------------------------------------------------------------

/// Text for stdout, collected and written in blocks of 64 KiB. A `std::cout <<` per piece (stdout
/// is kept in step with C stdio: each is an fwrite) cost more than the formatting itself in the
/// listings of a 100,000-point program, and so did a std::string per number: numbers and names
/// are written straight into the block (put). Written when a block fills, at flush() and when
/// destroyed; flush before writing to stderr so that the two keep their order on a terminal.
class StdoutBuffer {
public:
    StdoutBuffer();
    ~StdoutBuffer() { flush(); }
    StdoutBuffer(const StdoutBuffer&) = delete;
    StdoutBuffer& operator=(const StdoutBuffer&) = delete;

    StdoutBuffer& operator<<(std::string_view s) {
        if (s.size() > static_cast<std::size_t>(limit_ - end_)) return append_long(s);
        end_ = std::copy_n(s.data(), s.size(), end_);
        return filled();
    }
    StdoutBuffer& operator<<(const std::string& s) { return *this << std::string_view(s); }
    StdoutBuffer& operator<<(const char* s) { return *this << std::string_view(s); }
    StdoutBuffer& operator<<(char c) {
        return put(1, [c](char* p) {
            *p = c;
            return p + 1;
        });
    }
    /// An integer in decimal, as std::ostream writes it.
    template <std::integral T>
    requires(!std::same_as<T, char> && !std::same_as<T, bool>) StdoutBuffer& operator<<(T v) {
        return put(24, [v](char* p) { return std::to_chars(p, p + 24, v).ptr; });
    }
    StdoutBuffer& operator<<(bool) = delete;    // std::ostream would write 1 / 0
    StdoutBuffer& operator<<(double) = delete;  // format it (number, format_number) first

    /// Text written in place: `write(first)` writes at most `most` characters from `first` and
    /// returns their end (write_xyzwpr_text, format_number_to, std::to_chars...).
    template <typename Write>
    StdoutBuffer& put(std::size_t most, Write&& write) {
        if (most > static_cast<std::size_t>(limit_ - end_)) make_room(most);
        end_ = write(end_);
        return filled();
    }
    /// `n` spaces.
    StdoutBuffer& spaces(std::size_t n);
    /// num_w(v, width, decimals): format_number(v, decimals) right-aligned in `width` characters.
    StdoutBuffer& number(double v, int width, int decimals = 3);
    /// xyzwpr_text(v).
    StdoutBuffer& xyzwpr(const Xyzwpr& v);

    /// Writes what is collected to std::cout.
    void flush();
    /// The characters written so far, flushed or not (for padding text of unknown length).
    [[nodiscard]] std::size_t written() const noexcept {
        return flushed_ + static_cast<std::size_t>(end_ - data_.get());
    }

private:
    static constexpr std::size_t block_size = std::size_t{1} << 16;
    /// Room beyond a block for what put writes before the block is flushed.
    static constexpr std::size_t slack = std::size_t{1} << 12;

    StdoutBuffer& filled() {
        if (end_ >= flush_at_) flush();
        return *this;
    }
    StdoutBuffer& append_long(std::string_view s);
    /// Flushes, and grows the buffer when `n` characters would still not fit.
    void make_room(std::size_t n);

    std::unique_ptr<char[]> data_;
    std::size_t capacity_ = 0;
    char* end_ = nullptr;       ///< the end of what is collected
    char* limit_ = nullptr;     ///< data_ + capacity_
    char* flush_at_ = nullptr;  ///< data_ + block_size: a full block is written
    std::size_t flushed_ = 0;
};

/// printable(text) written to `out` (text of printable ASCII as it is, without a copy).
void append_printable(StdoutBuffer& out, std::string_view text);

/// offset_text(offset) written to `out`.
void append_offset_text(StdoutBuffer& out, const fanuc::MotionOffset& offset);

/// point_name(index.find(number)'s position, number) written to `out`, padded with spaces to at
/// least `width` characters (pad's characters), without a string for a name of plain ASCII.
void append_point_name(StdoutBuffer& out, const fanuc::Position* position, int number, std::size_t width = 0);

// ---- point selection (ls_edit_commands.cpp) -----------------------------------------------------

/// The values of --points, --group, --uframe, --utool, --include-incremental, --include-rx-names
/// and (shift, tool-shift) --all-frames.
struct SelectionOptions {
    std::string groups;
    int uframe = 0;
    int utool = 0;
    CLI::Option* uframe_opt = nullptr;
    CLI::Option* utool_opt = nullptr;
    std::string points;
    bool include_incremental = false;
    bool include_prefixed = false;
    bool all_frames = false;
};

/// Adds the selection options to an editing subcommand; with scope OneUframe (shift) or OneUtool
/// (tool-shift) also --all-frames, whose help says what it allows.
void add_selection_options(CLI::App& sub, SelectionOptions& s, fanuc::FrameScope scope = fanuc::FrameScope::Any);

/// The selection the options give. Throws UsageError for a malformed --group or --points and a
/// negative --uframe / --utool (any other number is accepted: the program decides which exist).
[[nodiscard]] fanuc::PointSelection make_selection(const SelectionOptions& s);

/// fanuc::check_selection worded with the options (exit code 2, an input error: the program does
/// not hold what was asked): Error(NotFound) "--points 200-210 matches no point of PROG: ..." with
/// what the program holds, Error(Ambiguous) "the selected points lie in 3 user frames: UF 0 (12
/// points), UF 1 (40), UF 3 (2); ... give --uframe N, or --all-frames ...". transfer calls it
/// before editing; shift and tool-shift, whose library edit checks by itself, call it to reword
/// the library's refusal (is_selection_error), so that a program is not scanned twice.
void check_selection(const fanuc::Program& program, const SelectionOptions& options,
                     const fanuc::PointSelection& selection, fanuc::FrameScope scope);

/// True for the codes fanuc::check_selection throws (NotFound, Ambiguous).
[[nodiscard]] bool is_selection_error(const Error& e) noexcept;

// ---- edit reports (ls_edit_commands.cpp) --------------------------------------------------------

/// Every edit status, in the order reports list them.
inline constexpr fanuc::EditStatus all_edit_statuses[] = {
    fanuc::EditStatus::Changed,     fanuc::EditStatus::Unchanged,    fanuc::EditStatus::Joint,
    fanuc::EditStatus::Untaught,    fanuc::EditStatus::Incremental,  fanuc::EditStatus::PrefixedNames,
    fanuc::EditStatus::NotSelected, fanuc::EditStatus::Unreachable,  fanuc::EditStatus::JointLimit,
    fanuc::EditStatus::Singular,    fanuc::EditStatus::ConfigChanged};

/// The number of entries of each status, counted in one pass (EditReport::count scans the whole
/// report per status: 11 passes over 16 MB at 100,000 points).
class StatusCounts {
    static_assert(static_cast<std::size_t>(fanuc::EditStatus::ConfigChanged) + 1 == std::size(all_edit_statuses),
                  "every status has a slot: ConfigChanged is the last one");

public:
    explicit StatusCounts(const fanuc::EditReport& r) noexcept {
        for (const auto& e : r.entries) ++n_[static_cast<std::size_t>(e.status)];
    }
    [[nodiscard]] std::size_t operator[](fanuc::EditStatus s) const noexcept { return n_[static_cast<std::size_t>(s)]; }

private:
    std::size_t n_[std::size(all_edit_statuses)] = {};
};

/// Prints the edit report as a pendant-style list: every group of every point, changed ones with
/// their values before and after, then the summary line; `brief` prints the summary only.
void print_report(const fanuc::Program& program, const fanuc::EditReport& r, bool brief);

/// The UF (uframe true) or UT numbers of the groups an edit changed.
[[nodiscard]] std::set<int> edited_frames(const fanuc::Program& program, const fanuc::EditReport& r, bool uframe);

/// "1, 2": the numbers joined by `sep`.
[[nodiscard]] std::string join_ints(const std::set<int>& s, const char* sep = ", ");

/// The note on stderr when an edit selected no taught Cartesian point.
void note_nothing_changed(const fanuc::EditReport& r);

/// The program's motions whose targets an edit of /POS cannot move (whatever the selection): to
/// a position register PR[x], whose value is on the controller, and to a palletizing point
/// PAL_n[...], whose position is in /APPL Palletizing[n] (kept verbatim, never edited).
struct MotionsNotEdited {
    std::size_t to_register = 0;             ///< motions with a PR[x] target
    std::size_t to_palletizing = 0;          ///< motions with a PAL_n[...] target
    std::vector<std::string> registers;      ///< the PR operands as written, each once, in file order
    std::vector<std::string> pallet_points;  ///< the PAL operands as written, each once, in file order
    std::set<int> palletizings;              ///< the n of PAL_n
};

/// The motions of `program` an edit of its points leaves going where they went (one pass over
/// the instructions).
[[nodiscard]] MotionsNotEdited motions_not_edited(const fanuc::Program& program);

/// The "motions_not_edited" of an editing command's JSON: {"to_register": {"motions", "targets"},
/// "to_palletizing": {"motions", "targets", "palletizing"}}.
[[nodiscard]] json to_json(const MotionsNotEdited& m);

/// One note on stderr for the motions to PR and one for those to palletizing points, if any:
/// "cellframe: note: 2 motions go to palletizing points (PAL_1[A_1], PAL_1[BTM]) whose positions
/// are in /APPL Palletizing[1]: they were not shifted; ...". `edited` says what the edit did to
/// the points ("shifted", "transferred"); at most four operands are named.
void note_motions_not_edited(const MotionsNotEdited& m, std::string_view edited);

/// Writes the program (unless --dry-run) and returns the "Written to ..." / "Dry run: ..." line.
[[nodiscard]] std::string finish_output(const fanuc::Program& program, const std::filesystem::path& out,
                                        const OutputOptions& o);

/// The "output" of an editing command's JSON: the path written, or null for --dry-run.
[[nodiscard]] json output_json(const std::filesystem::path& out, const OutputOptions& o);

}  // namespace cellframe::cli
