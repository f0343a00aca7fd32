// Robot presets by name and robot model files (kinematics/robot_file.hpp): every preset
// round-trips through its JSON exactly, every bad field is refused with its name, its position,
// the value found and what is expected, and a model file of a non-FANUC arm gives its arm.

#include <cellframe/kinematics/robot_file.hpp>
#include <cellframe/kinematics/robots.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "cellframe_test.hpp"

namespace cf = cellframe;
using cf::ErrorCode;
using cf::Joints;

namespace {

Joints random_joints(std::mt19937_64& rng, const cf::RobotModel& m) {
    Joints q{};
    for (std::size_t i = 0; i < 6; ++i) {
        std::uniform_real_distribution<double> u(m.limits.min_deg[i], m.limits.max_deg[i]);
        q[i] = u(rng);
    }
    return q;
}

/// Every field of two models is the same double (or the same int, bool, string).
void expect_same_model(const cf::RobotModel& a, const cf::RobotModel& b) {
    EXPECT_EQ(a.name, b.name);
    EXPECT_EQ(a.geometry.a1, b.geometry.a1);
    EXPECT_EQ(a.geometry.a2, b.geometry.a2);
    EXPECT_EQ(a.geometry.b, b.geometry.b);
    EXPECT_EQ(a.geometry.c1, b.geometry.c1);
    EXPECT_EQ(a.geometry.c2, b.geometry.c2);
    EXPECT_EQ(a.geometry.c3, b.geometry.c3);
    EXPECT_EQ(a.geometry.c4, b.geometry.c4);
    EXPECT_EQ(a.mapping.offset_deg, b.mapping.offset_deg);
    EXPECT_EQ(a.mapping.sign, b.mapping.sign);
    EXPECT_EQ(a.mapping.j2_j3_coupled, b.mapping.j2_j3_coupled);
    EXPECT_EQ(a.limits.min_deg, b.limits.min_deg);
    EXPECT_EQ(a.limits.max_deg, b.limits.max_deg);
    EXPECT_EQ(a.max_speed_deg_s, b.max_speed_deg_s);
    EXPECT_EQ(a.max_accel_deg_s2, b.max_accel_deg_s2);
    EXPECT_EQ(a.config_convention.turn_joints, b.config_convention.turn_joints);
    EXPECT_EQ(a.config_convention.flip_when_j5_positive, b.config_convention.flip_when_j5_positive);
}

/// A scratch directory of this test, emptied first.
std::filesystem::path scratch(const std::string& name) {
    const auto dir = std::filesystem::temp_directory_path() / ("cellframe_test_robot_file_" + name);
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    return dir;
}

void write(const std::filesystem::path& p, const std::string& text) {
    std::ofstream f(p, std::ios::binary);
    f << text;
}

}  // namespace

// ---- presets by name -----------------------------------------------------------------------------

TEST(RobotFile, PresetsByShortAndLongName) {
    ASSERT_EQ(cf::robot_presets().size(), 3u);
    for (const auto& p : cf::robot_presets()) {
        EXPECT_EQ(cf::robot_preset(p.name).name(), p.make().name());
        EXPECT_EQ(cf::robot_preset(p.long_name).name(), p.make().name());
        EXPECT_EQ(cf::load_robot(p.name).name(), p.make().name());
    }
    EXPECT_EQ(cf::robot_preset("m10ia").name(), cf::robots::fanuc_m10ia().name());
    EXPECT_CELLFRAME_ERROR((void)cf::robot_preset("M10iA"), ErrorCode::NotFound,
                           {"no robot preset 'M10iA'", "lrmate200id (fanuc_lrmate_200id)", "m10ia", "r2000ic165f"});
    EXPECT_CELLFRAME_ERROR((void)cf::load_robot("lr200"), ErrorCode::NotFound,
                           {"'lr200' is neither a robot preset (lrmate200id, m10ia, r2000ic165f)", "model file"});
}

// ---- round trip ------------------------------------------------------------------------------------

TEST(RobotFile, EveryPresetRoundTripsExactly) {
    std::mt19937_64 rng(cf::testing::default_seed);
    for (const auto& p : cf::robot_presets()) {
        const cf::Robot robot = p.make();
        const std::string text = cf::robot_to_json(robot.model());
        const cf::Robot back = cf::robot_from_json(text, p.name);
        SCOPED_TRACE(p.name);
        expect_same_model(robot.model(), back.model());
        EXPECT_EQ(robot.model().base_T_foot.matrix(), back.model().base_T_foot.matrix());
        EXPECT_EQ(cf::robot_to_json(back.model()), text);  // written again: the same bytes
        for (int k = 0; k < 1000; ++k) {
            const Joints q = random_joints(rng, robot.model());
            EXPECT_POSE_NEAR(back.forward(q), robot.forward(q), 1e-12, 1e-12);
            EXPECT_EQ(back.config_of(q), robot.config_of(q));
        }
    }
}

TEST(RobotFile, AnyModelRoundTripsNumbersExactly) {
    // random geometry, offsets and limits with all 17 digits, and a rotated base_T_foot
    std::mt19937_64 rng(cf::testing::default_seed + 1);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (int k = 0; k < 200; ++k) {
        cf::RobotModel m = cf::robots::fanuc_m10ia().model();
        m.name = "arm " + std::to_string(k) + " \"quoted\" \\ \xC3\xA9";
        m.geometry.a1 = 150.0 + 10.0 * u(rng);
        m.geometry.a2 = -200.0 + 10.0 * u(rng);
        m.geometry.b = 5.0 * u(rng);
        m.geometry.c2 = 600.0 + u(rng) / 3.0;
        m.geometry.c4 = 1e-7 * u(rng) + 100.0;
        for (std::size_t i = 0; i < 6; ++i) {
            m.mapping.offset_deg[i] += 0.1 * u(rng);
            m.limits.min_deg[i] += 0.01 * u(rng);
            m.max_speed_deg_s[i] *= 1.0 + 0.1 * u(rng);
        }
        m.mapping.j2_j3_coupled = k % 2 == 0;
        m.config_convention.turn_joints = {5, 3, 0};
        m.config_convention.flip_when_j5_positive = k % 3 == 0;
        m.base_T_foot = cf::testing::random_pose(rng, 500.0);
        const cf::Robot robot(m);
        const cf::Robot back = cf::robot_from_json(cf::robot_to_json(m));
        expect_same_model(m, back.model());
        EXPECT_POSE_NEAR(back.model().base_T_foot, m.base_T_foot, 1e-12, 1e-12);
        const Joints q = random_joints(rng, m);
        EXPECT_POSE_NEAR(back.forward(q), robot.forward(q), 1e-9, 1e-12);
    }
}

// ---- what a file may leave out -------------------------------------------------------------------

TEST(RobotFile, AFileStartsFromAPresetAndChangesSomeFields) {
    const cf::Robot r =
        cf::robot_from_json(R"({"preset": "m10ia", "limits": {"max_deg": [90, 160, 264, 190, 190, 360]}})");
    cf::RobotModel want = cf::robots::fanuc_m10ia().model();
    want.limits.max_deg[0] = 90;
    expect_same_model(r.model(), want);
    EXPECT_EQ(r.model().base_T_foot.matrix(), want.base_T_foot.matrix());
    // the geometry alone: FANUC conventions, base at the height of J2, the name from the source
    const cf::Robot g = cf::robot_from_json(
        R"({"geometry": {"a1": 50, "a2": -35, "b": 0, "c1": 330, "c2": 330, "c3": 335, "c4": 80}})", "dir/cell3.json");
    EXPECT_EQ(g.name(), "cell3");
    const cf::Robot lr = cf::robots::fanuc_lrmate_200id();
    EXPECT_POSE_NEAR(g.forward({10, 20, -30, 40, -50, 60}), lr.forward({10, 20, -30, 40, -50, 60}), 1e-12, 1e-12);
    // a byte order mark, CRLF line ends and \u escapes are JSON too
    const cf::Robot b =
        cf::robot_from_json("\xEF\xBB\xBF{\"preset\": \"m10ia\",\r\n \"name\": \"Cell \\u00e9 \\ud83e\\udd16\"}\r\n");
    EXPECT_EQ(b.name(), "Cell \xC3\xA9 \xF0\x9F\xA4\x96");
}

// ---- every bad field, refused with its name ----------------------------------------------------

struct BadCase {
    const char* text;
    ErrorCode code;
    std::vector<std::string> fragments;
};

TEST(RobotFile, EveryBadFieldIsRefusedWithItsName) {
    const std::vector<BadCase> cases = {
        // not JSON, or not one model
        {"", ErrorCode::ParseError, {"model:1:1:", "empty file"}},
        {R"({"preset": "m10ia",})", ErrorCode::ParseError, {"model:1:20:", "expected a key in double quotes", "'}'"}},
        {R"({"preset": "m10ia"} {})", ErrorCode::ParseError, {"model:1:21:", "the file holds one object"}},
        {"{\"preset\": \"m10ia\",\n  \"name\": \"a\",\n  \"name\": \"b\"}",
         ErrorCode::ParseError,
         {"model:3:3:", "the key \"name\" is given twice", "first at line 2"}},
        {R"({"preset": "m10ia", "max_speed_deg_s": [01, 2, 3, 4, 5, 6]})", ErrorCode::ParseError, {"leading zeros"}},
        {R"({"preset": "m10ia", "name": "a)", ErrorCode::ParseError, {"no closing", "cut short"}},
        {"{\"preset\": \"m10ia\", \"name\": \"\xFF\"}", ErrorCode::ParseError, {"not UTF-8"}},
        {R"({"preset": "m10ia", "base_T_foot": [1e999, 0, 0, 0, 0, 0]})",
         ErrorCode::ParseError,
         {"1e999", "beyond the range of a double"}},
        {R"([1, 2])", ErrorCode::ParseError, {"model:1:1:", "the model must be an object, found an array of 2 values"}},
        // the model
        {R"({"preset": "m10ia", "limit": {}})",
         ErrorCode::ParseError,
         {"model:1:30:", "has the key \"limit\", which is not one of", "limits", "check its spelling"}},
        {R"({"name": "x"})", ErrorCode::ParseError, {"neither \"preset\" nor \"geometry\"", "lrmate200id"}},
        {R"({"preset": "m20ia"})", ErrorCode::ParseError, {"model:1:12:", "preset is \"m20ia\", not one of", "m10ia"}},
        {R"({"preset": 3})", ErrorCode::ParseError, {"preset must be a string, found 3"}},
        {R"({"preset": "m10ia", "name": 5})", ErrorCode::ParseError, {"name must be a string, found 5"}},
        {R"({"preset": "m10ia", "format": "urdf"})",
         ErrorCode::InvalidArgument,
         {"format is \"urdf\"", "cellframe-robot"}},
        {R"({"preset": "m10ia", "version": 2})", ErrorCode::InvalidArgument, {"version is 2", "reads version 1"}},
        // geometry
        {R"({"geometry": {"a1": 50, "a2": -35, "b": 0, "c1": 330, "c2": 330, "c4": 80}})",
         ErrorCode::ParseError,
         {"geometry lacks \"c3\" (mm)"}},
        {R"({"preset": "m10ia", "geometry": {"c2": "330"}})",
         ErrorCode::ParseError,
         {"model:1:40:", "geometry.c2 must be a number (mm), found the string \"330\""}},
        {R"({"preset": "m10ia", "geometry": {"c2": -330}})",
         ErrorCode::InvalidArgument,
         {"geometry.c2 is -330", "must be positive"}},
        {R"({"preset": "m10ia", "geometry": {"a1": 2e6}})",
         ErrorCode::OutOfRange,
         {"geometry.a1 is 2e6, beyond the plausible", "check the value and its unit"}},
        {R"({"preset": "m10ia", "geometry": {"a0": 1}})", ErrorCode::ParseError, {"geometry has the key \"a0\""}},
        {R"({"preset": "m10ia", "geometry": {"a2": 0, "c3": 0}})",
         ErrorCode::InvalidArgument,
         {"model: ", "a2 = c3 = 0"}},
        // mapping
        {R"({"preset": "m10ia", "mapping": {"offset_deg": [1, 2]}})",
         ErrorCode::ParseError,
         {"mapping.offset_deg must be an array of 6 numbers (deg), found an array of 2 values"}},
        {R"({"preset": "m10ia", "mapping": {"sign": [1, 1, 0, 1, 1, 1]}})",
         ErrorCode::InvalidArgument,
         {"mapping.sign[2] is 0", "1 or -1", "J3"}},
        {R"({"preset": "m10ia", "mapping": {"sign": [1, 1, -2, 1, 1, 1]}})",
         ErrorCode::InvalidArgument,
         {"mapping.sign[2] is -2"}},
        {R"({"preset": "m10ia", "mapping": {"j2_j3_coupled": "yes"}})",
         ErrorCode::ParseError,
         {"mapping.j2_j3_coupled must be true or false, found the string \"yes\""}},
        // limits, speeds, accelerations
        {R"({"preset": "m10ia", "limits": {"max_deg": [180, -100, 264, 190, 190, 360]}})",
         ErrorCode::InvalidArgument,
         {"limits.max_deg[1] gives J2 the limits -90 to -100 deg", "must not exceed"}},
        {R"({"preset": "m10ia", "limits": {"min_deg": [0, 0, 0, 0, 0, "x"]}})",
         ErrorCode::ParseError,
         {"limits.min_deg[5] must be a number (deg)"}},
        {R"({"preset": "m10ia", "max_speed_deg_s": [210, 190, 210, 0, 400, 600]})",
         ErrorCode::InvalidArgument,
         {"max_speed_deg_s[3] is 0", "J4's maximum must be positive"}},
        {R"({"preset": "m10ia", "max_accel_deg_s2": {"j1": 1}})",
         ErrorCode::ParseError,
         {"max_accel_deg_s2 must be an array of 6 numbers (deg/s^2), found an object"}},
        // base_T_foot
        {R"({"preset": "m10ia", "base_T_foot": [0, 0, -450, 0, 0]})",
         ErrorCode::ParseError,
         {"base_T_foot must be an array of 6 numbers X, Y, Z (mm), W, P, R (deg), found an array of 5 values"}},
        {R"({"preset": "m10ia", "base_T_foot": [0, 0, -450, 0, 0, true]})",
         ErrorCode::ParseError,
         {"base_T_foot[5] must be a number (deg), found true"}},
        // config
        {R"({"preset": "m10ia", "config": {"turn_joints": [1, 4, 7]}})",
         ErrorCode::InvalidArgument,
         {"config.turn_joints[2] is 7: the joints whose turns CONFIG holds are numbered 1 to 6"}},
        {R"({"preset": "m10ia", "config": {"turn_joints": [1, 4.5, 6]}})",
         ErrorCode::ParseError,
         {"config.turn_joints[1] must be an integer", "found 4.5"}},
        {R"({"preset": "m10ia", "config": {"turn_joints": [1, 4, 1]}})",
         ErrorCode::InvalidArgument,
         {"config.turn_joints[2] is 1, as config.turn_joints[0]"}},
        {R"({"preset": "m10ia", "config": {"flip_when_j5_positive": 1}})",
         ErrorCode::ParseError,
         {"config.flip_when_j5_positive must be true or false, found 1"}},
    };
    for (const BadCase& c : cases) {
        SCOPED_TRACE(c.text);
        try {
            (void)cf::robot_from_json(c.text);
            ADD_FAILURE() << "accepted";
        } catch (const cf::Error& e) {
            EXPECT_EQ(e.code(), c.code) << e.what();
            for (const std::string& f : c.fragments) {
                EXPECT_NE(std::string(e.what()).find(f), std::string::npos) << e.what() << "\nlacks: " << f;
            }
        }
    }
    // the line and column of a field on a later line; nesting far beyond a model file
    EXPECT_CELLFRAME_ERROR(
        (void)cf::robot_from_json("{\n  \"preset\": \"m10ia\",\n  \"geometry\": {\"c2\": 0}\n}", "cell.json"),
        ErrorCode::InvalidArgument, {"cell.json:3:22: geometry.c2 is 0"});
    EXPECT_CELLFRAME_ERROR((void)cf::robot_from_json(std::string(100000, '[')), ErrorCode::ParseError,
                           {"nest more than 64 deep"});
}

// ---- files -----------------------------------------------------------------------------------------

TEST(RobotFile, ReadingAFileNamesItInEveryRefusal) {
    const auto dir = scratch("read");
    EXPECT_CELLFRAME_ERROR((void)cf::read_robot_file(dir / "none.json"), ErrorCode::IoError,
                           {"none.json", "does not exist"});
    EXPECT_CELLFRAME_ERROR((void)cf::read_robot_file(dir), ErrorCode::IoError, {"is a directory"});
    write(dir / "bad.json", "{\"preset\": \"m10ia\",\n \"limits\": {\"min_deg\": 0}}");
    EXPECT_CELLFRAME_ERROR((void)cf::read_robot_file(dir / "bad.json"), ErrorCode::ParseError,
                           {(dir / "bad.json").string() + ":2:24: limits.min_deg must be an array of 6 numbers"});
    write(dir / "big.json", std::string(cf::max_robot_file_bytes + 1, ' '));
    EXPECT_CELLFRAME_ERROR((void)cf::read_robot_file(dir / "big.json"), ErrorCode::ResourceLimit,
                           {"big.json", "1048577 bytes", "1048576"});
    // a file written by robot_to_json reads back, by path and through load_robot
    write(dir / "r2000.json", cf::robot_to_json(cf::robots::fanuc_r2000ic_165f().model()));
    expect_same_model(cf::read_robot_file(dir / "r2000.json").model(), cf::robots::fanuc_r2000ic_165f().model());
    expect_same_model(cf::load_robot((dir / "r2000.json").string()).model(), cf::robots::fanuc_r2000ic_165f().model());
    std::filesystem::remove_all(dir);
}

TEST(RobotFile, AModelFileOfANonFanucArm) {
    // An ABB IRB 2400/10 as a model file (OPW parameters of opw_kinematics' test data): J2 and J3
    // independent (not coupled), J3 positive down, the base frame at the foot, no 180° on J6. At
    // zero joints the flange centre is at X 940, Z 1455 mm (a1 + c3 + c4, c1 + c2 − a2) with its z
    // axis along +X, as ABB documents the IRB 2400's home position.
    const auto dir = scratch("abb");
    write(dir / "irb2400.json", R"({
  "name": "ABB IRB 2400/10",
  "geometry": {"a1": 100, "a2": -135, "b": 0, "c1": 615, "c2": 705, "c3": 755, "c4": 85},
  "mapping": {"offset_deg": [0, 0, 90, 0, 0, 0], "sign": [1, 1, 1, 1, 1, 1], "j2_j3_coupled": false},
  "limits": {"min_deg": [-180, -100, -60, -200, -120, -400], "max_deg": [180, 110, 65, 200, 120, 400]},
  "max_speed_deg_s": [150, 150, 150, 360, 360, 450],
  "max_accel_deg_s2": [750, 750, 750, 1800, 1800, 2250],
  "base_T_foot": [0, 0, 0, 0, 0, 0],
  "config": {"turn_joints": [1, 4, 6], "flip_when_j5_positive": true}
}
)");
    const cf::Robot abb = cf::read_robot_file(dir / "irb2400.json");
    EXPECT_EQ(abb.name(), "ABB IRB 2400/10");
    EXPECT_FALSE(abb.model().mapping.j2_j3_coupled);
    const cf::Pose home = abb.forward({0, 0, 0, 0, 0, 0});
    EXPECT_VEC_NEAR(home.translation(), Eigen::Vector3d(940, 0, 1455), 1e-12);
    EXPECT_VEC_NEAR(home.rotation().col(2), Eigen::Vector3d(1, 0, 0), 1e-15);
    // J1 90°: the arm points along +Y; J2 independent of J3: J2 alone tilts the forearm with it
    EXPECT_VEC_NEAR(abb.forward({90, 0, 0, 0, 0, 0}).translation(), Eigen::Vector3d(0, 940, 1455), 1e-9);
    const cf::Pose j2 = abb.forward({0, 30, 0, 0, 0, 0});
    EXPECT_VEC_NEAR(j2.rotation().col(2),
                    Eigen::Vector3d(std::cos(std::numbers::pi / 6), 0, -std::sin(std::numbers::pi / 6)), 1e-12);
    // J3 positive moves the forearm down
    EXPECT_LT(abb.forward({0, 0, 10, 0, 0, 0}).translation().z(), 1455.0);
    // FK → IK → FK over seeded joints; and it round-trips through robot_to_json
    std::mt19937_64 rng(cf::testing::default_seed + 2);
    const cf::Robot back = cf::robot_from_json(cf::robot_to_json(abb.model()));
    for (int k = 0; k < 200; ++k) {
        Joints q = random_joints(rng, abb.model());
        q[4] = q[4] >= 0 ? q[4] + 5 : q[4] - 5;  // away from the wrist singularity
        if (q[4] > 120 || q[4] < -120) continue;
        const cf::Pose T = abb.forward(q);
        const cf::Joints s = abb.solve(T, abb.config_of(q));
        EXPECT_POSE_NEAR(abb.forward(s), T, 1e-6, 1e-9);
        EXPECT_POSE_NEAR(back.forward(q), T, 1e-12, 1e-12);
    }
    std::filesystem::remove_all(dir);
}

TEST(RobotFile, AnyMutationOfAFileIsAModelOrACellframeError) {
    // seeded mutations (a byte changed, removed, inserted or a piece cut off) of a valid model file:
    // each one reads as a model or throws cellframe::Error, never another exception or a crash
    const std::string base = cf::robot_to_json(cf::robots::fanuc_m10ia().model());
    std::mt19937_64 rng(cf::testing::default_seed + 3);
    const std::string alphabet = "{}[]\":,.-+eE0123456789 \n\\utrfalsn\x80\xC3\xFF";
    std::size_t models = 0, errors = 0;
    for (int k = 0; k < 20000; ++k) {
        std::string s = base;
        const int edits = 1 + static_cast<int>(rng() % 3);
        for (int e = 0; e < edits && !s.empty(); ++e) {
            const std::size_t at = rng() % s.size();
            const char c = alphabet[rng() % alphabet.size()];
            switch (rng() % 4) {
                case 0: s[at] = c; break;
                case 1: s.erase(at, 1); break;
                case 2: s.insert(s.begin() + static_cast<std::ptrdiff_t>(at), c); break;
                default: s.resize(at); break;
            }
        }
        try {
            (void)cf::robot_from_json(s);
            ++models;
        } catch (const cf::Error&) {
            ++errors;
        } catch (const std::exception& x) {
            ADD_FAILURE() << "not a cellframe::Error: " << x.what() << "\ninput:\n" << s;
        }
    }
    EXPECT_GT(errors, 10000u);
    EXPECT_GT(models, 100u);  // changed digits and the like still make models
}
