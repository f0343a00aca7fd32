// Tests of the W, P, R an edit writes (fanuc/ls_edit.hpp, edit_points with Pose::xyzwpr_near):
// an unchanged orientation keeps its text, a changed one is the equivalent W, P, R nearest the
// values as read, and a shift then its inverse — through written and re-read text, as a user
// runs `cellframe ls shift` twice — gives the original text back wherever the values round back
// to it. Points at the gimbal (P = ±90.000), next to it (±89.999, ±90.001), at W or R = ±180.000
// and on the other P branch (|P| > 90).

#include <cellframe/fanuc/ls.hpp>
#include <cellframe/fanuc/ls_edit.hpp>

#include "cellframe_test.hpp"
#include "ls_test_support.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <random>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

using namespace cellframe;
using namespace cellframe::fanuc;
using cellframe::testing::default_seed;
using cellframe::testing::max_abs_diff;
using cellframe::testing::split_lines;

namespace {

/// The kinds of orientation the generator draws from (real programs hold all of them).
enum class Kind { General, Gimbal, NearGimbal, W180, R180, W180NearGimbal, BeyondNinety };
constexpr std::array all_kinds = {Kind::General, Kind::Gimbal,         Kind::NearGimbal,  Kind::W180,
                                  Kind::R180,    Kind::W180NearGimbal, Kind::BeyondNinety};

/// A value with 3 decimals, as a file holds it.
double milli(std::mt19937_64& rng, double lo, double hi) {
    std::uniform_int_distribution<std::int64_t> d(std::llround(lo * 1000.0), std::llround(hi * 1000.0));
    return static_cast<double>(d(rng)) / 1000.0;
}

double plus_minus(std::mt19937_64& rng, double v) { return std::bernoulli_distribution(0.5)(rng) ? v : -v; }

Xyzwpr random_point(std::mt19937_64& rng, Kind kind) {
    Xyzwpr v{milli(rng, -2000, 2000), milli(rng, -2000, 2000), milli(rng, -2000, 2000),
             milli(rng, -180, 180),   milli(rng, -89.9, 89.9), milli(rng, -180, 180)};
    const std::array near_gimbal = {89.999, 90.001, -89.999, -90.001};
    auto near = [&] { return near_gimbal[std::uniform_int_distribution<std::size_t>(0, 3)(rng)]; };
    switch (kind) {
        case Kind::General: break;
        case Kind::Gimbal: v.p = plus_minus(rng, 90.0); break;
        case Kind::NearGimbal: v.p = near(); break;
        case Kind::W180: v.w = plus_minus(rng, 180.0); break;
        case Kind::R180: v.r = plus_minus(rng, 180.0); break;
        case Kind::W180NearGimbal:
            v.w = plus_minus(rng, 180.0);
            v.r = std::bernoulli_distribution(0.5)(rng) ? plus_minus(rng, 180.0) : v.r;
            v.p = std::bernoulli_distribution(0.5)(rng) ? plus_minus(rng, 90.0) : near();
            break;
        case Kind::BeyondNinety: v.p = plus_minus(rng, milli(rng, 90.5, 180.0)); break;
    }
    return v;
}

/// A program with one Cartesian GP1 point (UF 1, UT 1) per value, in the controller's layout, as
/// text: what a file read from a controller looks like to the reader.
std::string program_text(const std::vector<Xyzwpr>& points) {
    Program prog = parse_ls("/PROG  ORIENT\n/ATTR\nDEFAULT_GROUP\t= 1,*,*,*,*;\n/MN\n/POS\n/END\n", "orient");
    for (std::size_t i = 0; i < points.size(); ++i) {
        const int n = static_cast<int>(i) + 1;
        MnLine line;
        line.text = "   " + std::to_string(n) + ":L P[" + std::to_string(n) + "] 500mm/sec CNT50    ;";
        line.eol = "\n";
        prog.mn_lines.push_back(line);
        Position p;
        p.number = n;
        PositionGroup g;
        g.group = 1;
        g.uframe = 1;
        g.utool = 1;
        g.config = Config::parse("N U T, 0, 0, 0");
        g.xyzwpr = points[i];
        p.groups.push_back(g);
        prog.positions.push_back(std::move(p));
    }
    return to_ls_text(prog);
}

std::vector<Xyzwpr> random_points(std::mt19937_64& rng, int per_kind) {
    std::vector<Xyzwpr> out;
    for (const Kind k : all_kinds) {
        for (int i = 0; i < per_kind; ++i) out.push_back(random_point(rng, k));
    }
    std::shuffle(out.begin(), out.end(), rng);
    return out;
}

/// Shifts by `offset`, writes, reads the text again, shifts by the inverse, writes: the flow of
/// `cellframe ls shift --offset ...` followed by the same command with `--inverse`.
std::string shift_write_read_inverse(const std::string& text, const Pose& offset) {
    Program a = parse_ls(text, "a.ls");
    (void)shift(a, offset);
    Program b = parse_ls(to_ls_text(a), "a_shifted.ls");
    (void)shift(b, offset.inverse());
    return to_ls_text(b);
}

/// A random offset: translation up to `mm` per axis, rotation about a random axis up to `deg`.
Pose random_offset(std::mt19937_64& rng, double mm, double deg) {
    std::uniform_real_distribution<double> t(-mm, mm);
    std::normal_distribution<double> n(0.0, 1.0);
    Eigen::Vector3d axis(n(rng), n(rng), n(rng));
    axis.normalize();
    const double angle = deg_to_rad(std::uniform_real_distribution<double>(-deg, deg)(rng));
    const Eigen::Matrix3d R = Eigen::AngleAxisd(angle, axis).toRotationMatrix();
    return Pose::from_rotation_translation(R, Eigen::Vector3d(t(rng), t(rng), t(rng)));
}

/// |a − b| modulo 360.
double gap(double a, double b) {
    const double d = std::fmod(std::abs(a - b), 360.0);
    return std::min(d, 360.0 - d);
}

/// P on the branch |P| ≤ 90 (the P of the other triple of the rotation for |P| > 90).
double fold_to_90(double p) {
    if (p > 90.0) return 180.0 - p;
    if (p < -90.0) return -180.0 - p;
    return p;
}

/// b is a (modulo 360, within `bound`) and on the same side of ±180 unless both are within
/// `bound` of ±180.
::testing::AssertionResult same_angle(double b, double a, double bound) {
    if (gap(a, b) > bound) return ::testing::AssertionFailure() << b << " is " << gap(a, b) << " from " << a;
    if (std::abs(b - a) > 180.0 && (std::abs(a) < 180.0 - bound || std::abs(b) < 180.0 - bound)) {
        return ::testing::AssertionFailure() << b << " jumped by 360 from " << a;
    }
    return ::testing::AssertionSuccess();
}

}  // namespace

// ---- an unchanged orientation keeps its text -----------------------------------------------------

TEST(LsOrientation, PureTranslationChangesOnlyTheXyzText) {
    // `cellframe ls shift --offset 1,2,3,0,0,0` and a tool shift without rotation: in a line diff
    // of the file only X/Y/Z lines differ; W, P, R print as read at P = ±90, at ±180 and beyond.
    std::mt19937_64 rng(default_seed);
    const std::string text = program_text(random_points(rng, 300));
    const std::vector<std::string> before = split_lines(text);
    for (int c = 0; c < 8; ++c) {
        SCOPED_TRACE(c);
        const Pose O = c == 0 ? Pose::from_translation({1.0, 2.0, 3.0})
                              : Pose::from_translation({milli(rng, -500, 500),
                                                        std::uniform_real_distribution<double>(-500.0, 500.0)(rng),
                                                        milli(rng, -500, 500)});
        for (const bool tool : {false, true}) {
            Program prog = parse_ls(text, "t.ls");
            const EditReport r = tool ? tool_shift(prog, O) : shift(prog, O);
            EXPECT_EQ(r.count(EditStatus::Changed), prog.positions.size());
            const std::vector<std::string> after = split_lines(to_ls_text(prog));
            ASSERT_EQ(after.size(), before.size());
            std::size_t differing = 0;
            for (std::size_t i = 0; i < before.size(); ++i) {
                if (after[i] == before[i]) continue;
                ++differing;
                ASSERT_EQ(before[i].rfind("\tX = ", 0), 0u) << "line " << i + 1 << " changed:\n"
                                                            << before[i] << "\n"
                                                            << after[i];
                ASSERT_EQ(after[i].rfind("\tX = ", 0), 0u) << after[i];
            }
            EXPECT_EQ(differing, prog.positions.size());
        }
    }
}

TEST(LsOrientation, UnchangedOrientationKeepsTheValuesAsRead) {
    // at the gimbal xyzwpr() of the same rotation is W = 0 and R = R − W; the edit keeps 10 / 20
    const std::string text = program_text({{100, 200, 300, 10, 90, 20},
                                           {100, 200, 300, 10, -90, 20},
                                           {100, 200, 300, -180, 89.999, 180},
                                           {100, 200, 300, 15, 135, -180}});
    Program prog = parse_ls(text, "u.ls");
    const EditReport r = shift(prog, Pose::from_translation({1.0, 2.0, 3.0}));
    ASSERT_EQ(r.count(EditStatus::Changed), 4u);
    const std::array<Xyzwpr, 4> expected = {Xyzwpr{101, 202, 303, 10, 90, 20}, Xyzwpr{101, 202, 303, 10, -90, 20},
                                            Xyzwpr{101, 202, 303, -180, 89.999, 180},
                                            Xyzwpr{101, 202, 303, 15, 135, -180}};
    for (std::size_t i = 0; i < 4; ++i) {
        const Xyzwpr& v = prog.positions[i].groups[0].xyzwpr;
        EXPECT_EQ(v.w, expected[i].w) << i;  // exactly the values as read
        EXPECT_EQ(v.p, expected[i].p) << i;
        EXPECT_EQ(v.r, expected[i].r) << i;
        EXPECT_NEAR(v.x, expected[i].x, 1e-12) << i;
    }
}

// ---- a changed orientation: the equivalent W, P, R nearest the values as read --------------------

TEST(LsOrientation, RotationAboutBaseZAtTheGimbalKeepsW) {
    // P = ±90: only W − R (P = +90) or W + R (P = −90) is determined; a rotation about the base Z
    // axis keeps the point at the gimbal, so W stays and R turns
    const std::string text = program_text({{100, 200, 300, 10, 90, 20}, {100, 200, 300, 10, -90, 20}});
    Program prog = parse_ls(text, "g.ls");
    (void)shift(prog, Pose::from_xyzwpr({0, 0, 0, 0, 0, 5}));
    const std::string out = to_ls_text(prog);
    EXPECT_NE(out.find("\tW =    10.000 deg,\tP =    90.000 deg,\tR =    25.000 deg\n"), std::string::npos) << out;
    EXPECT_NE(out.find("\tW =    10.000 deg,\tP =   -90.000 deg,\tR =    25.000 deg\n"), std::string::npos) << out;
}

TEST(LsOrientation, ChangedOrientationKeepsTheSideOf180AndThePBranch) {
    // W = −180 stays on its side, P = 90.001 and P = 135 stay beyond 90 (xyzwpr() would write
    // 89.999 and 45 with W and R turned by 180°)
    const std::string text =
        program_text({{0, 0, 500, -180, 10, 30}, {0, 0, 500, 10, 90.001, 20}, {0, 0, 500, 15, 135, -170}});
    Program prog = parse_ls(text, "s.ls");
    (void)shift(prog, Pose::from_xyzwpr({0, 0, 0, 0, 0, 1}));
    const std::string out = to_ls_text(prog);
    EXPECT_NE(out.find("\tW =  -180.000 deg,\tP =    10.000 deg,\tR =    31.000 deg\n"), std::string::npos) << out;
    EXPECT_NE(out.find("\tW =    10.000 deg,\tP =    90.001 deg,\tR =    21.000 deg\n"), std::string::npos) << out;
    EXPECT_NE(out.find("\tW =    15.000 deg,\tP =   135.000 deg,\tR =  -169.000 deg\n"), std::string::npos) << out;
}

TEST(LsOrientationProperty, EveryWrittenTripleIsTheEditedRotation) {
    // the choice among equivalent triples never changes the pose: from_xyzwpr(written) equals the
    // edited rotation to 1e-9, for shifts and tool shifts with rotation over every kind of point
    std::mt19937_64 rng(default_seed + 1);
    const std::string text = program_text(random_points(rng, 300));
    for (int c = 0; c < 10; ++c) {
        SCOPED_TRACE(c);
        const Pose O = random_offset(rng, 300.0, c < 5 ? 5.0 : 180.0);
        for (const bool tool : {false, true}) {
            Program prog = parse_ls(text, "e.ls");
            const EditReport r = tool ? tool_shift(prog, O) : shift(prog, O);
            for (const EditEntry& e : r.entries) {
                ASSERT_TRUE(e.before && e.after);
                const Pose in = Pose::from_xyzwpr(*e.before);
                const Pose expected = tool ? in * O : O * in;
                const Pose written = Pose::from_xyzwpr(*e.after);
                ASSERT_LT(max_abs_diff(written.rotation(), expected.rotation()), 1e-9) << "P[" << e.point << "]";
                ASSERT_LT(max_abs_diff(written.translation(), expected.translation()), 1e-9);
                for (const double a : {e.after->w, e.after->p, e.after->r}) ASSERT_LE(std::abs(a), 180.0005);
            }
        }
    }
}

// ---- a shift then its inverse restores the text --------------------------------------------------

TEST(LsOrientationProperty, ShiftThenInverseThroughTheFileRestoresTheText) {
    std::mt19937_64 rng(default_seed + 2);
    const std::vector<Xyzwpr> points = random_points(rng, 500);  // 3500 points
    const std::string text = program_text(points);
    const Program original = parse_ls(text, "o.ls");
    std::size_t restored = 0;
    std::size_t compared = 0;
    for (int c = 0; c < 12; ++c) {
        SCOPED_TRACE("offset " + std::to_string(c));
        // pure translations (3-decimal, as typed, and arbitrary), rotations about the base Z
        // (a fixture turned on the floor), small and large rotations about any axis
        Pose O;
        if (c < 2) {
            O = Pose::from_translation({milli(rng, -300, 300), milli(rng, -300, 300), milli(rng, -300, 300)});
        } else if (c < 4) {
            O = random_offset(rng, 300.0, 0.0);
        } else if (c < 6) {
            O = Pose::from_xyzwpr({milli(rng, -300, 300), milli(rng, -300, 300), 0, 0, 0, milli(rng, -20, 20)});
        } else {
            O = random_offset(rng, 300.0, c < 9 ? 2.0 : 90.0);
        }
        const std::string back = shift_write_read_inverse(text, O);
        if (c < 4) {
            EXPECT_EQ(back, text);  // a translation changes no angle, and X Y Z round back
            continue;
        }
        const Program final_prog = parse_ls(back, "f.ls");
        ASSERT_EQ(final_prog.positions.size(), original.positions.size());
        for (std::size_t i = 0; i < original.positions.size(); ++i) {
            const PositionGroup& a = original.positions[i].groups[0];
            const PositionGroup& b = final_prog.positions[i].groups[0];
            const Xyzwpr& va = a.xyzwpr;
            const Xyzwpr& vb = b.xyzwpr;
            SCOPED_TRACE("P[" + std::to_string(i + 1) + "]");
            // the pose to print precision: each printed value is off by at most 0.0005 twice
            EXPECT_POSE_NEAR(Pose::from_xyzwpr(va), Pose::from_xyzwpr(vb), 2e-3, 3e-3);
            // where the values print the same, the text is the original text
            const bool same_values =
                format_ls_number(va.w) == format_ls_number(vb.w) && format_ls_number(va.p) == format_ls_number(vb.p) &&
                format_ls_number(va.r) == format_ls_number(vb.r) && format_ls_number(va.x) == format_ls_number(vb.x) &&
                format_ls_number(va.y) == format_ls_number(vb.y) && format_ls_number(va.z) == format_ls_number(vb.z);
            if (same_values) {
                EXPECT_EQ(b.raw, a.raw);
            }
            ++compared;
            restored += b.raw == a.raw ? 1 : 0;
            // and no angle jumps by 180° or 360°: P stays on its branch, and an angle comes back
            // on the other side of ±180 only when it is within the rounding of ±180
            const double cos_p = std::abs(std::cos(deg_to_rad(va.p)));
            const bool rz_only = c < 6;
            if (rz_only || cos_p > 0.05) {
                EXPECT_TRUE(same_angle(vb.p, va.p, 3e-3)) << va << " -> " << vb;
            }
            if (rz_only) {
                // a rotation about base Z keeps W exactly and moves R back where it was; an R
                // of ±180.000 may come back as ∓180.000 when the shift carried it across ±180
                EXPECT_EQ(format_ls_number(vb.w), format_ls_number(va.w)) << va << " -> " << vb;
                EXPECT_TRUE(same_angle(vb.r, va.r, 1e-3)) << va << " -> " << vb;
                if (std::abs(va.r) != 180.0) {
                    EXPECT_EQ(format_ls_number(vb.r), format_ls_number(va.r)) << va << " -> " << vb;
                }
            } else if (cos_p > 0.05) {
                // each angle to the rounding, amplified by 1 / cos P
                const double bound = 3e-3 / cos_p + 2e-3;
                EXPECT_TRUE(same_angle(vb.w, va.w, bound)) << va << " -> " << vb;
                EXPECT_TRUE(same_angle(vb.r, va.r, bound)) << va << " -> " << vb;
            } else {
                // next to the gimbal only the distance to it and W ∓ R are well determined by the
                // rounded values (W − R at P ≈ +90, W + R at P ≈ −90, on either branch): when the
                // rounding exceeds the distance of P to ±90 (0.001 here), the equivalent triple
                // nearest the shifted values may be on the other branch (P = −90.001 back as
                // −89.998 with W and R turned by about 180°); W and R each say nothing there
                EXPECT_NEAR(fold_to_90(vb.p), fold_to_90(va.p), 3e-3) << va << " -> " << vb;
                const double d = va.p > 0.0 ? gap(vb.w - vb.r, va.w - va.r) : gap(vb.w + vb.r, va.w + va.r);
                EXPECT_LT(d, 0.02) << va << " -> " << vb;
            }
        }
    }
    RecordProperty("points_compared", static_cast<int>(compared));
    RecordProperty("points_restored", static_cast<int>(restored));
}

// ---- shift and tool_shift are edit_points with the same product ---------------------------------

namespace {

/// edit_points with uf_T_tool' = O · uf_T_tool (or uf_T_tool · O): the general path, with a
/// CartesianPoint per point, that shift and tool_shift shorten.
EditReport general_product(Program& prog, const Pose& O, bool tool) {
    return edit_points(prog, {}, [&](const CartesianPoint& p) {
        CartesianPoint q = p;
        q.uf_T_tool = tool ? p.uf_T_tool * O : O * p.uf_T_tool;
        return q;
    });
}

::testing::AssertionResult same_reports(const EditReport& a, const EditReport& b) {
    if (a.entries.size() != b.entries.size()) {
        return ::testing::AssertionFailure() << a.entries.size() << " entries against " << b.entries.size();
    }
    for (std::size_t i = 0; i < a.entries.size(); ++i) {
        const EditEntry& x = a.entries[i];
        const EditEntry& y = b.entries[i];
        if (x.point != y.point || x.group != y.group || x.status != y.status || x.reason != y.reason ||
            x.before != y.before || x.after != y.after) {
            return ::testing::AssertionFailure() << "entry " << i << " (P[" << x.point << "] GP" << x.group << ", "
                                                 << to_string(x.status) << " / " << to_string(y.status) << ") differs";
        }
    }
    return ::testing::AssertionSuccess();
}

}  // namespace

TEST(LsOrientationProperty, ShiftAndToolShiftAreEditPointsWithTheSameProduct) {
    // shift and tool_shift edit the pose directly (no CartesianPoint, no callback); what they give —
    // every report entry, bit for bit, the text written, and the error of a point moved too far —
    // is what edit_points gives with the same product, for points read from a file and for points
    // set in memory (no original bytes: the reference of the W, P, R choice is then the values)
    std::mt19937_64 rng(default_seed + 3);
    std::size_t changed = 0;
    std::size_t unchanged = 0;
    for (int c = 0; c < 24; ++c) {
        SCOPED_TRACE("case " + std::to_string(c));
        const std::string text = program_text(random_points(rng, 30));
        Pose O;
        switch (c % 6) {
            case 0: O = Pose::from_translation({milli(rng, -300, 300), milli(rng, -300, 300), 0.0}); break;
            case 1: O = Pose(); break;
            case 2: O = Pose::from_xyzwpr({1e-11, 0.0, 0.0, 0.0, 0.0, 1e-12}); break;  // below the unchanged tolerance
            case 3: O = Pose::from_xyzwpr({0.0, 0.0, 0.0, 0.0, 0.0, 2e-4}); break;     // prints the same at some points
            default: O = random_offset(rng, 300.0, c < 12 ? 2.0 : 180.0); break;
        }
        for (const bool tool : {false, true}) {
            for (const bool in_memory : {false, true}) {
                Program a = parse_ls(text, "a.ls");
                if (in_memory) {
                    for (auto& p : a.positions) {
                        for (auto& g : p.groups) g.raw.clear();
                    }
                }
                Program b = a;
                const EditReport ra = tool ? tool_shift(a, O) : shift(a, O);
                const EditReport rb = general_product(b, O, tool);
                ASSERT_TRUE(same_reports(ra, rb));
                ASSERT_EQ(to_ls_text(a), to_ls_text(b));
                changed += ra.count(EditStatus::Changed);
                unchanged += ra.count(EditStatus::Unchanged);
            }
        }
    }
    EXPECT_GT(changed, 1000u);
    EXPECT_GT(unchanged, 1000u);
    // a point moved beyond the plausibility limit: the same error (shift also restores the program)
    const std::string text = program_text({{999999.0, 0, 0, 0, 0, 0}, {0, 0, 0, 0, 0, 0}});
    for (const bool tool : {false, true}) {
        Program a = parse_ls(text, "a.ls");
        Program b = parse_ls(text, "b.ls");
        const Pose far = Pose::from_translation({10.0, 0.0, 0.0});
        std::string shift_error;
        std::string general_error;
        try {
            (void)(tool ? tool_shift(a, far) : shift(a, far));
        } catch (const Error& e) {
            EXPECT_EQ(e.code(), ErrorCode::OutOfRange);
            shift_error = e.what();
        }
        try {
            (void)general_product(b, far, tool);
        } catch (const Error& e) {
            general_error = e.what();
        }
        EXPECT_FALSE(shift_error.empty());
        EXPECT_EQ(shift_error, general_error);
        EXPECT_EQ(to_ls_text(a), text);
    }
}
