// Tests of how an edit writes the numbers of a group read from a file (issue 12, items 1 and 2):
// the group's original bytes are patched, every value that prints as read in its token's own
// precision and notation keeps its bytes, a changed value is written in its token's format and
// field (docs/fanuc-ls.md, "Writing"). Fixtures: zero_styles.ls, six_decimals.ls,
// two_decimals.ls, exponents.ls.

#include <cellframe/fanuc/ls.hpp>
#include <cellframe/fanuc/ls_edit.hpp>

#include "cellframe_test.hpp"
#include "ls_test_support.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <random>
#include <regex>
#include <string>
#include <vector>

using namespace cellframe;
using namespace cellframe::fanuc;
using cellframe::testing::default_seed;
using cellframe::testing::fixture;
using cellframe::testing::read_bytes;
using cellframe::testing::split_lines;

namespace {

const std::vector<std::string> token_fixtures = {"zero_styles.ls", "six_decimals.ls", "two_decimals.ls",
                                                 "exponents.ls"};

/// One value of a /POS line: its name, the field after '=' (blanks and number) and the number.
struct Value {
    std::string name;
    std::string field;
    std::string token;
    std::size_t at = 0;  ///< offset of the field in the line
};

std::vector<Value> values_of(const std::string& line) {
    static const std::regex re(R"(([A-Z]+[0-9]?)[ \t]*=([ \t]*)([-+.0-9eE*]+))");
    std::vector<Value> out;
    for (auto it = std::sregex_iterator(line.begin(), line.end(), re); it != std::sregex_iterator(); ++it) {
        const auto& m = *it;
        out.push_back({m[1].str(), m[2].str() + m[3].str(), m[3].str(), static_cast<std::size_t>(m.position(2))});
    }
    return out;
}

/// The line without the fields of its values: what must not change when only numbers change.
std::string skeleton(const std::string& line) {
    std::string s = line;
    const auto v = values_of(line);
    for (auto it = v.rbegin(); it != v.rend(); ++it) s.replace(it->at, it->field.size(), "#");
    return s;
}

double parse(const std::string& token) {
    double v = 0.0;
    const char* b = token.data();
    if (*b == '+') ++b;
    const auto r = std::from_chars(b, token.data() + token.size(), v);
    EXPECT_EQ(r.ptr, token.data() + token.size()) << token;
    return v;
}

/// Digits after the point (of the mantissa) and whether the token has an exponent.
struct Format {
    int decimals = 0;
    bool exponent = false;
};
Format format_of(const std::string& token) {
    Format f;
    const auto e = token.find_first_of("eE");
    f.exponent = e != std::string::npos;
    const std::string m = token.substr(0, e);
    const auto dot = m.find('.');
    f.decimals = dot == std::string::npos ? 0 : static_cast<int>(m.size() - dot - 1);
    return f;
}

/// The size of one unit of the token's last digit at value v.
double unit_of(const Format& f, double v) {
    if (!f.exponent) return std::pow(10.0, -f.decimals);
    const int e = v == 0.0 ? 0 : static_cast<int>(std::floor(std::log10(std::abs(v))));
    return std::pow(10.0, e - f.decimals);
}

/// Whether a and b print the same in f (independently of the library: to_chars / printf).
bool same_in(double a, double b, const Format& f) {
    char x[64];
    char y[64];
    if (f.exponent) {
        std::snprintf(x, sizeof x, "%.*e", f.decimals, a == 0.0 ? 0.0 : a);
        std::snprintf(y, sizeof y, "%.*e", f.decimals, b == 0.0 ? 0.0 : b);
        return std::string(x) == std::string(y);
    }
    auto key = [&](double v, char* buf) {
        const auto r = std::to_chars(buf, buf + 64, v, std::chars_format::fixed, f.decimals);
        std::string s(buf, r.ptr);
        if (s.front() == '-' && s.find_first_of("123456789") == std::string::npos) s.erase(0, 1);
        return s;
    };
    return key(a, x) == key(b, y);
}

PointSelection everything() {
    PointSelection all;
    all.all_frames = true;
    all.include_incremental = true;
    return all;
}

}  // namespace

TEST(LsTokens, FixturesReadAndRoundTripByteForByte) {
    for (const auto& name : token_fixtures) {
        SCOPED_TRACE(name);
        const std::string bytes = read_bytes(fixture(name));
        Program prog = parse_ls(bytes, name);
        EXPECT_EQ(to_ls_text(prog), bytes);
        EXPECT_EQ(shift(prog, Pose::identity(), everything()).count(EditStatus::Changed), 0u);
        EXPECT_EQ(to_ls_text(prog), bytes);
    }
    // exponents are read as the numbers they are
    const Program e = read_ls(fixture("exponents.ls"));
    EXPECT_DOUBLE_EQ(e.positions[0].groups[0].xyzwpr.p, -0.4710107);
    ASSERT_EQ(e.positions[0].groups[1].joints.size(), 3u);
    EXPECT_EQ(e.positions[0].groups[1].joints[0].value, 0.0);
    EXPECT_DOUBLE_EQ(e.positions[0].groups[1].joints[1].value, 125.0);
    EXPECT_DOUBLE_EQ(e.positions[0].groups[1].joints[2].value, -0.25);
}

TEST(LsTokens, APureTranslationChangesOnlyTheNumbersOfXYZ) {
    for (const auto& name : token_fixtures) {
        SCOPED_TRACE(name);
        const std::string bytes = read_bytes(fixture(name));
        Program prog = parse_ls(bytes, name);
        const Xyzwpr d{1.0, 2.0, 3.0, 0.0, 0.0, 0.0};
        const EditReport r = shift(prog, Pose::from_xyzwpr(d), everything());
        EXPECT_GT(r.count(EditStatus::Changed), 0u);
        const auto a = split_lines(bytes);
        const auto b = split_lines(to_ls_text(prog));
        ASSERT_EQ(a.size(), b.size());
        for (std::size_t i = 0; i < a.size(); ++i) {
            if (a[i] == b[i]) continue;
            SCOPED_TRACE(a[i] + " -> " + b[i]);
            EXPECT_EQ(skeleton(a[i]), skeleton(b[i]));
            const auto va = values_of(a[i]);
            const auto vb = values_of(b[i]);
            ASSERT_EQ(va.size(), vb.size());
            for (std::size_t k = 0; k < va.size(); ++k) {
                const std::string& n = va[k].name;
                if (n != "X" && n != "Y" && n != "Z") {
                    EXPECT_EQ(va[k].field, vb[k].field) << n;
                    continue;
                }
                const double want = parse(va[k].token) + (n == "X" ? 1.0 : n == "Y" ? 2.0 : 3.0);
                const Format f = format_of(va[k].token);
                EXPECT_EQ(format_of(vb[k].token).decimals, f.decimals);
                EXPECT_NEAR(parse(vb[k].token), want, 0.5 * unit_of(f, want) * (1 + 1e-9));
                EXPECT_EQ(vb[k].field.size(), va[k].field.size());  // these numbers fit their field
            }
        }
    }
}

TEST(LsTokens, AShiftAndItsInverseGiveTheFileBack) {
    std::mt19937_64 rng(default_seed);
    std::uniform_real_distribution<double> t(-50.0, 50.0), a(-5.0, 5.0);
    for (const auto& name : token_fixtures) {
        const std::string bytes = read_bytes(fixture(name));
        for (int c = 0; c < 10; ++c) {
            SCOPED_TRACE(name + " case " + std::to_string(c));
            const bool translation = c < 5;
            const Pose O = Pose::from_xyzwpr({t(rng), t(rng), t(rng), translation ? 0.0 : a(rng),
                                              translation ? 0.0 : a(rng), translation ? 0.0 : a(rng)});
            // in memory: the values return to those read, which print as read
            Program prog = parse_ls(bytes, name);
            shift(prog, O, everything());
            EXPECT_NE(to_ls_text(prog), bytes);
            shift(prog, O.inverse(), everything());
            EXPECT_EQ(to_ls_text(prog), bytes);
            // through the file: wherever the written values round back to the original text. A
            // translation does (X Y Z move by the offset, printed at their precision; W P R kept),
            // except for a "tiny non-zero" .000 token of X Y Z: read as 0, it comes back as exact
            // 0, which is written 0.000 (zero_styles.ls)
            if (translation && name != "zero_styles.ls") {
                Program file = parse_ls(bytes, name);
                shift(file, O, everything());
                Program back = parse_ls(to_ls_text(file), name);
                shift(back, O.inverse(), everything());
                EXPECT_EQ(to_ls_text(back), bytes);
            }
        }
    }
}

TEST(LsTokens, ARotationWritesWPRInTheirTokensFormat) {
    for (const auto& name : token_fixtures) {
        SCOPED_TRACE(name);
        const std::string bytes = read_bytes(fixture(name));
        Program prog = parse_ls(bytes, name);
        shift(prog, Pose::from_xyzwpr({0.0, 0.0, 0.0, 5.0, -3.0, 10.0}), everything());
        const auto a = split_lines(bytes);
        const auto b = split_lines(to_ls_text(prog));
        ASSERT_EQ(a.size(), b.size());
        std::size_t rotated = 0;
        for (std::size_t i = 0; i < a.size(); ++i) {
            const auto va = values_of(a[i]);
            const auto vb = values_of(b[i]);
            ASSERT_EQ(va.size(), vb.size());
            EXPECT_EQ(skeleton(a[i]), skeleton(b[i]));
            for (std::size_t k = 0; k < va.size(); ++k) {
                const Format fa = format_of(va[k].token);
                const Format fb = format_of(vb[k].token);
                EXPECT_EQ(fa.decimals, fb.decimals) << va[k].token << " -> " << vb[k].token;
                EXPECT_EQ(fa.exponent, fb.exponent) << va[k].token << " -> " << vb[k].token;
                if (va[k].name == "W" || va[k].name == "P" || va[k].name == "R") {
                    rotated += va[k].token != vb[k].token ? 1 : 0;
                }
            }
        }
        EXPECT_GT(rotated, 0u);
        // what is written is what the model holds, to half a unit of the last digit
        const Program back = parse_ls(to_ls_text(prog), name);
        for (std::size_t i = 0; i < prog.positions.size(); ++i) {
            const auto& g = prog.positions[i].groups[0];
            const auto& h = back.positions[i].groups[0];
            if (g.representation != Representation::Cartesian) continue;
            EXPECT_NEAR(g.xyzwpr.w, h.xyzwpr.w, 0.5e-2 + 1e-9);  // the coarsest fixture: 2 decimals
            EXPECT_NEAR(g.xyzwpr.p, h.xyzwpr.p, 0.5e-2 + 1e-9);
            EXPECT_NEAR(g.xyzwpr.r, h.xyzwpr.r, 0.5e-2 + 1e-9);
        }
    }
}

TEST(LsTokens, ChangedValuesAreWrittenInTheirTokensFieldAndZeroStyle) {
    const std::string text =
        "/PROG  Z\n/MN\n   1:J P[1] 100% FINE    ;\n/POS\nP[1]{\n   GP1:\n\tUF : 1, UT : 1,\n"
        "\tJ1=      .000 deg,\tJ2=     -.000 deg,\tJ3=  5.00 deg,\n\tJ4=1.500000e+01 deg,\tJ5=   0.000000 deg,"
        "\tJ6=  -10.000 deg\n};\n/END\n";
    Program prog = parse_ls(text, "z");
    const std::vector<double> now = {0.0, 1e-7, -1234.5, 1e-5, -2e-7, 10000.25};
    const JointEdit set = [&](const JointPoint& in) {
        JointPoint out = in;
        out.joints = now;
        return out;
    };
    const EditReport r = edit_points(prog, everything(), {}, set);
    EXPECT_EQ(r.count(EditStatus::Changed), 1u);
    const auto lines = split_lines(to_ls_text(prog));
    // J1: 0 prints as .000 (kept); J2: 1e-7 rounds to zero (kept); J3 widens; J4 in its
    // notation; J5 -2e-7 rounds to zero in 6 decimals (kept); J6 widens, keeping a blank after '='
    EXPECT_EQ(lines[7], "\tJ1=      .000 deg,\tJ2=     -.000 deg,\tJ3= -1234.50 deg,");
    EXPECT_EQ(lines[8], "\tJ4=1.000000e-05 deg,\tJ5=   0.000000 deg,\tJ6= 10000.250 deg");

    // exact zero, and non-zero values that round to zero, when they are changes: written as zero
    // (a computed value that rounds to zero is rounding noise; docs/fanuc-ls.md, section 3)
    Program z = parse_ls(text, "z");
    const JointEdit zeros = [&](const JointPoint& in) {
        JointPoint out = in;
        out.joints = {3.0, 2.0, 1.0, 0.0, -1e-9, 7.0};
        return out;
    };
    edit_points(z, everything(), {}, zeros);
    Program z2 = parse_ls(to_ls_text(z), "z2");
    const JointEdit back = [&](const JointPoint& in) {
        JointPoint out = in;
        out.joints = {0.0, -1e-6, 0.0, 0.0, 0.0, -1e-4};
        return out;
    };
    edit_points(z2, everything(), {}, back);
    const auto zl = split_lines(to_ls_text(z2));
    EXPECT_EQ(zl[7], "\tJ1=     0.000 deg,\tJ2=     0.000 deg,\tJ3=  0.00 deg,");
    EXPECT_EQ(zl[8], "\tJ4=0.000000e+00 deg,\tJ5=   0.000000 deg,\tJ6=    0.000 deg");
}

TEST(LsTokens, UFUTAndConfigAreRewrittenOnlyWhenTheyChange) {
    const std::string bytes = read_bytes(fixture("two_decimals.ls"));
    Program prog = parse_ls(bytes, "t");
    const CartesianEdit uf = [](const CartesianPoint& in) {
        CartesianPoint out = in;
        out.uframe = 12;
        return out;
    };
    edit_points(prog, everything(), uf);
    const auto a = split_lines(bytes);
    const auto b = split_lines(to_ls_text(prog));
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
        if (a[i].find("UF : 1") != std::string::npos) {
            EXPECT_EQ(b[i], "\tUF : 12, UT : 1,\t\tCONFIG : '',");
        } else {
            EXPECT_EQ(a[i], b[i]);
        }
    }
}

// Property: seeded random groups with precisions 2, 3, 6, exponent tokens, zero styles and odd
// spacing, shifted by random offsets (translations and rotations): untouched values keep their
// bytes, changed values parse back to the new value within half a unit of their last digit, in
// their token's format, and the report's status agrees with the written text.
TEST(LsTokens, PropertyUntouchedValuesKeepTheirBytes) {
    std::mt19937_64 rng(default_seed + 12);
    std::uniform_int_distribution<int> style(0, 5), blanks(0, 4), pick(0, 9);
    std::uniform_real_distribution<double> len(-1500.0, 1500.0), ang(-179.0, 179.0), tilt(-89.0, 89.0);
    auto token = [&](double v, int s) {
        char buf[64];
        switch (s) {
            case 0: std::snprintf(buf, sizeof buf, "%.2f", v); break;
            case 1: std::snprintf(buf, sizeof buf, "%.6f", v); break;
            case 2: std::snprintf(buf, sizeof buf, "%.6e", v); break;
            case 3: std::snprintf(buf, sizeof buf, "%.3E", v); break;
            default: std::snprintf(buf, sizeof buf, "%.3f", v); break;
        }
        std::string t = buf;
        // controllers' 3-decimal style: no leading zero, zeros as .000 / -.000 / 0.000
        if (s >= 4 && t.rfind("0.", 0) == 0 && v != 0.0) t.erase(0, 1);
        if (s >= 4 && t.rfind("-0.", 0) == 0) t.erase(1, 1);
        return t;
    };
    for (int c = 0; c < 300; ++c) {
        SCOPED_TRACE(c);
        const int s = style(rng);
        double v[6] = {len(rng), len(rng), len(rng), ang(rng), tilt(rng), ang(rng)};
        for (double& x : v) {
            const int p = pick(rng);
            if (p == 0) x = 0.0;
            if (p == 1) x = -0.0;
            if (p == 2) x = x * 1e-7;  // rounds to zero in 3 decimals
        }
        static const char* names[6] = {"X", "Y", "Z", "W", "P", "R"};
        std::string group = "   GP1:\n\tUF : 1, UT : 1,\t\tCONFIG : 'N U T, 0, 0, 0',\n";
        for (int k = 0; k < 6; ++k) {
            const int ks = pick(rng) < 8 ? s : style(rng);  // mostly one style per group
            group += std::string("\t") + names[k] + " =" + std::string(static_cast<std::size_t>(blanks(rng)), ' ') +
                     token(v[k], ks) + (k < 3 ? "  mm" : " deg") +
                     (k == 5   ? "\n"
                      : k == 2 ? ",\n"
                               : ",");
        }
        const std::string text = "/PROG  T\n/MN\n   1:L P[1] 100mm/sec FINE    ;\n/POS\nP[1]{\n" + group + "};\n/END\n";
        Program prog = parse_ls(text, "t");
        const Xyzwpr before = prog.positions[0].groups[0].xyzwpr;
        std::uniform_real_distribution<double> d(-2.0, 2.0);
        const bool rotate = c % 3 == 0;
        const double scale = c % 5 == 0 ? 1e-4 : 1.0;  // tiny moves: some values print the same
        const Pose O = Pose::from_xyzwpr({scale * d(rng), scale * d(rng), scale * d(rng), rotate ? scale * d(rng) : 0.0,
                                          rotate ? scale * d(rng) : 0.0, rotate ? scale * d(rng) : 0.0});
        const EditReport r = shift(prog, O, everything());
        const std::string out = to_ls_text(prog);
        ASSERT_EQ(r.entries.size(), 1u);
        EXPECT_EQ(r.entries[0].status == EditStatus::Unchanged, out == text) << out;
        const Xyzwpr after = prog.positions[0].groups[0].xyzwpr;
        const double was[6] = {before.x, before.y, before.z, before.w, before.p, before.r};
        const double now[6] = {after.x, after.y, after.z, after.w, after.p, after.r};
        const auto la = split_lines(text);
        const auto lb = split_lines(out);
        ASSERT_EQ(la.size(), lb.size());
        std::vector<Value> va, vb;
        for (std::size_t i = 0; i < la.size(); ++i) {
            if (la[i].find(" mm") == std::string::npos && la[i].find(" deg") == std::string::npos) {
                EXPECT_EQ(la[i], lb[i]);
                continue;
            }
            EXPECT_EQ(skeleton(la[i]), skeleton(lb[i]));
            for (auto& x : values_of(la[i])) va.push_back(x);
            for (auto& x : values_of(lb[i])) vb.push_back(x);
        }
        ASSERT_EQ(va.size(), 6u);
        ASSERT_EQ(vb.size(), 6u);
        for (int k = 0; k < 6; ++k) {
            SCOPED_TRACE(va[static_cast<std::size_t>(k)].field + " -> " + vb[static_cast<std::size_t>(k)].field);
            const Format f = format_of(va[static_cast<std::size_t>(k)].token);
            if (same_in(now[k], was[k], f)) {
                EXPECT_EQ(va[static_cast<std::size_t>(k)].field, vb[static_cast<std::size_t>(k)].field);
            } else {
                const Format g = format_of(vb[static_cast<std::size_t>(k)].token);
                EXPECT_EQ(g.decimals, f.decimals);
                EXPECT_EQ(g.exponent, f.exponent);
                EXPECT_NEAR(parse(vb[static_cast<std::size_t>(k)].token), now[k],
                            0.5 * unit_of(f, now[k]) * (1 + 1e-9) + 1e-300);
                EXPECT_GE(vb[static_cast<std::size_t>(k)].field.size(), va[static_cast<std::size_t>(k)].field.size());
            }
        }
    }
}
