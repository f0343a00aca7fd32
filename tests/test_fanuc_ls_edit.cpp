// Tests of editing FANUC .LS programs (include/cellframe/fanuc/ls_edit.hpp): point lists and
// selections, the checks before an edit, edit_points and its report, shift, tool_shift, reexpress
// and the transfer to another cell, each checked on a simulated cell where it has a physical
// meaning; and how write_ls puts an edited program in place (its temporary files). Reading and
// the text written are tests/test_fanuc_ls.cpp; compensate and transfer_to_robot are tested with
// the calibration.

#include <cellframe/cell/cell_transfer.hpp>
#include <cellframe/cell/offset.hpp>
#include <cellframe/fanuc/ls.hpp>
#include <cellframe/fanuc/ls_edit.hpp>
#include <cellframe/frames/frame_table.hpp>

#include "cellframe_test.hpp"
#include "ls_test_support.hpp"

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <random>
#include <set>
#include <span>
#include <string>
#include <utility>
#include <vector>

#if defined(__unix__) || defined(__APPLE__)
#include <unistd.h>
#define CELLFRAME_TEST_HAVE_PIDS 1
#endif

namespace fs = std::filesystem;
using namespace cellframe;
using namespace cellframe::fanuc;
using cellframe::testing::default_seed;
using cellframe::testing::fixture;
using cellframe::testing::read_bytes;

namespace {

const std::vector<std::string> all_fixtures = {
    "basic_cartesian.ls", "crlf_joint.ls", "german_latin1.ls",      "german_utf8.ls", "untaught.ls",
    "gp2_only.ls",        "multigroup.ls", "handmade_mixed_eol.ls", "prefixed_rx.ls", "incremental.ls",
    "wide_values.ls",     "empty_pos.ls",  "no_pos_section.ls",
};

/// The lines without CRs (the shared split_lines, CarriageReturn::Drop).
std::vector<std::string> split_lines(const std::string& s) {
    return cellframe::testing::split_lines(s, cellframe::testing::CarriageReturn::Drop);
}

/// Indices of lines that differ (texts of equal line count).
std::vector<std::size_t> differing_lines(const std::string& a, const std::string& b) {
    const auto la = split_lines(a);
    const auto lb = split_lines(b);
    EXPECT_EQ(la.size(), lb.size());
    std::vector<std::size_t> out;
    for (std::size_t i = 0; i < std::min(la.size(), lb.size()); ++i) {
        if (la[i] != lb[i]) out.push_back(i);
    }
    return out;
}

Pose random_offset(std::mt19937_64& rng, double mm = 50.0, double deg = 10.0) {
    std::uniform_real_distribution<double> t(-mm, mm);
    std::uniform_real_distribution<double> a(-deg, deg);
    return Pose::from_xyzwpr({t(rng), t(rng), t(rng), a(rng), a(rng), a(rng)});
}

const std::string minimal_head = "/PROG  T\n/ATTR\n/MN\n   1:J P[1] 100% FINE    ;\n/POS\n";

std::string one_point(const std::string& body) { return minimal_head + "P[1]{\n" + body + "};\n/END\n"; }

}  // namespace

// ---- point lists ------------------------------------------------------------------------------

TEST(LsNumbers, PointLists) {
    EXPECT_EQ(parse_point_numbers("1-20,25"), (std::vector<NumberRange>{{1, 20}, {25, 25}}));
    EXPECT_EQ(parse_point_numbers(" 3 , 5 - 7 "), (std::vector<NumberRange>{{3, 3}, {5, 7}}));
    EXPECT_CELLFRAME_ERROR((void)parse_point_numbers(""), ErrorCode::InvalidArgument, {"empty", "1-20,25"});
    EXPECT_CELLFRAME_ERROR((void)parse_point_numbers("1,,2"), ErrorCode::InvalidArgument, {"empty item"});
    EXPECT_CELLFRAME_ERROR((void)parse_point_numbers("3-1"), ErrorCode::InvalidArgument, {"backwards", "'3-1'"});
    EXPECT_CELLFRAME_ERROR((void)parse_point_numbers("x"), ErrorCode::InvalidArgument, {"'x'", "not a point number"});
    EXPECT_CELLFRAME_ERROR((void)parse_point_numbers("1-y"), ErrorCode::InvalidArgument, {"not a range"});
}

// ---- editing --------------------------------------------------------------------------------

TEST(LsEdit, IdentityOffsetLeavesEveryFileByteIdentical) {
    for (const auto& name : all_fixtures) {
        SCOPED_TRACE(name);
        const std::string bytes = read_bytes(fixture(name));
        Program prog = parse_ls(bytes, name);
        PointSelection all;
        all.include_incremental = true;
        all.include_prefixed_names = true;
        all.all_frames = true;  // german_latin1.ls has UT 1 and UT 3
        const EditReport r = shift(prog, Pose::identity(), all);
        EXPECT_EQ(r.count(EditStatus::Changed), 0u);
        EXPECT_EQ(to_ls_text(prog), bytes);
        EXPECT_EQ(tool_shift(prog, Pose::identity(), all).count(EditStatus::Changed), 0u);
        EXPECT_EQ(to_ls_text(prog), bytes);
    }
    // at the gimbal (P = 90 exactly) xyzwpr -> pose -> xyzwpr moves W into R; the identity must not
    const std::string gimbal = one_point(
        "   GP1:\n\tUF : 1, UT : 1,\t\tCONFIG : 'N U T, 0, 0, 0',\n"
        "\tX =   100.000  mm,\tY =   200.000  mm,\tZ =   300.000  mm,\n"
        "\tW =    10.000 deg,\tP =    90.000 deg,\tR =    20.000 deg\n");
    Program g = parse_ls(gimbal, "gimbal");
    EXPECT_EQ(shift(g, Pose::identity()).count(EditStatus::Unchanged), 1u);
    EXPECT_EQ(to_ls_text(g), gimbal);
}

TEST(LsEdit, ShiftThenInverseShiftReturnsTheOriginalFile) {
    std::mt19937_64 rng(default_seed);
    for (const char* name : {"basic_cartesian.ls", "multigroup.ls", "gp2_only.ls", "german_latin1.ls"}) {
        const std::string bytes = read_bytes(fixture(name));
        for (int c = 0; c < 25; ++c) {
            SCOPED_TRACE(std::string(name) + " case " + std::to_string(c));
            const Pose O = random_offset(rng);
            Program prog = parse_ls(bytes, name);
            const EditReport r1 = shift(prog, O);
            EXPECT_GT(r1.count(EditStatus::Changed), 0u);
            EXPECT_NE(to_ls_text(prog), bytes);
            shift(prog, O.inverse());
            // in memory the values are within 1e-12 of the originals: they print the same
            EXPECT_EQ(to_ls_text(prog), bytes);
        }
    }
}

TEST(LsEdit, ShiftWriteReadInverseShiftIsWithinPrintedResolution) {
    std::mt19937_64 rng(default_seed + 1);
    const std::string bytes = read_bytes(fixture("basic_cartesian.ls"));
    const Program original = parse_ls(bytes, "orig");
    for (int c = 0; c < 40; ++c) {
        SCOPED_TRACE(c);
        const Pose O = random_offset(rng, 200.0, 30.0);
        Program prog = parse_ls(bytes, "a");
        shift(prog, O);
        Program back = parse_ls(to_ls_text(prog), "b");  // values now rounded to 3 decimals
        shift(back, O.inverse());
        Program again = parse_ls(to_ls_text(back), "c");
        for (std::size_t i = 0; i < original.positions.size(); ++i) {
            const auto& a = original.positions[i];
            const auto& b = again.positions[i];
            const Pose pa = Pose::from_xyzwpr(a.groups[0].xyzwpr);
            const Pose pb = Pose::from_xyzwpr(b.groups[0].xyzwpr);
            // each printed value is off by at most 0.0005: the pose by < 0.001 mm and < 0.003 deg
            EXPECT_POSE_NEAR(pa, pb, 2e-3, 3e-3);
            if (std::abs(a.groups[0].xyzwpr.p) < 80.0) {  // away from the gimbal each number agrees too
                EXPECT_NEAR(a.groups[0].xyzwpr.x, b.groups[0].xyzwpr.x, 2e-3);
                EXPECT_NEAR(wrap_deg(a.groups[0].xyzwpr.w - b.groups[0].xyzwpr.w), 0.0, 3e-3);
                EXPECT_NEAR(wrap_deg(a.groups[0].xyzwpr.r - b.groups[0].xyzwpr.r), 0.0, 3e-3);
            }
        }
    }
}

TEST(LsEdit, FrameOffsetFollowsAMovedFixture) {
    // Simulated cell: UF1 on a fixture. The fixture moves by O expressed in UF1 (Eq. 15:
    // base_T_uf' = base_T_uf · O). The shifted points must put the tool where the old points put
    // it relative to the fixture: base_T_uf' · P == base_T_uf · P'.
    std::mt19937_64 rng(default_seed + 2);
    const Pose base_T_uf = Pose::from_xyzwpr({1200.0, -300.0, 450.0, 0.5, -1.0, 30.0});
    const Program original = read_ls(fixture("basic_cartesian.ls"));
    for (int c = 0; c < 20; ++c) {
        const Pose O = random_offset(rng);
        Program prog = original;
        const EditReport r = shift(prog, O);
        EXPECT_EQ(r.count(EditStatus::Changed), 7u);
        for (std::size_t i = 0; i < prog.positions.size(); ++i) {
            const Pose P = to_cartesian_point(original.positions[i], original.positions[i].groups[0]).uf_T_tool;
            const Pose Pp = to_cartesian_point(prog.positions[i], prog.positions[i].groups[0]).uf_T_tool;
            EXPECT_POSE_NEAR(base_T_uf * Pp, (base_T_uf * O) * P, 1e-9, 1e-9);
        }
    }
}

TEST(LsEdit, ToolShiftPutsTheNewTipOnTheTaughtPoses) {
    // The tool was bent: the physical tool is new_tool, UTOOL keeps old_tool. After
    // tool_shift(tool_offset_in_tool_frame(old, new)) the controller moves the flange to
    // base_T_uf · P' · old⁻¹, and the physical tip (flange · new) lands on base_T_uf · P.
    const Pose old_tool = Pose::from_xyzwpr({0.0, 0.0, 250.0, 0.0, 0.0, 0.0});
    const Pose new_tool = Pose::from_xyzwpr({1.2, -0.8, 248.5, 0.3, -0.2, 0.1});
    FrameTable frames;
    frames.set_uframe(1, Pose::from_xyzwpr({800.0, 100.0, 0.0, 0.0, 0.0, 15.0}));
    frames.set_utool(2, old_tool);
    const Program original = read_ls(fixture("basic_cartesian.ls"));
    Program prog = original;
    tool_shift(prog, tool_offset_in_tool_frame(old_tool, new_tool));
    for (std::size_t i = 0; i < prog.positions.size(); ++i) {
        const CartesianPoint before = to_cartesian_point(original.positions[i], original.positions[i].groups[0]);
        const CartesianPoint after = to_cartesian_point(prog.positions[i], prog.positions[i].groups[0]);
        const Pose flange = flange_in_base(after, frames);
        EXPECT_POSE_NEAR(flange * new_tool, tool_in_base(before, frames), 1e-9, 1e-9);
        EXPECT_EQ(after.utool, 2);
    }
}

TEST(LsEdit, ReexpressKeepsTheFlangeWhereItWas) {
    FrameTable frames;
    frames.set_uframe(1, Pose::from_xyzwpr({800.0, 100.0, 0.0, 0.0, 0.0, 15.0}));
    frames.set_uframe(3, Pose::from_xyzwpr({-200.0, 900.0, 50.0, 1.0, 2.0, -75.0}));
    frames.set_utool(2, Pose::from_xyzwpr({0.0, 0.0, 250.0, 0.0, 0.0, 0.0}));
    frames.set_utool(4, Pose::from_xyzwpr({10.0, 0.0, 180.0, 0.0, 30.0, 0.0}));
    const Program original = read_ls(fixture("basic_cartesian.ls"));
    Program prog = original;
    const EditReport r = reexpress(prog, 3, 4, frames);
    EXPECT_EQ(r.count(EditStatus::Changed), 7u);
    for (std::size_t i = 0; i < prog.positions.size(); ++i) {
        const CartesianPoint before = to_cartesian_point(original.positions[i], original.positions[i].groups[0]);
        const CartesianPoint after = to_cartesian_point(prog.positions[i], prog.positions[i].groups[0]);
        EXPECT_EQ(after.uframe, 3);
        EXPECT_EQ(after.utool, 4);
        EXPECT_EQ(after.config, before.config);
        EXPECT_POSE_NEAR(flange_in_base(after, frames), flange_in_base(before, frames), 1e-9, 1e-9);
    }
    const std::string text = to_ls_text(prog);
    EXPECT_NE(text.find("\tUF : 3, UT : 4,\t\tCONFIG : 'F U T, 0, 0, -1',"), std::string::npos);
    EXPECT_CELLFRAME_ERROR(reexpress(prog, 12, 4, frames), ErrorCode::OutOfRange, {"UFRAME[12]"});
}

TEST(LsEdit, OnlyTheChangedPointsLinesChange) {
    const std::string bytes = read_bytes(fixture("basic_cartesian.ls"));
    Program prog = parse_ls(bytes, "basic");
    PointSelection sel;
    sel.numbers = parse_point_numbers("2");
    const EditReport r = shift(prog, Pose::from_xyzwpr({1.2, -0.8, 0.0, 0.0, 0.0, 0.3}), sel);
    EXPECT_EQ(r.count(EditStatus::Changed), 1u);
    EXPECT_EQ(r.count(EditStatus::NotSelected), 6u);
    const std::string text = to_ls_text(prog);
    const auto diff = differing_lines(bytes, text);
    ASSERT_EQ(diff.size(), 2u);  // the X Y Z line and the W P R line of P[2]
    const auto lines = split_lines(text);
    EXPECT_EQ(lines[diff[0]].substr(0, 4), "\tX =");
    EXPECT_EQ(lines[diff[1]].substr(0, 4), "\tW =");
    EXPECT_EQ(lines[diff[0] - 3], "P[2]{");
    const auto& e = r.entries[1];
    EXPECT_EQ(e.point, 2);
    EXPECT_EQ(e.status, EditStatus::Changed);
    ASSERT_TRUE(e.before && e.after);
    EXPECT_DOUBLE_EQ(e.before->x, -258.768);
    EXPECT_NE(e.after->x, e.before->x);
}

TEST(LsEdit, RegeneratedLinesMatchTheControllerLayoutExactly) {
    // P[1] of a CRLF file moved by +1.5 mm in X (a pure translation leaves W P R as they were)
    std::string bytes = read_bytes(fixture("basic_cartesian.ls"));
    Program prog = parse_ls(bytes, "basic");
    PointSelection sel;
    sel.numbers = {{1, 1}};
    shift(prog, Pose::from_translation({1.5, 0.0, -0.25}), sel);
    const std::string text = to_ls_text(prog);
    EXPECT_NE(text.find("P[1:\"HOME\"]{\n   GP1:\n\tUF : 1, UT : 2,\t\tCONFIG : 'N U T, 0, 0, 0',\n"
                        "\tX =   551.500  mm,\tY =     0.000  mm,\tZ =   299.750  mm,\n"
                        "\tW =   180.000 deg,\tP =     0.000 deg,\tR =    90.000 deg\n};\n"),
              std::string::npos)
        << text;
    // a hand-typed point read from a file is patched (issue 12): only Z changes, in its token's
    // 4 decimals and field; its spacing, line ends and CONFIG text are kept
    Program hand = read_ls(fixture("handmade_mixed_eol.ls"));
    sel.numbers = {{1, 1}};
    shift(hand, Pose::from_translation({0.0, 0.0, 0.0829}), sel);
    const std::string htext = to_ls_text(hand);
    EXPECT_NE(htext.find("   GP1:\r\n  UF : 1, UT : 1,  CONFIG: 'NUT, 0, 0, 0',\n"
                         "  X = 200  mm,  Y =   235.485  mm,  Z = 1500.0000 mm,\r\n"
                         "  W = 0 deg, P =     -.098 deg,R = -90.045 deg\n};"),
              std::string::npos)
        << htext;
    // the controller's layout is what a group not read from a file gets
    Program fresh = read_ls(fixture("handmade_mixed_eol.ls"));
    fresh.positions[0].groups[0].raw.clear();
    shift(fresh, Pose::from_translation({0.0, 0.0, 0.0829}), sel);
    EXPECT_NE(to_ls_text(fresh).find("   GP1:\n\tUF : 1, UT : 1,\t\tCONFIG : 'NUT, 0, 0, 0',\n"
                                     "\tX =   200.000  mm,\tY =   235.485  mm,\tZ =  1500.000  mm,\n"
                                     "\tW =     0.000 deg,\tP =     -.098 deg,\tR =   -90.045 deg\n};"),
              std::string::npos)
        << to_ls_text(fresh);
    // everything outside P[1] is as it was
    EXPECT_EQ(
        htext.substr(htext.find("P[2:")),
        read_bytes(fixture("handmade_mixed_eol.ls")).substr(read_bytes(fixture("handmade_mixed_eol.ls")).find("P[2:")));
}

TEST(LsEdit, AnglesStayOnTheSideOfPlusMinus180TheyWereOn) {
    Program prog = read_ls(fixture("basic_cartesian.ls"));
    PointSelection sel;
    sel.numbers = {{4, 4}};
    shift(prog, Pose::from_translation({0.0, 0.0, 5.0}), sel);
    EXPECT_DOUBLE_EQ(prog.find_position(4)->groups[0].xyzwpr.w, -180.0);
    const std::string text = to_ls_text(prog);
    // (issue 12: P's "-.000" still rounds to zero, so it keeps its text)
    EXPECT_NE(text.find("\tW =  -180.000 deg,\tP =     -.000 deg,\tR =   -45.794 deg\n"), std::string::npos) << text;
}

TEST(LsEdit, SelectionByGroupFrameToolAndNumbers) {
    const Program mg = read_ls(fixture("multigroup.ls"));
    const Pose O = Pose::from_translation({10.0, 0.0, 0.0});
    {
        Program prog = mg;
        PointSelection sel;
        sel.groups = {3};
        const EditReport r = shift(prog, O, sel);
        EXPECT_EQ(r.count(EditStatus::Changed), 4u);      // GP3 of each point
        EXPECT_EQ(r.count(EditStatus::NotSelected), 8u);  // GP1 and GP2
        EXPECT_DOUBLE_EQ(prog.positions[0].groups[2].xyzwpr.x, -552.81);
        EXPECT_DOUBLE_EQ(prog.positions[0].groups[0].xyzwpr.x, 580.048);
    }
    {
        Program prog = mg;
        PointSelection sel;
        sel.numbers = parse_point_numbers("2-3");
        const EditReport r = shift(prog, O, sel);
        EXPECT_EQ(r.count(EditStatus::Changed), 4u);  // GP1 and GP3 of P[2], P[3]
        EXPECT_EQ(r.count(EditStatus::Joint), 2u);    // GP2 of P[2], P[3]
        EXPECT_EQ(r.count(EditStatus::NotSelected), 6u);
        // extended axes are carried over
        EXPECT_DOUBLE_EQ(prog.positions[1].groups[0].extended_axes[0].value, 3996.212);
    }
    {
        Program prog = read_ls(fixture("basic_cartesian.ls"));
        PointSelection sel;
        sel.uframe = 2;  // no point is in UF 2: refused (check_selection), not an unchanged copy
        EXPECT_CELLFRAME_ERROR(shift(prog, O, sel), ErrorCode::NotFound, {"UF 2", "matches no point"});
        sel.uframe = 1;
        sel.utool = 2;
        EXPECT_EQ(shift(prog, O, sel).count(EditStatus::Changed), 7u);
    }
    {
        Program prog = read_ls(fixture("gp2_only.ls"));
        const EditReport r = shift(prog, O);
        EXPECT_EQ(r.count(EditStatus::Changed), 1u);
        EXPECT_EQ(r.count(EditStatus::Joint), 1u);
        EXPECT_DOUBLE_EQ(prog.positions[1].group(2)->xyzwpr.x, -552.81);
    }
}

TEST(LsEdit, ReportSaysWhySomethingWasNotChanged) {
    {
        Program prog = read_ls(fixture("untaught.ls"));
        const EditReport r = shift(prog, Pose::from_translation({1.0, 0.0, 0.0}));
        ASSERT_EQ(r.entries.size(), 2u);
        EXPECT_EQ(r.entries[0].status, EditStatus::Untaught);
        EXPECT_NE(r.entries[0].reason.find("untaught"), std::string::npos);
        EXPECT_EQ(r.entries[1].status, EditStatus::Changed);
        EXPECT_EQ(to_string(EditStatus::Untaught), "Untaught");
    }
    {
        Program prog = read_ls(fixture("incremental.ls"));
        EditReport r = shift(prog, Pose::from_translation({1.0, 0.0, 0.0}));
        EXPECT_EQ(r.entries[1].status, EditStatus::Incremental);
        EXPECT_NE(r.entries[1].reason.find("INC"), std::string::npos);
        EXPECT_DOUBLE_EQ(prog.positions[1].groups[0].xyzwpr.z, -10.0);
        PointSelection sel;
        sel.include_incremental = true;
        sel.numbers = {{2, 2}};
        r = shift(prog, Pose::from_translation({1.0, 0.0, 0.0}), sel);
        EXPECT_EQ(r.entries[1].status, EditStatus::Changed);
    }
    {
        Program prog = read_ls(fixture("prefixed_rx.ls"));
        EditReport r = shift(prog, Pose::from_translation({1.0, 0.0, 0.0}));
        EXPECT_EQ(r.entries[0].status, EditStatus::PrefixedNames);
        EXPECT_EQ(r.entries[1].status, EditStatus::Changed);
        PointSelection sel;
        sel.include_prefixed_names = true;
        r = shift(prog, Pose::from_translation({1.0, 0.0, 0.0}), sel);
        EXPECT_EQ(r.entries[0].status, EditStatus::Changed);
        EXPECT_NE(to_ls_text(prog).find("\tRX =    97.133  mm,\tRY =   710.305  mm,"), std::string::npos);
    }
    {
        Program prog = read_ls(fixture("crlf_joint.ls"));
        const std::string bytes = read_bytes(fixture("crlf_joint.ls"));
        EditReport r = shift(prog, Pose::from_translation({1.0, 0.0, 0.0}));
        EXPECT_EQ(r.count(EditStatus::Joint), 6u);
        EXPECT_NE(r.entries[0].reason.find("joint"), std::string::npos);
        EXPECT_EQ(to_ls_text(prog), bytes);
        // a joint edit (e.g. from kinematics) changes the joint lines only
        PointSelection sel;
        sel.groups = {1};
        r = edit_points(
            prog, sel, [](const CartesianPoint& p) { return p; },
            [](const JointPoint& j) {
                JointPoint k = j;
                k.joints[0] += 1.0;
                return k;
            });
        EXPECT_EQ(r.count(EditStatus::Changed), 3u);
        const std::string text = to_ls_text(prog);
        EXPECT_NE(text.find("\tJ1=     1.000 deg,\tJ2=   -30.000 deg,\tJ3=    30.000 deg,\r\n"), std::string::npos);
        EXPECT_EQ(differing_lines(bytes, text).size(), 3u);
    }
}

TEST(LsEdit, UnreadableConfigTextIsLeftAloneByEdits) {
    // e.g. a 4-axis robot's shorter CONFIG: an edit changes the values and keeps the CONFIG text
    const std::string text = one_point(
        "   GP1:\n\tUF : 1, UT : 1,\t\tCONFIG : 'N, 0',\n"
        "\tX =   100.000  mm,\tY =   200.000  mm,\tZ =   300.000  mm,\n"
        "\tW =     0.000 deg,\tP =     0.000 deg,\tR =    90.000 deg\n");
    Program prog = parse_ls(text, "scara.ls");
    EXPECT_EQ(shift(prog, Pose::from_translation({0.0, 0.0, 1.0})).count(EditStatus::Changed), 1u);
    EXPECT_NE(
        to_ls_text(prog).find(
            "\tUF : 1, UT : 1,\t\tCONFIG : 'N, 0',\n\tX =   100.000  mm,\tY =   200.000  mm,\tZ =   301.000  mm,"),
        std::string::npos);
}

TEST(LsEdit, EditsLeaveThePalletizingPointsOfApplAsTheyAre) {
    // a moved fixture in UF 1: P[1] moves, the pallet points of /APPL (also UF 1) are not edited
    const std::string bytes = read_bytes(fixture("pallet_stack.ls"));
    Program prog = parse_ls(bytes, "pallet_stack.ls");
    const EditReport r = shift(prog, Pose::from_xyzwpr({10.0, 0.0, 0.0, 0.0, 0.0, 0.0}), PointSelection{});
    EXPECT_EQ(r.count(EditStatus::Changed), 1u);
    const std::string out = to_ls_text(prog);
    const auto appl_end = [](const std::string& t) { return t.substr(0, t.find("/MN")); };
    EXPECT_EQ(appl_end(out), appl_end(bytes));  // /APPL, its P [1,1,1], P [A_1], P [BTM], byte for byte
    EXPECT_NE(out.find("X =   260.000  mm"), std::string::npos);
}

TEST(LsEdit, CommentsAndBadEdits) {
    Program prog = read_ls(fixture("basic_cartesian.ls"));
    PointSelection sel;
    sel.numbers = {{2, 3}};
    edit_points(prog, sel, [](const CartesianPoint& p) {
        CartesianPoint q = p;
        q.comment = "moved";
        return q;
    });
    const std::string text = to_ls_text(prog);
    EXPECT_NE(text.find("\nP[2:\"moved\"]{\n   GP1:\n\tUF : 1, UT : 2,"), std::string::npos);
    EXPECT_NE(text.find("\nP[3:\"moved\"]{\n"), std::string::npos);
    EXPECT_EQ(differing_lines(read_bytes(fixture("basic_cartesian.ls")), text).size(), 2u);

    EXPECT_CELLFRAME_ERROR(edit_points(prog, {},
                                       [](const CartesianPoint& p) {
                                           CartesianPoint q = p;
                                           q.extended_axes.push_back(1.0);
                                           return q;
                                       }),
                           ErrorCode::SizeMismatch, {"P[1]", "extended axes", "keep"});
    EXPECT_CELLFRAME_ERROR(edit_points(prog, {},
                                       [](const CartesianPoint& p) {
                                           CartesianPoint q = p;
                                           q.uframe = -1;
                                           return q;
                                       }),
                           ErrorCode::OutOfRange, {"UF -1"});
    Program joints = read_ls(fixture("crlf_joint.ls"));
    EXPECT_CELLFRAME_ERROR(edit_points(
                               joints, {}, [](const CartesianPoint& p) { return p; },
                               [](const JointPoint& j) {
                                   JointPoint k = j;
                                   k.joints.pop_back();
                                   return k;
                               }),
                           ErrorCode::SizeMismatch, {"P[5]", "number of axes"});
    EXPECT_CELLFRAME_ERROR((void)to_joint_point(prog.positions[0], prog.positions[0].groups[0]), ErrorCode::WrongKind,
                           {"Cartesian"});
}

// ---- the checks before an edit ------------------------------------------------------------------

namespace {

/// One point of a generated program: its frames and kind.
struct PointSpec {
    int uframe = 1;
    int utool = 1;
    enum Kind { Cartesian, Joint, Untaught } kind = Cartesian;
};

/// A program whose P[i + 1] is specs[i], each used by a motion: a controller's layout.
std::string program_of(const std::vector<PointSpec>& specs) {
    std::string mn;
    std::string pos;
    for (std::size_t i = 0; i < specs.size(); ++i) {
        const std::string n = std::to_string(i + 1);
        const PointSpec& p = specs[i];
        mn += "   " + n + ":L P[" + n + "] 100mm/sec FINE    ;\n";
        pos += "P[" + n + "]{\n   GP1:\n";
        if (p.kind == PointSpec::Untaught) {
            pos +=
                "\tUF : F, UT : F,\t\tCONFIG : 'N U T, 0, 0, 0',\n\tX = ********  mm,\tY = ********  mm,\tZ = "
                "********  mm,\n\tW = ******** deg,\tP = ******** deg,\tR = ******** deg\n};\n";
            continue;
        }
        const std::string frames = "\tUF : " + std::to_string(p.uframe) + ", UT : " + std::to_string(p.utool) + ",";
        const double v = 10.0 * static_cast<double>(i);
        if (p.kind == PointSpec::Joint) {
            pos += frames + "\t\n\tJ1=" + format_ls_field(v) + " deg,\tJ2=" + format_ls_field(-30.0) +
                   " deg,\tJ3=" + format_ls_field(30.0) + " deg,\n\tJ4=" + format_ls_field(0.0) +
                   " deg,\tJ5=" + format_ls_field(-90.0) + " deg,\tJ6=" + format_ls_field(0.0) + " deg\n};\n";
        } else {
            pos += frames + "\t\tCONFIG : 'N U T, 0, 0, 0',\n\tX = " + format_ls_field(300.0 + v, 9) +
                   "  mm,\tY = " + format_ls_field(-v, 9) + "  mm,\tZ = " + format_ls_field(100.0, 9) +
                   "  mm,\n\tW = " + format_ls_field(180.0, 9) + " deg,\tP = " + format_ls_field(0.0, 9) +
                   " deg,\tR = " + format_ls_field(v, 9) + " deg\n};\n";
        }
    }
    return "/PROG  FRAMES\n/ATTR\n/MN\n" + mn + "/POS\n" + pos + "/END\n";
}

/// 12 points in UF 0 (the robot base), 40 in UF 1 and 2 in UF 3, interleaved as a program that
/// returns to the base between fixtures would; UT 1 throughout except P[5] (UT 24, a tool number
/// real controllers use beyond UTOOL[10]).
std::vector<PointSpec> three_frames() {
    std::vector<PointSpec> specs(54);
    for (int i : {0, 2, 3, 9, 18, 20, 21, 27, 30, 31, 36, 45}) specs[static_cast<std::size_t>(i)].uframe = 0;
    specs[52].uframe = 3;
    specs[53].uframe = 3;
    specs[4].utool = 24;
    return specs;
}

}  // namespace

TEST(LsSelection, AShiftAcrossSeveralUserFramesIsRefusedWithTheCountPerFrame) {
    const std::string text = program_of(three_frames());
    const Pose O = Pose::from_xyzwpr({1.2, -0.8, 0.0, 0.0, 0.0, 0.3});
    Program prog = parse_ls(text, "FRAMES.LS");
    EXPECT_CELLFRAME_ERROR(shift(prog, O), ErrorCode::Ambiguous,
                           {"the selected points lie in 3 user frames: UF 0 (12 points), UF 1 (40), UF 3 (2); a moved "
                            "fixture is one UF",
                            "PointSelection::uframe", "PointSelection::all_frames"});
    EXPECT_EQ(to_ls_text(prog), text);  // refused before anything was edited
    // one UF chosen: only its points move
    PointSelection sel;
    sel.uframe = 1;
    EXPECT_EQ(shift(prog, O, sel).count(EditStatus::Changed), 40u);
    // or the same offset in each, explicitly
    prog = parse_ls(text, "FRAMES.LS");
    PointSelection all;
    all.all_frames = true;
    EXPECT_EQ(shift(prog, O, all).count(EditStatus::Changed), 54u);
    // point numbers that lie in one UF need nothing more
    prog = parse_ls(text, "FRAMES.LS");
    PointSelection some;
    some.numbers = {{5, 9}};
    EXPECT_EQ(shift(prog, O, some).count(EditStatus::Changed), 5u);
    some.numbers = {{8, 10}};  // P[10] is in UF 0
    EXPECT_CELLFRAME_ERROR(shift(prog, O, some), ErrorCode::Ambiguous, {"2 user frames: UF 0 (1 point), UF 1 (2)"});
    // a tool shift does not mind the UFs, a shift does not mind the tools
    prog = parse_ls(text, "FRAMES.LS");
    EXPECT_CELLFRAME_ERROR(tool_shift(prog, O), ErrorCode::Ambiguous,
                           {"the selected points use 2 tools: UT 1 (53 points), UT 24 (1); a changed tool is one UT",
                            "PointSelection::utool"});
    sel = {};
    sel.utool = 24;  // a tool number beyond UTOOL[10] selects as any other
    EXPECT_EQ(tool_shift(prog, O, sel).count(EditStatus::Changed), 1u);
    sel = {};
    sel.uframe = 1;
    EXPECT_EQ(shift(prog, O, sel).count(EditStatus::Changed), 40u);  // UT 1 and UT 24 among them
    // reexpress keeps each point's robot pose: several UFs are no question there
    FrameTable frames;
    frames.set_uframe(1, Pose::from_xyzwpr({800.0, 100.0, 0.0, 0.0, 0.0, 15.0}));
    prog = parse_ls(text, "FRAMES.LS");
    sel = {};
    sel.numbers = {{1, 20}};  // P[5] is UT 24: a frame table holds UTOOL[0..10]
    EXPECT_CELLFRAME_ERROR(reexpress(prog, 1, 1, frames, sel), ErrorCode::OutOfRange,
                           {"1 selected point is taught with UT 24, but a FrameTable holds UTOOL[0..10]",
                            "standard tool frames", "select the points of other tools"});
    EXPECT_EQ(to_ls_text(prog), text);
    sel.numbers = {{6, 20}};  // UF 0 and UF 1, UT 1
    EXPECT_EQ(reexpress(prog, 1, 1, frames, sel).count(EditStatus::NotSelected), 39u);
}

TEST(LsSelection, ARefusalFoundLateInTheEditRestoresEveryPointEdited) {
    // the check is made in the edit's own pass: 200 points of UF 1 are edited before P[201] in
    // UF 2 (or UT 2) shows up; the program must then be exactly as it was, for the frame refusal
    // and for a point the edit cannot write (beyond the ±1e6 mm limit)
    std::vector<PointSpec> specs(201);
    specs[200].uframe = 2;
    std::string text = program_of(specs);
    const Pose O = Pose::from_xyzwpr({1.2, -0.8, 0.5, 0.1, -0.2, 0.3});
    Program prog = parse_ls(text, "LATE.LS");
    EXPECT_CELLFRAME_ERROR(shift(prog, O), ErrorCode::Ambiguous, {"2 user frames: UF 1 (200 points), UF 2 (1)"});
    EXPECT_EQ(to_ls_text(prog), text);
    specs[200] = {1, 2, PointSpec::Cartesian};
    text = program_of(specs);
    prog = parse_ls(text, "LATE.LS");
    EXPECT_CELLFRAME_ERROR(tool_shift(prog, O), ErrorCode::Ambiguous, {"2 tools: UT 1 (200 points), UT 2 (1)"});
    EXPECT_EQ(to_ls_text(prog), text);
    // P[201] is at X = 2300 mm: an offset of 997,800 mm moves it beyond 1e6 mm, the others not
    specs[200] = {};
    text = program_of(specs);
    prog = parse_ls(text, "LATE.LS");
    EXPECT_CELLFRAME_ERROR(shift(prog, Pose::from_translation({997'800.0, 0.0, 0.0})), ErrorCode::OutOfRange,
                           {"beyond the plausibility limit"});
    EXPECT_EQ(to_ls_text(prog), text);
    // with all_frames there is no refusal to wait for: edit_points' rule (partly edited) holds
    PointSelection all;
    all.all_frames = true;
    EXPECT_THROW(shift(prog, Pose::from_translation({997'800.0, 0.0, 0.0}), all), Error);
    EXPECT_NE(to_ls_text(prog), text);
    // the same refusals through the joint overloads (which probe first, then shift)
    specs[200].uframe = 2;
    text = program_of(specs);
    prog = parse_ls(text, "LATE.LS");
    EXPECT_CELLFRAME_ERROR(shift(prog, O, {}, JointEditOptions{}), ErrorCode::Ambiguous, {"UF 2 (1)"});
    EXPECT_EQ(to_ls_text(prog), text);
}

TEST(LsSelection, OnlyThePointsTheEditTransformsCount) {
    // a joint home in UF 0, an untaught point and an INC point in UF 2 around points of UF 1
    std::vector<PointSpec> specs(6);
    specs[0] = {0, 1, PointSpec::Joint};
    specs[3] = {1, 1, PointSpec::Untaught};
    specs[5].uframe = 2;
    std::string text = program_of(specs);
    text.replace(text.find("P[6] 100mm/sec FINE"), 19, "P[6] 100mm/sec FINE INC");
    Program prog = parse_ls(text, "INC.LS");
    const EditReport r = shift(prog, Pose::from_translation({1.0, 0.0, 0.0}));
    EXPECT_EQ(r.count(EditStatus::Changed), 3u);
    EXPECT_EQ(r.count(EditStatus::Joint), 1u);
    EXPECT_EQ(r.count(EditStatus::Untaught), 1u);
    EXPECT_EQ(r.count(EditStatus::Incremental), 1u);
    PointSelection inc;
    inc.include_incremental = true;  // now the UF 2 increment is edited too
    EXPECT_CELLFRAME_ERROR(shift(prog, Pose::from_translation({1.0, 0.0, 0.0}), inc), ErrorCode::Ambiguous,
                           {"UF 1 (3 points), UF 2 (1)"});

    const SelectionSummary s = summarize_selection(prog, inc);
    EXPECT_EQ(s.positions, 6u);
    EXPECT_EQ(s.first_point, 1);
    EXPECT_EQ(s.last_point, 6);
    EXPECT_EQ(s.uframes, (std::set<int>{0, 1, 2}));  // the untaught point's "F" is no number
    EXPECT_EQ(s.utools, (std::set<int>{1}));
    EXPECT_EQ(s.matched, 6u);
    EXPECT_EQ(s.edited_uframes, (std::map<int, std::size_t>{{1, 3}, {2, 1}}));
    EXPECT_EQ(s.edited_utools, (std::map<int, std::size_t>{{1, 4}}));

    // a position counts once per frame, however many of its groups are edited
    const SelectionSummary mg = summarize_selection(read_ls(fixture("multigroup.ls")), {});
    EXPECT_EQ(mg.matched, 12u);
    EXPECT_EQ(mg.groups, (std::set<int>{1, 2, 3}));
    EXPECT_EQ(mg.edited_uframes, (std::map<int, std::size_t>{{1, 4}}));
}

TEST(LsSelection, ASelectionThatMatchesNothingIsRefused) {
    const Pose O = Pose::from_translation({1.0, 0.0, 0.0});
    const std::string bytes = read_bytes(fixture("basic_cartesian.ls"));
    Program prog = parse_ls(bytes, "basic.ls");
    PointSelection sel;
    sel.numbers = {{100, 200}};
    EXPECT_CELLFRAME_ERROR(shift(prog, O, sel), ErrorCode::NotFound,
                           {"the selection (points 100-200) matches no point of the program", "7 positions",
                            "P[1] to P[7]", "in UF 1 with UT 2, groups GP1"});
    sel = {};
    sel.groups = {2};
    sel.utool = 24;
    EXPECT_CELLFRAME_ERROR(tool_shift(prog, O, sel), ErrorCode::NotFound, {"(GP2, UT 24)"});
    sel = {};
    sel.numbers = {{3, 3}, {9, 12}};
    sel.uframe = 0;
    EXPECT_CELLFRAME_ERROR(check_selection(prog, sel), ErrorCode::NotFound, {"(points 3,9-12, UF 0)"});
    EXPECT_EQ(to_ls_text(prog), bytes);
    Program empty = read_ls(fixture("empty_pos.ls"));
    sel = {};
    sel.numbers = {{1, 1}};
    EXPECT_CELLFRAME_ERROR(shift(empty, O, sel), ErrorCode::NotFound, {"has no positions"});
    // no filter: nothing to match, no refusal (the report says what there was)
    EXPECT_EQ(shift(empty, O).entries.size(), 0u);
    // a selection that matches only joint points is not refused: the report says why they stay
    Program joints = read_ls(fixture("crlf_joint.ls"));
    sel = {};
    sel.numbers = {{1, 5}};
    EXPECT_EQ(shift(joints, O, sel).count(EditStatus::Joint), 2u);  // GP1 and GP2 of P[5]
    sel.numbers = {{1, 4}};  // the message names the numbers there are, which need not run 1..n
    EXPECT_CELLFRAME_ERROR(shift(joints, O, sel), ErrorCode::NotFound,
                           {"3 positions, P[5] to P[12], in UF 0 with UT 1, groups GP1, 2"});
}

TEST(LsSelection, RandomProgramsAndSelectionsEditOnlyWhatIsUnambiguous) {
    // Property: shift refuses exactly when the filters match nothing (NotFound) or the points it
    // would transform lie in several UFs without all_frames (Ambiguous), and then changes nothing;
    // otherwise every changed point lies in the selection. The reference is edit_points' report.
    std::mt19937_64 rng(default_seed + 12);
    const int frame_numbers[] = {0, 1, 2, 3, 24};
    std::uniform_int_distribution<int> frame(0, 4);
    std::uniform_int_distribution<int> kind(0, 9);
    std::uniform_int_distribution<int> count(1, 12);
    std::bernoulli_distribution coin(0.5);
    std::size_t refused = 0;
    std::size_t ambiguous = 0;
    for (int c = 0; c < 300; ++c) {
        SCOPED_TRACE("case " + std::to_string(c));
        std::vector<PointSpec> specs(static_cast<std::size_t>(count(rng)));
        const int frames_used = 1 + frame(rng) % 3;  // programs with 1, 2 or 3 candidate UFs
        for (auto& p : specs) {
            p.uframe = frame_numbers[frame(rng) % frames_used];
            p.utool = frame_numbers[1 + frame(rng) % 4];
            const int k = kind(rng);
            p.kind = k < 7 ? PointSpec::Cartesian : (k < 9 ? PointSpec::Joint : PointSpec::Untaught);
        }
        const std::string text = program_of(specs);
        PointSelection sel;
        if (coin(rng)) sel.uframe = frame_numbers[frame(rng)];
        if (coin(rng)) sel.utool = frame_numbers[frame(rng)];
        if (coin(rng)) {
            const int first = 1 + frame(rng) * 3;
            sel.numbers = {{first, first + frame(rng)}};
        }
        sel.all_frames = kind(rng) == 0;

        Program ref = parse_ls(text, "R.LS");
        const EditReport r = edit_points(ref, sel, [](const CartesianPoint& p) { return p; });
        std::size_t matched = 0;
        std::set<int> ufs;
        for (const auto& e : r.entries) {
            if (e.status != EditStatus::NotSelected) ++matched;
            if (e.status == EditStatus::Unchanged) ufs.insert(specs[static_cast<std::size_t>(e.point - 1)].uframe);
        }
        const bool not_found = sel.filtered() && matched == 0;
        const bool several = !sel.all_frames && ufs.size() > 1;

        Program prog = parse_ls(text, "P.LS");
        try {
            const EditReport got = shift(prog, Pose::from_translation({1.0, 2.0, 3.0}), sel);
            EXPECT_FALSE(not_found || several);
            for (std::size_t i = 0; i < got.entries.size(); ++i) {
                EXPECT_EQ(got.entries[i].status == EditStatus::Changed, r.entries[i].status == EditStatus::Unchanged);
            }
        } catch (const Error& e) {
            ++refused;
            EXPECT_EQ(to_ls_text(prog), text);
            if (not_found) {
                EXPECT_EQ(e.code(), ErrorCode::NotFound) << e.what();
            } else {
                ++ambiguous;
                EXPECT_TRUE(several) << e.what();
                EXPECT_EQ(e.code(), ErrorCode::Ambiguous) << e.what();
                EXPECT_NE(std::string(e.what()).find(std::to_string(ufs.size()) + " user frames"), std::string::npos);
            }
        }
    }
    // the cases cover every outcome
    EXPECT_GT(refused, ambiguous);
    EXPECT_GT(ambiguous, 10u);
    EXPECT_LT(refused, 250u);
}

// ---- how write_ls puts an edited program in place ------------------------------------------------

#ifdef CELLFRAME_TEST_HAVE_PIDS
namespace {

/// The host part write_ls puts in its temporaries' names (ls.hpp): the host name's letters,
/// digits and '_', at most 32.
std::string temporary_host() {
    char buf[256] = {};
    std::string host;
    if (gethostname(buf, sizeof buf - 1) == 0) {
        for (const char* c = buf; *c != '\0' && host.size() < 32; ++c) {
            if (std::isalnum(static_cast<unsigned char>(*c)) != 0 || *c == '_') host += *c;
        }
    }
    return host.empty() ? std::string("host") : host;
}

}  // namespace

TEST(LsWrite, TheNextWriteRemovesTheTemporariesOfAKilledWriteOnly) {
    std::random_device rd;
    const fs::path dir = fs::temp_directory_path() / ("cellframe_stale_" + std::to_string(rd()));
    fs::create_directories(dir);
    const std::string host = temporary_host();
    const std::string dead = "2147483647";  // above every pid_max: no such process
    const auto hour_ago = fs::file_time_type::clock::now() - std::chrono::hours(1);
    auto make = [&](const std::string& name, bool old) {
        std::ofstream(dir / name) << "partial";
        if (old) fs::last_write_time(dir / name, hour_ago);
    };
    // removed: a writer of this machine that no longer runs; anything of this output's pattern
    // untouched for an hour (another machine's writer, the earlier naming)
    const std::vector<std::string> stale = {
        ".OUT.LS.tmp-" + host + "-" + dead + "-9f3a2c",
        ".OUT.LS.tmp-othermachine-1-ab12cd34ef56",
        ".OUT.LS.tmp-4d5e6f",
    };
    for (std::size_t i = 0; i < stale.size(); ++i) make(stale[i], i > 0);
    // kept: a running writer (pid 1 always runs), another machine's fresh file, a fresh file of
    // the earlier naming, other outputs' temporaries, names off the pattern, a directory
    const std::vector<std::string> kept = {
        ".OUT.LS.tmp-" + host + "-1-9f3a2c",
        ".OUT.LS.tmp-othermachine-" + dead + "-9f3a2c",
        ".OUT.LS.tmp-1a2b3c",
        ".OTHER.LS.tmp-" + host + "-" + dead + "-9f3a2c",
        ".OUT.LS.tmp-" + host + "-" + dead + "-xyz",
        ".OUT.LS.tmp-" + host + "-" + dead + "-9f3a2c.bak",
        "OUT.LS.tmp-" + host + "-" + dead + "-9f3a2c",
        ".OUT.LS.tmp-",
        "notes.txt",
    };
    // the first three are fresh: their age alone would remove them
    for (std::size_t i = 0; i < kept.size(); ++i) make(kept[i], i >= 3);
    fs::create_directory(dir / (".OUT.LS.tmp-" + host + "-" + dead + "-abcdef"));
    fs::last_write_time(dir / (".OUT.LS.tmp-" + host + "-" + dead + "-abcdef"), hour_ago);

    const Program prog = read_ls(fixture("basic_cartesian.ls"));
    write_ls(prog, dir / "OUT.LS");
    EXPECT_EQ(read_bytes(dir / "OUT.LS"), read_bytes(fixture("basic_cartesian.ls")));
    for (const auto& n : stale) EXPECT_FALSE(fs::exists(dir / n)) << n;
    for (const auto& n : kept) EXPECT_TRUE(fs::exists(dir / n)) << n;
    EXPECT_TRUE(fs::is_directory(dir / (".OUT.LS.tmp-" + host + "-" + dead + "-abcdef")));
    // and the write itself left nothing: every file is one of the above or OUT.LS
    std::size_t files = 0;
    for (const auto& e : fs::directory_iterator(dir)) {
        (void)e;
        ++files;
    }
    EXPECT_EQ(files, kept.size() + 2);
    fs::remove_all(dir);
}
#endif

TEST(LsWrite, ADirectoryIsNeverTheOutput) {
    std::random_device rd;
    const fs::path dir = fs::temp_directory_path() / ("cellframe_dir_out_" + std::to_string(rd()));
    fs::create_directories(dir);
    const Program prog = read_ls(fixture("basic_cartesian.ls"));
    WriteOptions no_replace;
    no_replace.allow_overwrite_existing = false;  // said "is a directory", not "allow replacing it"
    for (const WriteOptions& o : {WriteOptions{}, no_replace}) {
        EXPECT_CELLFRAME_ERROR(write_ls(prog, dir, o), ErrorCode::IoError,
                               {"it is a directory; give a file name such as", prog.name + ".LS"});
    }
    EXPECT_TRUE(fs::is_empty(dir));
    fs::remove_all(dir);
}

// ---- transfer to another cell -----------------------------------------------------------------

namespace {

/// A program of cell A as a controller exports it: points in UF 1 and UF 3 (on the fixture) and
/// UF 0, with UT 1 and UT 2, one with an extended axis, a joint point and an untaught point.
const std::string cell_a_program =
    "/PROG  CELL_A\n/ATTR\nDEFAULT_GROUP\t= 1,*,*,*,*;\n/MN\n"
    "   1:  UFRAME_NUM=1 ;\n   2:  UTOOL_NUM=1 ;\n   3:J P[1:APPROACH] 100% CNT50    ;\n"
    "   4:L P[2:PICK] 200mm/sec FINE    ;\n   5:  UFRAME_NUM=3 ;\n   6:  UTOOL_NUM=2 ;\n"
    "   7:L P[3] 200mm/sec FINE    ;\n   8:  UFRAME_NUM=0 ;\n   9:L P[4:WORLD] 200mm/sec FINE    ;\n"
    "  10:J P[5:HOME] 100% FINE    ;\n  11:L P[6] 100mm/sec FINE    ;\n"
    "/POS\n"
    "P[1:\"APPROACH\"]{\n   GP1:\n\tUF : 1, UT : 1,\t\tCONFIG : 'N U T, 0, 0, 0',\n"
    "\tX =   250.000  mm,\tY =   120.000  mm,\tZ =   150.000  mm,\n"
    "\tW =   180.000 deg,\tP =     0.000 deg,\tR =    90.000 deg\n};\n"
    "P[2:\"PICK\"]{\n   GP1:\n\tUF : 1, UT : 1,\t\tCONFIG : 'N U T, 0, 0, 0',\n"
    "\tX =   250.000  mm,\tY =   120.000  mm,\tZ =    20.000  mm,\n"
    "\tW =   180.000 deg,\tP =     0.000 deg,\tR =    90.000 deg\n};\n"
    "P[3]{\n   GP1:\n\tUF : 3, UT : 2,\t\tCONFIG : 'F U T, 0, 0, 0',\n"
    "\tX =   -45.500  mm,\tY =   310.250  mm,\tZ =    75.000  mm,\n"
    "\tW =  -170.000 deg,\tP =    10.000 deg,\tR =   -30.000 deg,\n"
    "\tE1=   500.000  mm\n};\n"
    "P[4:\"WORLD\"]{\n   GP1:\n\tUF : 0, UT : 2,\t\tCONFIG : 'N U T, 0, 0, 0',\n"
    "\tX =  1100.000  mm,\tY =  -200.000  mm,\tZ =   600.000  mm,\n"
    "\tW =   180.000 deg,\tP =   -20.000 deg,\tR =     5.000 deg\n};\n"
    "P[5:\"HOME\"]{\n   GP1:\n\tUF : 0, UT : 1,\t\n"
    "\tJ1=     0.000 deg,\tJ2=   -30.000 deg,\tJ3=    30.000 deg,\n"
    "\tJ4=     0.000 deg,\tJ5=   -90.000 deg,\tJ6=     0.000 deg\n};\n"
    "P[6]{\n   GP1:\n\tUF : F, UT : F,\t\tCONFIG : 'N U T, 0, 0, 0',\n"
    "\tX = ********  mm,\tY = ********  mm,\tZ = ********  mm,\n"
    "\tW = ******** deg,\tP = ******** deg,\tR = ******** deg\n};\n"
    "/END\n";

/// Two cells sharing a fixture: the truth of where everything is.
struct TwoCells {
    Pose baseA_T_fixture = Pose::from_xyzwpr({1500.0, -250.0, 400.0, 0.4, -0.8, 32.0});
    Pose baseB_T_fixture = Pose::from_xyzwpr({1380.0, 310.0, 395.0, -0.3, 0.6, -58.0});
    FrameTable frames_a;                   ///< cell A's controller (A's tools are A's real ones)
    std::vector<RobotTool> robot_b_tools;  ///< UT 2 as taught on robot B; UT 1 is the same on both
    Pose baseB_T_baseA;

    TwoCells() {
        frames_a.set_uframe(1, baseA_T_fixture * Pose::from_xyzwpr({100.0, 50.0, 0.0, 0.0, 0.0, 90.0}));
        frames_a.set_uframe(3, baseA_T_fixture * Pose::from_xyzwpr({-300.0, 200.0, 20.0, 0.0, 0.0, -15.0}));
        frames_a.set_utool(1, Pose::from_xyzwpr({0.0, 0.0, 250.0, 0.0, 0.0, 0.0}));
        frames_a.set_utool(2, Pose::from_xyzwpr({12.0, -5.0, 180.0, 0.0, 30.0, 0.0}));
        robot_b_tools.push_back({2, Pose::from_xyzwpr({12.8, -4.1, 181.2, 0.4, 29.5, 0.3})});
        baseB_T_baseA = cell_base_transform(baseA_T_fixture, baseB_T_fixture);
    }

    /// Robot B's real tool UT[k].
    [[nodiscard]] Pose real_tool_b(int utool) const {
        for (const auto& t : robot_b_tools) {
            if (t.utool == utool) return t.flange_T_tool;
        }
        return frames_a.utool(utool);
    }
    /// Where robot A's real tool is on the fixture when cell A's controller runs point p.
    [[nodiscard]] Pose tool_on_fixture_a(const CartesianPoint& p) const {
        return baseA_T_fixture.inverse() * tool_in_base(p, frames_a);
    }
    /// Where robot B's real tool is on the fixture when cell B's controller (frames_b) runs p.
    [[nodiscard]] Pose tool_on_fixture_b(const CartesianPoint& p, const FrameTable& frames_b) const {
        return baseB_T_fixture.inverse() * flange_in_base(p, frames_b) * real_tool_b(p.utool);
    }
};

}  // namespace

TEST(LsTransfer, ConvertedPointsPutRobotBsRealToolWhereAsWasOnTheFixture) {
    const TwoCells cells;
    for (TransferMode mode : {TransferMode::ShiftPoints, TransferMode::RewriteFrames}) {
        for (ToolTransfer tools : {ToolTransfer::KeepToolValues, ToolTransfer::UseTaughtTools}) {
            SCOPED_TRACE(std::string(mode == TransferMode::ShiftPoints ? "ShiftPoints" : "RewriteFrames") + ", " +
                         (tools == ToolTransfer::KeepToolValues ? "KeepToolValues" : "UseTaughtTools"));
            const Program original = parse_ls(cell_a_program, "CELL_A.LS");
            Program prog = original;
            const CellTransferEdit t =
                transfer(prog, cells.frames_a, cells.baseB_T_baseA, mode, tools, cells.robot_b_tools);

            // the physics, before printing: cell B's real tool where cell A's was on the fixture
            for (int n = 1; n <= 4; ++n) {
                SCOPED_TRACE("P[" + std::to_string(n) + "]");
                const Position& a = *original.find_position(n);
                const Position& b = *prog.find_position(n);
                const CartesianPoint pa = to_cartesian_point(a, a.groups[0]);
                const CartesianPoint pb = to_cartesian_point(b, b.groups[0]);
                EXPECT_POSE_NEAR(cells.tool_on_fixture_b(pb, t.frames_b), cells.tool_on_fixture_a(pa), 1e-9, 1e-9);
                EXPECT_EQ(pb.uframe, pa.uframe);
                EXPECT_EQ(pb.utool, pa.utool);
                EXPECT_EQ(pb.config, pa.config);
                EXPECT_EQ(pb.extended_axes, pa.extended_axes);
                EXPECT_EQ(pb.comment, pa.comment);
            }

            // which points had to change: all with ShiftPoints; with RewriteFrames the UF 0 point
            // and, when the UTOOL values stay robot A's, the points of the tool that differs
            const bool shift_all = mode == TransferMode::ShiftPoints;
            const bool keep_tools = tools == ToolTransfer::KeepToolValues;
            const std::vector<EditStatus> expected = {
                shift_all ? EditStatus::Changed : EditStatus::Unchanged,                // P[1] UF 1, UT 1
                shift_all ? EditStatus::Changed : EditStatus::Unchanged,                // P[2] UF 1, UT 1
                shift_all || keep_tools ? EditStatus::Changed : EditStatus::Unchanged,  // P[3] UF 3, UT 2
                EditStatus::Changed,                                                    // P[4] UF 0
                EditStatus::Joint,                                                      // P[5]
                EditStatus::Untaught,                                                   // P[6]
            };
            ASSERT_EQ(t.report.entries.size(), expected.size());
            for (std::size_t i = 0; i < expected.size(); ++i) {
                EXPECT_EQ(t.report.entries[i].status, expected[i]) << "P[" << t.report.entries[i].point << "]";
            }

            // the frames each UF's points moved by (Eq. 24)
            const std::vector<int> ufs = shift_all ? std::vector<int>{0, 1, 3} : std::vector<int>{0};
            ASSERT_EQ(t.uframe_offsets.size(), ufs.size());
            for (std::size_t i = 0; i < ufs.size(); ++i) {
                EXPECT_EQ(t.uframe_offsets[i].uframe, ufs[i]);
                EXPECT_POSE_NEAR(t.uframe_offsets[i].offset,
                                 cell_frame_offset(cells.frames_a.uframe(ufs[i]), cells.baseB_T_baseA), 1e-12, 1e-12);
            }

            // the written file differs from the input only in the moved values: the X Y Z and the
            // W P R lines of each changed point
            std::random_device rd;
            const fs::path out = fs::temp_directory_path() / ("cellframe_ls_transfer_" + std::to_string(rd()) + ".ls");
            write_ls(prog, out);
            const std::string written = read_bytes(out);
            fs::remove(out);
            const auto diff = differing_lines(cell_a_program, written);
            const auto lines = split_lines(written);
            ASSERT_EQ(diff.size(), 2 * t.report.count(EditStatus::Changed));
            for (std::size_t k = 0; k < diff.size(); k += 2) {
                EXPECT_EQ(lines[diff[k]].substr(0, 4), "\tX =");
                EXPECT_EQ(lines[diff[k + 1]].substr(0, 4), "\tW =");
                EXPECT_EQ(diff[k + 1], diff[k] + 1);
            }
            // and it holds the converted points to the printed resolution
            const Program back = parse_ls(written, "CELL_B.LS");
            for (int n = 1; n <= 4; ++n) {
                const Position& a = *original.find_position(n);
                const Position& b = *back.find_position(n);
                EXPECT_POSE_NEAR(cells.tool_on_fixture_b(to_cartesian_point(b, b.groups[0]), t.frames_b),
                                 cells.tool_on_fixture_a(to_cartesian_point(a, a.groups[0])), 2e-3, 3e-3);
            }
        }
    }
}

TEST(LsTransfer, IsTheCliEditOfTodayAndKeepsTheSelection) {
    // `cellframe ls transfer` built this edit itself: transfer_points one point at a time through
    // edit_points, ShiftPoints, KeepToolValues. fanuc::transfer gives the same bytes.
    const TwoCells cells;
    PointSelection sel;
    sel.uframe = 1;
    Program by_hand = parse_ls(cell_a_program, "CELL_A.LS");
    const EditReport r = edit_points(by_hand, sel, [&](const CartesianPoint& p) {
        return transfer_points(std::span<const CartesianPoint>(&p, 1), cells.frames_a, cells.baseB_T_baseA,
                               TransferMode::ShiftPoints, ToolTransfer::KeepToolValues, cells.robot_b_tools)
            .points.front();
    });
    Program prog = parse_ls(cell_a_program, "CELL_A.LS");
    const CellTransferEdit t = transfer(prog, cells.frames_a, cells.baseB_T_baseA, TransferMode::ShiftPoints,
                                        ToolTransfer::KeepToolValues, cells.robot_b_tools, sel);
    EXPECT_EQ(to_ls_text(prog), to_ls_text(by_hand));
    ASSERT_EQ(t.report.entries.size(), r.entries.size());
    for (std::size_t i = 0; i < r.entries.size(); ++i) EXPECT_EQ(t.report.entries[i].status, r.entries[i].status);
    EXPECT_EQ(t.report.count(EditStatus::Changed), 2u);      // P[1], P[2]
    EXPECT_EQ(t.report.count(EditStatus::NotSelected), 4u);  // the others
    ASSERT_EQ(t.uframe_offsets.size(), 1u);
    EXPECT_EQ(t.uframe_offsets[0].uframe, 1);
    // cell B keeps cell A's UFRAME and UTOOL values
    for (int i = 1; i <= max_uframe; ++i) EXPECT_EQ(t.frames_b.uframe(i).matrix(), cells.frames_a.uframe(i).matrix());
    for (int k = 1; k <= max_utool; ++k) EXPECT_EQ(t.frames_b.utool(k).matrix(), cells.frames_a.utool(k).matrix());
}

TEST(LsTransfer, IdentityTransferChangesNoByte) {
    // the same cell (base_B_T_base_A = identity) and the same tools: every file stays as it was
    for (const auto& name : all_fixtures) {
        SCOPED_TRACE(name);
        const std::string bytes = read_bytes(fixture(name));
        Program prog = parse_ls(bytes, name);
        FrameTable frames;
        frames.set_uframe(1, Pose::from_xyzwpr({800.0, 100.0, 0.0, 0.0, 0.0, 15.0}));
        frames.set_utool(2, Pose::from_xyzwpr({0.0, 0.0, 250.0, 0.0, 0.0, 0.0}));
        PointSelection all;
        all.include_incremental = true;
        all.include_prefixed_names = true;
        const CellTransferEdit t =
            transfer(prog, frames, Pose::identity(), TransferMode::ShiftPoints, ToolTransfer::KeepToolValues, {}, all);
        EXPECT_EQ(t.report.count(EditStatus::Changed), 0u);
        EXPECT_EQ(to_ls_text(prog), bytes);
    }
}

TEST(LsTransfer, ASelectionThatMatchesNothingIsRefusedButSeveralFramesAreNot) {
    // as shift: filters that match no point are NotFound, before anything is edited; but points of
    // several UFs (here UF 0, 1 and 3) are no question for a transfer: each moves by its own Oc
    const TwoCells cells;
    Program prog = parse_ls(cell_a_program, "CELL_A.LS");
    PointSelection sel;
    sel.uframe = 2;
    EXPECT_CELLFRAME_ERROR((void)transfer(prog, cells.frames_a, cells.baseB_T_baseA, TransferMode::ShiftPoints,
                                          ToolTransfer::KeepToolValues, cells.robot_b_tools, sel),
                           ErrorCode::NotFound,
                           {"the selection (UF 2) matches no point of the program", "in UF 0, 1, 3"});
    EXPECT_CELLFRAME_ERROR((void)transfer(prog, cells.frames_a, cells.baseB_T_baseA, TransferMode::ShiftPoints,
                                          ToolTransfer::KeepToolValues, cells.robot_b_tools, sel, JointEditOptions{}),
                           ErrorCode::NotFound, {"(UF 2)"});
    EXPECT_EQ(to_ls_text(prog), cell_a_program);
    const CellTransferEdit t = transfer(prog, cells.frames_a, cells.baseB_T_baseA, TransferMode::ShiftPoints,
                                        ToolTransfer::KeepToolValues, cells.robot_b_tools);
    EXPECT_EQ(t.report.count(EditStatus::Changed), 4u);
    EXPECT_EQ(t.uframe_offsets.size(), 3u);  // UF 0, 1, 3
}

TEST(LsTransfer, BadFramesAndToolsAreRefused) {
    const TwoCells cells;
    const Program original = parse_ls(cell_a_program, "CELL_A.LS");
    {
        // refused before any point is edited
        Program prog = original;
        const std::vector<RobotTool> twice = {{2, Pose::identity()}, {2, Pose::identity()}};
        EXPECT_CELLFRAME_ERROR((void)transfer(prog, cells.frames_a, cells.baseB_T_baseA, TransferMode::ShiftPoints,
                                              ToolTransfer::KeepToolValues, twice),
                               ErrorCode::Duplicate, {"UTOOL[2]", "twice"});
        const std::vector<RobotTool> flange = {{0, Pose::identity()}};
        EXPECT_CELLFRAME_ERROR((void)transfer(prog, cells.frames_a, cells.baseB_T_baseA, TransferMode::ShiftPoints,
                                              ToolTransfer::KeepToolValues, flange),
                               ErrorCode::OutOfRange, {"UTOOL[0]"});
        EXPECT_EQ(to_ls_text(prog), cell_a_program);
    }
    {
        // a point taught in a frame the table cannot hold
        std::string text = cell_a_program;
        text.replace(text.find("UF : 3, UT : 2"), 14, "UF : 12, UT : 2");
        Program prog = parse_ls(text, "CELL_A.LS");
        EXPECT_CELLFRAME_ERROR((void)transfer(prog, cells.frames_a, cells.baseB_T_baseA, TransferMode::ShiftPoints,
                                              ToolTransfer::KeepToolValues, cells.robot_b_tools),
                               ErrorCode::OutOfRange, {"UFRAME[12]"});
    }
}

TEST(LsEdit, AnEditCannotWriteACONFIGTheReaderWouldRefuse) {
    // turn numbers are one digit (max_turn_number): an edit that sets 12 is refused when the text
    // is made, naming the point, instead of a file the next read refuses
    const std::string text = one_point(
        "   GP1:\n\tUF : 1, UT : 1,\t\tCONFIG : 'N U T, 0, 0, 0',\n"
        "\tX =   100.000  mm,\tY =   200.000  mm,\tZ =   300.000  mm,\n"
        "\tW =   180.000 deg,\tP =     0.000 deg,\tR =    90.000 deg\n");
    for (const int turn : {-12, -10, 10, 12, 100}) {
        Program prog = parse_ls(text, "turns.ls");
        (void)edit_points(prog, {}, [turn](const CartesianPoint& p) {
            CartesianPoint q = p;
            q.config.turns[2] = turn;
            return q;
        });
        EXPECT_CELLFRAME_ERROR((void)to_ls_text(prog), ErrorCode::OutOfRange,
                               {"GP1 of P[1] has CONFIG turn number " + std::to_string(turn), "-9..9"});
    }
    for (const int turn : {-9, -1, 1, 9}) {
        Program prog = parse_ls(text, "turns.ls");
        (void)edit_points(prog, {}, [turn](const CartesianPoint& p) {
            CartesianPoint q = p;
            q.config.turns[0] = turn;
            return q;
        });
        const Program back = parse_ls(to_ls_text(prog), "back.ls");
        EXPECT_EQ(back.positions[0].groups[0].config.turns[0], turn);
    }
    // letters outside N/F, U/D, T/B (a cast from a char) are refused too
    Program prog = parse_ls(text, "turns.ls");
    prog.positions[0].groups[0].config.wrist = static_cast<cellframe::Wrist>('X');
    EXPECT_CELLFRAME_ERROR((void)to_ls_text(prog), ErrorCode::InvalidArgument, {"letters are not N/F, U/D, T/B"});
}
