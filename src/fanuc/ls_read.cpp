// .LS reading (include/cellframe/fanuc/ls.hpp): parse_ls and read_ls — the sections in order,
// /ATTR entries, /MN instructions with their motions and active frames, /POS points with every
// byte kept for the lossless writer. Scanning helpers: ls_internal.hpp, ls_scan.cpp.

#include <algorithm>
#include <array>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <new>
#include <optional>
#include <string>
#include <string_view>
#include <system_error>
#include <thread>
#include <unordered_map>
#include <utility>

#include "cellframe/core/error.hpp"
#include "cellframe/core/pose.hpp"
#include "cellframe/core/tolerances.hpp"
#include "cellframe/fanuc/ls.hpp"
#include "cellframe/frames/point.hpp"
#include "ls_internal.hpp"

namespace cellframe::fanuc {

using namespace ls_internal;

namespace {

// ---- lines -----------------------------------------------------------------------------------

TextLine to_text_line(const RawLine& l) { return TextLine{std::string(l.text), std::string(l.eol), l.number}; }

/// Appends the /MN line `l` (built in place: ~100 bytes each, one per instruction).
void push_mn_line(std::vector<MnLine>& lines, const RawLine& l) {
    MnLine& m = lines.emplace_back();
    m.text.assign(l.text);
    m.eol.assign(l.eol);
    m.source_line = l.number;
}

// ---- sections --------------------------------------------------------------------------------

/// Where the reader is. Section::Appl stands for the whole application part between /ATTR and /MN:
/// /APPL (controllers may write it more than once, the first often empty) and unknown "/WORD" sections.
enum class Section { None = 0, Prog = 1, Attr = 2, Appl = 3, Mn = 4, Pos = 5, End = 6 };

std::string_view section_name(Section s) noexcept {
    switch (s) {
        case Section::Prog: return "/PROG";
        case Section::Attr: return "/ATTR";
        case Section::Appl: return "/APPL";
        case Section::Mn: return "/MN";
        case Section::Pos: return "/POS";
        case Section::End: return "/END";
        case Section::None: break;
    }
    return "";
}

constexpr std::string_view utf8_bom = "\xEF\xBB\xBF";

/// What a line is for the section structure.
enum class HeaderKind {
    None,     ///< an ordinary line
    Known,    ///< /PROG <name>, /ATTR, /APPL, /MN, /POS, /END
    Unknown,  ///< "/WORD" alone on its line: a section cellframe does not know
    Slashed,  ///< '/' and a word, then more text: not a section header
};

struct HeaderLine {
    HeaderKind kind = HeaderKind::None;
    Section section = Section::None;  ///< Section::Appl for an unknown section
    std::string_view name;            ///< "/WORD"
};

HeaderLine header_of(std::string_view text) noexcept {
    HeaderLine h;
    if (text.size() < 2 || text[0] != '/' || !is_alpha(text[1])) return h;
    std::size_t i = 1;
    while (i < text.size() && is_word(text[i])) ++i;
    h.name = text.substr(0, i);
    const std::string_view word = text.substr(1, i - 1);
    const std::string_view rest = text.substr(i);
    h.kind = HeaderKind::Known;
    if (word == "PROG" && (rest.empty() || is_blank(rest.front()))) {
        h.section = Section::Prog;
    } else if (!trim_right(rest).empty()) {
        h.kind = HeaderKind::Slashed;
    } else if (word == "ATTR") {
        h.section = Section::Attr;
    } else if (word == "APPL") {
        h.section = Section::Appl;
    } else if (word == "MN") {
        h.section = Section::Mn;
    } else if (word == "POS") {
        h.section = Section::Pos;
    } else if (word == "END") {
        h.section = Section::End;
    } else {
        h.kind = HeaderKind::Unknown;
        h.section = Section::Appl;
    }
    return h;
}

std::string_view expected_after(Section current) noexcept {
    switch (current) {
        case Section::None: return "'/PROG <name>' at the start of the program";
        case Section::Prog: return "/ATTR, /APPL or /MN";
        case Section::Attr: return "/APPL or /MN";
        case Section::Appl: return "/APPL or /MN";
        case Section::Mn: return "/POS or /END";
        case Section::Pos: return "/END";
        case Section::End: break;
    }
    return "/END";
}

/// True for a line holding bytes no text editor writes (NUL and other control bytes except tab).
bool looks_binary(std::string_view t) noexcept {
    for (char ch : t) {
        const auto u = static_cast<unsigned char>(ch);
        if ((u < 0x20 && ch != '\t') || u == 0x7f) return true;
    }
    return false;
}

/// Up to the first 8 bytes of `t` in hex ("the bytes 00 03 50 41").
std::string hex_bytes(std::string_view t) {
    static constexpr char hex[] = "0123456789ABCDEF";
    std::string out = "the bytes";
    for (std::size_t i = 0; i < t.size() && i < 8; ++i) {
        const auto u = static_cast<unsigned char>(t[i]);
        out += ' ';
        out += hex[u >> 4];
        out += hex[u & 15];
    }
    return t.size() > 8 ? out + " ..." : out;
}

/// Refuses text that is not a program at its start (binary bytes: a .TP file renamed).
[[noreturn]] void refuse_start(std::string_view name, std::size_t line, std::string_view t) {
    if (looks_binary(t)) {
        parse_fail(name, line, 1, "'/PROG <name>' at the start of the program", hex_bytes(t),
                   "the file holds binary bytes, not .LS text: a .TP file is the controller's binary form of a "
                   "program — print it as .LS on the controller (or convert it with FANUC's tools, such as "
                   "ROBOGUIDE)");
    }
    parse_fail(name, line, 1, "'/PROG <name>' at the start of the program", quote_excerpt(t),
               "an .LS program starts with its /PROG line");
}

/// Refuses UTF-16 text (a program saved as "Unicode" by a Windows editor).
void refuse_utf16(std::string_view text, std::string_view name) {
    if (text.size() < 2) return;
    const auto b0 = static_cast<unsigned char>(text[0]);
    const auto b1 = static_cast<unsigned char>(text[1]);
    std::string_view how;
    if (b0 == 0xFF && b1 == 0xFE) how = "it starts with the bytes FF FE";
    if (b0 == 0xFE && b1 == 0xFF) how = "it starts with the bytes FE FF";
    if ((text[0] == '/' && text[1] == '\0') || (text[0] == '\0' && text[1] == '/')) how = "every second byte is 0";
    if (how.empty()) return;
    parse_fail_cause(name, 1, 1,
                     detail::message("the file is UTF-16 text (", how,
                                     "): FANUC writes .LS programs as 8-bit text — copy it again from the controller, "
                                     "or save it as ANSI or UTF-8 text (in Notepad: Save as, Encoding) without "
                                     "changing anything else"));
}

/// The line of the first header named `header` ("/MN"), 0 when there is none.
std::size_t first_header_line(const Program& prog, std::string_view header) noexcept {
    for (const auto& s : prog.sections) {
        if (s.name == header) return s.source_line;
    }
    return 0;
}

/// Refuses a section header where a controller never writes one.
void check_section_order(const Program& prog, std::string_view name, Section current, const HeaderLine& h,
                         std::size_t line, std::string_view t) {
    const Section s = h.section;
    bool ok = false;
    switch (s) {
        case Section::Prog: ok = current == Section::None; break;
        case Section::Attr: ok = current == Section::Prog; break;
        case Section::Appl:
        case Section::Mn: ok = current == Section::Prog || current == Section::Attr || current == Section::Appl; break;
        case Section::Pos: ok = current == Section::Mn; break;
        case Section::End: ok = current == Section::Mn || current == Section::Pos; break;
        case Section::None: break;
    }
    if (ok) return;
    if (current == Section::None) refuse_start(name, line, t);
    const std::string found = quote_excerpt(t);
    const std::size_t first = h.kind == HeaderKind::Known ? first_header_line(prog, h.name) : 0;
    if (s == Section::Prog) {
        parse_fail_cause(name, line, 1,
                         detail::message("a second /PROG (the first is at line ", first,
                                         "): the file holds two programs joined together — split it into one file "
                                         "per program"));
    }
    if ((s == Section::Mn || s == Section::Attr) && first != 0) {
        parse_fail_cause(name, line, 1,
                         detail::message("a second ", section_name(s), " (the first is at line ", first,
                                         "): a program has one ", section_name(s),
                                         " — the file holds two programs joined together, or one was pasted into "
                                         "another"));
    }
    if (s == Section::Attr && current == Section::Appl) {
        const SectionHeader* appl = nullptr;
        for (const auto& sh : prog.sections) {
            if (sh.name != "/PROG") {
                appl = &sh;
                break;
            }
        }
        parse_fail(name, line, 1, expected_after(current), found,
                   detail::message("controllers write /ATTR directly after /PROG, before the application sections (",
                                   appl != nullptr ? appl->name : std::string("/APPL"), " at line ",
                                   appl != nullptr ? appl->source_line : 0, ")"));
    }
    if (s == Section::Appl && static_cast<int>(current) >= static_cast<int>(Section::Mn)) {
        parse_fail(name, line, 1, expected_after(current), found,
                   h.kind == HeaderKind::Unknown
                       ? "a section cellframe does not know is kept before /MN, where controllers write application "
                         "data; after /MN a program holds only its instructions, /POS and /END"
                       : "controllers write /APPL before /MN");
    }
    if ((s == Section::Pos || s == Section::End) && static_cast<int>(current) < static_cast<int>(Section::Mn)) {
        parse_fail(name, line, 1, expected_after(current), found, "a program has its /MN before /POS and /END");
    }
    parse_fail(name, line, 1, expected_after(current), found,
               "sections come in the order /PROG, /ATTR, /APPL, /MN, /POS, /END");
}

// ---- /ATTR -----------------------------------------------------------------------------------

void parse_attributes(Program& prog) {
    for (const auto& l : prog.attr_lines) {
        std::string_view t = l.text;
        const auto eq = t.find('=');
        if (eq == std::string_view::npos) continue;
        std::string_view key = trim(t.substr(0, eq));
        if (const auto colon = key.rfind(':'); colon != std::string_view::npos) key = trim(key.substr(colon + 1));
        if (key.empty()) continue;
        std::string_view value = trim(t.substr(eq + 1));
        if (!value.empty() && (value.back() == ';' || value.back() == ','))
            value = trim(value.substr(0, value.size() - 1));
        prog.attributes.push_back(Attribute{std::string(key), std::string(value), l.source_line});
    }
}

// ---- /MN -------------------------------------------------------------------------------------

/// The /MN line of a frame-setting instruction: what ActiveFrame records of it.
struct FrameSetter {
    std::size_t mn_line = 0;      ///< index into Program::mn_lines
    std::size_t source_line = 0;  ///< 1-based line in the file
};

struct Frames {
    std::array<ActiveFrame, max_motion_groups> uframe{};
    std::array<ActiveFrame, max_motion_groups> utool{};
};

/// Splits the inside of P[...] / PR[...] / VR[...]: "GP1:3:comment", "3:comment", "R[1]".
void split_operand(std::string_view inside, std::optional<int>& index, std::optional<int>& group,
                   std::string& comment) {
    std::string_view s = inside;
    if (s.size() > 2 && upper(s[0]) == 'G' && upper(s[1]) == 'P') {
        std::size_t j = 2;
        while (j < s.size() && is_digit(s[j])) ++j;
        if (j > 2 && j < s.size() && s[j] == ':') {
            group = parse_uint(s.substr(2, j - 2));
            s = s.substr(j + 1);
        }
    }
    std::size_t j = 0;
    while (j < s.size() && is_digit(s[j])) ++j;
    if (j > 0 && (j == s.size() || s[j] == ':')) {
        index = parse_uint(s.substr(0, j));
        if (j < s.size()) comment.assign(s.substr(j + 1));
    } else {
        index = std::nullopt;  // indirect: PR[R[3]], PR[AR[1]]
    }
}

class MnParser {
public:
    MnParser(Program& prog, std::string_view name) : prog_(prog), name_(name) {}

    void run() {
        prog_.instructions.reserve(prog_.mn_lines.size());
        const bool unnumbered = has_unnumbered_lines();
        std::size_t current = MnLine::npos;  // instruction index
        std::size_t current_colon = 0;
        bool in_point_logic = false;
        for (std::size_t li = 0; li < prog_.mn_lines.size(); ++li) {
            MnLine& line = prog_.mn_lines[li];
            if (li == 0) {
                line.kind = MnLineKind::SectionHeader;
                continue;
            }
            const std::string_view t = line.text;
            std::size_t i = 0;
            while (i < t.size() && is_blank(t[i])) ++i;
            std::size_t j = i;
            while (j < t.size() && is_digit(t[j])) ++j;
            const std::optional<int> numbered =
                j > i && j < t.size() && t[j] == ':' ? parse_uint(t.substr(i, j - i)) : std::nullopt;
            if (numbered) {
                const int number = *numbered;
                const bool has_motion = current != MnLine::npos && prog_.instructions[current].motion.has_value();
                if (has_motion && j >= current_colon + 2) {
                    in_point_logic = true;
                    line.kind = MnLineKind::PointLogic;
                    line.number = number;
                    line.instruction = current;
                    ++prog_.instructions[current].mn_line_count;
                    apply_frame_instruction(t.substr(j + 1), li);
                    continue;
                }
                in_point_logic = false;
                current = start_instruction(li, number, j);
                current_colon = j;
                continue;
            }
            if (current != MnLine::npos && in_point_logic && trim(t).substr(0, 6) == "------") {
                in_point_logic = false;
                line.kind = MnLineKind::PointLogicEnd;
                line.instruction = current;
                ++prog_.instructions[current].mn_line_count;
                continue;
            }
            if (i < t.size() && t[i] == ':' && unnumbered && !continues_circular(current, t.substr(i + 1))) {
                // a program printed without line numbers ("    :  UFRAME_NUM=1 ;"): each ':' line is
                // an instruction, except the second point of a C motion
                in_point_logic = false;
                current = start_instruction(li, std::nullopt, i);
                current_colon = i;
                continue;
            }
            if (current != MnLine::npos && i < t.size() && t[i] == ':') {
                line.kind = MnLineKind::Continuation;
                line.instruction = current;
                ++prog_.instructions[current].mn_line_count;
                Instruction& ins = prog_.instructions[current];
                if (ins.motion) parse_motion_continuation(t.substr(i + 1), li, i + 2, *ins.motion);
                continue;
            }
            line.kind = MnLineKind::Other;
        }
    }

private:
    /// True when /MN is printed without line numbers: it has "    :  ..." lines and no numbered
    /// "   1:  ..." line (stops at the first numbered line, normally the first line).
    [[nodiscard]] bool has_unnumbered_lines() const noexcept {
        bool colon_lines = false;
        for (std::size_t li = 1; li < prog_.mn_lines.size(); ++li) {
            const std::string_view t = prog_.mn_lines[li].text;
            std::size_t i = 0;
            while (i < t.size() && is_blank(t[i])) ++i;
            if (i == t.size()) continue;
            if (t[i] == ':') colon_lines = true;
            std::size_t j = i;
            while (j < t.size() && is_digit(t[j])) ++j;
            if (j > i && j < t.size() && t[j] == ':') return false;
        }
        return colon_lines;
    }

    /// True when `content` (after the ':') is the end point of the C motion `current`.
    [[nodiscard]] bool continues_circular(std::size_t current, std::string_view content) const noexcept {
        if (current == MnLine::npos) return false;
        const Instruction& ins = prog_.instructions[current];
        if (!ins.motion || ins.motion->type != MotionType::Circular || ins.motion->targets.size() != 1) return false;
        return operand_bracket(trim(content)) != std::string_view::npos;
    }

    /// The index of the '[' of the position operand `s` starts with — "P[" (1), "PR[" (2),
    /// "PAL_n[" (after the digits) — or npos when it starts with none.
    [[nodiscard]] static std::size_t operand_bracket(std::string_view s) noexcept {
        if (s.substr(0, 2) == "P[") return 1;
        if (s.substr(0, 3) == "PR[") return 2;
        if (s.substr(0, 4) != "PAL_") return std::string_view::npos;
        std::size_t j = 4;
        while (j < s.size() && is_digit(s[j])) ++j;
        return j > 4 && j < s.size() && s[j] == '[' ? j : std::string_view::npos;
    }

    /// Starts the instruction of mn_lines[li], whose ':' is at column index `colon`; returns its index.
    std::size_t start_instruction(std::size_t li, std::optional<int> number, std::size_t colon) {
        MnLine& line = prog_.mn_lines[li];
        const std::string_view t = line.text;
        // built in place (an Instruction is ~700 bytes: moving one in was a copy of each)
        Instruction& ins = prog_.instructions.emplace_back();
        ins.number = number;
        ins.first_mn_line = li;
        ins.source_line = line.source_line;
        ins.uframe = frames_.uframe;
        ins.utool = frames_.utool;
        const std::size_t index = prog_.instructions.size() - 1;
        line.kind = MnLineKind::Instruction;
        line.number = number;
        line.instruction = index;
        const std::string_view content = t.substr(colon + 1);
        if (!parse_motion_start(content, li, colon + 2)) apply_frame_instruction(content, li);
        return index;
    }

    /// Parses a numbered line's content as a motion ("L P[1] 100mm/sec FINE ;"). Returns false
    /// when it is not a motion. `col0` is the 1-based column of content[0].
    bool parse_motion_start(std::string_view content, std::size_t li, std::size_t col0) {
        // controllers write "12:L P[1] ..."; generated files also "12: L P[1] ..."
        std::size_t lead = 0;
        while (lead < content.size() && is_blank(content[lead])) ++lead;
        content.remove_prefix(lead);
        col0 += lead;
        if (content.size() < 3) return false;
        const char type = content[0];
        if ((type != 'J' && type != 'L' && type != 'C' && type != 'A') || !is_blank(content[1])) return false;
        std::size_t i = 1;
        while (i < content.size() && is_blank(content[i])) ++i;
        if (operand_bracket(content.substr(i)) == std::string_view::npos) return false;
        Motion& m = prog_.instructions.back().motion.emplace();
        m.type = static_cast<MotionType>(type);
        parse_target(content, i, li, col0, m);
        return true;
    }

    void parse_motion_continuation(std::string_view content, std::size_t li, std::size_t col0, Motion& m) {
        std::size_t i = 0;
        while (i < content.size() && is_blank(content[i])) ++i;
        if (operand_bracket(content.substr(i)) != std::string_view::npos) {
            parse_target(content, i, li, col0, m);
        } else if (!m.targets.empty()) {
            parse_options(content, 0, m, m.targets.back());
        }
    }

    /// content[i] starts "P[", "PR[" or "PAL_n[": parses the operand and the options after it.
    void parse_target(std::string_view content, std::size_t i, std::size_t li, std::size_t col0, Motion& m) {
        const std::size_t open = i + operand_bracket(content.substr(i));
        const std::size_t close = matching_bracket(content, open);
        if (close == std::string_view::npos) {
            parse_fail(name_, prog_.mn_lines[li].source_line, col0 + open, "']' closing the position operand",
                       "the end of the line",
                       open - i > 2 ? "the motion's PAL_n[...] is not closed"
                                    : "the motion's P[...] or PR[...] is not closed");
        }
        MotionTarget& target = m.targets.emplace_back();
        target.mn_line = li;
        target.position.text.assign(content.substr(i, close + 1 - i));
        const std::string_view inside = content.substr(open + 1, close - open - 1);
        if (open - i > 2) {
            // PAL_n[A_1]: n is the palletizing, the inside names one of its points (kept as written)
            target.position.kind = PositionRef::Kind::Palletizing;
            target.position.index = parse_uint(content.substr(i + 4, open - i - 4));
            target.position.comment.assign(inside);
        } else {
            target.position.kind = open - i == 2 ? PositionRef::Kind::Register : PositionRef::Kind::Point;
            split_operand(inside, target.position.index, target.position.group, target.position.comment);
        }
        parse_options(content, close + 1, m, target);
    }

    /// Scans content[from..] outside brackets for Offset / Tool_Offset / VOFFSET / INC / RTCP.
    static void parse_options(std::string_view s, std::size_t from, Motion& m, MotionTarget& target) {
        std::size_t i = from;
        while (i < s.size()) {
            const char c = s[i];
            if (c == '[') {
                const std::size_t close = matching_bracket(s, i);
                if (close == std::string_view::npos) return;
                i = close + 1;
                continue;
            }
            if (c == ';') return;  // the instruction ends; a trailing "! comment" is not scanned
            if (!(is_alpha(c) || c == '_') || (i > 0 && is_word(s[i - 1]))) {
                ++i;
                continue;
            }
            std::size_t j = i;
            while (j < s.size() && is_word(s[j])) ++j;
            const std::string_view word = s.substr(i, j - i);
            i = j;
            // only words of the lengths of the five options are compared ("mm", "sec", "CNT100", "FINE" are not)
            const std::size_t n = word.size();
            if (n != 3 && n != 4 && n != 6 && n != 7 && n != 11) continue;
            std::optional<MotionOffset::Kind> kind;
            if (iequals(word, "Offset")) kind = MotionOffset::Kind::Offset;
            if (iequals(word, "Tool_Offset")) kind = MotionOffset::Kind::ToolOffset;
            if (iequals(word, "VOFFSET")) kind = MotionOffset::Kind::VisionOffset;
            if (iequals(word, "INC")) m.incremental = true;
            if (iequals(word, "RTCP")) m.remote_tcp = true;
            if (!kind) continue;
            MotionOffset off;
            off.kind = *kind;
            std::size_t k = j;
            while (k < s.size() && is_blank(s[k])) ++k;
            if (k < s.size() && s[k] == ',') {
                ++k;
                while (k < s.size() && is_blank(s[k])) ++k;
                std::size_t w = k;
                while (w < s.size() && is_alpha(s[w])) ++w;
                if (w > k && w < s.size() && s[w] == '[') {
                    const std::size_t close = matching_bracket(s, w);
                    if (close != std::string_view::npos) {
                        RegisterRef r;
                        r.type = std::string(s.substr(k, w - k));
                        r.text = std::string(s.substr(k, close + 1 - k));
                        std::string comment;
                        split_operand(s.substr(w + 1, close - w - 1), r.index, r.group, comment);
                        off.reg = std::move(r);
                        i = close + 1;
                    }
                }
            }
            target.offsets.push_back(std::move(off));
        }
    }

    /// Applies UFRAME_NUM / UTOOL_NUM (and localised names) found in an instruction's content.
    /// `li`: the index of its line in Program::mn_lines (what ActiveFrame::set_by_line names).
    void apply_frame_instruction(std::string_view content, std::size_t li) {
        const FrameSetter by{li, prog_.mn_lines[li].source_line};
        const std::string_view t = trim(content);
        if (t.empty() || t.front() == '!' || t.substr(0, 2) == "//") return;  // remarks, commented-out lines
        static constexpr std::string_view uf_names[] = {"UFRAME_NUM", "BENUTZER_NUM"};
        static constexpr std::string_view ut_names[] = {"UTOOL_NUM", "WKZ_NUM", "WERKZEUG_NUM"};
        for (auto n : uf_names) apply_assignment(t, n, frames_.uframe, by);
        for (auto n : ut_names) apply_assignment(t, n, frames_.utool, by);
        // System-variable forms select frames too; their value is not tracked here.
        if (t.find("$MNUFRAMENUM") != std::string_view::npos) set_unknown(frames_.uframe, {}, by);
        if (t.find("$MNUTOOLNUM") != std::string_view::npos) set_unknown(frames_.utool, {}, by);
    }

    static void set_unknown(std::array<ActiveFrame, max_motion_groups>& frames, std::optional<int> group,
                            const FrameSetter& by) {
        for (int g = 1; g <= max_motion_groups; ++g) {
            if (group && *group != g) continue;
            ActiveFrame& f = frames[static_cast<std::size_t>(g - 1)];
            f.state = ActiveFrame::State::Unknown;
            f.number = 0;
            f.set_by_line = by.mn_line;
            f.set_at_line = by.source_line;
        }
    }

    static void apply_assignment(std::string_view t, std::string_view keyword,
                                 std::array<ActiveFrame, max_motion_groups>& frames, const FrameSetter& by) {
        std::size_t at = 0;
        while ((at = t.find(keyword, at)) != std::string_view::npos) {
            const bool word_start = at == 0 || !(is_word(t[at - 1]) || t[at - 1] == '$');
            std::size_t i = at + keyword.size();
            at = i;
            if (!word_start || (i < t.size() && is_word(t[i]))) continue;
            std::optional<int> group;
            if (i < t.size() && t[i] == '[') {
                const std::size_t close = matching_bracket(t, i);
                if (close == std::string_view::npos) continue;
                const std::string_view inside = trim(t.substr(i + 1, close - i - 1));
                if (inside.size() > 2 && upper(inside[0]) == 'G' && upper(inside[1]) == 'P') {
                    group = parse_uint(inside.substr(2));
                }
                i = close + 1;
            }
            while (i < t.size() && is_blank(t[i])) ++i;
            if (i >= t.size() || t[i] != '=' || (i + 1 < t.size() && t[i + 1] == '=')) continue;
            ++i;
            std::size_t end = t.find(';', i);
            if (end == std::string_view::npos) end = t.size();
            std::string_view value = trim(t.substr(i, end - i));
            while (value.size() >= 2 && value.front() == '(' && value.back() == ')') {
                value = trim(value.substr(1, value.size() - 2));
            }
            const bool plain = at - keyword.size() == 0;  // the instruction itself is the assignment
            const auto literal = parse_uint(value);
            if (plain && literal) {
                for (int g = 1; g <= max_motion_groups; ++g) {
                    if (group && *group != g) continue;
                    ActiveFrame& f = frames[static_cast<std::size_t>(g - 1)];
                    f.state = ActiveFrame::State::Number;
                    f.number = *literal;
                    f.set_by_line = by.mn_line;
                    f.set_at_line = by.source_line;
                }
            } else {
                set_unknown(frames, group, by);
            }
        }
    }

    Program& prog_;
    std::string_view name_;
    Frames frames_;
};

// ---- /POS ------------------------------------------------------------------------------------

class PosParser {
public:
    /// `unterminated`: the file has no /END after /POS (the section runs to the end of the text).
    PosParser(Program& prog, std::string_view src, std::size_t begin, std::size_t end, std::size_t first_line,
              std::string_view name, bool unterminated)
        : prog_(prog), c_(src, begin, end, first_line, name), pos_line_(first_line - 1), unterminated_(unterminated) {}

    /// Parses /POS; returns the line number where it ends (that of its /END line).
    std::size_t run() {
        std::size_t piece_start = c_.pos();
        // every position has one "};": reserving for that many saves moving them as the vector grows
        std::size_t blocks = 0;
        for (std::size_t k = c_.find("};", piece_start); k != std::string_view::npos; k = c_.find("};", k + 2))
            ++blocks;
        prog_.positions.reserve(blocks);
        while (true) {
            c_.skip_ws();
            if (c_.at_end()) break;
            if (unterminated_ && is_cut_end_line(c_.rest())) {  // "/EN": the /END line cut short
                while (!c_.at_end()) c_.advance();
                break;
            }
            if (c_.peek() == '/') fail_header_in_pos();
            const std::size_t block_start = std::max(c_.line_start(), piece_start);
            // built in place (a Position is ~220 bytes); only the complete ones count in messages
            Position& p = prog_.positions.emplace_back();
            p.leading_raw.assign(c_.slice(piece_start, block_start));
            p.source_line = c_.line();
            try {
                parse_point(p, block_start);
            } catch (const Error&) {
                // a file cut short fails wherever the cut falls, on its last line: say so instead of what
                // was expected there
                if (unterminated_ && c_.rest().find_first_of("\r\n") == std::string_view::npos) {
                    while (!c_.at_end()) c_.advance();
                    fail_cut_inside(p);
                }
                throw;
            }
            piece_start = c_.pos();
            complete_ = prog_.positions.size();
        }
        if (unterminated_) fail_cut_after();
        prog_.pos_trailing_raw.assign(c_.slice(piece_start, c_.pos()));
        return c_.line();
    }

private:
    /// True for the start of an /END line cut short: "/", "/E", "/EN" (and blanks).
    static bool is_cut_end_line(std::string_view rest) noexcept {
        const std::string_view t = trim(rest);
        return !t.empty() && t.size() < 4 && std::string_view("/END").substr(0, t.size()) == t;
    }

    std::string last_complete_point() const {
        if (complete_ == 0) return "there is no complete point before it";
        const Position& last = prog_.positions[complete_ - 1];
        return detail::message("the last complete point is P[", last.number, "] (line ", last.source_line, ")");
    }

    [[noreturn]] void fail_cut_inside(const Position& p) const {
        const std::string point = header_done_ ? detail::message("P[", p.number, "]") : std::string("a point");
        c_.fail_cause(detail::message("the file ends inside ", point, " (begun at line ", p.source_line, "); ",
                                      last_complete_point(),
                                      ": the file was cut short (a controller closes every point with '};' and "
                                      "ends the program with /END) — copy it again from the controller"));
    }

    [[noreturn]] void fail_cut_after() const {
        if (prog_.positions.empty()) {
            c_.fail_cause(detail::message("the file ends after /POS (line ", pos_line_,
                                          ") without /END: it was cut short (a controller ends every program with "
                                          "/END) — copy it again from the controller"));
        }
        c_.fail_cause(detail::message("the file ends after P[", prog_.positions.back().number,
                                      "] without /END: it was cut short (a controller ends every program with /END), "
                                      "points after P[",
                                      prog_.positions.back().number,
                                      "] may be missing — copy it again from the controller"));
    }

    /// A section header where the next point or /END should be.
    [[noreturn]] void fail_header_in_pos() const {
        const std::string_view r = c_.rest();
        if (r.substr(0, 5) == "/PROG" && (r.size() == 5 || is_ws(r[5]))) {
            c_.fail_cause(detail::message("a second /PROG inside /POS (the program's /PROG is at line ",
                                          first_header_line(prog_, "/PROG"),
                                          ") with no /END before it: the file holds two programs joined together — "
                                          "split it into one file per program, each ending with /END"));
        }
        c_.fail("'P[<number>]{' starting a position, or /END",
                "/POS holds only points and ends with /END (application sections come before /MN)");
    }

    /// '};' is missing: the next point (or /END) starts where the groups of `p` should have ended.
    [[noreturn]] void fail_not_closed(const Position& p) const {
        std::string next = "/END";
        if (!c_.at_end()) {
            const std::string_view r = c_.rest();
            std::size_t k = 2;
            while (k < r.size() && is_digit(r[k])) ++k;
            next = detail::message(r.substr(0, k), "]");
        }
        c_.fail_cause(detail::message("P[", p.number, "] (line ", p.source_line,
                                      ") is not closed: '};' is missing before ", next, " (line ", c_.line(),
                                      "); a controller closes every point with '};' — the file was edited by hand or "
                                      "damaged: add the '};' line"));
    }

    void parse_point(Position& p, std::size_t block_start) {
        header_done_ = false;
        parse_header(p);
        header_done_ = true;
        check_defined_once(p);
        p.original_number = p.number;
        p.original_comment = p.comment;
        // header ends at the first group (or the closing brace)
        c_.skip_ws();
        std::size_t header_end = std::max(c_.line_start(), after_brace_);
        p.header_raw.assign(c_.slice(block_start, header_end));
        std::size_t group_start = header_end;
        while (true) {
            c_.skip_ws();
            if (c_.at_end()) fail_not_closed(p);
            if (c_.peek() == '}') {
                if (p.groups.empty())
                    c_.fail("'GP<n>:' starting the first motion group of P[" + std::to_string(p.number) + "]");
                break;
            }
            if (c_.peek() == 'P' && c_.peek(1) == '[') fail_not_closed(p);
            if (!(upper(c_.peek()) == 'G' && upper(c_.peek(1)) == 'P')) {
                c_.fail("'GP<n>:' starting a motion group, or '};' closing P[" + std::to_string(p.number) + "]");
            }
            PositionGroup& g = p.groups.emplace_back();  // in place: a PositionGroup is ~450 bytes
            group_start_ = group_start;
            parse_group(p, g);
            c_.skip_ws();
            const std::size_t group_end = std::max(c_.line_start(), last_token_end_);
            g.raw.assign(c_.slice(group_start, group_end));
            group_start = group_end;
        }
        // footer "};"
        c_.advance();  // '}'
        c_.skip_ws();
        if (!c_.accept(';')) c_.fail("';' after '}' closing P[" + std::to_string(p.number) + "]");
        c_.finish_line();
        p.footer_raw.assign(c_.slice(group_start, c_.pos()));
    }

    /// Refuses a point number defined twice. Controllers write the points in ascending order, and a
    /// number above every one before cannot repeat one: the numbers are indexed (a hash map) only
    /// from the first point that is not above all before it.
    void check_defined_once(const Position& p) {
        if (!indexed_ && p.number > max_number_) {
            max_number_ = p.number;
            return;
        }
        if (!indexed_) {
            seen_.reserve(2 * complete_ + 16);
            for (std::size_t k = 0; k < complete_; ++k) {
                seen_.emplace(prog_.positions[k].number, prog_.positions[k].source_line);
            }
            indexed_ = true;
        }
        if (auto [it, inserted] = seen_.emplace(p.number, p.source_line); !inserted) {
            c_.fail_cause_at(
                p.source_line, 1,
                detail::message("P[", p.number, "] is defined twice, at lines ", it->second, " and ", p.source_line,
                                ": a controller writes each point once (the file was merged or edited "
                                "by hand); give one of them another number, and its motions too"));
        }
    }

    void parse_header(Position& p) {
        if (!(c_.peek() == 'P' && c_.peek(1) == '[')) c_.fail("'P[<number>]{' starting a position, or /END");
        c_.advance();
        c_.advance();
        c_.skip_blanks();
        const std::size_t num_col = c_.column();
        const std::size_t a = c_.pos();
        c_.skip_in_line(c_.span(is_digit));
        const auto number = parse_uint(c_.slice(a, c_.pos()));
        if (!number || *number < 1) {
            c_.fail_at(c_.line(), num_col, "a point number (1 or more)",
                       a == c_.pos() ? c_.found() : quote_excerpt(c_.slice(a, c_.pos())));
        }
        p.number = *number;
        c_.skip_blanks();
        if (c_.accept(':')) {
            c_.skip_blanks();
            if (c_.accept('"')) {
                const std::size_t s = c_.pos();
                while (!c_.at_end() && c_.peek() != '"' && c_.peek() != '\r' && c_.peek() != '\n') c_.advance();
                if (c_.peek() != '"') c_.fail("'\"' closing the comment of P[" + std::to_string(p.number) + "]");
                p.comment.emplace(c_.slice(s, c_.pos()));
                c_.advance();
            } else {
                const std::size_t s = c_.pos();
                while (!c_.at_end() && c_.peek() != ']' && c_.peek() != '\r' && c_.peek() != '\n') c_.advance();
                p.comment.emplace(trim_right(c_.slice(s, c_.pos())));
            }
            c_.skip_blanks();
        }
        if (!c_.accept(']')) c_.fail("']' closing P[" + std::to_string(p.number));
        c_.skip_blanks();
        if (!c_.accept('{')) c_.fail("'{' after P[" + std::to_string(p.number) + "]");
        after_brace_ = c_.pos();
    }

    std::optional<int> parse_frame_number(std::string_view which, int point) {
        c_.skip_blanks();
        if (upper(c_.peek()) == 'F' && !is_word(c_.peek(1))) {
            c_.advance();
            return std::nullopt;
        }
        const std::size_t col = c_.column();
        const std::size_t a = c_.pos();
        c_.skip_in_line(c_.span(is_digit));
        const auto v = parse_uint(c_.slice(a, c_.pos()));
        if (!v) {
            c_.fail_at(c_.line(), col, detail::message("a ", which, " number or F"),
                       a == c_.pos() ? c_.found() : quote_excerpt(c_.slice(a, c_.pos())),
                       detail::message("P[", point, "] gives ", which, " as a number (0 and up) or F when untaught"));
        }
        return v;
    }

    void expect_keyword(std::string_view kw, int point) {
        const auto m = c_.mark();
        const std::string_view w = c_.word();
        if (!iequals(w, kw)) {
            c_.fail_at(m, detail::message("'", kw, " :'"),
                       detail::message("each group of P[", point, "] starts 'UF : i, UT : k,'"));
        }
    }

    /// Parses the group at the cursor into `g`, the last of p.groups.
    void parse_group(const Position& p, PositionGroup& g) {
        g.source_line = c_.line();
        c_.advance();  // G
        c_.advance();  // P
        const std::size_t col = c_.column();
        const std::size_t a = c_.pos();
        c_.skip_in_line(c_.span(is_digit));
        const auto gp = parse_uint(c_.slice(a, c_.pos()));
        if (!gp || *gp < 1 || *gp > max_motion_groups) {
            c_.fail_at(c_.line(), col, "a group number 1..5 after GP",
                       a == c_.pos() ? c_.found() : quote_excerpt(c_.slice(a, c_.pos())));
        }
        g.group = *gp;
        if (std::any_of(p.groups.begin(), p.groups.end() - 1,
                        [&](const PositionGroup& other) { return other.group == g.group; })) {
            c_.fail_at(c_.line(), col, "each group once per position", detail::message("GP", g.group, " again"),
                       detail::message("P[", p.number, "] lists GP", g.group, " twice"));
        }
        c_.skip_blanks();
        if (!c_.accept(':')) c_.fail("':' after GP" + std::to_string(g.group));
        c_.skip_ws();
        expect_keyword("UF", p.number);
        c_.skip_blanks();
        c_.expect(':', "':' after UF");
        g.uframe = parse_frame_number("UF", p.number);
        c_.skip_blanks();
        c_.expect(',', "',' after the UF number");
        c_.skip_ws();
        expect_keyword("UT", p.number);
        c_.skip_blanks();
        c_.expect(':', "':' after UT");
        g.utool = parse_frame_number("UT", p.number);
        c_.skip_blanks();
        last_token_end_ = c_.pos();
        if (c_.accept(',')) last_token_end_ = c_.pos();
        c_.skip_ws();
        // optional CONFIG : '...'  (keyword as found: CONFIG, KONFIG, ...)
        g.has_config = false;
        if (is_alpha(c_.peek())) {
            const PosCursor saved = c_;
            const std::string_view kw = c_.word();
            c_.skip_blanks();
            if (!axis_name(kw) && c_.peek() == ':') {
                c_.advance();
                c_.skip_blanks();
                c_.expect('\'', "''' opening the CONFIG text");
                const std::size_t s = c_.pos();
                c_.skip_in_line(c_.span([](char ch) { return ch != '\'' && ch != '\r' && ch != '\n'; }));
                if (c_.peek() != '\'') c_.fail("''' closing the CONFIG text");
                if (kw != g.config_keyword) g.config_keyword.assign(kw);
                g.config_text.assign(c_.slice(s, c_.pos()));
                g.has_config = true;
                parse_config(g);
                c_.advance();
                c_.skip_blanks();
                last_token_end_ = c_.pos();
                if (c_.accept(',')) last_token_end_ = c_.pos();
            } else {
                c_ = saved;
            }
        }
        parse_values(p, g);
        g.taught = g.taught && g.uframe.has_value() && g.utool.has_value();
        g.original = static_cast<const GroupValues&>(g);
    }

    /// g.config and g.config_parsed from g.config_text. A program has few distinct CONFIG texts
    /// ("N U T, 0, 0, 0" in most points): the last ones parsed are kept, so most points only compare.
    void parse_config(PositionGroup& g) {
        for (const ParsedConfig& c : configs_) {
            if (c.used && c.text == g.config_text) {
                g.config = c.config;
                g.config_parsed = c.parsed;
                return;
            }
        }
        try {
            g.config = Config::parse(g.config_text);
            g.config_parsed = true;
        } catch (const Error&) {
            g.config_parsed = false;  // kept and written as found
        }
        ParsedConfig& slot = configs_[next_config_++ % configs_.size()];
        slot.text = g.config_text;
        slot.config = g.config;
        slot.parsed = g.config_parsed;
        slot.used = true;
    }

    void parse_values(const Position& p, PositionGroup& g) {
        std::array<bool, 6> have{};
        int n_cart = 0;
        bool any = false;
        bool joint = false;
        bool stars = false;
        std::optional<bool> prefixed;
        while (true) {
            const std::size_t line_before = c_.line();
            c_.skip_ws();
            const bool new_line = c_.line() != line_before;
            if (c_.at_end() || c_.peek() == '}' || (c_.peek() == 'P' && c_.peek(1) == '[') ||
                (upper(c_.peek()) == 'G' && upper(c_.peek(1)) == 'P' && is_digit(c_.peek(2)))) {
                if (!any)
                    c_.fail(detail::message("the values of GP", g.group, " of P[", p.number, "] (X = ... or J1= ...)"));
                break;
            }
            // Values are separated by ',' — or by a line end alone: controllers write no ',' after
            // "R = ******** deg" before the untaught extended axes "E1 = ********  mm" on the next line.
            if (any && !comma_ && !new_line) {
                c_.fail(detail::message("',' before the next value, or the next 'GP<n>:' / '};' of P[", p.number, "]"));
            }
            const auto name_mark = c_.mark();
            const std::string_view w = c_.word();
            const auto ax = axis_name(w);
            if (!ax) {
                c_.fail_at(name_mark, "an axis name (X Y Z W P R, J1..J9 or E1..E3)",
                           detail::message("in GP", g.group, " of P[", p.number, "]"));
            }
            if (ax->kind == AxisKind::Cartesian) {
                if (joint) {
                    c_.fail_at(name_mark, "a joint value J<n> or E<n> (this group is joint)");
                }
                if (prefixed && *prefixed != ax->prefixed) {
                    c_.fail_at(name_mark, "the same naming for all six Cartesian values");
                }
                prefixed = ax->prefixed;
                if (have[static_cast<std::size_t>(ax->index)]) {
                    c_.fail_at(name_mark, "each of X Y Z W P R once",
                               detail::message("GP", g.group, " of P[", p.number, "] repeats it"));
                }
                if (!g.extended_axes.empty()) {
                    c_.fail_at(name_mark, "X Y Z W P R before the extended axes E1..E3");
                }
            } else if (ax->kind == AxisKind::Joint) {
                if (n_cart > 0) {
                    c_.fail_at(name_mark, "a Cartesian value X Y Z W P R or E<n> (this group is Cartesian)");
                }
                if (!g.extended_axes.empty()) {
                    c_.fail_at(name_mark, "joints J1..J9 before the extended axes E1..E3");
                }
                if (ax->index != static_cast<int>(g.joints.size()) + 1) {
                    c_.fail_at(name_mark, detail::message("J", g.joints.size() + 1),
                               "joints are written J1, J2, ... in order");
                }
                joint = true;
            } else {
                if (ax->index != static_cast<int>(g.extended_axes.size()) + 1) {
                    c_.fail_at(name_mark, detail::message("E", g.extended_axes.size() + 1),
                               "extended axes are written E1, E2, E3 in order");
                }
            }
            c_.skip_blanks();
            if (!c_.accept('=')) c_.fail(detail::message("'=' after ", w));
            {
                // where the value's field starts in the group's raw text, for the writer
                const std::size_t at = c_.pos() - group_start_;
                const int slot = ax->kind == AxisKind::Extended ? 8 + ax->index
                                 : ax->kind == AxisKind::Joint  ? ax->index - 1
                                                                : ax->index;
                if (slot >= 0 && slot < 12) {
                    g.value_fields[static_cast<std::size_t>(slot)] = at < 256 ? static_cast<std::uint8_t>(at) : 0;
                }
            }
            c_.skip_blanks();
            // value: a number or ******** (any value of any group may be untaught)
            const std::size_t val_line = c_.line();
            const std::size_t val_col = c_.column();
            double value = 0.0;
            bool untaught = false;
            std::string_view value_text;
            if (c_.peek() == '*') {
                c_.skip_in_line(c_.span([](char ch) { return ch == '*'; }));
                untaught = true;
            } else {
                const std::size_t a = c_.pos();
                c_.skip_in_line(c_.span([](char ch) { return is_digit(ch) || ch == '.' || ch == '-' || ch == '+'; }));
                const std::string_view num = c_.slice(a, c_.pos());
                value_text = num;
                if (c_.peek() == ',' && is_digit(c_.peek(1))) fail_decimal_comma(a, val_line, val_col);
                bool parsed = false;
                if ((c_.peek() == 'E' || c_.peek() == 'e') && !num.empty() &&
                    (is_digit(c_.peek(1)) || ((c_.peek(1) == '+' || c_.peek(1) == '-') && is_digit(c_.peek(2))))) {
                    // exponent notation (offline tools write "-4.710107e-01"): kept verbatim, and a
                    // changed value is written in the same notation (docs/fanuc-ls.md)
                    c_.skip_in_line(c_.peek(1) == '+' || c_.peek(1) == '-' ? 2 : 1);
                    c_.skip_in_line(c_.span(is_digit));
                    value_text = c_.slice(a, c_.pos());
                    parsed = parse_ls_number(value_text, value);
                } else {
                    parsed = parse_number(num, value);
                }
                if (!parsed) {
                    if (num.empty()) {
                        c_.fail_at(
                            val_line, val_col,
                            detail::message("a number or ******** for ", w, " of GP", g.group, " of P[", p.number, "]"),
                            c_.found(),
                            detail::message(w,
                                            " has no value: a controller writes a number (550.000, -.063) "
                                            "or ******** for an untaught value"));
                    }
                    c_.fail_at(val_line, val_col, detail::message("a number or ******** for ", w),
                               quote_excerpt(value_text), "values are written like 550.000, -.063 or ********");
                }
            }
            c_.skip_blanks();
            const auto unit_mark = c_.mark();
            const std::string_view unit_word = c_.word();
            AxisUnit unit = AxisUnit::Mm;
            // "mm" or "deg" in any case (compared by hand: this runs for every value)
            if (unit_word.size() == 2 && upper(unit_word[0]) == 'M' && upper(unit_word[1]) == 'M') {
                unit = AxisUnit::Mm;
            } else if (unit_word.size() == 3 && upper(unit_word[0]) == 'D' && upper(unit_word[1]) == 'E' &&
                       upper(unit_word[2]) == 'G') {
                unit = AxisUnit::Deg;
            } else {
                c_.fail_at(unit_mark, detail::message("the unit mm or deg after the value of ", w));
            }
            // A value no controller holds (beyond ±1e6 mm or deg) is refused here, at its line and
            // column, not later by whatever uses the point (the writer, an edit, the kinematics).
            if (!untaught && !(std::abs(value) <= tol::max_length_mm)) {
                static_assert(tol::max_length_mm == 1e6 && tol::max_angle_deg == 1e6, "update the message");
                const std::string_view unit_name = unit == AxisUnit::Mm ? "mm" : "deg";
                c_.fail_at(
                    val_line, val_col,
                    detail::message("a value of ", w, " of GP", g.group, " of P[", p.number, "] within ±1e+06 ",
                                    unit_name),
                    quote_excerpt(value_text),
                    detail::message("no controller holds a value beyond the plausibility limit of ±1e+06 ", unit_name,
                                    " (", unit == AxisUnit::Mm ? "tol::max_length_mm" : "tol::max_angle_deg",
                                    "): check the program or tool that wrote this file"));
            }
            if (ax->kind == AxisKind::Cartesian) {
                const bool want_mm = ax->index < 3;
                if ((unit == AxisUnit::Mm) != want_mm) {
                    c_.fail_at(unit_mark, detail::message("the unit ", want_mm ? "mm" : "deg", " for ", w));
                }
                const double v = untaught ? 0.0 : value;
                switch (ax->index) {
                    case 0: g.xyzwpr.x = v; break;
                    case 1: g.xyzwpr.y = v; break;
                    case 2: g.xyzwpr.z = v; break;
                    case 3: g.xyzwpr.w = v; break;
                    case 4: g.xyzwpr.p = v; break;
                    default: g.xyzwpr.r = v; break;
                }
                have[static_cast<std::size_t>(ax->index)] = true;
                g.untaught_xyzwpr[static_cast<std::size_t>(ax->index)] = untaught;
                ++n_cart;
            } else if (ax->kind == AxisKind::Joint) {
                g.joints.push_back(AxisValue{untaught ? 0.0 : value, unit, untaught});
            } else {
                g.extended_axes.push_back(AxisValue{untaught ? 0.0 : value, unit, untaught});
            }
            stars = stars || untaught;
            any = true;
            c_.skip_blanks();
            last_token_end_ = c_.pos();
            comma_ = c_.accept(',');
            if (comma_) last_token_end_ = c_.pos();
        }
        if (joint) {
            g.representation = Representation::Joint;
        } else {
            g.representation = Representation::Cartesian;
            if (n_cart != 6) {
                static constexpr std::string_view names = "XYZWPR";
                std::string missing;
                for (std::size_t k = 0; k < 6; ++k) {
                    if (!have[k]) {
                        if (!missing.empty()) missing += ", ";
                        missing += names[k];
                    }
                }
                c_.fail(detail::message("X, Y, Z, W, P and R in GP", g.group, " of P[", p.number, "]"),
                        "missing " + missing);
            }
            if (prefixed && *prefixed) g.name_prefix = "R";
        }
        g.taught = !stars;
        comma_ = false;
    }

    /// The number-like text at offset `a`: digits, signs, '.', ',' and an exponent ("295,983", "1.2E+03").
    std::string_view number_token(std::size_t a) const {
        const std::string_view all = c_.slice(a, c_.pos() + c_.rest().size());
        std::size_t k = 0;
        while (k < all.size() && (is_digit(all[k]) || all[k] == '.' || all[k] == ',' || all[k] == '-' ||
                                  all[k] == '+' || all[k] == 'E' || all[k] == 'e')) {
            ++k;
        }
        return all.substr(0, k);
    }

    [[noreturn]] void fail_decimal_comma(std::size_t a, std::size_t line, std::size_t column) const {
        std::string_view token = number_token(a);
        while (!token.empty() && token.back() == ',') token.remove_suffix(1);
        std::string fixed;
        const bool thousands = token.find('.') != std::string_view::npos && token.find('.') < token.rfind(',');
        for (char ch : token) {
            if (ch == '.' && thousands) continue;
            fixed += ch == ',' ? '.' : ch;
        }
        c_.fail_cause_at(line, column,
                         detail::message("decimal comma in '", token, "': FANUC writes a point (", fixed,
                                         "); the file was saved by a program that writes decimal commas (a "
                                         "spreadsheet, or an editor set to a German or French locale) — copy it "
                                         "again from the controller, or replace the decimal commas in /POS by points"));
    }

    Program& prog_;
    PosCursor c_;
    std::size_t group_start_ = 0;  ///< offset of the raw text of the group being parsed
    std::size_t pos_line_ = 0;     ///< the line of "/POS"
    bool unterminated_ = false;
    bool header_done_ = false;
    std::size_t complete_ = 0;                   ///< the positions read to their "};"
    int max_number_ = 0;                         ///< the largest point number so far (while not indexed_)
    bool indexed_ = false;                       ///< seen_ holds every point number read
    std::unordered_map<int, std::size_t> seen_;  ///< point number → its line (once indexed_)
    struct ParsedConfig {
        std::string text;
        Config config;
        bool parsed = false;
        bool used = false;
    };
    std::array<ParsedConfig, 8> configs_{};  ///< CONFIG texts parsed last (parse_config)
    std::size_t next_config_ = 0;
    std::size_t after_brace_ = 0;
    std::size_t last_token_end_ = 0;
    bool comma_ = false;
};

// ---- /MN and /POS together -------------------------------------------------------------------

/// Where /POS is in the text (parse_ls finds it while it reads the sections).
struct PosSection {
    std::size_t begin = 0;       ///< the first byte after the "/POS" line
    std::size_t end = 0;         ///< the "/END" line (or the end of the text)
    std::size_t first_line = 0;  ///< the line of `begin`
    bool unterminated = false;   ///< no /END: the text ends in /POS
};

/// Texts from this size on parse /MN and /POS on two threads (when the machine has two cores): a
/// 100,000-point program is 22 MB; below 1 MiB (about 4,500 points) the thread costs more than it saves.
constexpr std::size_t parallel_min_bytes = std::size_t{1} << 20;

/// Parses /MN (MnParser) and /POS (PosParser) of `prog`; returns the line of the /END line.
///
/// Once the sections are known the two are independent: MnParser fills mn_lines and instructions,
/// PosParser positions and pos_trailing_raw. For a large text /POS is parsed on a second thread into
/// a Program of its own, then moved in. The result and the errors are those of one thread: the
/// error of /MN wins over that of /POS (file order), whichever thread finishes first.
std::size_t parse_mn_and_pos(Program& prog, std::string_view text, std::string_view name, const PosSection& pos) {
    const auto parse_pos = [&](Program& into) {
        return PosParser(into, text, pos.begin, pos.end, pos.first_line, name, pos.unterminated).run();
    };
    if (text.size() >= parallel_min_bytes && std::thread::hardware_concurrency() >= 2) {
        Program pos_part;
        pos_part.sections = prog.sections;  // PosParser's messages name the /PROG line
        std::size_t end_line = 0;
        std::exception_ptr pos_error;
        std::thread worker;
        try {
            worker = std::thread([&] {
                try {
                    end_line = parse_pos(pos_part);
                } catch (...) {
                    pos_error = std::current_exception();
                }
            });
        } catch (const std::system_error&) {
            // no thread to be had: one thread does both, below
        }
        if (worker.joinable()) {
            std::exception_ptr mn_error;
            try {
                MnParser(prog, name).run();
            } catch (...) {
                mn_error = std::current_exception();
            }
            worker.join();
            if (mn_error) std::rethrow_exception(mn_error);
            if (pos_error) std::rethrow_exception(pos_error);
            prog.positions = std::move(pos_part.positions);
            prog.pos_trailing_raw = std::move(pos_part.pos_trailing_raw);
            return end_line;
        }
    }
    MnParser(prog, name).run();
    return parse_pos(prog);
}

}  // namespace

// ---- public --------------------------------------------------------------------------------

Program parse_ls(std::string_view text, std::string_view name_for_errors) {
    Program prog;
    prog.source_name = std::string(name_for_errors);
    const std::string_view name = name_for_errors;
    refuse_utf16(text, name);
    LineScanner scanner(text);
    RawLine line;
    Section current = Section::None;
    std::size_t pos_begin = 0;
    std::size_t pos_first_line = 0;
    std::size_t pos_end = 0;
    bool pos_unterminated = false;
    std::size_t end_sections_from = 0;  // prog.sections from /END on
    bool first = true;
    while (scanner.next(line)) {
        if (current == Section::End) {
            prog.end_lines.push_back(to_text_line(line));
            continue;
        }
        std::string_view t = line.text;
        if (first && t.substr(0, utf8_bom.size()) == utf8_bom) t.remove_prefix(utf8_bom.size());
        first = false;
        const HeaderLine h = header_of(t);
        if (h.kind == HeaderKind::None || (h.kind == HeaderKind::Slashed && current == Section::Appl)) {
            switch (current) {
                case Section::None:
                    if (!trim(t).empty()) refuse_start(name, line.number, t);
                    prog.prog_lines.push_back(to_text_line(line));
                    break;
                case Section::Prog: prog.prog_lines.push_back(to_text_line(line)); break;
                case Section::Attr: prog.attr_lines.push_back(to_text_line(line)); break;
                case Section::Appl: prog.appl_lines.push_back(to_text_line(line)); break;
                case Section::Mn: push_mn_line(prog.mn_lines, line); break;
                case Section::Pos: break;  // parsed from the bytes below
                case Section::End: break;
            }
            continue;
        }
        if (h.kind == HeaderKind::Slashed) {
            if (current == Section::None) refuse_start(name, line.number, t);
            parse_fail(name, line.number, 1, expected_after(current), quote_excerpt(t),
                       "a line that starts with '/' and a word is a section header; sections come in the order "
                       "/PROG, /ATTR, /APPL, /MN, /POS, /END");
        }
        check_section_order(prog, name, current, h, line.number, t);
        prog.sections.push_back(SectionHeader{std::string(h.name), line.number, h.kind == HeaderKind::Known});
        if (current == Section::Pos) pos_end = line.offset;
        current = h.section;
        switch (h.section) {
            case Section::Prog: {
                prog.prog_lines.push_back(to_text_line(line));
                std::string_view rest = t.substr(5);
                rest = trim(rest);
                std::size_t k = 0;
                while (k < rest.size() && !is_blank(rest[k])) ++k;
                prog.name = std::string(rest.substr(0, k));
                prog.subtype = std::string(trim(rest.substr(k)));
                if (prog.name.empty()) {
                    parse_fail(name, line.number, t.size() + 1, "a program name after /PROG", "the end of the line");
                }
                break;
            }
            case Section::Attr: prog.attr_lines.push_back(to_text_line(line)); break;
            case Section::Appl: prog.appl_lines.push_back(to_text_line(line)); break;
            case Section::Mn: {
                // one entry per line up to /POS (or the end): reserved, so that the ~100-byte
                // entries are not moved as the vector grows (a hint: "/POS" in a comment only stops it early)
                const std::size_t stop = std::min(text.find("/POS", line.offset), text.size());
                prog.mn_lines.reserve(count_line_ends(text.substr(line.offset, stop - line.offset)) + 1);
                push_mn_line(prog.mn_lines, line);
                break;
            }
            case Section::Pos: {
                prog.pos_lines.push_back(to_text_line(line));
                pos_begin = line.offset + line.text.size() + line.eol.size();
                pos_first_line = line.number + 1;
                // /POS holds only positions: go straight to its /END line (PosParser reads the bytes);
                // without /END the section runs to the end of the text, and PosParser says where it was cut
                std::size_t end = find_end_header(text, pos_begin);
                if (end == std::string_view::npos) {
                    end = text.size();
                    pos_end = end;
                    pos_unterminated = true;
                }
                // its lines are counted by PosParser, which reads them anyway: the lines from /END on
                // are numbered from pos_first_line here and moved on when it has (below)
                scanner.skip_to(end, 0);
                end_sections_from = prog.sections.size();
                break;
            }
            case Section::End: prog.end_lines.push_back(to_text_line(line)); break;
            case Section::None: break;
        }
    }
    if (current == Section::None) {
        parse_fail(name, scanner.lines_read() + 1, 1, expected_after(current), "the end of the file",
                   "the text is empty");
    }
    if (current != Section::End && !pos_unterminated) {
        // where the text ends: after the last line end, or at the end of a last line without one
        const bool open_line = line.eol.empty();
        parse_fail(name, open_line ? line.number : line.number + 1, open_line ? line.text.size() + 1 : 1,
                   expected_after(current), "the end of the file",
                   detail::message("the file ends in ", section_name(current), " (its last line is line ", line.number,
                                   ", ", quote_excerpt(line.text),
                                   ") without /END: it was cut short (a controller ends every program with /END) — "
                                   "copy it again from the controller"));
    }
    parse_attributes(prog);
    if (prog.pos_lines.empty()) {
        MnParser(prog, name).run();
        return prog;
    }
    const std::size_t end_line =
        parse_mn_and_pos(prog, text, name, PosSection{pos_begin, pos_end, pos_first_line, pos_unterminated});
    // the /END line was numbered as if /POS had no lines after its header
    const std::size_t pos_lines = end_line - pos_first_line;
    for (auto& l : prog.end_lines) l.source_line += pos_lines;
    for (std::size_t k = end_sections_from; k < prog.sections.size(); ++k) prog.sections[k].source_line += pos_lines;
    return prog;
}

namespace {

/// "314572800 bytes (300 MiB)", "4096 bytes": a size for messages.
std::string size_text(std::uintmax_t bytes) {
    const std::uintmax_t mib = std::uintmax_t{1} << 20;
    if (bytes < mib) return detail::message(bytes, " bytes");
    return detail::message(bytes, " bytes (", (bytes + mib / 2) / mib, " MiB)");
}

/// The bytes of the file, at most `max_bytes` of them (read_ls).
std::string read_bytes(const std::filesystem::path& path, std::uintmax_t max_bytes) {
    std::error_code ec;
    const auto status = std::filesystem::status(path, ec);
    if (!ec && std::filesystem::is_directory(status)) {
        detail::fail(ErrorCode::IoError, "cannot read '", path.string(), "': it is a directory, not an .LS file");
    }
    const bool regular = !ec && std::filesystem::is_regular_file(status);
    std::error_code size_ec;
    const std::uintmax_t size = regular ? std::filesystem::file_size(path, size_ec) : 0;
    const auto too_large = [&](const std::string& found) {
        detail::fail(ErrorCode::ResourceLimit, "cannot read '", path.string(), "': ", found, "; read_ls reads at most ",
                     size_text(max_bytes),
                     ", by default fanuc::max_ls_file_bytes; controller programs are a few MB: check that this is the",
                     " .LS program you mean (not a device, a disk image or a log), or split the program");
    };
    if (regular && !size_ec && size > max_bytes) too_large("it holds " + size_text(size));
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        detail::fail(ErrorCode::IoError, "cannot open '", path.string(), "' for reading: ", std::strerror(errno),
                     "; check the path and the permissions");
    }
    // in blocks into a string reserved to the file's size (a hint only: the loop reads to the end,
    // and a file that grows while it is read, a device or a pipe stops at the limit); an
    // istreambuf_iterator took a character at a time (9 % of `cellframe ls info`'s instructions)
    std::string text;
    if (regular && !size_ec) text.reserve(static_cast<std::size_t>(size));
    std::array<char, 1 << 16> block{};
    while (in) {
        in.read(block.data(), static_cast<std::streamsize>(block.size()));
        const auto n = static_cast<std::size_t>(in.gcount());
        // checked before appending: the text never holds more than the limit
        if (n > max_bytes - text.size()) {
            too_large(regular ? "it grew beyond the limit while it was read"
                              : "it is not a regular file (a device or a pipe) and gives more bytes than the limit");
        }
        text.append(block.data(), n);
    }
    if (in.bad()) {
        detail::fail(ErrorCode::IoError, "reading '", path.string(), "' failed: ", std::strerror(errno));
    }
    return text;
}

}  // namespace

Program read_ls(const std::filesystem::path& path, std::uintmax_t max_bytes) {
    try {
        Program prog = parse_ls(read_bytes(path, max_bytes), path.string());
        prog.source_path = path;
        return prog;
    } catch (const std::bad_alloc&) {
        // the text and the partial program are freed by now: the message has memory to be built
        std::error_code ec;
        const std::uintmax_t size = std::filesystem::file_size(path, ec);
        detail::fail(ErrorCode::ResourceLimit, "out of memory while reading '", path.string(), "'",
                     ec ? std::string() : " (" + size_text(size) + ")",
                     ": the program does not fit into the memory this process may use; free memory (or raise the",
                     " process's limit, ulimit -v) and try again");
    }
}

}  // namespace cellframe::fanuc
