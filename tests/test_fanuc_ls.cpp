// Tests of the FANUC .LS reader, writer and queries (include/cellframe/fanuc/ls.hpp). Editing is
// tests/test_fanuc_ls_edit.cpp.
// Fixtures: tests/data/ls/*.ls, written for these tests from the format as controllers export it
// (docs/fanuc-ls.md lists the variants each one covers).

#include <cellframe/fanuc/ls.hpp>

#include "cellframe_test.hpp"
#include "ls_test_support.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <random>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace fs = std::filesystem;
using namespace cellframe;
using namespace cellframe::fanuc;
using cellframe::testing::default_seed;
using cellframe::testing::fixture;
using cellframe::testing::read_bytes;

namespace {

/// Every tests/data/ls/*.ls (the files a controller could have written; the refused ones are in
/// tests/data/ls/damaged/), sorted: a new fixture is in every round-trip test without a list to edit.
std::vector<std::string> list_fixtures() {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(fs::path(CELLFRAME_TEST_DATA_DIR) / "ls")) {
        if (e.is_regular_file() && e.path().extension() == ".ls") names.push_back(e.path().filename().string());
    }
    std::sort(names.begin(), names.end());
    return names;
}

const std::vector<std::string> all_fixtures = list_fixtures();

/// Fixtures written exactly in the controller's layout (regenerating every point reproduces them).
const std::vector<std::string> canonical_fixtures = {
    "basic_cartesian.ls", "crlf_joint.ls",      "german_latin1.ls", "german_utf8.ls", "untaught.ls",
    "gp2_only.ls",        "multigroup.ls",      "prefixed_rx.ls",   "incremental.ls", "wide_values.ls",
    "appl_repeated.ls",   "unknown_section.ls", "unnumbered_mn.ls",
};

using cellframe::testing::TempDir;
using cellframe::testing::write_bytes;

/// Clears every raw piece so that to_ls_text regenerates all points.
void clear_raw(Program& prog) {
    for (auto& p : prog.positions) {
        p.header_raw.clear();
        p.footer_raw.clear();
        for (auto& g : p.groups) g.raw.clear();
    }
}

const std::string minimal_head = "/PROG  T\n/ATTR\n/MN\n   1:J P[1] 100% FINE    ;\n/POS\n";

std::string one_point(const std::string& body) { return minimal_head + "P[1]{\n" + body + "};\n/END\n"; }

const std::string cart_body =
    "   GP1:\n\tUF : 1, UT : 1,\t\tCONFIG : 'N U T, 0, 0, 0',\n"
    "\tX =   100.000  mm,\tY =   200.000  mm,\tZ =   300.000  mm,\n"
    "\tW =   180.000 deg,\tP =     0.000 deg,\tR =    90.000 deg\n";

}  // namespace

// ---- lossless round trips -------------------------------------------------------------------

TEST(LsRoundTrip, EveryFixtureIsReproducedByteForByte) {
    ASSERT_GE(all_fixtures.size(), 18u);  // the directory was found and holds the fixtures
    for (const auto& name : all_fixtures) {
        SCOPED_TRACE(name);
        const std::string bytes = read_bytes(fixture(name));
        ASSERT_FALSE(bytes.empty());
        const Program prog = parse_ls(bytes, name);
        EXPECT_EQ(to_ls_text(prog), bytes);
    }
}

TEST(LsRoundTrip, ReadThenWriteGivesAnIdenticalFile) {
    TempDir dir;
    for (const auto& name : all_fixtures) {
        SCOPED_TRACE(name);
        const Program prog = read_ls(fixture(name));
        EXPECT_EQ(prog.source_path, fixture(name));
        const fs::path out = dir.path / name;
        write_ls(prog, out);
        EXPECT_EQ(read_bytes(out), read_bytes(fixture(name)));
    }
}

TEST(LsRoundTrip, RegeneratingEveryPointReproducesControllerLayout) {
    // The canonical fixtures are laid out as controllers write /POS (tabs, widths, units, the
    // trailing tab after a joint group's UF/UT): regenerating every point must give the same bytes.
    for (const auto& name : canonical_fixtures) {
        SCOPED_TRACE(name);
        const std::string bytes = read_bytes(fixture(name));
        Program prog = parse_ls(bytes, name);
        clear_raw(prog);
        // Controllers print a tiny non-zero value as ".000" or "-.000"; once read, the value is
        // zero and is written "0.000" (only a changed point is regenerated, so this only shows here).
        std::string expected = bytes;
        for (const std::string from : {" -.000 ", "  .000 "}) {
            for (auto k = expected.find(from); k != std::string::npos; k = expected.find(from, k)) {
                expected.replace(k, from.size(), " 0.000 ");
            }
        }
        EXPECT_EQ(to_ls_text(prog), expected);
    }
}

TEST(LsRoundTrip, RandomProgramsRoundTripAndParseToTheirValues) {
    std::mt19937_64 rng(default_seed);
    std::uniform_real_distribution<double> big(-20000.0, 20000.0);
    std::uniform_real_distribution<double> small(-1.0, 1.0);
    std::uniform_real_distribution<double> ang(-180.0, 180.0);
    std::uniform_int_distribution<int> coin(0, 1);
    std::uniform_int_distribution<int> njoints(1, 9);
    for (int c = 0; c < 60; ++c) {
        SCOPED_TRACE(c);
        // build a program from values, generated by the library itself
        Program prog = parse_ls("/PROG  RND\n/ATTR\n/MN\n   1:  !x ;\n/POS\n/END\n", "rnd");
        std::vector<double> truth;
        int number = 1 + static_cast<int>(rng() % 5);
        const int npoints = 1 + static_cast<int>(rng() % 8);
        for (int i = 0; i < npoints; ++i) {
            Position p;
            p.number = number;
            number += 1 + static_cast<int>(rng() % 3);
            if (coin(rng) != 0) p.comment = coin(rng) != 0 ? "c" + std::to_string(i) : "";
            for (int gp = 1; gp <= 3; ++gp) {
                if (gp > 1 && coin(rng) == 0) continue;
                PositionGroup g;
                g.group = gp;
                g.uframe = static_cast<int>(rng() % 10);
                g.utool = static_cast<int>(rng() % 11);
                auto val = [&]() {
                    const double v = coin(rng) != 0 ? big(rng) : small(rng);
                    truth.push_back(v);
                    return v;
                };
                if (coin(rng) != 0) {
                    g.representation = Representation::Cartesian;
                    g.config = Config::parse(coin(rng) != 0 ? "N U T, 0, 0, 0" : "F D B, 1, -1, 0");
                    g.xyzwpr = {val(), val(), val(), ang(rng), ang(rng) / 2.0, ang(rng)};
                    truth.push_back(g.xyzwpr.w);
                    truth.push_back(g.xyzwpr.p);
                    truth.push_back(g.xyzwpr.r);
                    const auto ne = static_cast<std::size_t>(rng() % 4);
                    for (std::size_t k = 0; k < ne; ++k) g.extended_axes.push_back({val(), AxisUnit::Mm});
                } else {
                    g.representation = Representation::Joint;
                    g.has_config = false;
                    const int n = njoints(rng);
                    for (int k = 0; k < n; ++k) {
                        g.joints.push_back({val(), coin(rng) != 0 ? AxisUnit::Deg : AxisUnit::Mm});
                    }
                }
                p.groups.push_back(std::move(g));
            }
            prog.positions.push_back(std::move(p));
        }
        std::string text = to_ls_text(prog);
        // random line ends
        std::string mixed;
        for (char ch : text) {
            if (ch == '\n') {
                mixed += coin(rng) != 0 ? "\r\n" : "\n";
            } else {
                mixed += ch;
            }
        }
        const Program back = parse_ls(mixed, "mixed");
        EXPECT_EQ(to_ls_text(back), mixed);
        ASSERT_EQ(back.positions.size(), prog.positions.size());
        for (std::size_t i = 0; i < prog.positions.size(); ++i) {
            const auto& a = prog.positions[i];
            const auto& b = back.positions[i];
            EXPECT_EQ(a.number, b.number);
            EXPECT_EQ(a.comment, b.comment);
            ASSERT_EQ(a.groups.size(), b.groups.size());
            for (std::size_t k = 0; k < a.groups.size(); ++k) {
                const auto& ga = a.groups[k];
                const auto& gb = b.groups[k];
                EXPECT_EQ(ga.group, gb.group);
                EXPECT_EQ(ga.uframe, gb.uframe);
                EXPECT_EQ(ga.representation, gb.representation);
                EXPECT_NEAR(ga.xyzwpr.x, gb.xyzwpr.x, 5e-4);
                EXPECT_NEAR(ga.xyzwpr.r, gb.xyzwpr.r, 5e-4);
                ASSERT_EQ(ga.joints.size(), gb.joints.size());
                for (std::size_t j = 0; j < ga.joints.size(); ++j) {
                    EXPECT_NEAR(ga.joints[j].value, gb.joints[j].value, 5e-4);
                    EXPECT_EQ(ga.joints[j].unit, gb.joints[j].unit);
                }
                ASSERT_EQ(ga.extended_axes.size(), gb.extended_axes.size());
                if (ga.representation == Representation::Cartesian) {
                    EXPECT_EQ(ga.config, gb.config);
                }
            }
        }
    }
}

// ---- the model and its queries --------------------------------------------------------------

TEST(LsModel, BasicCartesianProgram) {
    const Program prog = read_ls(fixture("basic_cartesian.ls"));
    EXPECT_EQ(prog.name, "BASIC_CART");
    EXPECT_EQ(prog.subtype, "");
    EXPECT_EQ(program_comment(prog), "basic fixture");
    EXPECT_EQ(attribute_value(prog, "LINE_COUNT"), "12");
    EXPECT_EQ(attribute_value(prog, "STACK_SIZE"), "0");
    const auto dg = default_group(prog);
    ASSERT_TRUE(dg.has_value());
    EXPECT_EQ(*dg, (std::array<bool, 5>{true, false, false, false, false}));
    EXPECT_EQ(prog.appl_lines.size(), 1u);
    ASSERT_EQ(prog.positions.size(), 7u);

    const Position& p1 = prog.positions[0];
    EXPECT_EQ(p1.number, 1);
    EXPECT_EQ(p1.comment, "HOME");
    ASSERT_EQ(p1.groups.size(), 1u);
    const PositionGroup& g1 = p1.groups[0];
    EXPECT_EQ(g1.group, 1);
    EXPECT_EQ(g1.uframe, 1);
    EXPECT_EQ(g1.utool, 2);
    EXPECT_EQ(g1.representation, Representation::Cartesian);
    EXPECT_TRUE(g1.taught);
    EXPECT_EQ(g1.config_keyword, "CONFIG");
    EXPECT_EQ(g1.config_text, "N U T, 0, 0, 0");
    EXPECT_EQ(g1.xyzwpr, (Xyzwpr{550.0, 0.0, 300.0, 180.0, 0.0, 90.0}));

    EXPECT_FALSE(prog.positions[1].comment.has_value());
    EXPECT_DOUBLE_EQ(prog.positions[1].groups[0].xyzwpr.p, 0.002);
    ASSERT_TRUE(prog.positions[2].comment.has_value());
    EXPECT_EQ(*prog.positions[2].comment, "");  // P[3:""]
    EXPECT_DOUBLE_EQ(prog.positions[2].groups[0].xyzwpr.w, 0.026);
    EXPECT_DOUBLE_EQ(prog.positions[2].groups[0].xyzwpr.p, -0.063);
    EXPECT_EQ(prog.positions[2].groups[0].config, Config::parse("F U T, 0, 0, -1"));
    EXPECT_DOUBLE_EQ(prog.positions[3].groups[0].xyzwpr.w, -180.0);
    EXPECT_EQ(prog.positions[3].groups[0].xyzwpr.p, 0.0);  // "-.000"
    EXPECT_DOUBLE_EQ(prog.positions[4].groups[0].xyzwpr.x, 12720.393);
    EXPECT_DOUBLE_EQ(prog.positions[4].groups[0].xyzwpr.y, -5361.361);
    EXPECT_DOUBLE_EQ(prog.positions[4].groups[0].xyzwpr.r, 0.215);
    EXPECT_EQ(prog.positions[4].groups[0].config, Config::parse("N D B, 1, 0, 0"));
    ASSERT_NE(prog.find_position(6), nullptr);
    EXPECT_EQ(prog.find_position(6)->number, 6);
    EXPECT_EQ(prog.find_position(99), nullptr);
    EXPECT_EQ(p1.group(2), nullptr);
    EXPECT_EQ(p1.group(1), &p1.groups[0]);
}

TEST(LsModel, MotionsOperandsOffsetsAndActiveFrames) {
    const Program prog = read_ls(fixture("basic_cartesian.ls"));
    ASSERT_EQ(prog.instructions.size(), 12u);
    EXPECT_EQ(prog.mn_lines[0].kind, MnLineKind::SectionHeader);
    // 1: remark, 2: UFRAME_NUM=1, 3: UTOOL_NUM=2
    EXPECT_FALSE(prog.instructions[0].motion.has_value());
    EXPECT_EQ(prog.instructions[0].uframe[0].state, ActiveFrame::State::NotSet);
    const Instruction& i4 = prog.instructions[3];
    EXPECT_EQ(i4.number, 4);
    ASSERT_TRUE(i4.motion.has_value());
    EXPECT_EQ(i4.motion->type, MotionType::Joint);
    ASSERT_EQ(i4.motion->targets.size(), 1u);
    EXPECT_EQ(i4.motion->targets[0].position.kind, PositionRef::Kind::Point);
    EXPECT_EQ(i4.motion->targets[0].position.index, 1);
    EXPECT_EQ(i4.motion->targets[0].position.comment, "HOME");
    EXPECT_EQ(i4.motion->targets[0].position.text, "P[1:HOME]");
    EXPECT_EQ(i4.uframe[0].state, ActiveFrame::State::Number);
    EXPECT_EQ(i4.uframe[0].number, 1);
    EXPECT_EQ(i4.uframe[0].set_at_line, prog.instructions[1].source_line);
    // the setting instruction is named by its /MN line, its text read from there
    EXPECT_EQ(i4.uframe[0].set_by_line, prog.instructions[1].first_mn_line);
    EXPECT_EQ(set_by_text(prog, i4.uframe[0]), "UFRAME_NUM=1 ;");
    EXPECT_EQ(set_by_text(prog, i4.utool[4]), "UTOOL_NUM=2 ;");
    EXPECT_EQ(set_by_text(prog, prog.instructions[0].uframe[0]), "");  // NotSet
    EXPECT_EQ(prog.instructions[0].uframe[0].set_by_line, ActiveFrame::npos);
    EXPECT_EQ(instruction_text(prog, i4), prog.mn_lines[i4.first_mn_line].text.substr(5));
    EXPECT_EQ(instruction_text(prog, prog.instructions[1]), "  UFRAME_NUM=1 ;");
    EXPECT_EQ(i4.utool[0].number, 2);
    EXPECT_EQ(i4.utool[4].number, 2);  // plain UTOOL_NUM applies to every group

    const Motion& m6 = *prog.instructions[5].motion;
    EXPECT_EQ(m6.type, MotionType::Linear);
    ASSERT_EQ(m6.targets[0].offsets.size(), 1u);
    EXPECT_EQ(m6.targets[0].offsets[0].kind, MotionOffset::Kind::Offset);
    ASSERT_TRUE(m6.targets[0].offsets[0].reg.has_value());
    EXPECT_EQ(m6.targets[0].offsets[0].reg->type, "PR");
    EXPECT_EQ(m6.targets[0].offsets[0].reg->index, 5);
    EXPECT_EQ(m6.targets[0].offsets[0].reg->text, "PR[5:shift]");

    const Instruction& i7 = prog.instructions[6];
    const Motion& m7 = *i7.motion;
    EXPECT_EQ(m7.type, MotionType::Circular);
    EXPECT_EQ(i7.mn_line_count, 2u);
    EXPECT_EQ(prog.mn_lines[i7.first_mn_line + 1].kind, MnLineKind::Continuation);
    EXPECT_EQ(prog.mn_lines[i7.first_mn_line + 1].instruction, 6u);
    ASSERT_EQ(m7.targets.size(), 2u);
    EXPECT_EQ(m7.targets[0].position.index, 4);
    EXPECT_EQ(m7.targets[1].position.index, 5);
    EXPECT_EQ(m7.targets[0].offsets.at(0).kind, MotionOffset::Kind::ToolOffset);
    EXPECT_EQ(m7.targets[0].offsets.at(0).reg->index, 6);
    EXPECT_EQ(m7.targets[1].offsets.at(0).reg->index, 7);
    EXPECT_EQ(m7.targets[1].mn_line, i7.first_mn_line + 1);

    const Motion& m8 = *prog.instructions[7].motion;
    EXPECT_EQ(m8.targets[0].offsets.at(0).kind, MotionOffset::Kind::VisionOffset);
    EXPECT_EQ(m8.targets[0].offsets.at(0).reg->type, "VR");
    EXPECT_EQ(m8.targets[0].offsets.at(0).reg->index, 2);

    const Instruction& i10 = prog.instructions[9];
    EXPECT_EQ(i10.motion->targets[0].position.kind, PositionRef::Kind::Register);
    EXPECT_EQ(i10.motion->targets[0].position.index, 10);
    EXPECT_EQ(i10.utool[0].number, 3);  // set by line 9
    const Motion& m11 = *prog.instructions[10].motion;
    ASSERT_EQ(m11.targets[0].offsets.size(), 1u);
    EXPECT_FALSE(m11.targets[0].offsets[0].reg.has_value());  // bare "Offset": OFFSET CONDITION's PR

    // P[7] and P[1] (UT 2) are used after UTOOL_NUM=3: the controller would refuse them
    const auto mismatches = find_frame_mismatches(prog);
    ASSERT_EQ(mismatches.size(), 2u);
    EXPECT_EQ(mismatches[0].point, 7);
    EXPECT_FALSE(mismatches[0].uframe);
    EXPECT_EQ(mismatches[0].point_frame, 2);
    EXPECT_EQ(mismatches[0].active_frame, 3);
    EXPECT_EQ(mismatches[0].instruction, 10u);
    EXPECT_EQ(mismatches[1].point, 1);
}

TEST(LsModel, CrlfJointPointsNonContiguousNumbersAndAnExtraAxisGroup) {
    const Program prog = read_ls(fixture("crlf_joint.ls"));
    EXPECT_EQ(prog.prog_lines[0].eol, "\r\n");
    ASSERT_EQ(prog.positions.size(), 3u);
    EXPECT_EQ(prog.positions[0].number, 5);
    EXPECT_EQ(prog.positions[1].number, 9);
    EXPECT_EQ(prog.positions[2].number, 12);
    EXPECT_EQ(prog.positions[2].comment, "rest");
    const PositionGroup& g = prog.positions[1].groups[0];
    EXPECT_EQ(g.representation, Representation::Joint);
    EXPECT_FALSE(g.has_config);
    ASSERT_EQ(g.joints.size(), 6u);
    EXPECT_DOUBLE_EQ(g.joints[0].value, 54.957);
    EXPECT_DOUBLE_EQ(g.joints[3].value, -0.35);
    EXPECT_EQ(g.joints[3].unit, AxisUnit::Deg);
    const PositionGroup& g2 = prog.positions[2].groups[1];
    EXPECT_EQ(g2.group, 2);
    ASSERT_EQ(g2.joints.size(), 1u);
    EXPECT_DOUBLE_EQ(g2.joints[0].value, 4699.974);
    EXPECT_EQ(g2.joints[0].unit, AxisUnit::Mm);
    EXPECT_EQ(default_group(prog), (std::array<bool, 5>{true, true, false, false, false}));
    EXPECT_EQ(to_joint_point(prog.positions[0], prog.positions[0].groups[0]).joints,
              (std::vector<double>{0.0, -30.0, 30.0, 0.0, 90.0, 0.0}));
    EXPECT_CELLFRAME_ERROR((void)to_cartesian_point(prog.positions[0], prog.positions[0].groups[0]),
                           ErrorCode::WrongKind, {"GP1 of P[5]", "joint point", "to_joint_point"});
}

TEST(LsModel, GermanExportInLatin1AndUtf8) {
    for (const char* name : {"german_latin1.ls", "german_utf8.ls"}) {
        SCOPED_TRACE(name);
        const Program prog = read_ls(fixture(name));
        EXPECT_EQ(prog.name, "FOLGE125");
        EXPECT_TRUE(prog.appl_lines.empty());
        EXPECT_EQ(attribute_value(prog, "PROG_SIZE"), "1132");                        // PROG_GRÖßE
        EXPECT_EQ(attribute_value(prog, "MODIFIED"), "TAG 24-03-16  ZEIT 15:37:40");  // GEÄNDERT
        EXPECT_EQ(attribute_value(prog, "LINE_COUNT"), "8");                          // ZEILEN
        EXPECT_EQ(attribute_value(prog, "STACK_SIZE"), "500");
        EXPECT_EQ(default_group(prog), (std::array<bool, 5>{true, false, false, false, false}));  // DEFAULT_GRUP
        ASSERT_EQ(prog.positions.size(), 3u);
        EXPECT_EQ(prog.positions[0].groups[0].config_keyword, "KONFIG");
        EXPECT_EQ(prog.positions[1].groups[0].config, Config::parse("N U T, 0, 0, 1"));
        // BENUTZER_NUM = UFRAME_NUM, WKZ_NUM = UTOOL_NUM
        ASSERT_EQ(prog.instructions.size(), 8u);
        const Instruction& j1 = prog.instructions[3];
        ASSERT_TRUE(j1.motion.has_value());
        EXPECT_EQ(j1.uframe[0].number, 2);
        EXPECT_EQ(j1.utool[0].number, 1);
        EXPECT_EQ(j1.mn_line_count, 5u);  // the motion, three point-logic lines and "------"
        EXPECT_EQ(prog.mn_lines[j1.first_mn_line + 1].kind, MnLineKind::PointLogic);
        EXPECT_EQ(prog.mn_lines[j1.first_mn_line + 1].number, 1);
        EXPECT_EQ(prog.mn_lines[j1.first_mn_line + 4].kind, MnLineKind::PointLogicEnd);
        EXPECT_EQ(prog.instructions[4].number, 5);
        EXPECT_EQ(prog.instructions[7].utool[0].number, 3);
        EXPECT_EQ(prog.instructions[5].motion->targets[0].offsets.at(0).reg->index, 11);
        EXPECT_TRUE(find_frame_mismatches(prog).empty());
    }
    const Program latin1 = read_ls(fixture("german_latin1.ls"));
    const Program utf8 = read_ls(fixture("german_utf8.ls"));
    EXPECT_EQ(latin1.positions[1].comment,
              "\xDC"
              "bergabe");  // bytes as found
    EXPECT_EQ(utf8.positions[1].comment,
              "\xC3\x9C"
              "bergabe");
    EXPECT_EQ(program_comment(latin1),
              "Schwei\xDF"
              "punkt");
    EXPECT_EQ(canonical_attribute_key("KOMMENTAR"), "COMMENT");
    EXPECT_EQ(canonical_attribute_key("PROG_GR\xC3\x96SSE"), "PROG_SIZE");
    EXPECT_EQ(canonical_attribute_key("SOMETHING_NEW"), "SOMETHING_NEW");
}

TEST(LsModel, UntaughtGp2OnlyMultigroupPrefixedAndEmpty) {
    const Program un = read_ls(fixture("untaught.ls"));
    const PositionGroup& u = un.positions[0].groups[0];
    EXPECT_FALSE(u.taught);
    EXPECT_FALSE(u.uframe.has_value());
    EXPECT_FALSE(u.utool.has_value());
    EXPECT_EQ(u.config, Config::parse("N D B, 0, 0, 0"));
    EXPECT_TRUE(un.positions[1].groups[0].taught);
    EXPECT_CELLFRAME_ERROR((void)to_cartesian_point(un.positions[0], u), ErrorCode::InvalidArgument, {"untaught"});
    EXPECT_CELLFRAME_ERROR((void)to_joint_point(un.positions[0], u), ErrorCode::InvalidArgument, {"untaught"});
    EXPECT_CELLFRAME_ERROR((void)to_joint_point(un.positions[1], un.positions[1].groups[0]), ErrorCode::WrongKind,
                           {"GP1 of P[2]", "Cartesian point", "to_cartesian_point"});

    const Program gp2 = read_ls(fixture("gp2_only.ls"));
    EXPECT_EQ(default_group(gp2), (std::array<bool, 5>{false, true, false, false, false}));
    ASSERT_EQ(gp2.positions.size(), 2u);
    EXPECT_EQ(gp2.positions[0].group(1), nullptr);
    ASSERT_NE(gp2.positions[0].group(2), nullptr);
    EXPECT_EQ(gp2.positions[0].group(2)->representation, Representation::Joint);
    EXPECT_EQ(gp2.positions[1].group(2)->representation, Representation::Cartesian);
    EXPECT_EQ(gp2.positions[1].group(2)->uframe, 3);

    const Program mg = read_ls(fixture("multigroup.ls"));
    EXPECT_EQ(mg.subtype, "Macro");
    EXPECT_EQ(mg.appl_lines.size(), 6u);
    EXPECT_EQ(mg.appl_lines[3].text, "");
    const Position& p2 = mg.positions[1];
    ASSERT_EQ(p2.groups.size(), 3u);
    ASSERT_EQ(p2.groups[0].extended_axes.size(), 3u);
    EXPECT_DOUBLE_EQ(p2.groups[0].extended_axes[0].value, 3996.212);
    EXPECT_DOUBLE_EQ(p2.groups[0].extended_axes[2].value, 90.0);
    EXPECT_EQ(p2.groups[1].representation, Representation::Joint);
    EXPECT_EQ(p2.groups[2].group, 3);
    EXPECT_EQ(p2.groups[2].config, Config::parse("N U B, 0, 0, 0"));
    const Instruction& c5 = mg.instructions[4];
    EXPECT_EQ(c5.motion->type, MotionType::Circular);
    EXPECT_EQ(c5.mn_line_count, 3u);
    EXPECT_EQ(c5.motion->targets.size(), 2u);
    EXPECT_EQ(mg.instructions[3].mn_line_count, 2u);  // "L P[2] ... FINE" + ":  Arc Start[1] ;"

    const Program rx = read_ls(fixture("prefixed_rx.ls"));
    EXPECT_EQ(rx.positions[0].groups[0].name_prefix, "R");
    EXPECT_DOUBLE_EQ(rx.positions[0].groups[0].xyzwpr.z, -974.871);
    EXPECT_EQ(rx.positions[1].groups[0].name_prefix, "");

    const Program empty = read_ls(fixture("empty_pos.ls"));
    EXPECT_TRUE(empty.positions.empty());
    EXPECT_EQ(empty.pos_lines.size(), 1u);
    const Program nopos = read_ls(fixture("no_pos_section.ls"));
    EXPECT_TRUE(nopos.pos_lines.empty());
    EXPECT_EQ(nopos.instructions.size(), 1u);
}

TEST(LsModel, HandEditedFileWithOddSpacingAndMixedLineEnds) {
    const std::string bytes = read_bytes(fixture("handmade_mixed_eol.ls"));
    const Program prog = parse_ls(bytes, "handmade");
    EXPECT_EQ(prog.prog_lines[0].eol, "\r\n");
    EXPECT_EQ(prog.attr_lines[0].eol, "\n");
    ASSERT_EQ(prog.positions.size(), 2u);
    const PositionGroup& g = prog.positions[0].groups[0];
    EXPECT_EQ(g.xyzwpr, (Xyzwpr{200.0, 235.485, 1499.9171, 0.0, -0.098, -90.045}));
    EXPECT_EQ(g.config_text, "NUT, 0, 0, 0");
    EXPECT_EQ(g.config, Config::parse("N U T, 0, 0, 0"));
    EXPECT_EQ(prog.positions[1].comment, "typed");
    EXPECT_EQ(to_joint_point(prog.positions[1], prog.positions[1].groups[0]).joints,
              (std::vector<double>{0.0, 12.5, -45.0, 0.0, -0.5, 200.0}));
    ASSERT_EQ(prog.end_lines.size(), 2u);
    EXPECT_EQ(prog.end_lines[1].text, "trailing notes after /END");
    EXPECT_EQ(prog.end_lines[1].eol, "");
    EXPECT_FALSE(prog.positions[1].leading_raw.empty());  // the blank lines before P[2]
}

TEST(LsModel, IncrementalIndirectAndConditionalFrames) {
    const Program prog = read_ls(fixture("incremental.ls"));
    EXPECT_EQ(incremental_points(prog), (std::vector<int>{2}));
    EXPECT_TRUE(prog.instructions[3].motion->incremental);
    EXPECT_FALSE(prog.instructions[2].motion->incremental);
    const Instruction& i6 = prog.instructions[5];
    EXPECT_EQ(i6.uframe[0].state, ActiveFrame::State::Unknown);  // UFRAME_NUM=R[3]
    EXPECT_EQ(set_by_text(prog, i6.uframe[0]), "UFRAME_NUM=R[3] ;");
    const Instruction& i8 = prog.instructions[7];
    EXPECT_EQ(i8.utool[0].state, ActiveFrame::State::Unknown);  // IF R[1]=1,UTOOL_NUM=4
    const MotionTarget& t = i8.motion->targets.at(0);
    EXPECT_EQ(t.position.kind, PositionRef::Kind::Register);
    EXPECT_EQ(t.position.group, 1);
    EXPECT_EQ(t.position.index, 4);
    EXPECT_EQ(t.position.comment, "approach");
    ASSERT_EQ(t.offsets.size(), 2u);
    EXPECT_EQ(t.offsets[0].reg->group, 1);
    EXPECT_EQ(t.offsets[0].reg->index, 22);
    EXPECT_EQ(t.offsets[1].kind, MotionOffset::Kind::ToolOffset);
    EXPECT_FALSE(t.offsets[1].reg->index.has_value());  // PR[R[5]]
    const Instruction& i11 = prog.instructions[10];
    EXPECT_EQ(i11.uframe[0].state, ActiveFrame::State::Number);  // UFRAME_NUM[GP1]=2
    EXPECT_EQ(i11.uframe[0].number, 2);
    EXPECT_EQ(i11.uframe[1].state, ActiveFrame::State::Unknown);  // GP2 still from R[3]
    EXPECT_EQ(i11.utool[0].number, 1);
    EXPECT_TRUE(find_frame_mismatches(prog).empty());
}

TEST(LsModel, SummaryForInfo) {
    const ProgramSummary s = summarize(read_ls(fixture("basic_cartesian.ls")));
    EXPECT_EQ(s.positions, 7u);
    ASSERT_EQ(s.groups.size(), 1u);
    EXPECT_EQ(s.groups[0].group, 1);
    EXPECT_EQ(s.groups[0].cartesian, 7u);
    EXPECT_EQ(s.groups[0].joint, 0u);
    EXPECT_EQ(s.groups[0].frames, (std::vector<std::pair<int, int>>{{1, 2}}));
    EXPECT_EQ(s.instructions, 12u);
    EXPECT_EQ(s.motions, 8u);
    EXPECT_EQ(s.register_motions, 1u);
    EXPECT_EQ(s.offset_motions, 2u);
    EXPECT_EQ(s.tool_offset_motions, 1u);
    EXPECT_EQ(s.vision_offset_motions, 1u);
    EXPECT_EQ(s.incremental_motions, 0u);
    EXPECT_TRUE(s.unused_points.empty());
    EXPECT_TRUE(s.undefined_points.empty());
    EXPECT_EQ(s.frame_mismatches.size(), 2u);

    const ProgramSummary m = summarize(read_ls(fixture("multigroup.ls")));
    ASSERT_EQ(m.groups.size(), 3u);
    EXPECT_EQ(m.groups[1].group, 2);
    EXPECT_EQ(m.groups[1].joint, 4u);
    EXPECT_EQ(m.groups[2].cartesian, 4u);
    const ProgramSummary u = summarize(read_ls(fixture("untaught.ls")));
    EXPECT_EQ(u.groups.at(0).untaught, 1u);
    EXPECT_EQ(u.groups.at(0).cartesian, 1u);
    const ProgramSummary g2 = summarize(read_ls(fixture("gp2_only.ls")));
    ASSERT_EQ(g2.groups.size(), 1u);
    EXPECT_EQ(g2.groups[0].group, 2);
    EXPECT_EQ(g2.groups[0].frames, (std::vector<std::pair<int, int>>{{3, 1}}));
    const ProgramSummary inc = summarize(read_ls(fixture("incremental.ls")));
    EXPECT_EQ(inc.incremental_motions, 1u);
    const Program odd = parse_ls(minimal_head + "P[2]{\n" + cart_body + "};\n/END\n", "odd");
    const ProgramSummary o = summarize(odd);
    EXPECT_EQ(o.unused_points, (std::vector<int>{2}));
    EXPECT_EQ(o.undefined_points, (std::vector<int>{1}));
    // a joint point taught in UF 0 and moved to under UFRAME_NUM=3 is no mismatch; a Cartesian one is
    const Program mixed = parse_ls(
        "/PROG  T\n/MN\n   1:  UFRAME_NUM=3 ;\n   2:J P[1] 100% FINE    ;\n   3:J P[2] 100% FINE    ;\n/POS\n"
        "P[1]{\n   GP1:\n\tUF : 0, UT : 1,\t\n\tJ1= 0 deg,\tJ2= 0 deg\n};\nP[2]{\n" +
            cart_body + "};\n/END\n",
        "mixed");
    const auto mm = find_frame_mismatches(mixed);
    ASSERT_EQ(mm.size(), 1u);
    EXPECT_EQ(mm[0].point, 2);
    EXPECT_TRUE(mm[0].uframe);
    EXPECT_EQ(mm[0].point_frame, 1);
    EXPECT_EQ(mm[0].active_frame, 3);
}

TEST(LsModel, PalletizingMotionsGoToPointsOfAppNotOfPos) {
    // PAL_n[...] operands: the points of palletizing n, taught in /APPL Palletizing[n], not in /POS
    const Program prog = read_ls(fixture("pallet_stack.ls"));
    ASSERT_EQ(prog.instructions.size(), 8u);
    const Motion& m5 = prog.instructions[4].motion.value();
    EXPECT_EQ(m5.type, MotionType::Joint);
    ASSERT_EQ(m5.targets.size(), 1u);
    const PositionRef& a1 = m5.targets[0].position;
    EXPECT_EQ(a1.kind, PositionRef::Kind::Palletizing);
    EXPECT_EQ(a1.index, 1);  // the palletizing number
    EXPECT_EQ(a1.comment, "A_1");
    EXPECT_EQ(a1.text, "PAL_1[A_1]");
    EXPECT_FALSE(a1.group.has_value());
    const Motion& m6 = prog.instructions[5].motion.value();
    EXPECT_EQ(m6.type, MotionType::Linear);
    EXPECT_EQ(m6.targets.at(0).position.kind, PositionRef::Kind::Palletizing);
    EXPECT_EQ(m6.targets.at(0).position.comment, "BTM");
    EXPECT_EQ(m6.targets.at(0).position.text, "PAL_1[BTM]");
    EXPECT_EQ(prog.instructions[5].uframe[0].number, 1);  // the frames apply to them as to any motion
    // PALLETIZING-B_1 / -END_1 are no motions; the motions to P[1] are as before
    EXPECT_FALSE(prog.instructions[3].motion.has_value());
    EXPECT_FALSE(prog.instructions[6].motion.has_value());
    EXPECT_EQ(prog.instructions[2].motion->targets.at(0).position.kind, PositionRef::Kind::Point);

    const ProgramSummary s = summarize(prog);
    EXPECT_EQ(s.motions, 4u);
    EXPECT_EQ(s.palletizing_motions, 2u);
    EXPECT_EQ(s.register_motions, 0u);
    EXPECT_TRUE(s.unused_points.empty());     // P[1] is used
    EXPECT_TRUE(s.undefined_points.empty());  // PAL_1[...] are not P[1] of /POS
    EXPECT_TRUE(s.frame_mismatches.empty());
    EXPECT_TRUE(incremental_points(prog).empty());
    // the /APPL block is kept as found, its pallet points included
    ASSERT_FALSE(prog.appl_lines.empty());
    EXPECT_EQ(prog.appl_lines[1].text, "Palletizing[1];");
    EXPECT_EQ(prog.positions.size(), 1u);
}

TEST(LsModel, PalletizingOperandsInEveryMotionForm) {
    const std::string text =
        "/PROG  T\n/MN\n"
        "   1:C PAL_2[A_1] Offset,PR[3]   \n"
        "    :  PAL_2[1,1,1] 100mm/sec FINE    ;\n"
        "   2:A PAL_12[R_1] 100mm/sec CNT100    ;\n"
        "   3:L PAL_1[BTM] 100mm/sec FINE INC   ;\n"
        "   4:J PAL_[A_1] 50% FINE    ;\n"  // no palletizing number: not a motion cellframe knows
        "   5:J PR[4] 50% FINE    ;\n"
        "/POS\n/END\n";
    const Program prog = parse_ls(text, "pal.ls");
    EXPECT_EQ(to_ls_text(prog), text);
    const Motion& c = prog.instructions.at(0).motion.value();
    EXPECT_EQ(c.type, MotionType::Circular);
    ASSERT_EQ(c.targets.size(), 2u);
    EXPECT_EQ(c.targets[0].position.kind, PositionRef::Kind::Palletizing);
    EXPECT_EQ(c.targets[0].position.index, 2);
    ASSERT_EQ(c.targets[0].offsets.size(), 1u);
    EXPECT_EQ(c.targets[0].offsets[0].reg->index, 3);
    EXPECT_EQ(c.targets[1].position.kind, PositionRef::Kind::Palletizing);
    EXPECT_EQ(c.targets[1].position.comment, "1,1,1");
    EXPECT_EQ(c.targets[1].mn_line, prog.instructions[0].first_mn_line + 1);
    const PositionRef& r1 = prog.instructions.at(1).motion.value().targets.at(0).position;
    EXPECT_EQ(r1.index, 12);
    EXPECT_EQ(r1.comment, "R_1");
    EXPECT_TRUE(prog.instructions.at(2).motion->incremental);
    EXPECT_FALSE(prog.instructions.at(3).motion.has_value());
    const ProgramSummary s = summarize(prog);
    EXPECT_EQ(s.motions, 4u);
    EXPECT_EQ(s.palletizing_motions, 3u);
    EXPECT_EQ(s.register_motions, 1u);
    EXPECT_EQ(s.incremental_motions, 1u);
    EXPECT_TRUE(incremental_points(prog).empty());  // an INC motion to a PAL point uses no P[n]
    EXPECT_TRUE(s.undefined_points.empty());

    EXPECT_CELLFRAME_ERROR((void)parse_ls("/PROG X\n/MN\n   1:L PAL_1[BTM 100mm/sec FINE ;\n/END\n", "e.ls"),
                           ErrorCode::ParseError,
                           {"e.ls:3:13:", "expected ']' closing the position operand", "PAL_n[...] is not closed"});
}

TEST(LsModel, UnreadableConfigTextIsKeptAsFound) {
    // e.g. a 4-axis robot's shorter CONFIG: kept as bytes, not interpreted, written as found
    const std::string text = one_point(
        "   GP1:\n\tUF : 1, UT : 1,\t\tCONFIG : 'N, 0',\n"
        "\tX =   100.000  mm,\tY =   200.000  mm,\tZ =   300.000  mm,\n"
        "\tW =     0.000 deg,\tP =     0.000 deg,\tR =    90.000 deg\n");
    Program prog = parse_ls(text, "scara.ls");
    const PositionGroup& g = prog.positions[0].groups[0];
    EXPECT_FALSE(g.config_parsed);
    EXPECT_EQ(g.config_text, "N, 0");
    EXPECT_EQ(to_ls_text(prog), text);
    // a changed point is regenerated with its CONFIG text as found (edits: LsEdit.UnreadableConfigText...)
    prog.positions[0].groups[0].xyzwpr.z += 1.0;
    EXPECT_NE(
        to_ls_text(prog).find(
            "\tUF : 1, UT : 1,\t\tCONFIG : 'N, 0',\n\tX =   100.000  mm,\tY =   200.000  mm,\tZ =   301.000  mm,"),
        std::string::npos);
}

TEST(LsModel, GeneratedStyleMotionLinesAreRecognised) {
    const std::string text =
        "/PROG layer_1\n/ATTR\n/MN\n:SR[30]=57.0;\n1: L P[1] 240cm/min CNT100 COORD ;\n: Arc Start[1];\n"
        "2: L P[2] WELD_SPEED CNT100 COORD PTH ;\n3:  JMP LBL[1] ;\n4:  CALL X ;\n5:  ABORT ;\n/POS\n/END\n";
    const Program prog = parse_ls(text, "gen.ls");
    EXPECT_EQ(to_ls_text(prog), text);
    EXPECT_EQ(prog.mn_lines[1].kind, MnLineKind::Other);  // ":SR[30]=57.0;" before any numbered line
    ASSERT_EQ(prog.instructions.size(), 5u);
    ASSERT_TRUE(prog.instructions[0].motion.has_value());
    EXPECT_EQ(prog.instructions[0].motion->type, MotionType::Linear);
    EXPECT_EQ(prog.instructions[0].mn_line_count, 2u);
    EXPECT_TRUE(prog.instructions[1].motion.has_value());
    EXPECT_FALSE(prog.instructions[2].motion.has_value());  // JMP
    EXPECT_FALSE(prog.instructions[3].motion.has_value());  // CALL
    EXPECT_FALSE(prog.instructions[4].motion.has_value());  // ABORT
}

// ---- writing ---------------------------------------------------------------------------------

TEST(LsNumbers, FormatAsControllersPrint) {
    EXPECT_EQ(format_ls_number(0.0), "0.000");
    EXPECT_EQ(format_ls_number(-0.0), "0.000");
    EXPECT_EQ(format_ls_number(0.215), ".215");
    EXPECT_EQ(format_ls_number(-0.063), "-.063");
    EXPECT_EQ(format_ls_number(0.0001), "0.000");
    EXPECT_EQ(format_ls_number(-0.0004), "0.000");
    EXPECT_EQ(format_ls_number(0.0006), ".001");
    EXPECT_EQ(format_ls_number(0.9996), "1.000");
    EXPECT_EQ(format_ls_number(-0.9996), "-1.000");
    EXPECT_EQ(format_ls_number(550.0), "550.000");
    EXPECT_EQ(format_ls_number(-180.0), "-180.000");
    EXPECT_EQ(format_ls_number(12720.3934), "12720.393");
    EXPECT_EQ(format_ls_field(550.0), "   550.000");
    EXPECT_EQ(format_ls_field(-0.063), "     -.063");
    EXPECT_EQ(format_ls_field(-1435.948), " -1435.948");
    EXPECT_EQ(format_ls_field(12720.393), " 12720.393");
    EXPECT_EQ(format_ls_field(-12345.678), "-12345.678");
    EXPECT_EQ(format_ls_field(123456.789), "123456.789");
    EXPECT_EQ(format_ls_field(-123456.789), "-123456.789");  // widens past 10
    EXPECT_CELLFRAME_ERROR((void)format_ls_number(std::nan("")), ErrorCode::NonFinite, {"finite"});
    EXPECT_CELLFRAME_ERROR((void)format_ls_field(std::numeric_limits<double>::infinity()), ErrorCode::NonFinite,
                           {"finite"});
}

TEST(LsNumbers, ValuesBeyondThePlausibilityLimitAreNeverWritten) {
    // ±1e6 (mm or deg: tol::max_length_mm, tol::max_angle_deg) is the longest /POS text
    EXPECT_EQ(format_ls_number(1e6), "1000000.000");
    EXPECT_EQ(format_ls_field(-1e6), "-1000000.000");
    for (const double bad : {1.7e308, -1.7e308, 1e7, std::nextafter(1e6, 2e6)}) {
        EXPECT_CELLFRAME_ERROR((void)format_ls_number(bad), ErrorCode::OutOfRange,
                               {"a /POS value is ", "beyond the plausibility limit of ±1e+06 mm or deg"});
    }
    EXPECT_CELLFRAME_ERROR((void)format_ls_number(-std::numeric_limits<double>::infinity()), ErrorCode::NonFinite,
                           {"-infinity"});
    // a program whose value was set beyond the limit: refused by the point conversion and the writer
    Program prog = read_ls(fixture("basic_cartesian.ls"));
    prog.positions[0].groups[0].xyzwpr.y = 1.7e308;
    EXPECT_CELLFRAME_ERROR((void)to_cartesian_point(prog.positions[0], prog.positions[0].groups[0]),
                           ErrorCode::OutOfRange, {"GP1 of P[", "y is 1.7e+308 mm", "plausibility limit"});
    EXPECT_CELLFRAME_ERROR((void)to_ls_text(prog), ErrorCode::OutOfRange, {"1.7e+308"});
    prog.positions[0].groups[0].xyzwpr.y = 0.0;
    prog.positions[0].groups[0].xyzwpr.r = -1e7;
    EXPECT_CELLFRAME_ERROR((void)to_cartesian_point(prog.positions[0], prog.positions[0].groups[0]),
                           ErrorCode::OutOfRange, {"r is -1e+07 deg"});
}

namespace {

/// The /POS text of a value by the rules of format_ls_number, from std::to_chars (the reference
/// the writer's own integer formatting must reproduce).
std::string reference_ls_number(double v) {
    if (std::abs(v) < 5e-4) return "0.000";  // tol::print_zero
    char buf[64];
    const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed, 3);
    std::string s(buf, r.ptr);
    if (s == "0.000" || s == "-0.000") return "0.000";
    if (s.rfind("0.", 0) == 0) s.erase(0, 1);
    if (s.rfind("-0.", 0) == 0) s.erase(1, 1);
    return s;
}

/// Seeded values of every kind a /POS value takes: magnitudes from 1e-5 to 1e6 (log-uniform),
/// values with 3 decimals and their neighbours, exact ties at the fourth decimal (odd multiples of
/// 1/16), the print-zero and plausibility limits.
std::vector<double> ls_number_cases() {
    std::mt19937_64 rng(default_seed + 31);
    std::uniform_real_distribution<double> exponent(-5.0, 6.0);
    std::uniform_int_distribution<std::int64_t> milli(-1000000000, 1000000000);
    std::uniform_int_distribution<std::int64_t> sixteenths(-16000000, 16000000);
    std::bernoulli_distribution negative(0.5);
    std::vector<double> out = {0.0,
                               -0.0,
                               5e-4,
                               -5e-4,
                               std::nextafter(5e-4, 0.0),
                               4.9999e-4,
                               5.0001e-4,
                               1e6,
                               -1e6,
                               0.0625,
                               -0.0625,
                               0.1875,
                               999.9995,
                               -999.9995,
                               0.9995,
                               1e-300,
                               std::numeric_limits<double>::denorm_min()};
    for (int i = 0; i < 200000; ++i) {
        const double m = std::pow(10.0, exponent(rng));
        out.push_back(negative(rng) ? -m : m);
        const double k = static_cast<double>(milli(rng)) / 1000.0;
        out.push_back(k);
        out.push_back(std::nextafter(k, 2e6));
        out.push_back(std::nextafter(k, -2e6));
        const double tie = static_cast<double>(2 * sixteenths(rng) + 1) / 16.0;  // tie · 1000 ends in .5
        out.push_back(tie);
        out.push_back(std::nextafter(tie, negative(rng) ? 2e6 : -2e6));
    }
    out.erase(std::remove_if(out.begin(), out.end(), [](double v) { return !(std::abs(v) <= 1e6); }), out.end());
    return out;
}

}  // namespace

TEST(LsNumbers, EveryValuePrintsAsStdToCharsRoundsIt) {
    // Property: format_ls_number and format_ls_field (the writer's formatting, exact integer
    // rounding) give the characters of std::to_chars(fixed, 3) with the /POS rules applied.
    for (const double v : ls_number_cases()) {
        const std::string want = reference_ls_number(v);
        ASSERT_EQ(format_ls_number(v), want) << std::hexfloat << v;
        const std::string field = format_ls_field(v);
        ASSERT_EQ(field, std::string(want.size() < 10 ? 10 - want.size() : 0, ' ') + want) << std::hexfloat << v;
    }
}

TEST(LsNumbers, AGroupIsRegeneratedExactlyWhenAValuePrintsDifferently) {
    // Property: a group whose values still print as read keeps its bytes; one whose value prints
    // differently is patched (issue 12: the new number in the token's field, the rest kept). The
    // file's layout is not the controller's (X's field three blanks wider), so a regenerated group
    // would show.
    const std::string head =
        "/PROG  T\n/ATTR\n/MN\n   1:J P[1] 100% FINE    ;\n/POS\nP[1]{\n   GP1:\n"
        "\tUF : 1, UT : 1,\t\tCONFIG : 'N U T, 0, 0, 0',\n\tX =    ";
    const std::string tail =
        "  mm,\tY =     0.000  mm,\tZ =     0.000  mm,\n\tW =     0.000 deg,\tP =     0.000 deg,"
        "\tR =     0.000 deg\n};\n/END\n";
    std::mt19937_64 rng(default_seed + 32);
    std::uniform_int_distribution<int> pick(0, 3);
    std::size_t kept = 0;
    std::size_t regenerated = 0;
    const std::vector<double> cases = ls_number_cases();
    for (std::size_t i = 0; i < cases.size(); i += 97) {
        const std::string read_text = reference_ls_number(cases[i]);
        const std::string text = head + read_text + tail;
        Program prog = parse_ls(text, "x.ls");
        double& x = prog.positions[0].groups[0].xyzwpr.x;
        const double as_read = x;
        // the new value: the same, a neighbour, half a unit of the last digit away, or another case
        const double candidates[4] = {as_read, std::nextafter(as_read, pick(rng) < 2 ? 2e6 : -2e6),
                                      as_read + (pick(rng) < 2 ? 5e-4 : -5e-4), cases[(i * 7919) % cases.size()]};
        x = candidates[pick(rng)];
        const bool same = reference_ls_number(x) == reference_ls_number(as_read);
        const std::string out = to_ls_text(prog);
        ASSERT_EQ(out == text, same) << std::hexfloat << as_read << " -> " << x;
        if (same) {
            ++kept;
        } else {
            ++regenerated;
            // (issue 12) a changed group read from a file is patched: the new number right-aligned
            // in the token's field ("    " + read_text here), keeping a blank after '='
            const std::string written = reference_ls_number(x);
            const std::size_t width = std::max(read_text.size() + 4, written.size() + 1);
            const std::string field = std::string(width - written.size(), ' ') + written;
            EXPECT_NE(out.find("\tX =" + field + "  mm,"), std::string::npos) << out;
        }
    }
    EXPECT_GT(kept, 1000u);
    EXPECT_GT(regenerated, 1000u);
}

TEST(LsWrite, UnwritableValuesAreRefused) {
    Program prog = read_ls(fixture("basic_cartesian.ls"));
    prog.positions[0].groups[0].xyzwpr.x = std::nan("");
    EXPECT_CELLFRAME_ERROR((void)to_ls_text(prog), ErrorCode::NonFinite, {"finite"});
    Program p2 = read_ls(fixture("basic_cartesian.ls"));
    p2.positions[0].comment = "a \"quoted\" word";
    EXPECT_CELLFRAME_ERROR((void)to_ls_text(p2), ErrorCode::InvalidArgument, {"P[1]", "quote"});
    Program p3 = read_ls(fixture("crlf_joint.ls"));
    p3.positions[0].groups[0].joints.clear();
    EXPECT_CELLFRAME_ERROR((void)to_ls_text(p3), ErrorCode::InvalidArgument, {"GP1", "0 joints"});
    Program p4 = read_ls(fixture("basic_cartesian.ls"));
    p4.positions[0].groups[0].group = 7;
    EXPECT_CELLFRAME_ERROR((void)to_ls_text(p4), ErrorCode::InvalidArgument, {"GP7"});
    Program p5 = read_ls(fixture("basic_cartesian.ls"));
    p5.positions[0].groups[0].uframe = -1;
    EXPECT_CELLFRAME_ERROR((void)to_ls_text(p5), ErrorCode::OutOfRange, {"GP1", "UF -1", "0 or more"});
    p5.positions[0].groups[0].uframe = 1;
    p5.positions[0].groups[0].utool = -2;
    EXPECT_CELLFRAME_ERROR((void)to_ls_text(p5), ErrorCode::OutOfRange, {"GP1", "UT -2", "0 or more"});
    Program p6 = read_ls(fixture("basic_cartesian.ls"));
    p6.positions[0].number = 0;
    EXPECT_CELLFRAME_ERROR((void)to_ls_text(p6), ErrorCode::InvalidArgument, {"number 0", "start at 1"});
}

TEST(LsWrite, PointsAddedToAProgramAreWrittenInControllerLayout) {
    Program prog = read_ls(fixture("no_pos_section.ls"));
    Position p;
    p.number = 3;
    p.comment = "new";
    PositionGroup g;
    g.group = 1;
    g.uframe = 1;
    g.utool = 1;
    g.config = Config::parse("N U T, 0, 0, 0");
    g.xyzwpr = {0.5, -0.25, 1234.5678, 180.0, -90.0, 0.0};
    p.groups.push_back(g);
    prog.positions.push_back(p);
    EXPECT_EQ(to_ls_text(prog),
              "/PROG  NO_POS\n/ATTR\n/MN\n   1:  CALL OTHER    ;\n/POS\nP[3:\"new\"]{\n   GP1:\n"
              "\tUF : 1, UT : 1,\t\tCONFIG : 'N U T, 0, 0, 0',\n"
              "\tX =      .500  mm,\tY =     -.250  mm,\tZ =  1234.568  mm,\n"
              "\tW =   180.000 deg,\tP =   -90.000 deg,\tR =     0.000 deg\n};\n/END\n");
    const Program back = parse_ls(to_ls_text(prog), "back");
    EXPECT_EQ(back.positions.at(0).groups.at(0).xyzwpr.z, 1234.568);
}

// ---- errors ---------------------------------------------------------------------------------

TEST(LsErrors, SectionStructure) {
    EXPECT_CELLFRAME_ERROR((void)parse_ls("", "e.ls"), ErrorCode::ParseError,
                           {"e.ls:1:1:", "expected '/PROG <name>'", "found the end of the file"});
    EXPECT_CELLFRAME_ERROR((void)parse_ls("hello\n/PROG X\n", "e.ls"), ErrorCode::ParseError,
                           {"e.ls:1:1:", "expected '/PROG <name>'", "found 'hello'"});
    EXPECT_CELLFRAME_ERROR((void)parse_ls("/ATTR\n", "e.ls"), ErrorCode::ParseError,
                           {"e.ls:1:1:", "expected '/PROG <name>'", "found '/ATTR'"});
    EXPECT_CELLFRAME_ERROR((void)parse_ls("/PROG\n/MN\n/END\n", "e.ls"), ErrorCode::ParseError,
                           {"e.ls:1:6:", "expected a program name", "found the end of the line"});
    EXPECT_CELLFRAME_ERROR(
        (void)parse_ls("/PROG X\n/MN\n   1:  !a ;\n", "e.ls"), ErrorCode::ParseError,
        {"e.ls:4:1:", "expected /POS or /END", "found the end of the file",
         "the file ends in /MN (its last line is line 3, '   1:  !a ;') without /END: it was cut short"});
    EXPECT_CELLFRAME_ERROR((void)parse_ls("/PROG X\n/MN\n/ATTR\n/END\n", "e.ls"), ErrorCode::ParseError,
                           {"e.ls:3:1:", "expected /POS or /END", "found '/ATTR'", "order /PROG, /ATTR"});
    EXPECT_CELLFRAME_ERROR((void)parse_ls("/PROG X\n/MN\n/MN\n/END\n", "e.ls"), ErrorCode::ParseError,
                           {"e.ls:3:1: a second /MN (the first is at line 2)", "two programs joined"});
    EXPECT_CELLFRAME_ERROR((void)parse_ls("/PROG X\n/ATTR\n/POS\n/END\n", "e.ls"), ErrorCode::ParseError,
                           {"e.ls:3:1:", "expected /APPL or /MN", "found '/POS'"});
    EXPECT_CELLFRAME_ERROR((void)parse_ls("/PROG X\n/MN\n/FOO\n/END\n", "e.ls"), ErrorCode::ParseError,
                           {"e.ls:3:1:", "found '/FOO'", "kept before /MN"});
    EXPECT_CELLFRAME_ERROR((void)parse_ls("/PROG X\n/MN\n   1:L P[3 100mm/sec FINE ;\n/END\n", "e.ls"),
                           ErrorCode::ParseError, {"e.ls:3:9:", "expected ']' closing the position operand"});
    // /APPL takes any content, even lines that look like sections
    EXPECT_NO_THROW((void)parse_ls("/PROG X\n/APPL\n/WHATEVER : 1;\n/MN\n/END\n", "ok.ls"));
}

TEST(LsErrors, PositionsWithFileLineColumnExpectedAndFound) {
    // minimal_head has 5 lines: the position starts on line 6
    struct Case {
        std::string body;  // the text between "P[1]{\n" and "};"
        std::vector<std::string> fragments;
    };
    const std::vector<Case> cases = {
        {"   GX1:\n", {"p.ls:7:4:", "expected 'GP<n>:'", "found 'GX1:'"}},
        {"", {"p.ls:7:1:", "'GP<n>:' starting the first motion group"}},
        {"   GP6:\n", {"p.ls:7:6:", "a group number 1..5", "found '6'"}},
        {"   GP1\n", {"p.ls:7:7:", "':' after GP1", "found the end of the line"}},
        {"   GP1:\n\tUX : 1,\n", {"p.ls:8:2:", "expected 'UF :'", "found 'UX : 1,'", "UF : i, UT : k"}},
        {"   GP1:\n\tUF : x, UT : 1,\n", {"p.ls:8:7:", "a UF number or F", "found 'x, UT : 1,'"}},
        {"   GP1:\n\tUF : 1 UT : 1,\n", {"p.ls:8:9:", "',' after the UF number", "found 'UT : 1,'"}},
        {"   GP1:\n\tUF : 1, UT : 1,\t\tCONFIG : 'N U T, 0, 0, 0,\n",
         {"p.ls:8:44:", "''' closing the CONFIG", "found the end of the line"}},
        {"   GP1:\n\tUF : 1, UT : 1,\n\tQ = 1.000 mm\n",
         {"p.ls:9:2:", "an axis name", "found 'Q = 1.000 mm'", "GP1 of P[1]"}},
        {"   GP1:\n\tUF : 1, UT : 1,\n\tX = 1.2.3 mm\n", {"p.ls:9:6:", "a number or ******** for X", "found '1.2.3'"}},
        {"   GP1:\n\tUF : 1, UT : 1,\n\tX = abc mm\n", {"p.ls:9:6:", "a number or ******** for X", "found 'abc mm'"}},
        {"   GP1:\n\tUF : 1, UT : 1,\n\tX = 1.0 cm\n", {"p.ls:9:10:", "the unit mm or deg", "found 'cm'"}},
        {"   GP1:\n\tUF : 1, UT : 1,\n\tX = 1.0 mm,\tW = 1.0 mm\n", {"p.ls:9:22:", "the unit deg for W", "found 'mm'"}},
        {"   GP1:\n\tUF : 1, UT : 1,\n\tX = 1 mm,\tY = 2 mm,\tZ = 3 mm,\n\tW = 0 deg,\tP = 0 deg\n",
         {"p.ls:11:1:", "X, Y, Z, W, P and R in GP1 of P[1]", "missing R"}},
        {"   GP1:\n\tUF : 1, UT : 1,\n\tX = 1 mm,\tJ1= 2 deg\n",
         {"p.ls:9:12:", "a Cartesian value", "found 'J1= 2 deg'"}},
        {"   GP1:\n\tUF : 1, UT : 1,\n\tJ1= 1 deg,\tX = 2 mm\n", {"p.ls:9:13:", "a joint value", "found 'X = 2 mm'"}},
        {"   GP1:\n\tUF : 1, UT : 1,\n\tJ1= 1 deg,\tJ3= 2 deg\n",
         {"p.ls:9:13:", "expected J2", "found 'J3= 2 deg'", "in order"}},
        {"   GP1:\n\tUF : 1, UT : 1,\n\tX = 1 mm,\tX = 2 mm\n", {"p.ls:9:12:", "each of X Y Z W P R once"}},
        {"   GP1:\n\tUF : 1, UT : 1,\n\tJ1= 1 deg\tJ2= 2 deg\n", {"p.ls:9:12:", "',' before the next value"}},
        {"   GP1:\n\tUF : 1, UT : 1,\n\tJ1= 1 deg\n   GP1:\n\tUF : 1, UT : 1,\n\tJ1= 1 deg\n",
         {"p.ls:10:6:", "each group once", "lists GP1 twice"}},
        {"   GP1:\n\tUF : 1, UT : 1,\n", {"p.ls:9:1:", "the values of GP1 of P[1]", "found '};'"}},
    };
    for (const auto& c : cases) {
        SCOPED_TRACE(c.body);
        const std::string text = one_point(c.body);
        try {
            (void)parse_ls(text, "p.ls");
            ADD_FAILURE() << "no error for:\n" << text;
        } catch (const Error& e) {
            EXPECT_EQ(e.code(), ErrorCode::ParseError);
            for (const auto& f : c.fragments) {
                EXPECT_NE(std::string(e.what()).find(f), std::string::npos)
                    << "message \"" << e.what() << "\" lacks \"" << f << "\"";
            }
        }
    }
    EXPECT_CELLFRAME_ERROR((void)parse_ls(minimal_head + "X[1]{\n/END\n", "p.ls"), ErrorCode::ParseError,
                           {"p.ls:6:1:", "'P[<number>]{' starting a position, or /END", "found 'X[1]{'"});
    EXPECT_CELLFRAME_ERROR((void)parse_ls(minimal_head + "P[0]{\n" + cart_body + "};\n/END\n", "p.ls"),
                           ErrorCode::ParseError, {"p.ls:6:3:", "a point number (1 or more)", "found '0'"});
    EXPECT_CELLFRAME_ERROR((void)parse_ls(minimal_head + "P[a]{\n/END\n", "p.ls"), ErrorCode::ParseError,
                           {"p.ls:6:3:", "a point number", "found 'a]{'"});
    EXPECT_CELLFRAME_ERROR((void)parse_ls(minimal_head + "P[1:\"abc]{\n/END\n", "p.ls"), ErrorCode::ParseError,
                           {"p.ls:6:11:", "closing the comment of P[1]", "found the end of the line"});
    EXPECT_CELLFRAME_ERROR((void)parse_ls(minimal_head + "P[1]\n" + cart_body + "};\n/END\n", "p.ls"),
                           ErrorCode::ParseError, {"p.ls:6:5:", "'{' after P[1]", "found the end of the line"});
    EXPECT_CELLFRAME_ERROR((void)parse_ls(minimal_head + "P[1]{\n" + cart_body + "}\n/END\n", "p.ls"),
                           ErrorCode::ParseError, {"p.ls:12:1:", "';' after '}' closing P[1]", "found /END"});
    EXPECT_CELLFRAME_ERROR((void)parse_ls(minimal_head + "P[1]{\n" + cart_body + "/END\n", "p.ls"),
                           ErrorCode::ParseError,
                           {"p.ls:11:1: P[1] (line 6) is not closed: '};' is missing before /END (line 11)"});
    EXPECT_CELLFRAME_ERROR(
        (void)parse_ls(minimal_head + "P[1]{\n" + cart_body + "};\nP[1]{\n" + cart_body + "};\n/END\n", "p.ls"),
        ErrorCode::ParseError,
        {"p.ls:12:1: P[1] is defined twice, at lines 6 and 12: a controller writes each point once"});
}

TEST(LsErrors, InputSizeLimit) {
    // a regular file: its size against the limit before reading, exactly at the limit accepted
    TempDir dir;
    const std::string text = read_bytes(fixture("basic_cartesian.ls"));
    const fs::path file = dir.path / "p.ls";
    write_bytes(file, text);
    EXPECT_EQ(read_ls(file, text.size()).positions.size(), read_ls(file).positions.size());
    EXPECT_CELLFRAME_ERROR(
        (void)read_ls(file, text.size() - 1), ErrorCode::ResourceLimit,
        {"cannot read '", "p.ls': it holds " + std::to_string(text.size()) + " bytes",
         "reads at most " + std::to_string(text.size() - 1) + " bytes, by default fanuc::max_ls_file_bytes",
         "check that this is the .LS program you mean"});
    // a generated file just over a small limit, with the size in MiB
    const std::uintmax_t limit = std::uintmax_t{1} << 20;
    write_bytes(dir.path / "big.ls", text + std::string(limit, ' '));
    EXPECT_CELLFRAME_ERROR(
        (void)read_ls(dir.path / "big.ls", limit), ErrorCode::ResourceLimit,
        {"it holds " + std::to_string(limit + text.size()) + " bytes (1 MiB)", "at most 1048576 bytes (1 MiB)"});
    EXPECT_EQ(max_ls_file_bytes, std::uintmax_t{256} * 1024 * 1024);
    // a device without end: read in blocks up to the limit, then refused (the default limit too)
    if (fs::exists("/dev/zero")) {
        EXPECT_CELLFRAME_ERROR((void)read_ls("/dev/zero", limit), ErrorCode::ResourceLimit,
                               {"cannot read '/dev/zero': it is not a regular file (a device or a pipe) and gives "
                                "more bytes than the limit; read_ls reads at most 1048576 bytes (1 MiB)"});
        EXPECT_CELLFRAME_ERROR((void)read_ls("/dev/zero"), ErrorCode::ResourceLimit,
                               {"'/dev/zero'", "at most 268435456 bytes (256 MiB)"});
    }
    // an empty device is read (and is not a program)
    if (fs::exists("/dev/null")) {
        EXPECT_CELLFRAME_ERROR((void)read_ls("/dev/null", limit), ErrorCode::ParseError, {"/dev/null:"});
    }
}

TEST(LsErrors, IoErrorsAndNothingIsWrittenOnError) {
    TempDir dir;
    EXPECT_CELLFRAME_ERROR((void)read_ls(dir.path / "missing.ls"), ErrorCode::IoError, {"cannot open", "missing.ls"});
    EXPECT_CELLFRAME_ERROR((void)read_ls(dir.path), ErrorCode::IoError, {"is a directory"});
    const Program prog = read_ls(fixture("basic_cartesian.ls"));
    EXPECT_CELLFRAME_ERROR(write_ls(prog, dir.path / "no_such_dir" / "out.ls"), ErrorCode::IoError,
                           {"cannot create a temporary file", "no_such_dir"});
    EXPECT_CELLFRAME_ERROR(write_ls(prog, dir.path), ErrorCode::IoError, {"is a directory"});
    EXPECT_TRUE(dir.listing().empty());

    // a value that cannot be written: nothing is created, an existing target is untouched
    Program bad = prog;
    bad.positions[2].groups[0].xyzwpr.w = std::numeric_limits<double>::infinity();
    EXPECT_CELLFRAME_ERROR(write_ls(bad, dir.path / "new.ls"), ErrorCode::NonFinite, {"finite"});
    EXPECT_TRUE(dir.listing().empty());
    write_bytes(dir.path / "old.ls", "previous content");
    EXPECT_CELLFRAME_ERROR(write_ls(bad, dir.path / "old.ls"), ErrorCode::NonFinite, {"finite"});
    EXPECT_EQ(read_bytes(dir.path / "old.ls"), "previous content");
    EXPECT_EQ(dir.listing(), (std::set<std::string>{"old.ls"}));

    WriteOptions no_replace;
    no_replace.allow_overwrite_existing = false;
    EXPECT_CELLFRAME_ERROR(write_ls(prog, dir.path / "old.ls", no_replace), ErrorCode::InvalidArgument,
                           {"old.ls", "exists", "allow_overwrite_existing"});
    EXPECT_EQ(read_bytes(dir.path / "old.ls"), "previous content");
    write_ls(prog, dir.path / "old.ls");  // replacing another file is allowed by default
    EXPECT_EQ(read_bytes(dir.path / "old.ls"), read_bytes(fixture("basic_cartesian.ls")));
    EXPECT_EQ(dir.listing(), (std::set<std::string>{"old.ls"}));  // no temporary file left behind
}

TEST(LsErrors, TheInputIsNeverOverwrittenUnlessAsked) {
    TempDir dir;
    const fs::path in = dir.path / "prog.ls";
    fs::copy_file(fixture("basic_cartesian.ls"), in);
    Program prog = read_ls(in);
    prog.positions[0].groups[0].xyzwpr.x += 1.0;  // the program now differs from the file
    EXPECT_CELLFRAME_ERROR(write_ls(prog, in), ErrorCode::InvalidArgument,
                           {"prog.ls", "read from", "allow_overwrite_input"});
    EXPECT_CELLFRAME_ERROR(write_ls(prog, dir.path / "." / "prog.ls"), ErrorCode::InvalidArgument, {"read from"});
    EXPECT_EQ(read_bytes(in), read_bytes(fixture("basic_cartesian.ls")));
    WriteOptions allow;
    allow.allow_overwrite_input = true;
    write_ls(prog, in, allow);
    EXPECT_EQ(read_bytes(in), to_ls_text(prog));
    EXPECT_EQ(dir.listing(), (std::set<std::string>{"prog.ls"}));
}

TEST(LsErrors, ReadingNeverWrites) {
    TempDir dir;
    for (const auto& name : all_fixtures) fs::copy_file(fixture(name), dir.path / name);
    const auto before = dir.listing();
    std::vector<fs::file_time_type> times;
    for (const auto& name : before) times.push_back(fs::last_write_time(dir.path / name));
    for (const auto& name : before) (void)read_ls(dir.path / name);
    EXPECT_EQ(dir.listing(), before);
    std::size_t k = 0;
    for (const auto& name : before) {
        EXPECT_EQ(fs::last_write_time(dir.path / name), times[k++]) << name;
        EXPECT_EQ(read_bytes(dir.path / name), read_bytes(fixture(name))) << name;
    }
}
