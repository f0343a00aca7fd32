#pragma once
/// \file fanuc/ls.hpp
/// FANUC ASCII teach-pendant programs (.LS): a lossless reader and writer, and the /MN facts frame
/// math needs (motions, the positions they use, their offsets, the active UFRAME/UTOOL). Editing
/// the /POS points with the library's frame math is fanuc/ls_edit.hpp.
///
/// Lossless policy: every byte read is kept. A program written back without changes is
/// byte-identical to its input (CRLF, LF or mixed line ends, any 8-bit encoding, localised
/// keywords, tabs and odd spacing). A position group whose values still print the same is
/// re-emitted from its original bytes; in a changed group read from a file only the values that
/// changed get new text (in the decimals and notation of the value they replace), every other
/// byte stays; a group not read from a file is written in the layout FANUC controllers write.
/// See docs/fanuc-ls.md.

#include <array>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "cellframe/core/error.hpp"
#include "cellframe/core/pose.hpp"
#include "cellframe/frames/point.hpp"

namespace cellframe::fanuc {

/// Number of motion groups a FANUC program can address (GP1..GP5).
inline constexpr int max_motion_groups = 5;

/// One physical line as found in the file: its bytes without the end of line, and the end of
/// line itself ("\r\n", "\n", "\r", or "" for a last line that has none).
struct TextLine {
    std::string text;
    std::string eol;
    std::size_t source_line = 0;  ///< 1-based line number in the file (0 for lines not read from a file)
};

// ---- /ATTR ---------------------------------------------------------------------------------

/// One `KEY = value;` entry of /ATTR, as found. Keys may be localised (German controllers write
/// KOMMENTAR, PROG_GRÖßE, DEFAULT_GRUP, ...); canonical_attribute_key() maps the known ones.
/// Values are the text between '=' and the closing ';' or ',' (blanks trimmed), bytes as found.
struct Attribute {
    std::string key;    ///< e.g. "COMMENT", "KOMMENTAR", "STACK_SIZE" (the "TCD:" prefix is removed)
    std::string value;  ///< e.g. "\"Marcado\"", "1,*,*,*,*"
    std::size_t source_line = 0;
};

// ---- /MN -----------------------------------------------------------------------------------

/// What a physical /MN line is.
enum class MnLineKind {
    SectionHeader,  ///< the "/MN" line itself
    Instruction,    ///< a numbered program line "  12:L P[3] 500mm/sec FINE    ;"
    Continuation,   ///< a "    :  P[7] 100mm/sec FINE ;" line continuing the instruction above
    PointLogic,     ///< a numbered line inside the point-logic block of a motion ("      1:  DO[1]=ON ;")
    PointLogicEnd,  ///< the "       ------ ;" line closing a point-logic block
    Other,          ///< anything else (blank lines); kept as found
};

/// A physical /MN line with what the reader recognised in it.
struct MnLine : TextLine {
    MnLineKind kind = MnLineKind::Other;
    std::optional<int> number;       ///< the number before ':' of Instruction and PointLogic lines
    std::size_t instruction = npos;  ///< index into Program::instructions (npos for the header)
    static constexpr std::size_t npos = static_cast<std::size_t>(-1);
};

/// Motion type of a motion instruction.
enum class MotionType : char {
    Joint = 'J',        ///< J: joint interpolation
    Linear = 'L',       ///< L: linear
    Circular = 'C',     ///< C: circular through a via point (two targets: via, then end)
    CircularArc = 'A',  ///< A: circular arc through consecutive A points
};

/// A position operand: P[n] (a point of /POS), PR[n] (a position register) or PAL_n[...] (a point
/// of palletizing n), as written.
struct PositionRef {
    enum class Kind {
        Point,        ///< P[n]: a point of /POS
        Register,     ///< PR[n]: a position register, whose value is on the controller, not in the program
        Palletizing,  ///< PAL_n[A_1], PAL_n[BTM], PAL_n[R_1]: a point of palletizing n, taught in /APPL
                      ///< Palletizing[n] (kept verbatim in Program::appl_lines), not in /POS
    };
    Kind kind = Kind::Point;
    /// P[n], PR[n]: n; nullopt for an indirect index such as PR[R[3]] or PR[AR[1]]. PAL_n[...]: the
    /// palletizing number n.
    std::optional<int> index;
    std::optional<int> group;  ///< the group of PR[GP2:5]; nullopt when not given
    /// P[1:HOME], PR[2:HOME]: the text after ':' ("HOME"). PAL_n[...]: the pallet point, the whole
    /// text inside the brackets as written: "A_1" (approach), "BTM" (bottom), "R_1" (retreat), "1,1,1".
    std::string comment;
    std::string text;  ///< the operand exactly as written, e.g. "PR[22:offset Z30]", "PAL_1[A_1]"
};

/// A register operand of an option: PR[n] of Offset/Tool_Offset, VR[n] of VOFFSET.
struct RegisterRef {
    std::string type;          ///< "PR" or "VR"
    std::optional<int> index;  ///< nullopt when indirect (PR[R[1]])
    std::optional<int> group;  ///< PR[GP1:3]
    std::string text;          ///< as written, e.g. "PR[22:offset Z30]"
};

/// A frame-changing option of a motion.
struct MotionOffset {
    enum class Kind {
        Offset,        ///< "Offset" / "Offset,PR[x]": P' = PR·P in the active UF (chapter Table 5, Eq. 15)
        ToolOffset,    ///< "Tool_Offset" / "Tool_Offset,PR[x]": P' = P·PR in the tool frame (Table 3, Eq. 10)
        VisionOffset,  ///< "VOFFSET" / "VOFFSET,VR[x]": a vision offset (chapter Table 6)
    };
    Kind kind = Kind::Offset;
    /// The register given with the option; nullopt for the bare form, which uses the register set
    /// by the last OFFSET CONDITION / TOOL_OFFSET CONDITION / VOFFSET CONDITION instruction.
    std::optional<RegisterRef> reg;
};

/// One position a motion moves to (or through): its operand and the offsets written with it.
struct MotionTarget {
    PositionRef position;
    std::vector<MotionOffset> offsets;
    std::size_t mn_line = 0;  ///< index into Program::mn_lines of the line holding the operand
};

/// The motion facts of a motion instruction.
struct Motion {
    MotionType type = MotionType::Joint;
    /// One target; a C motion has two (via point, then end point, the end point on the
    /// continuation line).
    std::vector<MotionTarget> targets;
    bool incremental = false;  ///< "INC": the position is an increment, not a pose
    bool remote_tcp = false;   ///< "RTCP": remote TCP motion
};

/// Which frame number is in effect for a motion group at an instruction. Small (24 bytes: every
/// instruction holds ten): the text of the instruction that set it is not copied into each one
/// but read from its /MN line by set_by_text(program, frame).
struct ActiveFrame {
    enum class State : std::uint8_t {
        NotSet,   ///< no instruction above sets it: the number active when the program starts
        Number,   ///< set to a literal number: `number`
        Unknown,  ///< set from a register or conditionally (IF ...,UFRAME_NUM=...): not known statically
    };
    static constexpr std::size_t npos = static_cast<std::size_t>(-1);
    State state = State::NotSet;
    int number = 0;  ///< the number when state == Number
    /// Index into Program::mn_lines of the line that set it (an instruction's numbered line or a
    /// point-logic line); npos when NotSet. Its content: set_by_text(program, frame).
    std::size_t set_by_line = npos;
    std::size_t set_at_line = 0;  ///< 1-based source line of that line (0 when NotSet)
};

/// One program instruction: its numbered line and the continuation / point-logic lines after it.
/// The content after "n:" is that of its line: instruction_text(program, instruction).
struct Instruction {
    std::optional<int> number;      ///< the line number as written ("  12:")
    std::size_t first_mn_line = 0;  ///< index into Program::mn_lines of its numbered line
    std::size_t mn_line_count = 1;  ///< its lines: numbered, continuation, point logic
    std::size_t source_line = 0;    ///< 1-based line in the file of the numbered line
    std::optional<Motion> motion;   ///< set for J/L/C/A motion instructions
    /// UFRAME_NUM / UTOOL_NUM in effect for GP1..GP5 when this instruction runs, set by the
    /// instructions above it in textual order (jumps, calls and branches are not followed).
    std::array<ActiveFrame, max_motion_groups> uframe{};
    std::array<ActiveFrame, max_motion_groups> utool{};
};

// ---- /POS ----------------------------------------------------------------------------------

/// Unit of a joint or extended-axis value.
enum class AxisUnit { Deg, Mm };

/// A joint or extended-axis value with its unit (deg for rotary, mm for linear axes).
struct AxisValue {
    double value = 0.0;
    AxisUnit unit = AxisUnit::Deg;
    bool untaught = false;  ///< written "********" (an axis never taught; `value` is then 0)
    friend bool operator==(const AxisValue&, const AxisValue&) = default;
};

/// How a group's position is represented.
enum class Representation { Cartesian, Joint };

/// The values of one motion group of a position (what an edit changes).
struct GroupValues {
    int group = 1;              ///< GP number, 1..5
    std::optional<int> uframe;  ///< UF number; nullopt when written "F" (untaught)
    std::optional<int> utool;   ///< UT number; nullopt when written "F"
    Representation representation = Representation::Cartesian;
    /// False when any value is "********" (or UF/UT are "F"): the point (or one of its axes, such
    /// as an extended axis E1 added later) was never taught. Edits leave such a group as it is.
    bool taught = true;
    /// Which of X Y Z W P R were written "********" (Cartesian groups; joints and extended axes
    /// carry AxisValue::untaught). The writer writes "********" for each flagged value; a group with
    /// taught == false and no value flagged at all is written all "********".
    std::array<bool, 6> untaught_xyzwpr{};
    Config config;                         ///< Cartesian: CONFIG (meaningful when has_config)
    bool has_config = true;                ///< false when the group has no CONFIG entry
    Xyzwpr xyzwpr;                         ///< Cartesian: X Y Z mm, W P R deg (uf_T_tool, Eq. 11)
    std::vector<AxisValue> joints;         ///< Joint: J1..Jn (n ≤ 9)
    std::vector<AxisValue> extended_axes;  ///< E1..E3 (Cartesian groups; also accepted in joint groups)
    friend bool operator==(const GroupValues&, const GroupValues&) = default;
};

/// One motion group of a position: its values plus what the lossless writer needs.
struct PositionGroup : GroupValues {
    /// The original bytes of this group (its "GPk:" line to its last value line, line ends
    /// included); empty for a group not read from a file.
    std::string raw;
    /// The values as read: while the values still print as these do, `raw` is written.
    GroupValues original;
    std::string config_keyword = "CONFIG";  ///< as found: "CONFIG", "KONFIG", ...
    std::string config_text;                ///< the CONFIG text between the quotes, as found
    /// False when config_text is not in a form Config::parse reads (kept and written as found;
    /// `config` is then the default and edits leave the CONFIG text alone).
    bool config_parsed = true;
    /// "R" when the Cartesian names are RX RY RZ RW RP RR (seen in a German stationary-tool
    /// export; meaning not publicly documented, see docs/fanuc-ls.md), "" for X Y Z W P R.
    std::string name_prefix;
    std::size_t source_line = 0;  ///< 1-based line of "GPk:"
    /// Where the field of each value starts in `raw` (just after its '='): X..R or J1..J9 at
    /// 0..8, E1..E3 at 9..11; 0 where not known (beyond 255 bytes). Set by the reader so that the
    /// writer patches a changed group without scanning `raw` for its values (docs/fanuc-ls.md).
    std::array<std::uint8_t, 12> value_fields{};
};

/// A position P[n] of /POS with its groups.
struct Position {
    int number = 0;                      ///< n of P[n]; need not start at 1 nor be contiguous
    std::optional<std::string> comment;  ///< P[n:"text"] → "text" (possibly ""); nullopt for P[n]
    std::vector<PositionGroup> groups;   ///< in file order

    std::string leading_raw;  ///< blank lines between the previous position (or "/POS") and this one
    std::string header_raw;   ///< the original "P[n:\"text\"]{" line with its line end
    std::string footer_raw;   ///< the original "};" line with its line end
    int original_number = 0;
    std::optional<std::string> original_comment;
    std::size_t source_line = 0;  ///< 1-based line of "P[n]{"

    /// The group GPk, or nullptr.
    [[nodiscard]] const PositionGroup* group(int gp) const noexcept;
    [[nodiscard]] PositionGroup* group(int gp) noexcept;
};

// ---- the program ---------------------------------------------------------------------------

/// A section header line as found: "/PROG", "/ATTR", "/APPL", a section cellframe does not know
/// ("/WORD"), "/MN", "/POS", "/END".
struct SectionHeader {
    std::string name;             ///< '/' and the word, e.g. "/APPL" (the name only, not the program name of /PROG)
    std::size_t source_line = 0;  ///< 1-based line in the file
    bool known = true;            ///< false for an unknown "/WORD" section (kept verbatim in appl_lines)
};

/// A FANUC .LS program, every byte kept. Sections in file order: /PROG, /ATTR (optional), the
/// application sections (optional: /APPL, which controllers may write more than once — often an
/// empty /APPL line, then one with entries — and any unknown "/WORD" section), /MN, /POS
/// (optional), /END (and whatever follows it). See docs/fanuc-ls.md, section 1.
struct Program {
    std::string source_name;            ///< the file name or the name given to parse_ls (for messages)
    std::filesystem::path source_path;  ///< the file read by read_ls (empty for parse_ls)

    std::string name;     ///< program name from "/PROG  NAME"
    std::string subtype;  ///< what follows the name on the /PROG line, e.g. "Macro"

    std::vector<TextLine> prog_lines;   ///< the /PROG line (and any blank lines or BOM before it)
    std::vector<TextLine> attr_lines;   ///< "/ATTR" and its lines; empty when absent
    std::vector<Attribute> attributes;  ///< the entries of /ATTR, in order
    /// Every line from the first application section ("/APPL" or an unknown "/WORD" after /PROG
    /// or /ATTR) up to /MN, repeated and empty sections included, as found; empty when absent.
    std::vector<TextLine> appl_lines;
    std::vector<MnLine> mn_lines;  ///< "/MN" and its lines
    std::vector<Instruction> instructions;
    std::vector<TextLine> pos_lines;      ///< the "/POS" line; empty when the program has no /POS
    std::vector<Position> positions;      ///< in file order
    std::string pos_trailing_raw;         ///< blank lines after the last position
    std::vector<TextLine> end_lines;      ///< the "/END" line and every line after it
    std::vector<SectionHeader> sections;  ///< every section header line, in file order

    /// The position P[n], or nullptr.
    [[nodiscard]] const Position* find_position(int number) const noexcept;
    [[nodiscard]] Position* find_position(int number) noexcept;
};

// ---- reading and writing -------------------------------------------------------------------

/// Parses .LS text (bytes; no encoding is assumed). `name_for_errors` names the text in error
/// messages. Accepts every structure a controller writes (repeated and empty /APPL, unknown
/// sections before /MN, unknown /ATTR keys, "********" in any value of any group, /MN with or
/// without line numbers). Throws Error(ParseError) only for text that cannot be a controller's
/// file; the message starts with "name:line:column:" and either says what was expected and what
/// was found, or names the damage (a decimal comma, a file cut short inside P[n], a point without
/// its "};", a point number defined twice, UTF-16 or binary bytes). docs/fanuc-ls.md, section 5.
[[nodiscard]] Program parse_ls(std::string_view text, std::string_view name_for_errors = "<text>");

/// The largest .LS file read_ls reads: 256 MiB. The largest programs controllers hold are a few
/// MB (a 100,000-point program is about 22 MB of text), so a larger input is not a program (a
/// device such as /dev/zero, a disk image, a log); reading it would only exhaust the memory.
inline constexpr std::uintmax_t max_ls_file_bytes = std::uintmax_t{256} << 20;

/// Reads and parses the .LS file at `path` (never writes anything). Throws Error(IoError) when
/// the file cannot be read or is a directory, Error(ParseError) as parse_ls, and
/// Error(ResourceLimit) for a file of more than `max_bytes` bytes (checked before reading for a
/// regular file; devices and pipes are read in blocks up to the limit, so /dev/zero is refused
/// too) or when the memory runs out while it is read or parsed.
[[nodiscard]] Program read_ls(const std::filesystem::path& path, std::uintmax_t max_bytes = max_ls_file_bytes);

/// The program as .LS text: byte-identical to the input for an unchanged program; in a changed
/// group only the changed values get new text, and groups not read from a file are written in
/// the controller's layout (docs/fanuc-ls.md). Throws for values that
/// cannot be written: Error(NonFinite) for NaN or infinity, Error(OutOfRange) for a negative UF or
/// UT number or a changed CONFIG with a turn number beyond ±max_turn_number (the reader would
/// refuse it), Error(InvalidArgument) for a joint group without joints, more than 9 joints or 3
/// extended axes, a group number outside 1..5, a point number below 1, a comment holding a
/// quote or a line break, or CONFIG letters other than N/F, U/D, T/B.
[[nodiscard]] std::string to_ls_text(const Program& program);

/// Options of write_ls. Whatever they allow, write_ls never writes anything but a regular file or
/// a new name: a directory, device, FIFO, socket, a dangling symbolic link or a file with more than
/// one hard link is refused (write_ls lists why).
struct WriteOptions {
    /// Allow out_path to be the file the program was read from (Program::source_path).
    bool allow_overwrite_input = false;
    /// Allow replacing an existing file other than the input. When false, "never replace" is
    /// atomic: the new file appears under out_path only if no file of that name exists at that
    /// instant (rename without replace, or a hard link of the written temporary), so of several
    /// writers of the same new name exactly one succeeds.
    bool allow_overwrite_existing = true;
    /// Allow replacing a file that is read-only (no write permission bit, or none for this user):
    /// it is replaced with the same mode, so it stays read-only. When false such a file is refused.
    bool allow_replace_read_only = false;
};

/// What write_ls finds at an output name: where the text would go and what is there now.
struct OutputTarget {
    /// What the file written is, or would be.
    enum class Kind {
        New,           ///< nothing of that name: a new file is created
        Regular,       ///< an existing regular file: it is replaced (mode and owner kept)
        Directory,     ///< a directory: refused
        DanglingLink,  ///< a symbolic link to a name that does not exist: refused
        Other,         ///< a device, FIFO, socket or other non-regular file: refused
    };
    Kind kind = Kind::New;
    /// The file written: out_path itself, or the end of its chain of symbolic links (a relative
    /// link is resolved from the link's directory); the links stay links.
    std::filesystem::path path;
    /// out_path when it is a symbolic link (empty otherwise).
    std::filesystem::path link;
    /// What is there, for messages: "a regular file", "a character device", "a FIFO (named pipe)", ...
    std::string kind_name;
    /// Names of the file (Regular only): more than 1 is refused by write_ls.
    std::uintmax_t hard_links = 0;
    /// The file has no write permission bit, or none for this user (Regular only).
    bool read_only = false;
};

/// Examines `out_path` as write_ls does before it writes: follows symbolic links (at most 40) and
/// classifies what is at their end. Writes nothing. Throws Error(IoError) when a link cannot be
/// read, the chain is longer than 40 links, or the name cannot be examined.
[[nodiscard]] OutputTarget inspect_output(const std::filesystem::path& out_path);

/// What write_ls did.
struct WriteResult {
    std::filesystem::path written;  ///< the file written (OutputTarget::path)
    std::filesystem::path link;     ///< out_path when the file was written through a symbolic link, else empty
    bool replaced = false;          ///< an existing file was replaced (its mode and owner kept)
};

/// Writes the program to `out_path` atomically: the text is generated first (nothing is written
/// if that throws), then written to a temporary file in the same directory, flushed, and renamed
/// over `out_path`; on failure the temporary file is removed and the target is untouched.
///
/// The protocol (docs/cli.md, "Write protocol"), on POSIX systems:
/// 1. inspect_output(out_path): a symbolic link is followed and its target written (the link stays
///    a link; WriteResult::link names it); a dangling link is refused (writing through it would
///    create a file wherever it points, replacing it would turn the link into a file); a
///    directory, device, FIFO or socket is refused whatever the options allow.
/// 2. An existing file is refused when allow_overwrite_existing is false, when it has more than one
///    hard link (a rename would give this name a new file and leave the other names with the old
///    program, and writing through in place is not atomic), or when it is read-only and
///    allow_replace_read_only is false.
/// 3. The temporary is created in the target's directory (O_EXCL), written, given the replaced
///    file's owner and group (fchown; refused with Error(IoError) when this process may not, rather
///    than silently changing the owner) and mode (fchmod), flushed and fsynced.
/// 4. It is renamed over the target, or, when replacing is not allowed, put in place without
///    replace (renameat2 RENAME_NOREPLACE, else link(2) then unlink of the temporary): a file that
///    appeared meanwhile is refused with Error(InvalidArgument) "… exists", never replaced.
/// 5. The directory is fsynced, so the new name survives a power loss.
///
/// The temporary is ".<name>.tmp-<host>-<pid>-<hex>" (e.g. ".PICK.LS.tmp-cell7-4711-9f3a2c"):
/// the output's file name, this machine's name (letters, digits, '_'), the writing process and a
/// random number. A name longer than 189 bytes is shortened in the temporary to its first 172
/// bytes, '~' and 16 hex digits of its FNV-1a hash, so that the temporary stays within the 255
/// bytes a file name may have. A write that is killed leaves it behind; the next write to the same output
/// removes such leftovers first. A file is removed only when its name is exactly that pattern for
/// this output (or ".<name>.tmp-<hex>", as earlier versions named it), it is a regular file (not
/// a link or directory), and either it names this machine and a process that no longer runs here,
/// or it was last modified more than 10 minutes ago (a write takes seconds; this covers other
/// machines sharing the directory and reused process numbers). A running write is thus left alone
/// (one stalled for 10 minutes would find its temporary gone and fail with Error(IoError), the
/// target untouched), and no other file is touched. Removal is best effort: it never fails a write.
///
/// Throws Error(IoError) when out_path is a directory, a device, FIFO, socket, dangling link or a
/// file with several hard links (whatever the options allow), when the owner cannot be kept, or
/// writing fails; Error(InvalidArgument) when out_path is the input file and allow_overwrite_input
/// is false, exists (or appears while writing) and allow_overwrite_existing is false, or is
/// read-only and allow_replace_read_only is false; and whatever to_ls_text throws.
WriteResult write_ls(const Program& program, const std::filesystem::path& out_path, const WriteOptions& options = {});

/// Writes `text` to `out_path` by the protocol of write_ls (atomic, links followed, the same
/// refusals; WriteOptions::allow_overwrite_input does not apply): for the other files cellframe
/// writes, e.g. the HTML reports of report/reports.hpp. Throws as write_ls.
WriteResult write_text(std::string_view text, const std::filesystem::path& out_path, const WriteOptions& options = {});

// ---- number format -------------------------------------------------------------------------

/// A value as FANUC prints it in /POS: 3 decimals, rounded; the leading zero of |v| < 1 dropped
/// (".215", "-.063"); values that print as zero (|v| < tol::print_zero) written "0.000".
/// Throws Error(NonFinite), or Error(OutOfRange) beyond ±1e6 (mm or deg: tol::max_length_mm,
/// tol::max_angle_deg), so that no /POS text is longer than "-1000000.000".
[[nodiscard]] std::string format_ls_number(double value);

/// format_ls_number right-aligned in a field of `width` characters, widening when the number is
/// longer. /POS uses 10 after "J1=" / "E1=" ("J1=    25.000 deg") and 9 after "X = "
/// ("X =   550.000  mm"); "-12345.678" fills 10, "-123456.789" takes 11.
[[nodiscard]] std::string format_ls_field(double value, std::size_t width = 10);

// ---- /ATTR helpers -------------------------------------------------------------------------

/// The English key of a localised /ATTR key (e.g. "KOMMENTAR" → "COMMENT", "PROG_GRÖßE" in
/// UTF-8 or ISO-8859-1 → "PROG_SIZE", "DEFAULT_GRUP" → "DEFAULT_GROUP"); other keys unchanged.
[[nodiscard]] std::string canonical_attribute_key(std::string_view key);

/// The value of the first attribute whose canonical key is `canonical_key`, or nullopt.
[[nodiscard]] std::optional<std::string> attribute_value(const Program& program, std::string_view canonical_key);

/// The program comment of /ATTR (COMMENT / KOMMENTAR) without its quotes, or nullopt.
[[nodiscard]] std::optional<std::string> program_comment(const Program& program);

/// DEFAULT_GROUP as five flags (GP1..GP5: '1' true, '*' false), or nullopt when absent or not in
/// that form.
[[nodiscard]] std::optional<std::array<bool, max_motion_groups>> default_group(const Program& program);

// ---- /MN helpers ---------------------------------------------------------------------------

/// A motion whose point P[n] was taught in another UF or UT than the one active at the motion
/// (the controller refuses to run it).
struct FrameMismatch {
    std::size_t instruction = 0;  ///< index into Program::instructions
    int point = 0;                ///< n of P[n]
    int group = 1;
    bool uframe = true;    ///< true: UF differs; false: UT differs
    int point_frame = 0;   ///< the UF/UT number stored with the point
    int active_frame = 0;  ///< the UFRAME_NUM / UTOOL_NUM active at the motion
};

/// Motions of Cartesian P[n] points (not PR, not PAL_n[...], not joint points, which need no frame conversion)
/// whose taught UF/UT differ from the statically known active UFRAME_NUM / UTOOL_NUM (only
/// ActiveFrame::State::Number is compared).
[[nodiscard]] std::vector<FrameMismatch> find_frame_mismatches(const Program& program);

/// The content of an instruction's numbered line after "n:" (after the line's first ':'), as
/// found, e.g. "L P[1] 100mm/sec FINE    ;"; "" when its line is not in the program.
[[nodiscard]] std::string_view instruction_text(const Program& program, const Instruction& instruction) noexcept;

/// The content of the /MN line that set `frame` (after its first ':', blanks trimmed), e.g.
/// "UFRAME_NUM=1 ;" or "IF R[1]=1,UTOOL_NUM=4 ;"; "" when NotSet or the line is not in the program.
[[nodiscard]] std::string_view set_by_text(const Program& program, const ActiveFrame& frame) noexcept;

/// Point numbers used by INC (incremental) motions: their values are increments, not poses.
[[nodiscard]] std::vector<int> incremental_points(const Program& program);

/// Per motion group: how many positions have it, of which kind, and the UF/UT pairs they use.
struct GroupSummary {
    int group = 1;
    std::size_t cartesian = 0;                ///< taught Cartesian
    std::size_t joint = 0;                    ///< taught joint
    std::size_t untaught = 0;                 ///< "********" / UF, UT "F"
    std::vector<std::pair<int, int>> frames;  ///< (UF, UT) of the taught positions, sorted, unique
};

/// What `cellframe ls info` shows: the positions by group and kind, the frames they use, the
/// motions and their offsets, and consistency findings.
struct ProgramSummary {
    std::size_t positions = 0;
    std::vector<GroupSummary> groups;  ///< the groups present, ascending
    std::size_t instructions = 0;
    std::size_t motions = 0;                      ///< J / L / C / A instructions
    std::size_t register_motions = 0;             ///< motions to a PR[x]
    std::size_t palletizing_motions = 0;          ///< motions to a palletizing point PAL_n[...]
    std::size_t offset_motions = 0;               ///< with Offset
    std::size_t tool_offset_motions = 0;          ///< with Tool_Offset
    std::size_t vision_offset_motions = 0;        ///< with VOFFSET
    std::size_t incremental_motions = 0;          ///< with INC
    std::vector<int> unused_points;               ///< in /POS but not used by any motion
    std::vector<int> undefined_points;            ///< used by a motion but not in /POS
    std::vector<FrameMismatch> frame_mismatches;  ///< see find_frame_mismatches
};

/// The summary of a program (counts, frames used, motions, findings). Never throws.
[[nodiscard]] ProgramSummary summarize(const Program& program);

/// The CartesianPoint of a taught Cartesian group (Eq. 11: uf_T_tool from X Y Z W P R in mm and
/// deg, the UF/UT numbers, CONFIG, extended axes; the comment from the position). Throws
/// Error(WrongKind) for a joint group, Error(InvalidArgument) for an untaught one,
/// Error(NonFinite) / Error(OutOfRange) "GPg of P[n]: ..." for a value beyond the plausibility
/// limits (±1e6 mm, ±1e6°: tol::max_length_mm, tol::max_angle_deg).
[[nodiscard]] CartesianPoint to_cartesian_point(const Position& position, const PositionGroup& group);

/// The JointPoint of a taught joint group (values in deg / mm as written, the comment from the
/// position). Throws Error(WrongKind) for a Cartesian group, Error(InvalidArgument) for an
/// untaught one, Error(NonFinite) / Error(OutOfRange) "GPg of P[n]: ..." for a value beyond ±1e6.
[[nodiscard]] JointPoint to_joint_point(const Position& position, const PositionGroup& group);

}  // namespace cellframe::fanuc
