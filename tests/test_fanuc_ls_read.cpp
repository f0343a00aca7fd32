// What the .LS reader accepts from controllers and what it refuses (include/cellframe/fanuc/ls.hpp,
// src/fanuc/ls_read.cpp; docs/fanuc-ls.md sections 1, 2 and 5): repeated and empty application
// sections, unknown sections, /MN printed without line numbers, "********" in any value of any
// group — each read, kept byte for byte and edited without touching what did not move — and
// damaged files (decimal commas, files cut short, a point without "};", a point defined twice,
// UTF-16 or binary bytes) refused with line, column and the cause.
// Fixtures: tests/data/ls/*.ls (read), tests/data/ls/damaged/*.ls (refused).

#include <cellframe/fanuc/ls.hpp>
#include <cellframe/fanuc/ls_edit.hpp>

#include "cellframe_test.hpp"
#include "ls_test_support.hpp"

#include <algorithm>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <set>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace fs = std::filesystem;
using namespace cellframe;
using namespace cellframe::fanuc;
using cellframe::testing::default_seed;
using cellframe::testing::fixture;
using cellframe::testing::ls_data_dir;
using cellframe::testing::read_bytes;
using cellframe::testing::split_lines;

namespace {

fs::path data_dir() { return ls_data_dir(); }
fs::path damaged(const std::string& name) { return data_dir() / "damaged" / name; }

/// Every tests/data/ls/*.ls, sorted (the damaged files are in a subdirectory).
std::vector<std::string> fixture_names() {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(data_dir())) {
        if (e.is_regular_file() && e.path().extension() == ".ls") names.push_back(e.path().filename().string());
    }
    std::sort(names.begin(), names.end());
    return names;
}

/// The ParseError message parse_ls gives for `text`, or "" (with a test failure) when it reads.
std::string parse_error(std::string_view text, std::string_view name) {
    try {
        (void)parse_ls(text, name);
    } catch (const Error& e) {
        EXPECT_EQ(e.code(), ErrorCode::ParseError) << e.what();
        return e.what();
    }
    ADD_FAILURE() << "no error for " << name;
    return "";
}

/// The lines that differ between two texts of the same line count.
std::vector<std::string> changed_lines(const std::string& before, const std::string& after) {
    const auto a = split_lines(before);
    const auto b = split_lines(after);
    EXPECT_EQ(a.size(), b.size());
    std::vector<std::string> out;
    for (std::size_t i = 0; i < std::min(a.size(), b.size()); ++i) {
        if (a[i] != b[i]) out.push_back(b[i]);
    }
    return out;
}

std::vector<std::string> section_names(const Program& prog) {
    std::vector<std::string> names;
    for (const auto& s : prog.sections) names.push_back(s.name);
    return names;
}

const PositionGroup& group(const Program& prog, int point, int gp) {
    const Position* p = prog.find_position(point);
    EXPECT_NE(p, nullptr) << "P[" << point << "]";
    const PositionGroup* g = p->group(gp);
    EXPECT_NE(g, nullptr) << "P[" << point << "] GP" << gp;
    return *g;
}

bool all_of(const std::array<bool, 6>& flags, bool v) {
    return std::all_of(flags.begin(), flags.end(), [v](bool f) { return f == v; });
}

const std::string head = "/PROG  T\n/ATTR\nDEFAULT_GROUP\t= 1,*,*,*,*;\n/MN\n   1:J P[1] 100% FINE    ;\n/POS\n";

std::string program_with(const std::string& pos_body) { return head + pos_body + "/END\n"; }

const std::string taught_p1 =
    "P[1]{\n   GP1:\n\tUF : 1, UT : 1,\t\tCONFIG : 'N U T, 0, 0, 0',\n"
    "\tX =   100.000  mm,\tY =   200.000  mm,\tZ =   300.000  mm,\n"
    "\tW =   180.000 deg,\tP =     0.000 deg,\tR =    90.000 deg\n};\n";

}  // namespace

// ---- every fixture ------------------------------------------------------------------------------

TEST(LsRead, EveryFixtureReadsAndRoundTripsByteForByte) {
    const std::vector<std::string> names = fixture_names();
    for (const char* expected : {"appl_repeated.ls", "appl_sections.ls", "unknown_section.ls", "untaught_extended.ls",
                                 "unnumbered_mn.ls", "basic_cartesian.ls", "untaught.ls"}) {
        EXPECT_NE(std::find(names.begin(), names.end(), expected), names.end()) << expected << " not found";
    }
    ASSERT_GE(names.size(), 18u);
    for (const auto& name : names) {
        SCOPED_TRACE(name);
        const std::string bytes = read_bytes(fixture(name));
        Program prog = parse_ls(bytes, name);
        EXPECT_EQ(to_ls_text(prog), bytes);
        // the identity shift of every point (INC and RX..RR included) changes no byte
        PointSelection all;
        all.include_incremental = true;
        all.include_prefixed_names = true;
        all.all_frames = true;  // every UF of the fixture, the same identity in each
        (void)shift(prog, Pose::identity(), all);
        EXPECT_EQ(to_ls_text(prog), bytes);
    }
}

namespace {

/// The lines of `text` split at LF, CRLF and lone CR (line k at index k - 1).
std::vector<std::string> physical_lines(std::string_view text) {
    std::vector<std::string> lines;
    std::size_t start = 0;
    for (std::size_t i = 0; i < text.size(); ++i) {
        if (text[i] != '\n' && text[i] != '\r') continue;
        lines.emplace_back(text.substr(start, i - start));
        if (text[i] == '\r' && i + 1 < text.size() && text[i + 1] == '\n') ++i;
        start = i + 1;
    }
    if (start < text.size()) lines.emplace_back(text.substr(start));
    return lines;
}

}  // namespace

TEST(LsRead, LineNumbersAfterPosAreTheFilesLines) {
    // /POS is read by its own parser, which counts its lines: the /END line and those after it
    // are numbered from that count; checked against a plain split, in every line-end style
    std::vector<std::pair<std::string, std::string>> texts;
    for (const auto& name : fixture_names()) texts.emplace_back(name, read_bytes(fixture(name)));
    const std::string lf =
        program_with(taught_p1 + "\n" + taught_p1.substr(0, 2) + "2" + taught_p1.substr(3)) + "after /END\n\nlast line";
    for (const char* eol : {"\n", "\r\n", "\r"}) {
        std::string t;
        for (char ch : lf) t += ch == '\n' ? std::string(eol) : std::string(1, ch);
        texts.emplace_back(std::string("eol ") + (eol[0] == '\r' ? (eol[1] ? "CRLF" : "CR") : "LF"), t);
    }
    for (const auto& [name, text] : texts) {
        SCOPED_TRACE(name);
        const Program prog = parse_ls(text, name);
        const std::vector<std::string> lines = physical_lines(text);
        for (const SectionHeader& h : prog.sections) {
            ASSERT_GE(h.source_line, 1u);
            ASSERT_LE(h.source_line, lines.size());
            EXPECT_EQ(lines[h.source_line - 1].find(h.name), h.name == "/PROG" ? lines[0].find("/PROG") : 0u) << h.name;
        }
        for (const TextLine& l : prog.end_lines) {
            ASSERT_GE(l.source_line, 1u);
            ASSERT_LE(l.source_line, lines.size());
            EXPECT_EQ(lines[l.source_line - 1], l.text);
        }
        for (const Position& p : prog.positions) {
            ASSERT_GE(p.source_line, 1u);
            EXPECT_EQ(lines[p.source_line - 1].find("P["), 0u);
        }
    }
}

TEST(LsRead, ValuesAreTheNearestDoubleToTheirDecimals) {
    // the reader builds each value from its digits (m / 10^k); it must give what std::from_chars
    // gives, for every number of decimals a file may hold, and at the limits
    std::mt19937_64 rng(20261215);
    std::uniform_int_distribution<long long> mantissa(0, 999999999999LL);
    std::uniform_int_distribution<int> decimals(0, 9);
    std::vector<std::string> values = {"0",
                                       "-0.000",
                                       ".5",
                                       "-.063",
                                       "1000000.000",
                                       "-1000000",
                                       "999999.9995",
                                       "0.1",
                                       "0.3",
                                       "123456.789",
                                       "0.000000000000000000001",
                                       "900719.9254740993",
                                       "000000000000000000001.25"};
    for (int i = 0; i < 3000; ++i) {
        std::string digits = std::to_string(mantissa(rng) % 1000000000000LL);
        const int k = decimals(rng);
        while (static_cast<int>(digits.size()) <= k) digits.insert(0, "0");
        digits.insert(digits.size() - static_cast<std::size_t>(k), ".");
        if (k == 0) digits.pop_back();
        if (rng() % 2) digits.insert(0, "-");
        // keep within the reader's plausibility limit of 1e6
        double v = 0.0;
        (void)std::from_chars(digits.data(), digits.data() + digits.size(), v);
        if (std::abs(v) <= 1e6) values.push_back(digits);
    }
    for (const std::string& text : values) {
        SCOPED_TRACE(text);
        double expected = 0.0;
        const std::string_view unsigned_text =
            text[0] == '-' ? std::string_view(text).substr(1) : std::string_view(text);
        (void)std::from_chars(unsigned_text.data(), unsigned_text.data() + unsigned_text.size(), expected,
                              std::chars_format::fixed);
        if (text[0] == '-') expected = -expected;
        const Program prog =
            parse_ls(program_with("P[1]{\n   GP1:\n\tUF : 0, UT : 1,\n\tJ1= " + text + " deg\n};\n"), "v.ls");
        const double got = prog.positions.at(0).groups.at(0).joints.at(0).value;
        EXPECT_EQ(std::bit_cast<std::uint64_t>(got), std::bit_cast<std::uint64_t>(expected)) << got << " " << expected;
    }
}

TEST(LsRead, LargeProgramsReadAsSmallOnes) {
    // from 1 MiB of text on, /MN and /POS are parsed on two threads (on a machine with two cores):
    // the program, its line numbers and its errors are those of one thread; /MN's error comes first
    const int n = 8000;  // about 1.6 MB
    std::string mn = "/PROG  BIG\n/ATTR\nDEFAULT_GROUP\t= 1,*,*,*,*;\n/MN\n   1:  UFRAME_NUM=1 ;\n";
    std::string pos = "/POS\n";
    for (int i = 1; i <= n; ++i) {
        const std::string k = std::to_string(i);
        mn += "  " + std::to_string(i + 1) + ":L P[" + k + "] 100mm/sec FINE    ;\n";
        pos += "P[" + k + "]{\n   GP1:\n\tUF : 1, UT : 1,\t\tCONFIG : 'N U T, 0, 0, 0',\n\tX =   " + k +
               ".250  mm,\tY =   200.000  mm,\tZ =   300.000  mm,\n\tW =   180.000 deg,\tP =     0.000 deg,\tR =    "
               "90.000 deg\n};\n";
    }
    const std::string text = mn + pos + "/END\nafter\n";
    ASSERT_GE(text.size(), std::size_t{1} << 20);
    const Program prog = parse_ls(text, "big.ls");
    EXPECT_EQ(to_ls_text(prog), text);
    ASSERT_EQ(prog.positions.size(), static_cast<std::size_t>(n));
    ASSERT_EQ(prog.instructions.size(), static_cast<std::size_t>(n) + 1);
    EXPECT_DOUBLE_EQ(prog.positions.back().groups.at(0).xyzwpr.x, n + 0.25);
    EXPECT_EQ(prog.instructions.back().uframe[0].number, 1);
    const std::size_t end_line = 4 + (n + 1) + 1 + 6 * static_cast<std::size_t>(n) + 1;
    EXPECT_EQ(prog.sections.back().name, "/END");
    EXPECT_EQ(prog.sections.back().source_line, end_line);
    ASSERT_EQ(prog.end_lines.size(), 2u);
    EXPECT_EQ(prog.end_lines[1].source_line, end_line + 1);

    // an error in /POS alone; one in /MN too (the /MN one wins); a section error before both
    const std::string::size_type last_x = text.rfind(".250  mm");
    std::string pos_bad = text;
    pos_bad[last_x] = ',';
    const std::size_t last_point_line = end_line - 6;
    EXPECT_CELLFRAME_ERROR((void)parse_ls(pos_bad, "big.ls"), ErrorCode::ParseError,
                           {"big.ls:" + std::to_string(last_point_line + 3) + ":", "decimal comma in"});
    std::string both_bad = pos_bad;
    both_bad.replace(both_bad.find("L P[7]"), 6, "L P[7 ");
    EXPECT_CELLFRAME_ERROR((void)parse_ls(both_bad, "big.ls"), ErrorCode::ParseError,
                           {"big.ls:12:", "expected ']' closing the position operand"});
    std::string section_bad = both_bad;
    section_bad.replace(section_bad.find("/ATTR"), 5, "/MN  ");
    EXPECT_CELLFRAME_ERROR((void)parse_ls(section_bad, "big.ls"), ErrorCode::ParseError,
                           {"big.ls:4:1:", "a second /MN"});
}

// ---- sections -----------------------------------------------------------------------------------

TEST(LsRead, ApplWrittenTwiceFirstEmpty) {
    const Program prog = read_ls(fixture("appl_repeated.ls"));
    EXPECT_EQ(section_names(prog),
              (std::vector<std::string>{"/PROG", "/ATTR", "/APPL", "/APPL", "/MN", "/POS", "/END"}));
    EXPECT_EQ(prog.sections[2].source_line, 23u);
    EXPECT_EQ(prog.sections[3].source_line, 24u);
    EXPECT_TRUE(prog.sections[3].known);
    ASSERT_EQ(prog.appl_lines.size(), 5u);
    EXPECT_EQ(prog.appl_lines[0].text, "/APPL");
    EXPECT_EQ(prog.appl_lines[1].text, "/APPL");
    EXPECT_EQ(prog.appl_lines[2].text, "");
    EXPECT_EQ(prog.appl_lines[3].text, "AUTO_SINGULARITY_HEADER;");
    EXPECT_EQ(prog.appl_lines[4].eol, "\r\n");
    // unknown /ATTR keys are kept as entries
    EXPECT_EQ(attribute_value(prog, "STORAGE"), "SHADOW");
    EXPECT_EQ(attribute_value(prog, "LOCAL_REGISTERS"), "0,0,0");
    EXPECT_EQ(program_comment(prog), "Pick conveyor");
    // the rest reads as ever: 14 instructions, 7 motions, the frames they run in, 5 points
    ASSERT_EQ(prog.instructions.size(), 14u);
    EXPECT_EQ(summarize(prog).motions, 7u);
    const Instruction& to_p4 = prog.instructions[9];
    ASSERT_TRUE(to_p4.motion.has_value());
    EXPECT_EQ(to_p4.motion->targets.at(0).position.index, 4);
    EXPECT_EQ(to_p4.uframe[0].state, ActiveFrame::State::Number);
    EXPECT_EQ(to_p4.uframe[0].number, 3);
    ASSERT_EQ(prog.positions.size(), 5u);
    const PositionGroup& p1 = group(prog, 1, 1);
    EXPECT_EQ(prog.positions[0].comment, "Perch");
    EXPECT_TRUE(p1.taught);
    EXPECT_EQ(p1.uframe, 2);
    EXPECT_EQ(p1.xyzwpr.x, 512.306);
    ASSERT_EQ(p1.extended_axes.size(), 1u);
    EXPECT_EQ(p1.extended_axes[0].value, 1250.0);
    EXPECT_FALSE(p1.extended_axes[0].untaught);
    EXPECT_EQ(group(prog, 4, 1).uframe, 3);
    EXPECT_TRUE(find_frame_mismatches(prog).empty());
}

TEST(LsRead, EveryShapeOfTheApplicationPart) {
    struct Case {
        std::string appl;  // the text between /ATTR's entries and /MN
        std::vector<std::string> sections;
    };
    const std::vector<Case> cases = {
        {"", {}},
        {"/APPL\n", {"/APPL"}},
        {"/APPL\n/APPL\n", {"/APPL", "/APPL"}},
        {"/APPL\n/APPL\n\nAUTO_SINGULARITY_HEADER;\n  ENABLE_SINGULARITY_AVOIDANCE   : TRUE;\n", {"/APPL", "/APPL"}},
        {"/APPL\n  SPOT : TRUE ; \n  SPOT Welding Equipment Number : 1 ;\n", {"/APPL"}},
        {"/APPL\n  ARC : TRUE ; \n/APPL\n  HANDLING : TRUE ; \n/APPL\n", {"/APPL", "/APPL", "/APPL"}},
        {"/APPL\n/SOMETHING_NEW\n  KEY : 1 ;\n\n", {"/APPL", "/SOMETHING_NEW"}},
        {"/SOMETHING_NEW\n/APPL\n", {"/SOMETHING_NEW", "/APPL"}},
    };
    for (const auto& c : cases) {
        for (const std::string eol : {"\n", "\r\n"}) {
            std::string text = "/PROG  T\n/ATTR\nOWNER\t\t= MNEDITOR;\n" + c.appl +
                               "/MN\n   1:  UFRAME_NUM=1 ;\n   2:J P[1] 100% FINE    ;\n/POS\n" + taught_p1 + "/END\n";
            std::string t;
            for (char ch : text) t += ch == '\n' ? eol : std::string(1, ch);
            SCOPED_TRACE(t);
            const Program prog = parse_ls(t, "a.ls");
            EXPECT_EQ(to_ls_text(prog), t);
            std::vector<std::string> expected = {"/PROG", "/ATTR"};
            expected.insert(expected.end(), c.sections.begin(), c.sections.end());
            for (const char* s : {"/MN", "/POS", "/END"}) expected.emplace_back(s);
            EXPECT_EQ(section_names(prog), expected);
            EXPECT_EQ(prog.instructions.size(), 2u);
            EXPECT_EQ(prog.instructions[1].uframe[0].number, 1);
            EXPECT_EQ(prog.positions.size(), 1u);
        }
    }
    // without /ATTR, the application part follows /PROG
    const std::string no_attr = "/PROG  T\n/APPL\n/APPL\n/MN\n   1:  !x ;\n/POS\n/END\n";
    EXPECT_EQ(to_ls_text(parse_ls(no_attr, "n.ls")), no_attr);
}

TEST(LsRead, ApplicationSectionsOfWeldingAndTrackingTools) {
    const Program prog = read_ls(fixture("appl_sections.ls"));
    EXPECT_EQ(section_names(prog),
              (std::vector<std::string>{"/PROG", "/ATTR", "/APPL", "/APPL", "/MN", "/POS", "/END"}));
    ASSERT_FALSE(prog.appl_lines.empty());
    EXPECT_EQ(prog.appl_lines.back().text, "");  // the blank line before /MN is kept
    EXPECT_NE(std::find_if(prog.appl_lines.begin(), prog.appl_lines.end(),
                           [](const TextLine& l) { return l.text == "LINE_TRACK;"; }),
              prog.appl_lines.end());
    // values with six decimals are read exactly as written
    const PositionGroup& p1 = group(prog, 1, 1);
    EXPECT_EQ(p1.xyzwpr.x, 1905.819580);
    EXPECT_EQ(p1.xyzwpr.r, -12.536338);
    // the C motion has two targets, Arc Start / Arc End are continuation lines of their motions
    ASSERT_EQ(prog.instructions.size(), 11u);
    const Instruction& c = prog.instructions[5];
    ASSERT_TRUE(c.motion.has_value());
    EXPECT_EQ(c.motion->type, MotionType::Circular);
    ASSERT_EQ(c.motion->targets.size(), 2u);
    EXPECT_EQ(c.motion->targets[1].position.index, 5);
    EXPECT_EQ(prog.instructions[4].mn_line_count, 2u);  // "L P[3] ..." and "    :  Arc Start[2]"
    EXPECT_TRUE(summarize(prog).unused_points.empty());
}

TEST(LsRead, UnknownSectionsAreKeptVerbatim) {
    const std::string bytes = read_bytes(fixture("unknown_section.ls"));
    const Program prog = parse_ls(bytes, "unknown_section.ls");
    EXPECT_EQ(section_names(prog),
              (std::vector<std::string>{"/PROG", "/ATTR", "/APPL", "/VENDOR_DATA", "/APPL", "/MN", "/POS", "/END"}));
    EXPECT_TRUE(prog.sections[2].known);
    EXPECT_FALSE(prog.sections[3].known);
    // "/not a header, content ;" inside a section is content, not a section
    EXPECT_NE(std::find_if(prog.appl_lines.begin(), prog.appl_lines.end(),
                           [](const TextLine& l) { return l.text == "  /not a header, content ;"; }),
              prog.appl_lines.end());
    EXPECT_EQ(prog.appl_lines.size(), 9u);
    EXPECT_EQ(to_ls_text(prog), bytes);
    EXPECT_EQ(prog.positions.size(), 2u);
}

// ---- untaught values ----------------------------------------------------------------------------

TEST(LsRead, UntaughtValuesInAnyAxisOfAnyGroup) {
    const Program prog = read_ls(fixture("untaught_extended.ls"));
    ASSERT_EQ(prog.positions.size(), 8u);
    // P[1]: taught robot, rail and positioner
    EXPECT_TRUE(group(prog, 1, 1).taught);
    EXPECT_EQ(group(prog, 1, 1).extended_axes.at(0).value, 3996.212);
    EXPECT_TRUE(group(prog, 1, 2).taught);
    EXPECT_EQ(group(prog, 1, 2).representation, Representation::Joint);
    // P[2]: everything untaught; E1 and E2 written "E1 = ********  mm" after an R without ','
    const PositionGroup& p2 = group(prog, 2, 1);
    EXPECT_FALSE(p2.taught);
    EXPECT_FALSE(p2.uframe.has_value());
    EXPECT_FALSE(p2.utool.has_value());
    EXPECT_TRUE(all_of(p2.untaught_xyzwpr, true));
    ASSERT_EQ(p2.extended_axes.size(), 2u);
    EXPECT_TRUE(p2.extended_axes[0].untaught && p2.extended_axes[1].untaught);
    EXPECT_EQ(p2.extended_axes[1].unit, AxisUnit::Mm);
    const PositionGroup& p2g2 = group(prog, 2, 2);
    EXPECT_FALSE(p2g2.taught);
    EXPECT_EQ(p2g2.config_text, "");
    // P[4]: an untaught joint group with an untaught E1
    const PositionGroup& p4 = group(prog, 4, 1);
    EXPECT_FALSE(p4.taught);
    EXPECT_EQ(p4.representation, Representation::Joint);
    ASSERT_EQ(p4.joints.size(), 6u);
    for (const auto& j : p4.joints) EXPECT_TRUE(j.untaught);
    EXPECT_TRUE(p4.extended_axes.at(0).untaught);
    EXPECT_TRUE(group(prog, 4, 2).taught);
    // P[5]: the robot taught, its rail E1 not: the group is untaught, the values read are kept
    const PositionGroup& p5 = group(prog, 5, 1);
    EXPECT_FALSE(p5.taught);
    EXPECT_EQ(p5.uframe, 1);
    EXPECT_TRUE(all_of(p5.untaught_xyzwpr, false));
    EXPECT_EQ(p5.xyzwpr.x, 1390.442);
    EXPECT_EQ(p5.xyzwpr.r, -91.340);
    EXPECT_TRUE(p5.extended_axes.at(0).untaught);
    EXPECT_CELLFRAME_ERROR((void)to_cartesian_point(prog.positions[4], p5), ErrorCode::InvalidArgument,
                           {"GP1 of P[5] is untaught"});
    // P[6]: only Y untaught
    const PositionGroup& p6 = group(prog, 6, 1);
    EXPECT_FALSE(p6.taught);
    EXPECT_EQ(p6.untaught_xyzwpr, (std::array<bool, 6>{false, true, false, false, false, false}));
    EXPECT_EQ(p6.xyzwpr.x, 1402.553);
    EXPECT_EQ(p6.xyzwpr.y, 0.0);
    EXPECT_FALSE(p6.extended_axes.at(0).untaught);
    // P[7]: untaught GP2 with extra blanks before the stars; P[8] untaught skip point
    EXPECT_TRUE(group(prog, 7, 1).taught);
    EXPECT_FALSE(group(prog, 7, 2).taught);
    EXPECT_EQ(group(prog, 7, 2).joints.size(), 2u);
    EXPECT_FALSE(group(prog, 8, 1).taught);
    EXPECT_FALSE(group(prog, 8, 2).taught);

    const ProgramSummary s = summarize(prog);
    ASSERT_EQ(s.groups.size(), 2u);
    EXPECT_EQ(s.groups[0].cartesian, 3u);  // P[1], P[3], P[7]
    EXPECT_EQ(s.groups[0].untaught, 5u);   // P[2], P[4], P[5], P[6], P[8]
    EXPECT_EQ(s.groups[1].joint, 5u);
    EXPECT_EQ(s.groups[1].untaught, 3u);
}

TEST(LsRead, AShiftMovesOnlyTheTaughtPointsOfAFileWithUntaughtAxes) {
    const std::string bytes = read_bytes(fixture("untaught_extended.ls"));
    Program prog = parse_ls(bytes, "untaught_extended.ls");
    PointSelection sel;
    sel.uframe = 1;
    const EditReport r = shift(prog, Pose::from_xyzwpr({1.0, 2.0, 3.0, 0.0, 0.0, 0.0}), sel);
    std::set<int> changed;
    for (const auto& e : r.entries) {
        if (e.status == EditStatus::Changed) changed.insert(e.point * 10 + e.group);
        if (e.group == 1 && (e.point == 5 || e.point == 6)) {  // UF 1, an axis untaught
            EXPECT_EQ(e.status, EditStatus::Untaught) << "P[" << e.point << "]";
        }
    }
    EXPECT_EQ(changed, (std::set<int>{11, 31, 71}));  // GP1 of P[1], P[3], P[7]
    const std::string text = to_ls_text(prog);
    const std::vector<std::string> diff = changed_lines(bytes, text);
    ASSERT_EQ(diff.size(), 3u);
    EXPECT_EQ(diff[0], "\tX =  1403.553  mm,\tY =  -316.076  mm,\tZ =   908.211  mm,\r");
    for (const auto& l : diff) EXPECT_EQ(l.rfind("\tX = ", 0), 0u) << l;
    // the edited text reads again, with the same untaught flags
    const Program again = parse_ls(text, "again.ls");
    EXPECT_EQ(group(again, 6, 1).untaught_xyzwpr, group(prog, 6, 1).untaught_xyzwpr);
    EXPECT_EQ(to_ls_text(again), text);
}

TEST(LsRead, UntaughtGroupsAreRegeneratedInTheControllerLayout) {
    const std::string bytes = read_bytes(fixture("untaught_extended.ls"));
    Program prog = parse_ls(bytes, "untaught_extended.ls");
    // regenerating the wholly untaught points (P[2], P[4], P[8]) writes the bytes the controller wrote
    for (int n : {2, 4, 8}) {
        for (auto& g : prog.find_position(n)->groups) g.raw.clear();
    }
    EXPECT_EQ(to_ls_text(prog), bytes);
    // a changed value of a partly untaught group is written with the other values' stars kept
    PositionGroup& p6 = prog.find_position(6)->groups[0];
    p6.xyzwpr.x += 1.0;
    const std::string text = to_ls_text(prog);
    const std::vector<std::string> diff = changed_lines(bytes, text);
    ASSERT_EQ(diff.size(), 1u);
    EXPECT_EQ(diff[0], "\tX =  1403.553  mm,\tY = ********  mm,\tZ =   905.211  mm,\r");
    EXPECT_EQ(group(parse_ls(text, "t.ls"), 6, 1).untaught_xyzwpr, p6.untaught_xyzwpr);
    // an unchanged value under the stars is no change: the bytes stay as read
    Program other = parse_ls(bytes, "u.ls");
    other.find_position(6)->groups[0].xyzwpr.y = 5.0;  // Y is ********
    EXPECT_EQ(to_ls_text(other), bytes);
}

TEST(LsRead, UntaughtShapes) {
    struct Case {
        std::string group;  // the GP1 lines
        bool taught;
    };
    const std::vector<Case> cases = {
        // extended axis untaught after a taught R (with and without the ',' a taught line has)
        {"\tUF : 1, UT : 1,\t\tCONFIG : 'N U T, 0, 0, 0',\n\tX =   1.000  mm,\tY =   2.000  mm,\tZ =   3.000  mm,\n"
         "\tW =   0.000 deg,\tP =   0.000 deg,\tR =   0.000 deg,\n\tE1 = ********  mm\n",
         false},
        {"\tUF : 1, UT : 1,\t\tCONFIG : 'N U T, 0, 0, 0',\n\tX =   1.000  mm,\tY =   2.000  mm,\tZ =   3.000  mm,\n"
         "\tW =   0.000 deg,\tP =   0.000 deg,\tR =   0.000 deg\n\tE1=   100.000  mm\n",
         true},
        // a joint group with one joint untaught, stars with extra blanks
        {"\tUF : 0, UT : 1,\t\n\tJ1=    10.000 deg,\tJ2=     ******** deg,\tJ3=     0.000 deg\n", false},
        // UF/UT F with values written
        {"\tUF : F, UT : F,\t\n\tJ1=    10.000 deg\n", false},
        // the whole untaught Cartesian form, E1..E3
        {"\tUF : F, UT : F,\t\tCONFIG : 'N D B, 0, 0, 0',\n\tX = ********  mm,\tY = ********  mm,\tZ = ********  mm,\n"
         "\tW = ******** deg,\tP = ******** deg,\tR = ******** deg\n\tE1 = ********  mm,\tE2 = ********  mm,\tE3 = "
         "******** deg\n",
         false},
    };
    for (const auto& c : cases) {
        const std::string text = program_with("P[1]{\n   GP1:\n" + c.group + "};\n");
        SCOPED_TRACE(text);
        const Program prog = parse_ls(text, "u.ls");
        EXPECT_EQ(prog.positions.at(0).groups.at(0).taught, c.taught);
        EXPECT_EQ(to_ls_text(prog), text);
    }
    // two values on one line still need their ','
    const std::string msg = parse_error(
        program_with("P[1]{\n   GP1:\n\tUF : 0, UT : 1,\t\n\tJ1= ******** deg\tJ2= ******** deg\n};\n"), "c.ls");
    EXPECT_NE(msg.find("c.ls:10:19: expected ',' before the next value"), std::string::npos) << msg;
}

// ---- /MN without line numbers -------------------------------------------------------------------

TEST(LsRead, MnPrintedWithoutLineNumbers) {
    const std::string bytes = read_bytes(fixture("unnumbered_mn.ls"));
    Program prog = parse_ls(bytes, "unnumbered_mn.ls");
    ASSERT_EQ(prog.instructions.size(), 13u);  // 14 lines: the C motion's second line continues it
    for (const auto& ins : prog.instructions) EXPECT_FALSE(ins.number.has_value());
    const Instruction& j1 = prog.instructions[6];
    ASSERT_TRUE(j1.motion.has_value());
    EXPECT_EQ(j1.motion->type, MotionType::Joint);
    EXPECT_EQ(j1.uframe[0].state, ActiveFrame::State::Number);
    EXPECT_EQ(j1.uframe[0].number, 4);
    EXPECT_EQ(j1.utool[0].number, 2);
    EXPECT_EQ(set_by_text(prog, j1.uframe[0]), "UFRAME_NUM=4 ;");
    const Instruction& l2 = prog.instructions[7];
    ASSERT_TRUE(l2.motion.has_value());
    ASSERT_EQ(l2.motion->targets.at(0).offsets.size(), 1u);
    EXPECT_EQ(l2.motion->targets[0].offsets[0].kind, MotionOffset::Kind::Offset);
    EXPECT_EQ(l2.motion->targets[0].offsets[0].reg->index, 12);
    const Instruction& c = prog.instructions[8];
    ASSERT_TRUE(c.motion.has_value());
    EXPECT_EQ(c.motion->type, MotionType::Circular);
    ASSERT_EQ(c.motion->targets.size(), 2u);
    EXPECT_EQ(c.motion->targets[1].position.index, 4);
    EXPECT_EQ(c.mn_line_count, 2u);
    EXPECT_EQ(prog.mn_lines[c.first_mn_line + 1].kind, MnLineKind::Continuation);
    EXPECT_EQ(incremental_points(prog), (std::vector<int>{5}));
    const ProgramSummary s = summarize(prog);
    EXPECT_EQ(s.motions, 4u);
    EXPECT_TRUE(s.unused_points.empty());
    EXPECT_TRUE(s.frame_mismatches.empty());
    // a shift in UF 4 moves P[1]..P[4] and leaves the INC point P[5] alone
    PointSelection sel;
    sel.uframe = 4;
    const EditReport r = shift(prog, Pose::from_xyzwpr({0.0, 0.0, -2.5, 0.0, 0.0, 0.0}), sel);
    EXPECT_EQ(r.count(EditStatus::Changed), 4u);
    EXPECT_EQ(r.count(EditStatus::Incremental), 1u);
    const std::vector<std::string> diff = changed_lines(bytes, to_ls_text(prog));
    ASSERT_EQ(diff.size(), 4u);
    EXPECT_EQ(diff[0], "\tX =  1201.500  mm,\tY =   300.250  mm,\tZ =   647.500  mm,");
}

// ---- damaged files ------------------------------------------------------------------------------

TEST(LsRead, ActiveFramesNameTheLineThatSetThem) {
    // a frame set in a motion's point logic counts from that line on; the text of the setting
    // line is read from /MN (not copied into every instruction after it)
    const std::string text =
        "/PROG  T\n/ATTR\n/MN\n   1:  UFRAME_NUM=3 ;\n   2:J P[1] 100% FINE    ;\n      1:  UTOOL_NUM[GP1]=4 ;\n"
        "       ------ ;\n   3:  IF R[1]=1,UFRAME_NUM=5 ;\n   4:L P[1] 100mm/sec FINE    ;\n/POS\n/END\n";
    const Program prog = parse_ls(text, "f.ls");
    ASSERT_EQ(prog.instructions.size(), 4u);
    const Instruction& j2 = prog.instructions[1];
    EXPECT_EQ(j2.uframe[0].state, ActiveFrame::State::Number);
    EXPECT_EQ(j2.uframe[0].set_by_line, 1u);
    EXPECT_EQ(j2.uframe[0].set_at_line, 4u);
    EXPECT_EQ(set_by_text(prog, j2.uframe[0]), "UFRAME_NUM=3 ;");
    EXPECT_EQ(j2.utool[0].state, ActiveFrame::State::NotSet);  // set by its own point logic: after it
    const Instruction& i3 = prog.instructions[2];
    EXPECT_EQ(i3.utool[0].number, 4);
    EXPECT_EQ(i3.utool[0].set_by_line, 3u);
    EXPECT_EQ(i3.utool[0].set_at_line, 6u);
    EXPECT_EQ(set_by_text(prog, i3.utool[0]), "UTOOL_NUM[GP1]=4 ;");
    EXPECT_EQ(i3.utool[1].state, ActiveFrame::State::NotSet);  // [GP1] only
    const Instruction& l4 = prog.instructions[3];
    EXPECT_EQ(l4.uframe[0].state, ActiveFrame::State::Unknown);
    EXPECT_EQ(set_by_text(prog, l4.uframe[0]), "IF R[1]=1,UFRAME_NUM=5 ;");
    EXPECT_EQ(instruction_text(prog, l4), "L P[1] 100mm/sec FINE    ;");
    // a copy reads its own lines; an index beyond the lines gives no text
    Program copy = prog;
    copy.mn_lines.resize(2);
    EXPECT_EQ(set_by_text(copy, l4.uframe[0]), "");
    EXPECT_EQ(instruction_text(copy, l4), "");
}

TEST(LsReadErrors, DamagedFilesAreRefusedWithTheirCause) {
    struct Case {
        std::string file;
        std::string message;
    };
    const std::vector<Case> cases = {
        {"decimal_comma.ls",
         "decimal_comma.ls:47:8: decimal comma in '295,983': FANUC writes a point (295.983); the file was saved by a "
         "program that writes decimal commas (a spreadsheet, or an editor set to a German or French locale) — copy "
         "it again from the controller, or replace the decimal commas in /POS by points"},
        {"truncated_in_point.ls",
         "truncated_in_point.ls:113:28: the file ends inside P[12] (begun at line 110); the last complete point is "
         "P[11] (line 104): the file was cut short (a controller closes every point with '};' and ends the program "
         "with /END) — copy it again from the controller"},
        {"truncated_after_point.ls",
         "truncated_after_point.ls:116:1: the file ends after P[12] without /END: it was cut short (a controller "
         "ends every program with /END), points after P[12] may be missing — copy it again from the controller"},
        {"truncated_in_mn.ls",
         "truncated_in_mn.ls:36:15: expected /POS or /END, found the end of the file; the file ends in /MN (its last "
         "line is line 36, '   9:L P[7] 10') without /END: it was cut short (a controller ends every program with "
         "/END) — copy it again from the controller"},
        {"missing_close.ls",
         "missing_close.ls:73:1: P[5] (line 68) is not closed: '};' is missing before P[6] (line 73); a controller "
         "closes every point with '};' — the file was edited by hand or damaged: add the '};' line"},
        {"no_value.ls",
         "no_value.ls:83:51: expected a number or ******** for Z of GP1 of P[7], found 'mm,'; Z has no value: a "
         "controller writes a number (550.000, -.063) or ******** for an untaught value"},
        {"duplicate_point.ls",
         "duplicate_point.ls:92:1: P[5] is defined twice, at lines 68 and 92: a controller writes each point once "
         "(the file was merged or edited by hand); give one of them another number, and its motions too"},
        {"two_programs.ls",
         "two_programs.ls:116:1: a second /PROG inside /POS (the program's /PROG is at line 1) with no /END before "
         "it: the file holds two programs joined together — split it into one file per program, each ending with "
         "/END"},
        {"utf16.ls",
         "utf16.ls:1:1: the file is UTF-16 text (it starts with the bytes FF FE): FANUC writes .LS programs as 8-bit "
         "text — copy it again from the controller, or save it as ANSI or UTF-8 text (in Notepad: Save as, "
         "Encoding) without changing anything else"},
        {"binary.ls",
         "binary.ls:1:1: expected '/PROG <name>' at the start of the program, found the bytes 00 03 50 41 4C 4C 45 54 "
         "...; the file holds binary bytes, not .LS text: a .TP file is the controller's binary form of a program — "
         "print it as .LS on the controller (or convert it with FANUC's tools, such as ROBOGUIDE)"},
    };
    std::set<std::string> tested;
    for (const auto& c : cases) {
        SCOPED_TRACE(c.file);
        EXPECT_EQ(parse_error(read_bytes(damaged(c.file)), c.file), c.message);
        // read_ls names the path and refuses the same way
        EXPECT_CELLFRAME_ERROR((void)read_ls(damaged(c.file)), ErrorCode::ParseError, {damaged(c.file).string() + ":"});
        tested.insert(c.file);
    }
    // every damaged fixture has its case
    for (const auto& e : fs::directory_iterator(data_dir() / "damaged")) {
        EXPECT_TRUE(tested.count(e.path().filename().string())) << e.path();
    }
}

TEST(LsReadErrors, DecimalCommasInAnyFormAndExponentsBeyondTheLimit) {
    struct Case {
        std::string value;  // written after "X = "
        std::string message;
    };
    const std::vector<Case> cases = {
        {"  295,983", "n.ls:10:8: decimal comma in '295,983': FANUC writes a point (295.983);"},
        {"   -,063", "n.ls:10:9: decimal comma in '-,063': FANUC writes a point (-.063);"},
        {"-0,5", "n.ls:10:6: decimal comma in '-0,5': FANUC writes a point (-0.5);"},
        {"12.720,393", "n.ls:10:6: decimal comma in '12.720,393': FANUC writes a point (12720.393);"},
        // an exponent is read (offline tools write them, tests/test_fanuc_ls_tokens.cpp), but not
        // beyond what a controller holds (found by the fuzzer: the writer refused it)
        {"1641.3e57", "n.ls:10:6: expected a value of X of GP1 of P[1] within ±1e+06 mm, found '1641.3e57'"},
    };
    for (const auto& c : cases) {
        SCOPED_TRACE(c.value);
        const std::string text =
            program_with("P[1]{\n   GP1:\n\tUF : 1, UT : 1,\n\tX = " + c.value +
                         "  mm,\tY = 0  mm,\tZ = 0  mm,\n\tW = 0 deg,\tP = 0 deg,\tR = 0 deg\n};\n");
        const std::string msg = parse_error(text, "n.ls");
        EXPECT_EQ(msg.rfind(c.message, 0), 0u) << msg;
    }
}

TEST(LsReadErrors, EveryCutInsidePosNamesTheLastCompletePoint) {
    // property: a file cut at any byte of /POS (before its /END) is refused as cut short, naming the
    // last point whose "};" is complete
    const std::string bytes = read_bytes(fixture("appl_repeated.ls"));
    const std::size_t pos = bytes.find("/POS\r\n") + 6;
    const std::size_t end = bytes.find("/END");
    ASSERT_LT(pos, end);
    for (std::size_t cut = pos; cut < end + 3; ++cut) {
        const std::string text = bytes.substr(0, cut);
        int complete = 0;
        for (std::size_t k = text.find("};"); k != std::string::npos; k = text.find("};", k + 2)) ++complete;
        // "the last complete point is P[k]" / "ends after P[k]"; with none: "no complete point" / "after /POS"
        const std::string last = complete > 0 ? "P[" + std::to_string(complete) + "] " : "";
        const std::string msg = parse_error(text, "cut.ls");
        SCOPED_TRACE(msg);
        EXPECT_NE(msg.find("the file ends"), std::string::npos);
        EXPECT_NE(msg.find("cut short"), std::string::npos);
        EXPECT_NE(msg.find(last), std::string::npos);
    }
}

TEST(LsReadErrors, RandomDecimalCommasAreFoundWhereTheyAre) {
    // property: one value of /POS written with a decimal comma is refused at its line and column
    const std::string bytes = read_bytes(fixture("untaught_extended.ls"));
    std::vector<std::size_t> dots;
    for (std::size_t k = bytes.find("/POS"); k < bytes.size(); ++k) {
        if (bytes[k] == '.' && k + 1 < bytes.size() && bytes[k + 1] >= '0' && bytes[k + 1] <= '9') dots.push_back(k);
    }
    ASSERT_GT(dots.size(), 30u);
    std::mt19937_64 rng(default_seed);
    for (int i = 0; i < 100; ++i) {
        const std::size_t k = dots[std::uniform_int_distribution<std::size_t>(0, dots.size() - 1)(rng)];
        std::string text = bytes;
        text[k] = ',';
        const std::size_t line_start = text.rfind('\n', k) + 1;
        std::size_t num_start = k;
        while (num_start > line_start && text[num_start - 1] != ' ') --num_start;
        const std::size_t line = static_cast<std::size_t>(std::count(text.begin(), text.begin() + long(k), '\n')) + 1;
        const std::string where =
            "d.ls:" + std::to_string(line) + ":" + std::to_string(num_start - line_start + 1) + ": decimal comma in '";
        const std::string msg = parse_error(text, "d.ls");
        EXPECT_EQ(msg.rfind(where, 0), 0u) << msg;
    }
}

TEST(LsReadErrors, SectionsAControllerNeverWrites) {
    struct Case {
        std::string text;
        std::string message_start;
    };
    const std::vector<Case> cases = {
        {"/PROG  A\n/ATTR\n/ATTR\n/MN\n/END\n",
         "s.ls:3:1: a second /ATTR (the first is at line 2): a program has one /ATTR — the file holds two programs "
         "joined together"},
        {"/PROG  A\n/MN\n   1:  !a ;\n/PROG  B\n/MN\n/END\n",
         "s.ls:4:1: a second /PROG (the first is at line 1): the file holds two programs joined together — split it"},
        {"/PROG  A\n/APPL\n/ATTR\n/MN\n/END\n",
         "s.ls:3:1: expected /APPL or /MN, found '/ATTR'; controllers write /ATTR directly after /PROG, before the "
         "application sections (/APPL at line 2)"},
        {"/PROG  A\n/MN\n/APPL\n/END\n",
         "s.ls:3:1: expected /POS or /END, found '/APPL'; controllers write /APPL before /MN"},
        {"/PROG  A\n/MN\n   1:  !a ;\n/POS\n/MN\n/END\n",
         "s.ls:5:1: expected 'P[<number>]{' starting a position, or /END, found '/MN'; /POS holds only points"},
        {"/PROG  A\n/ATTR\n/POS\n/END\n", "s.ls:3:1: expected /APPL or /MN, found '/POS'; a program has its /MN"},
        {"/PROG  A\n/MN\n/APPL_X y\n/END\n", "s.ls:3:1: expected /POS or /END, found '/APPL_X y'; a line that starts"},
        {"/PROG  A\n/MN\n/POS\n", "s.ls:4:1: the file ends after /POS (line 3) without /END: it was cut short"},
        {"/PROG  A\n/MN\n/POS\n/EN", "s.ls:4:4: the file ends after /POS (line 3) without /END"},
        {std::string("/\0P\0R\0O\0G\0", 10), "s.ls:1:1: the file is UTF-16 text (every second byte is 0)"},
        {"\xFE\xFF\0/\0P", "s.ls:1:1: the file is UTF-16 text (it starts with the bytes FE FF)"},
    };
    for (const auto& c : cases) {
        SCOPED_TRACE(c.text);
        const std::string msg = parse_error(c.text, "s.ls");
        EXPECT_EQ(msg.rfind(c.message_start, 0), 0u) << msg;
    }
}

TEST(LsReadErrors, PointsAControllerNeverWrites) {
    struct Case {
        std::string body;
        std::string message_start;
    };
    const std::vector<Case> cases = {
        // '};' missing before /END, '}' without ';', a point cut before its number
        {taught_p1.substr(0, taught_p1.size() - 3),
         "p.ls:12:1: P[1] (line 7) is not closed: '};' is missing before /END (line 12)"},
        {taught_p1.substr(0, taught_p1.size() - 2) + "\n", "p.ls:13:1: expected ';' after '}' closing P[1]"},
        {taught_p1 + "P[1:\"again\"]{\n" + taught_p1.substr(6), "p.ls:13:1: P[1] is defined twice, at lines 7 and 13"},
        // numbers that stop ascending (P[3], P[1], P[2], then P[1] again; P[3] was first)
        {"P[3" + taught_p1.substr(3) + taught_p1 + "P[2" + taught_p1.substr(3) + taught_p1,
         "p.ls:25:1: P[1] is defined twice, at lines 13 and 25"},
        {"P[3" + taught_p1.substr(3) + taught_p1 + "P[3" + taught_p1.substr(3),
         "p.ls:19:1: P[3] is defined twice, at lines 7 and 19"},
        {"P[1]{\n   GP1:\n\tUF : 1, UT : 1,\n\tX =  mm\n};\n",
         "p.ls:10:7: expected a number or ******** for X of GP1 of P[1], found 'mm'; X has no value"},
    };
    for (const auto& c : cases) {
        SCOPED_TRACE(c.body);
        const std::string msg = parse_error(program_with(c.body), "p.ls");
        EXPECT_EQ(msg.rfind(c.message_start, 0), 0u) << msg;
    }
    // descending numbers, each once: read
    const Program prog =
        parse_ls(program_with("P[3" + taught_p1.substr(3) + "P[2" + taught_p1.substr(3) + taught_p1), "p.ls");
    ASSERT_EQ(prog.positions.size(), 3u);
    EXPECT_EQ(prog.positions[2].number, 1);
}

// A value no controller holds is refused by the reader at its line and column (a ParseError, as every
// other damage), not later by the writer or an edit (found by the fuzzer: X with 61 digits).
TEST(LsReadErrors, ValuesBeyondThePlausibilityLimitAreRefusedWhereTheyAre) {
    const auto with = [](const std::string& x, const std::string& r, const std::string& joint) {
        return program_with("P[1]{\n   GP1:\n\tUF : 1, UT : 1,\t\tCONFIG : 'N U T, 0, 0, 0',\n\tX = " + x +
                            "  mm,\tY =   200.000  mm,\tZ =   300.000  mm,\n\tW =   180.000 deg,\tP =     0.000 deg,"
                            "\tR = " +
                            r + " deg,\n\tE1= " + joint + "  mm\n};\n");
    };
    // the limit itself reads; one digit more does not
    const Program ok = parse_ls(with("1000000.000", "-1000000.000", "-1000000.000"), "p.ls");
    EXPECT_DOUBLE_EQ(ok.positions.at(0).groups.at(0).xyzwpr.x, 1e6);
    EXPECT_DOUBLE_EQ(ok.positions.at(0).groups.at(0).xyzwpr.r, -1e6);
    struct Case {
        std::string text, message_start, cause;
    };
    const std::string huge(61, '1');
    const std::vector<Case> cases = {
        {with(huge + ".000", "90.000", "0.000"), "p.ls:10:6: expected a value of X of GP1 of P[1] within ±1e+06 mm",
         "found '111111111111111111111111...'"},
        {with("100.000", "-1000000.001", "0.000"), "p.ls:11:44: expected a value of R of GP1 of P[1] within ±1e+06 deg",
         "found '-1000000.001'; no controller holds a value beyond the plausibility limit of ±1e+06 deg "
         "(tol::max_angle_deg)"},
        {with("100.000", "90.000", "2000000.000"), "p.ls:12:6: expected a value of E1 of GP1 of P[1] within ±1e+06 mm",
         "found '2000000.000'; no controller holds a value beyond the plausibility limit of ±1e+06 mm "
         "(tol::max_length_mm)"},
    };
    for (const auto& c : cases) {
        SCOPED_TRACE(c.message_start);
        const std::string msg = parse_error(c.text, "p.ls");
        EXPECT_EQ(msg.rfind(c.message_start, 0), 0u) << msg;
        EXPECT_NE(msg.find(c.cause), std::string::npos) << msg;
    }
}
