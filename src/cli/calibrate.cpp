// `cellframe calibrate plan`, `cellframe calibrate` and `cellframe ls compensate`: robot
// calibration (chapter §5, the DynaCal workflow) from the command line (docs/cli.md, "Robot
// calibration and compensation"): choose the poses, identify the robot from tracker positions or
// cable lengths, write the calibration file, compensate a program with it.

#include <cellframe/calibration/calibration.hpp>
#include <cellframe/calibration/compensation.hpp>
#include <cellframe/calibration/pose_planning.hpp>
#include <cellframe/core/error.hpp>
#include <cellframe/core/format.hpp>
#include <cellframe/core/pose.hpp>
#include <cellframe/fanuc/ls.hpp>
#include <cellframe/fanuc/ls_edit.hpp>
#include <cellframe/frames/frame_table.hpp>
#include <cellframe/kinematics/dh_chain.hpp>
#include <cellframe/kinematics/robot.hpp>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstddef>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <system_error>
#include <vector>

#if __has_include(<unistd.h>)
#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#endif

#include "calibration_file.hpp"
#include "common.hpp"
#include "csv_out.hpp"
#include "json.hpp"
#include "ls_common.hpp"
#include "progress.hpp"
#include "report_output.hpp"
#include "robot_model.hpp"

namespace cellframe::cli {

namespace {

/// Identification of the calibration file (docs/cli.md, "Calibration file").
constexpr const char* calibration_format = "cellframe-calibration";
constexpr int calibration_version = 1;

std::string device_name(MeasurementKind k) { return k == MeasurementKind::Position ? "tracker" : "cable"; }

MeasurementKind parse_device(const std::string& s) {
    if (s == "tracker") return MeasurementKind::Position;
    if (s == "cable") return MeasurementKind::CableLength;
    throw UsageError(message("--device: '", s,
                             "' is not a device: give tracker (3D positions: laser tracker, camera) or cable "
                             "(cable lengths: DynaCal)"));
}

std::string joints_csv(const Joints& q) {
    std::string s;
    for (std::size_t i = 0; i < 6; ++i) s += (i ? "," : "") + format_number(q[i], 6);
    return s;
}

/// Writes `text` to `out` atomically (a temporary file in the same directory, flushed, then
/// renamed); an existing file is refused unless `force`, a directory or other non-regular file
/// always (docs/cli.md, "Write protocol").
void write_text_file(const std::filesystem::path& out, const std::string& text, bool force, const char* option) {
    namespace fs = std::filesystem;
    const fanuc::OutputTarget t = fanuc::inspect_output(out);
    if (t.kind == fanuc::OutputTarget::Kind::Directory || t.kind == fanuc::OutputTarget::Kind::Other ||
        t.kind == fanuc::OutputTarget::Kind::DanglingLink) {
        throw UsageError(
            message(option, " ", out.string(), ": it is ", t.kind_name, ": give the name of a regular file"));
    }
    if (t.kind == fanuc::OutputTarget::Kind::Regular && !force) {
        throw UsageError(message(option, " ", out.string(), " exists: give --force to replace it, or another name"));
    }
    if (t.kind == fanuc::OutputTarget::Kind::Regular && t.hard_links > 1) {
        throw UsageError(message(option, " ", out.string(), " has ", t.hard_links,
                                 " hard links: replacing it would leave the other names with the old file; give "
                                 "another name"));
    }
    const fs::path target = t.path;
    const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
    std::random_device rd;
    std::ostringstream name;
    name << "." << target.filename().string() << ".tmp-" << std::hex << rd() << rd();
    const fs::path tmp = dir / name.str();
    {
        std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
        f << text;
        f.flush();
        if (!f) {
            std::error_code ec;
            fs::remove(tmp, ec);
            fail(ErrorCode::IoError, "cannot write ", tmp.string(), ": check the directory's permissions and space");
        }
    }
#if __has_include(<unistd.h>)
    if (const int fd = ::open(tmp.c_str(), O_RDONLY); fd >= 0) {  // the text on disk before the rename
        (void)::fsync(fd);
        ::close(fd);
    }
    if (!force) {
        // never replace: link(2) fails when a file of that name appeared meanwhile
        const int rc = ::link(tmp.c_str(), target.c_str());
        const int err = errno;
        std::error_code ec;
        fs::remove(tmp, ec);
        if (rc != 0 && err == EEXIST) {
            throw UsageError(message(option, " ", out.string(), " appeared while writing: give --force to replace it"));
        }
        if (rc != 0) fail(ErrorCode::IoError, "cannot create ", target.string(), ": ", std::strerror(err));
        return;
    }
#endif
    std::error_code ec;
    fs::rename(tmp, target, ec);
    if (ec) {
        fs::remove(tmp, ec);
        fail(ErrorCode::IoError, "cannot rename the temporary file to ", target.string(), ": ", ec.message());
    }
}

// ---- the calibration file ----------------------------------------------------------------------

json pose_json(const Pose& T) { return to_json(T.xyzwpr()); }

json calibration_json(const Calibration& cal) {
    json chain = {{"convention", cal.chain.convention == DhConvention::Modified ? "modified" : "standard"},
                  {"j2_j3_coupled", cal.chain.j2_j3_coupled},
                  {"base_T_chain", pose_json(cal.chain.base_T_chain)},
                  {"last_T_flange", pose_json(cal.chain.last_T_flange)}};
    json joints = json::array();
    for (const DhJoint& j : cal.chain.joints) {
        joints.push_back({{"a_mm", j.a_mm},
                          {"alpha_deg", j.alpha_deg},
                          {"d_mm", j.d_mm},
                          {"theta_offset_deg", j.theta_offset_deg},
                          {"beta_deg", j.beta_deg},
                          {"direction", j.direction}});
    }
    chain["joints"] = joints;
    json targets = json::array();
    for (const auto& t : cal.flange_p_targets) targets.push_back(to_json(t));
    json j = {{"format", calibration_format},
              {"version", calibration_version},
              {"robot", utf8(cal.robot_name)},
              {"device", device_name(cal.kind)},
              {"chain", chain},
              {"device_T_base", pose_json(cal.device_T_base)},
              {"flange_p_targets", targets}};
    if (cal.kind == MeasurementKind::CableLength) {
        j["base_p_anchor"] = to_json(cal.base_p_anchor);
        j["length_offset_mm"] = cal.length_offset_mm;
    }
    j["accuracy"] = {{"poses", cal.residual_mm.size()},
                     {"before_rms_mm", cal.nominal.stats.rms_mm},
                     {"before_max_mm", cal.nominal.stats.max_mm},
                     {"after_rms_mm", cal.rms_mm},
                     {"after_max_mm", cal.max_mm},
                     {"sigma_mm", cal.sigma_mm}};
    json params = json::array();
    for (const CalibrationParameter& p : cal.parameters) {
        params.push_back({{"name", p.name},
                          {"unit", p.angle ? "deg" : "mm"},
                          {"nominal", p.nominal},
                          {"value", p.value},
                          {"sigma", p.std_dev},
                          {"status", std::string(to_string(p.status))},
                          {"reason", p.reason}});
    }
    j["parameters"] = params;
    return j;
}

/// Reads one field of the calibration file, refusing a missing one or one of the wrong type.
struct FieldReader {
    std::string file;

    [[noreturn]] void bad(const std::string& field, const std::string& what) const {
        fail(ErrorCode::ParseError, file, ": field '", field, "' ", what,
             " (docs/cli.md, \"Calibration file\"; write the file with 'cellframe calibrate -o')");
    }
    const json& at(const json& j, const std::string& key, const std::string& path) const {
        if (!j.is_object() || !j.contains(key)) bad(path, "is missing");
        return j.at(key);
    }
    double number(const json& j, const std::string& key, const std::string& path, double limit) const {
        const json& v = at(j, key, path);
        if (!v.is_number()) bad(path, message("must be a number, found ", printable(v.dump())));
        const double x = v.get<double>();
        if (!std::isfinite(x) || std::abs(x) > limit) {
            bad(path, message("is ", x, ", beyond the plausible ±", limit, ": check the value and its unit"));
        }
        return x;
    }
    Eigen::Vector3d vector(const json& v, const std::string& path) const {
        if (!v.is_array() || v.size() != 3) bad(path, "must be an array of 3 numbers [x, y, z] (mm)");
        Eigen::Vector3d p;
        for (std::size_t i = 0; i < 3; ++i) {
            if (!v[i].is_number() || !std::isfinite(v[i].get<double>()) ||
                std::abs(v[i].get<double>()) > tol::max_length_mm) {
                bad(path, message("must hold 3 finite numbers within ±", tol::max_length_mm, " mm, found ",
                                  printable(v.dump())));
            }
            p[static_cast<Eigen::Index>(i)] = v[i].get<double>();
        }
        return p;
    }
    Pose pose(const json& j, const std::string& key, const std::string& path) const {
        const json& v = at(j, key, path);
        Xyzwpr x;
        x.x = number(v, "x", path + ".x", tol::max_length_mm);
        x.y = number(v, "y", path + ".y", tol::max_length_mm);
        x.z = number(v, "z", path + ".z", tol::max_length_mm);
        x.w = number(v, "w", path + ".w", tol::max_angle_deg);
        x.p = number(v, "p", path + ".p", tol::max_angle_deg);
        x.r = number(v, "r", path + ".r", tol::max_angle_deg);
        return Pose::from_xyzwpr(x);
    }
};

}  // namespace

Calibration read_calibration(const std::string& path, const Robot& robot, const char* option) {
    std::ifstream in(path, std::ios::binary);
    if (!in) fail(ErrorCode::IoError, option, " ", path, ": cannot open the file for reading: check the path");
    std::ostringstream text;
    text << in.rdbuf();
    json j;
    try {
        j = json::parse(text.str());
    } catch (const json::parse_error& e) {
        fail(ErrorCode::ParseError, path, ": not a JSON file (", e.what(),
             "): give the file 'cellframe calibrate -o' wrote");
    }
    const FieldReader r{path};
    const json& format = r.at(j, "format", "format");
    if (!format.is_string() || format.get<std::string>() != calibration_format) {
        r.bad("format", message("must be \"", calibration_format, "\", found ", printable(format.dump())));
    }
    const json& version = r.at(j, "version", "version");
    if (!version.is_number_integer() || version.get<int>() != calibration_version) {
        r.bad("version", message("must be ", calibration_version, " (this cellframe reads version ",
                                 calibration_version, "), found ", printable(version.dump())));
    }
    Calibration cal;
    const json& device = r.at(j, "device", "device");
    if (!device.is_string() || (device.get<std::string>() != "tracker" && device.get<std::string>() != "cable")) {
        r.bad("device", message("must be \"tracker\" or \"cable\", found ", printable(device.dump())));
    }
    cal.kind = device.get<std::string>() == "tracker" ? MeasurementKind::Position : MeasurementKind::CableLength;
    const json& name = r.at(j, "robot", "robot");
    if (!name.is_string()) r.bad("robot", "must be a string (the robot model's name)");
    cal.robot_name = name.get<std::string>();
    if (cal.robot_name != robot.name()) {
        fail(ErrorCode::WrongKind, path, ": the calibration is of a ", printable(cal.robot_name), ", but --robot is a ",
             printable(robot.name()), ": give the robot the calibration was made for");
    }
    cal.nominal_chain = dh_chain_of(robot, DhConvention::Modified);
    const json& chain = r.at(j, "chain", "chain");
    const json& conv = r.at(chain, "convention", "chain.convention");
    if (!conv.is_string() || conv.get<std::string>() != "modified") {
        r.bad("chain.convention",
              message("must be \"modified\" (the chain calibration identifies), found ", printable(conv.dump())));
    }
    cal.chain = cal.nominal_chain;
    const json& coupled = r.at(chain, "j2_j3_coupled", "chain.j2_j3_coupled");
    if (!coupled.is_boolean() || coupled.get<bool>() != cal.nominal_chain.j2_j3_coupled) {
        r.bad("chain.j2_j3_coupled", message("must be ", cal.nominal_chain.j2_j3_coupled ? "true" : "false",
                                             " as for the robot's model, found ", printable(coupled.dump())));
    }
    cal.chain.base_T_chain = r.pose(chain, "base_T_chain", "chain.base_T_chain");
    cal.chain.last_T_flange = r.pose(chain, "last_T_flange", "chain.last_T_flange");
    const json& joints = r.at(chain, "joints", "chain.joints");
    if (!joints.is_array() || joints.size() != cal.nominal_chain.joints.size()) {
        r.bad("chain.joints", message("must be an array of ", cal.nominal_chain.joints.size(), " joints, found ",
                                      joints.is_array() ? std::to_string(joints.size()) + " entries" : "no array"));
    }
    for (std::size_t i = 0; i < joints.size(); ++i) {
        const std::string at = "chain.joints[" + std::to_string(i) + "]";
        DhJoint& dj = cal.chain.joints[i];
        dj.a_mm = r.number(joints[i], "a_mm", at + ".a_mm", tol::max_length_mm);
        dj.alpha_deg = r.number(joints[i], "alpha_deg", at + ".alpha_deg", tol::max_angle_deg);
        dj.d_mm = r.number(joints[i], "d_mm", at + ".d_mm", tol::max_length_mm);
        dj.theta_offset_deg = r.number(joints[i], "theta_offset_deg", at + ".theta_offset_deg", tol::max_angle_deg);
        dj.beta_deg = r.number(joints[i], "beta_deg", at + ".beta_deg", tol::max_angle_deg);
        const double dir = r.number(joints[i], "direction", at + ".direction", 1.0);
        if (dir != cal.nominal_chain.joints[i].direction) {
            r.bad(at + ".direction",
                  message("must be ", cal.nominal_chain.joints[i].direction, " as in the robot's model, found ", dir));
        }
    }
    cal.device_T_base = r.pose(j, "device_T_base", "device_T_base");
    const json& targets = r.at(j, "flange_p_targets", "flange_p_targets");
    if (!targets.is_array() || targets.empty()) r.bad("flange_p_targets", "must be a non-empty array of [x, y, z]");
    for (std::size_t i = 0; i < targets.size(); ++i) {
        cal.flange_p_targets.push_back(r.vector(targets[i], "flange_p_targets[" + std::to_string(i) + "]"));
    }
    if (cal.kind == MeasurementKind::CableLength) {
        cal.base_p_anchor = r.vector(r.at(j, "base_p_anchor", "base_p_anchor"), "base_p_anchor");
        cal.length_offset_mm = r.number(j, "length_offset_mm", "length_offset_mm", tol::max_length_mm);
    }
    return cal;
}

namespace {

// ---- calibrate plan ----------------------------------------------------------------------------

struct PlanOptions {
    std::string robot;
    std::size_t count = 40;
    std::size_t candidates = 400;
    unsigned seed = 1;
    std::string device = "tracker";
    std::string anchor;
    std::string out;
    std::string ls;
    bool force = false;
    bool json = false;
    bool csv = false;  ///< --csv: the poses as a table on stdout
};

/// The program name of `--ls FILE`: its stem in capitals, which must be a FANUC program name.
std::string plan_program_name(const std::string& file) {
    std::string name = std::filesystem::path(file).stem().string();
    for (char& ch : name) ch = static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
    const bool ok = !name.empty() && name.size() <= 36 && std::isalpha(static_cast<unsigned char>(name[0])) &&
                    name.find_first_not_of("ABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_") == std::string::npos;
    if (!ok) {
        throw UsageError(message("--ls ", file, ": the program is named after the file, and '", printable(name),
                                 "' is not a FANUC program name (a letter, then letters, digits or '_', up to 36): "
                                 "name the file so, e.g. --ls CAL_POSES.ls"));
    }
    return name;
}

/// The poses as a FANUC joint program: UF 0 and UT 0 selected (the frame numbers of its points),
/// then one joint move at 10 % with FINE (the robot stops at each pose for the measurement) per
/// pose C1, C2, ...; the points as joint values to the controller's 3 decimals.
std::string plan_ls_text(const std::string& name, const std::vector<Joints>& poses) {
    std::ostringstream os;
    os << "/PROG  " << name
       << "\n/ATTR\nCOMMENT\t\t= \"cellframe calibrate plan\";\nDEFAULT_GROUP\t= 1,*,*,*,*;\n/MN\n";
    int line = 1;
    const auto mn = [&](const std::string& text) {
        std::string n = std::to_string(line++);
        os << std::string(n.size() < 4 ? 4 - n.size() : 0, ' ') << n << ":" << text << "\n";
    };
    mn("  UFRAME_NUM=0 ;");
    mn("  UTOOL_NUM=0 ;");
    for (std::size_t i = 0; i < poses.size(); ++i) {
        mn("J P[" + std::to_string(i + 1) + ":C" + std::to_string(i + 1) + "] 10% FINE    ;");
    }
    os << "/POS\n";
    for (std::size_t i = 0; i < poses.size(); ++i) {
        const Joints& q = poses[i];
        os << "P[" << i + 1 << ":\"C" << i + 1 << "\"]{\n   GP1:\n\tUF : 0, UT : 0,\t\n";
        for (std::size_t k = 0; k < 6; ++k) {
            os << "\tJ" << k + 1 << "=" << fanuc::format_ls_field(q[k]) << " deg"
               << (k == 5   ? "\n"
                   : k == 2 ? ",\n"
                            : ",");
        }
        os << "};\n";
    }
    os << "/END\n";
    return os.str();
}

/// Candidate joint sets: uniform in a calibration range within the robot's limits (J5 10° or
/// more from the wrist singularity, either sign).
std::vector<Joints> candidate_poses(const Robot& robot, std::size_t n, unsigned seed) {
    const auto& lim = robot.model().limits;
    const std::array<double, 6> lo{-150.0, -40.0, -60.0, -180.0, 10.0, -180.0};
    const std::array<double, 6> hi{150.0, 80.0, 60.0, 180.0, 110.0, 180.0};
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    std::vector<Joints> out;
    std::size_t tries = 0;
    while (out.size() < n && tries < 100 * n) {
        ++tries;
        Joints q{};
        for (std::size_t i = 0; i < 6; ++i) q[i] = lo[i] + (hi[i] - lo[i]) * u(rng);
        if (u(rng) < 0.5) q[4] = -q[4];
        bool inside = true;
        for (std::size_t i = 0; i < 6; ++i) inside = inside && q[i] >= lim.min_deg[i] && q[i] <= lim.max_deg[i];
        if (inside) out.push_back(q);
    }
    return out;
}

json indices_json(const ObservabilityIndices& x) {
    return {{"o1", x.o1},
            {"o2", x.o2},
            {"condition_number", x.o2 > 0.0 ? 1.0 / x.o2 : 0.0},
            {"o3", x.o3},
            {"o4", x.o4},
            {"equations", x.equations},
            {"parameters", x.singular_values.size()}};
}

void run_plan(const PlanOptions& o) {
    refuse_csv_with_json(o.csv, o.json);
    const Robot robot = load_robot(o.robot);
    PoseSelectionOptions opt;
    opt.kind = parse_device(o.device);
    if (opt.kind == MeasurementKind::CableLength) {
        if (o.anchor.empty()) {
            throw UsageError(
                "--device cable needs --anchor X,Y,Z: where the cable's fixed point will be in the base R (mm), "
                "roughly (the plan depends on it)");
        }
        const auto v = parse_number_list(o.anchor, "--anchor");
        if (v.size() != 3) throw UsageError(message("--anchor expects 3 numbers X,Y,Z (mm), got ", v.size()));
        opt.base_p_anchor = Eigen::Vector3d(v[0], v[1], v[2]);
    }
    if (o.count > o.candidates) {
        throw UsageError(message("--count ", o.count, " is more than --candidates ", o.candidates,
                                 ": give more candidates or fewer poses"));
    }
    const std::filesystem::path out(o.out);
    std::string ls_name;
    std::filesystem::path ls_out;
    if (!o.ls.empty()) {
        // checked before the work, so that a refusal costs nothing and nothing is written
        ls_name = plan_program_name(o.ls);
        ls_out = o.ls;
        std::error_code ec;
        if (!o.out.empty() && (o.out == o.ls || std::filesystem::equivalent(o.out, o.ls, ec))) {
            throw UsageError(message("-o and --ls name the same file ", o.ls, ": give two names"));
        }
        const fanuc::OutputTarget t = fanuc::inspect_output(ls_out);
        if (t.kind == fanuc::OutputTarget::Kind::Directory || t.kind == fanuc::OutputTarget::Kind::Other ||
            t.kind == fanuc::OutputTarget::Kind::DanglingLink) {
            throw UsageError(message("--ls ", o.ls, ": it is ", t.kind_name, ": give the name of a regular file"));
        }
        if (t.kind == fanuc::OutputTarget::Kind::Regular && !o.force) {
            throw UsageError(message("--ls ", o.ls, " exists: give --force to replace it, or another name"));
        }
    }
    if (!o.out.empty() && !o.force && fanuc::inspect_output(out).kind == fanuc::OutputTarget::Kind::Regular) {
        throw UsageError(message("-o ", o.out, " exists: give --force to replace it, or another name"));
    }
    Progress progress;
    progress.stage("choosing " + std::to_string(o.count) + " poses of " + std::to_string(o.candidates));
    const std::vector<Joints> cands = candidate_poses(robot, o.candidates, o.seed);
    if (cands.size() < o.count) {
        fail(ErrorCode::TooFewInputs, "only ", cands.size(), " candidate poses lie within the joint limits of the ",
             robot.name(), ", ", o.count, " are asked for: give fewer poses (--count)");
    }
    const PosePlan plan = plan_calibration_poses(robot, cands, o.count, opt);
    progress.done();
    std::vector<Joints> poses;
    for (std::size_t i : plan.selected) poses.push_back(cands[i]);
    if (!o.out.empty()) {
        std::string csv = "name,j1,j2,j3,j4,j5,j6\n";
        for (std::size_t i = 0; i < poses.size(); ++i)
            csv += "C" + std::to_string(i + 1) + "," + joints_csv(poses[i]) + "\n";
        write_text_file(out, csv, o.force, "-o");
    }
    if (!o.ls.empty()) {
        // parsed first: the text is a program the library reads (and writes back byte for byte)
        const fanuc::Program prog = fanuc::parse_ls(plan_ls_text(ls_name, poses), o.ls);
        OutputOptions oo;
        oo.out = o.ls;
        oo.force = o.force;
        (void)write_program(prog, ls_out, oo);
    }
    if (o.csv) {
        std::cout << "name,j1,j2,j3,j4,j5,j6\n";
        for (std::size_t i = 0; i < poses.size(); ++i) {
            std::cout << "C" << (i + 1);
            for (double v : poses[i]) std::cout << "," << csv_number(v);
            std::cout << "\n";
        }
        return;
    }
    if (o.json) {
        json j = {{"command", "calibrate plan"},
                  {"robot", utf8(robot.name())},
                  {"device", o.device},
                  {"candidates", cands.size()},
                  {"seed", o.seed}};
        j["indices"] = indices_json(plan.indices);
        json ps = json::array();
        for (const Joints& q : poses) ps.push_back(std::vector<double>(q.begin(), q.end()));
        j["poses"] = ps;
        j["unidentifiable"] = plan.unidentifiable;
        j["not_excited"] = plan.not_excited;
        j["warnings"] = to_json(plan.warnings);
        j["output"] = o.out.empty() ? json(nullptr) : json(o.out);
        j["ls"] = o.ls.empty() ? json(nullptr) : json(o.ls);
        print_json(j);
        return;
    }
    std::cout << "Calibration poses for a " << printable(robot.name()) << " (" << o.device << "): " << poses.size()
              << " of " << cands.size() << " candidates (seed " << o.seed << "), chosen to excite every identifiable "
              << "parameter\n";
    std::cout << "  " << pad("pose", 6);
    for (int i = 1; i <= 6; ++i) std::cout << "       J" << i;
    std::cout << "\n";
    for (std::size_t i = 0; i < poses.size(); ++i) {
        std::cout << "  " << pad("C" + std::to_string(i + 1), 6);
        for (double v : poses[i]) std::cout << num_w(v, 9, 2);
        std::cout << "\n";
    }
    const auto& x = plan.indices;
    std::cout << "  identifiability: " << x.singular_values.size() << " parameters, " << x.equations
              << " equations; condition number " << format_number(x.o2 > 0 ? 1.0 / x.o2 : 0.0, 1) << " (O2 "
              << format_number(x.o2, 5) << "), O1 " << format_number(x.o1, 4) << ", O3 " << format_number(x.o3, 4)
              << ", O4 " << format_number(x.o4, 6) << "\n";
    if (!plan.unidentifiable.empty()) {
        std::cout << "  kept at nominal by any pose set (absorbed by the device frame or the target): ";
        for (std::size_t i = 0; i < plan.unidentifiable.size(); ++i)
            std::cout << (i ? ", " : "") << plan.unidentifiable[i];
        std::cout << "\n";
    }
    for (const Warning& w : plan.warnings)
        std::cout << "  warning (" << to_string(w.kind) << "): " << w.message << "\n";
    if (!o.out.empty()) std::cout << "Written to " << o.out << " (measure each pose, then 'cellframe calibrate').\n";
    if (!o.ls.empty()) {
        std::cout << "Written to " << o.ls << " (program " << ls_name << ": J moves to C1..C" << poses.size()
                  << " at 10 % FINE in UF 0, UT 0; run it, measuring at each pose).\n";
    }
}

// ---- calibrate ---------------------------------------------------------------------------------

struct CalibrateOptions {
    std::string robot;
    std::string file;
    std::string device;
    std::string out;
    std::size_t min_poses = 30;
    bool force = false;
    bool json = false;
    bool csv = false;      ///< --csv: the parameters as a table on stdout
    std::string report;    ///< --report FILE.html
    std::string validate;  ///< --validate FILE.csv: measurements at poses not used in the fit
};

/// The targets of a file with a target column (0-based; empty for a file without one): each an
/// integer 1..max_targets, and every number from 1 to the highest measured at least once.
std::vector<std::size_t> target_numbers(const CsvFile& csv, const std::string& file) {
    if (csv.kind != CsvKind::JointsTargetPoint && csv.kind != CsvKind::JointsTargetLength) return {};
    constexpr double max_targets = 100;
    std::vector<std::size_t> out;
    std::vector<bool> seen;
    const std::vector<std::string> names = row_names(csv.rows);
    for (std::size_t i = 0; i < csv.rows.size(); ++i) {
        const double t = csv.rows[i].values[6];
        if (!(t >= 1 && t <= max_targets) || t != std::floor(t)) {
            fail(ErrorCode::ParseError, file, ":", csv.rows[i].line, ": ", printable(names[i]), " has target ", t,
                 ": the target column numbers the targets 1, 2, 3, ... (at most ", max_targets,
                 "): give each row the number of the target measured");
        }
        const auto k = static_cast<std::size_t>(t) - 1;
        if (seen.size() <= k) seen.resize(k + 1, false);
        seen[k] = true;
        out.push_back(k);
    }
    for (std::size_t k = 0; k < seen.size(); ++k) {
        if (!seen[k]) {
            fail(ErrorCode::InvalidArgument, file, ": no row measures target ", k + 1, " but target ", seen.size(),
                 " is measured: number the targets 1 to ", seen.size(), " without gaps");
        }
    }
    return out;
}

/// The measurements of --validate, read as the calibration reads its own (same kind, targets that
/// were calibrated) before the fit, so that a missing or malformed file is refused at once.
struct ValidationData {
    std::vector<std::string> names;
    std::vector<PointMeasurement> points;  ///< tracker
    std::vector<CableMeasurement> cables;  ///< cable
};

ValidationData read_validation(const CalibrateOptions& o, MeasurementKind kind, std::size_t n_targets,
                               const std::vector<CsvLayout>& layouts, const std::string& help) {
    const CsvFile csv = read_csv(o.validate, layouts, "calibrate --validate", help);
    const bool point_kind = csv.kind == CsvKind::JointsPoint || csv.kind == CsvKind::JointsTargetPoint;
    if (point_kind != (kind == MeasurementKind::Position)) {
        fail(ErrorCode::InvalidArgument, "--validate ", o.validate, " holds ",
             point_kind ? "measured positions" : "cable lengths", " but ", o.file, " holds ",
             point_kind ? "cable lengths" : "measured positions",
             ": validate with measurements of the device the calibration was made with");
    }
    const bool with_target = csv.kind == CsvKind::JointsTargetPoint || csv.kind == CsvKind::JointsTargetLength;
    const std::size_t first_value = with_target ? 7 : 6;
    ValidationData v;
    v.names = row_names(csv.rows);
    for (std::size_t i = 0; i < csv.rows.size(); ++i) {
        const auto& r = csv.rows[i].values;
        std::size_t target = 0;
        if (with_target) {
            const double t = r[6];
            if (!(t >= 1 && t <= static_cast<double>(n_targets)) || t != std::floor(t)) {
                fail(ErrorCode::InvalidArgument, o.validate, ":", csv.rows[i].line, ": ", printable(v.names[i]),
                     " has target ", t, " but the calibration has ", n_targets, n_targets == 1 ? " target" : " targets",
                     " (1", n_targets > 1 ? message(" to ", n_targets) : std::string(),
                     "): validate the targets that were calibrated");
            }
            target = static_cast<std::size_t>(t) - 1;
        }
        Joints q{};
        for (std::size_t k = 0; k < 6; ++k) q[k] = r[k];
        if (point_kind) {
            v.points.push_back({q, Eigen::Vector3d(r[first_value], r[first_value + 1], r[first_value + 2]), target});
        } else {
            v.cables.push_back({q, r[first_value], target});
        }
    }
    return v;
}

/// The validation poses' errors with the nominal model (its fitted frames) and the identified one.
report::ValidationSet evaluate_validation(const Calibration& cal, const ValidationData& v) {
    report::ValidationSet out;
    out.names = v.names;
    if (!v.points.empty()) {
        out.before = evaluate(cal, v.points, ModelChoice::Nominal);
        out.after = evaluate(cal, v.points, ModelChoice::Identified);
    } else {
        out.before = evaluate(cal, v.cables, ModelChoice::Nominal);
        out.after = evaluate(cal, v.cables, ModelChoice::Identified);
    }
    return out;
}

json stats_json(const AccuracyStats& s) { return {{"mean_mm", s.mean_mm}, {"rms_mm", s.rms_mm}, {"max_mm", s.max_mm}}; }

void run_calibrate(const CalibrateOptions& o) {
    refuse_csv_with_json(o.csv, o.json);
    const Robot robot = load_robot(o.robot);
    std::vector<CsvLayout> layouts;
    const bool any = o.device.empty();
    const MeasurementKind want = any ? MeasurementKind::Position : parse_device(o.device);
    if (any || want == MeasurementKind::Position) layouts.push_back({CsvKind::JointsPoint, true});
    if (any || want == MeasurementKind::CableLength) layouts.push_back({CsvKind::JointsLength, true});
    // several targets: the target column must be named (a header line)
    if (any || want == MeasurementKind::Position) layouts.push_back({CsvKind::JointsTargetPoint, false});
    if (any || want == MeasurementKind::CableLength) layouts.push_back({CsvKind::JointsTargetLength, false});
    const std::string help = any ? "j1,...,j6,mx,my,mz or j1,...,j6,length, with a column target before mx or length "
                                   "for several targets"
                             : want == MeasurementKind::Position ? "j1,...,j6,mx,my,mz or j1,...,j6,target,mx,my,mz"
                                                                 : "j1,...,j6,length or j1,...,j6,target,length";
    if (!o.out.empty()) {
        const fanuc::OutputTarget t = fanuc::inspect_output(o.out);
        if (t.kind == fanuc::OutputTarget::Kind::Regular && !o.force) {
            throw UsageError(message("-o ", o.out, " exists: give --force to replace it, or another name"));
        }
    }
    check_report_path(o.report, o.force, {o.file, o.out, o.validate});
    if (!o.validate.empty() && !o.out.empty() && std::filesystem::path(o.validate) == std::filesystem::path(o.out)) {
        throw UsageError(message("--validate ", o.validate,
                                 " is also -o: the calibration file would replace the "
                                 "validation measurements; give -o another name"));
    }
    const CsvFile csv = read_csv(o.file, layouts, "calibrate", help);
    const bool point_kind = csv.kind == CsvKind::JointsPoint || csv.kind == CsvKind::JointsTargetPoint;
    const MeasurementKind kind = point_kind ? MeasurementKind::Position : MeasurementKind::CableLength;
    const std::vector<std::size_t> targets = target_numbers(csv, o.file);
    const std::size_t n_targets = targets.empty() ? 1 : *std::max_element(targets.begin(), targets.end()) + 1;
    const std::size_t first_value = targets.empty() ? 6 : 7;  // mx or length
    std::optional<ValidationData> validation_data;
    if (!o.validate.empty()) validation_data = read_validation(o, kind, n_targets, layouts, help);
    CalibrationOptions opt;
    opt.min_poses = o.min_poses;
    Progress progress;
    progress.stage("identifying the " + robot.name() + " from " + std::to_string(csv.rows.size()) + " measurements");
    auto joints_of = [&](const CsvRow& r) {
        Joints q{};
        for (std::size_t i = 0; i < 6; ++i) q[i] = r.values[i];
        return q;
    };
    Calibration cal;
    const auto target_of = [&](std::size_t i) { return targets.empty() ? std::size_t{0} : targets[i]; };
    if (kind == MeasurementKind::Position) {
        std::vector<PointMeasurement> data;
        for (std::size_t i = 0; i < csv.rows.size(); ++i) {
            const auto& v = csv.rows[i].values;
            data.push_back({joints_of(csv.rows[i]),
                            Eigen::Vector3d(v[first_value], v[first_value + 1], v[first_value + 2]), target_of(i)});
        }
        cal = calibrate(robot, data, opt);
    } else {
        std::vector<CableMeasurement> data;
        for (std::size_t i = 0; i < csv.rows.size(); ++i)
            data.push_back({joints_of(csv.rows[i]), csv.rows[i].values[first_value], target_of(i)});
        cal = calibrate(robot, data, opt);
    }
    progress.done();
    std::optional<report::ValidationSet> validation;
    if (validation_data) validation = evaluate_validation(cal, *validation_data);
    const json file_json = calibration_json(cal);
    const std::string html = o.report.empty() ? std::string()
                                              : report::calibration_report(cal, report_info("calibrate", o.file),
                                                                           row_names(csv.rows), validation);
    if (!o.out.empty()) write_text_file(o.out, file_json.dump(2) + "\n", o.force, "-o");
    if (!o.report.empty()) std::cerr << "cellframe: " << printable(write_report(o.report, html, o.force)) << "\n";
    const std::vector<std::string> names = row_names(csv.rows);

    if (o.csv) {
        std::cout << "name,unit,nominal,value,sigma,status,reason\n";
        for (const CalibrationParameter& p : cal.parameters) {
            std::cout << csv_text(p.name) << "," << (p.angle ? "deg" : "mm") << "," << csv_number(p.nominal) << ","
                      << csv_number(p.value) << "," << csv_number(p.std_dev) << "," << to_string(p.status) << ","
                      << csv_text(p.reason) << "\n";
        }
        if (!o.out.empty()) std::cerr << "cellframe: written to " << printable(o.out) << "\n";
        return;
    }
    if (o.json) {
        json j = {{"command", "calibrate"},      {"input", o.file},          {"robot", utf8(robot.name())},
                  {"device", device_name(kind)}, {"poses", csv.rows.size()}, {"targets", n_targets}};
        j["before"] = stats_json(cal.nominal.stats);
        j["after"] = {{"mean_mm", cal.mean_mm}, {"rms_mm", cal.rms_mm}, {"max_mm", cal.max_mm}};
        j["sigma_mm"] = cal.sigma_mm;
        j["iterations"] = cal.iterations;
        j["indices"] = indices_json(cal.observability);
        j["parameters"] = file_json["parameters"];
        json res = json::array();
        for (std::size_t i = 0; i < cal.residual_mm.size(); ++i)
            res.push_back({{"name", utf8(names[i])}, {"residual_mm", cal.residual_mm[i]}});
        j["residuals"] = res;
        j["warnings"] = to_json(cal.warnings);
        j["calibration"] = file_json;
        j["output"] = o.out.empty() ? json(nullptr) : json(o.out);
        if (validation) {
            json errors = json::array();
            for (std::size_t i = 0; i < validation->names.size(); ++i) {
                errors.push_back({{"name", utf8(validation->names[i])},
                                  {"before_mm", validation->before->error_mm[i]},
                                  {"after_mm", validation->after.error_mm[i]}});
            }
            j["validation"] = {{"input", o.validate},
                               {"poses", validation->names.size()},
                               {"before", stats_json(*validation->before)},
                               {"after", stats_json(validation->after)},
                               {"errors", errors}};
        } else {
            j["validation"] = nullptr;
        }
        print_json(j);
        return;
    }
    std::cout << "Calibration of a " << printable(robot.name()) << " from " << csv.rows.size() << " "
              << (kind == MeasurementKind::Position ? "measured positions" : "cable lengths");
    if (n_targets > 1) std::cout << " of " << n_targets << " targets";
    std::cout << " (" << printable(o.file) << ")\n";
    std::cout << "  accuracy over the measurements (mm)      mean      rms      max\n";
    std::cout << "    before (nominal model, fitted frames) " << num_w(cal.nominal.stats.mean_mm, 8) << " "
              << num_w(cal.nominal.stats.rms_mm, 8) << " " << num_w(cal.nominal.stats.max_mm, 8) << "\n";
    std::cout << "    after (identified model)              " << num_w(cal.mean_mm, 8) << " " << num_w(cal.rms_mm, 8)
              << " " << num_w(cal.max_mm, 8) << "\n";
    if (validation) {
        const std::size_t m = validation->names.size();
        std::cout << "  accuracy at " << m << " validation " << (m == 1 ? "pose" : "poses") << " ("
                  << printable(o.validate) << ", not used in the fit; mm)\n";
        std::cout << "    before (nominal model, fitted frames) " << num_w(validation->before->mean_mm, 8) << " "
                  << num_w(validation->before->rms_mm, 8) << " " << num_w(validation->before->max_mm, 8) << "\n";
        std::cout << "    after (identified model)              " << num_w(validation->after.mean_mm, 8) << " "
                  << num_w(validation->after.rms_mm, 8) << " " << num_w(validation->after.max_mm, 8) << "\n";
    }
    std::cout << "  noise estimate " << format_number(cal.sigma_mm, 4) << " mm per coordinate, " << cal.iterations
              << " iterations, condition number "
              << format_number(cal.observability.o2 > 0 ? 1.0 / cal.observability.o2 : 0.0, 1) << "\n";
    std::cout << "  identified parameters         nominal    identified     1 sigma\n";
    for (const CalibrationParameter& p : cal.parameters) {
        if (p.status != ParameterStatus::Identified) continue;
        const char* unit = p.angle ? "deg" : "mm ";
        std::cout << "    " << pad(p.name, 18) << " " << num_w(p.nominal, 12, 4) << " " << num_w(p.value, 12, 4) << " "
                  << num_w(p.std_dev, 10, 4) << " " << unit << "\n";
    }
    bool header = false;
    for (const CalibrationParameter& p : cal.parameters) {
        if (p.status == ParameterStatus::Identified) continue;
        if (!header) std::cout << "  not identified (kept at nominal)\n";
        header = true;
        std::cout << "    " << pad(p.name, 18) << " " << to_string(p.status) << ": " << printable(p.reason) << "\n";
    }
    for (const Warning& w : cal.warnings) std::cout << "  warning (" << to_string(w.kind) << "): " << w.message << "\n";
    if (n_targets > 1) {
        std::cout << "  targets on the flange (mm)           x           y           z\n";
        for (std::size_t t = 0; t < cal.flange_p_targets.size(); ++t) {
            const Eigen::Vector3d& p = cal.flange_p_targets[t];
            std::cout << "    target " << pad(std::to_string(t + 1), 18) << num_w(p.x(), 12, 4) << num_w(p.y(), 12, 4)
                      << num_w(p.z(), 12, 4) << "\n";
        }
    }
    if (!o.out.empty()) std::cout << "Written to " << o.out << " (use it with --calibration).\n";
}

// ---- ls compensate -----------------------------------------------------------------------------

struct CompensateOptions {
    std::string file;
    std::string robot;
    std::string calibration;
    std::vector<std::string> uframes;
    std::vector<std::string> utools;
    OutputOptions out;
    bool brief = false;
    bool json = false;
    std::string report;  ///< --report FILE.html
};

void run_compensate(const CompensateOptions& o) {
    const std::filesystem::path out = resolve_output(o.file, o.out);
    check_report_path(o.report, o.out.force, {o.file, out});
    const Robot robot = load_robot(o.robot);
    const Calibration cal = read_calibration(o.calibration, robot, "--calibration");
    FrameTable frames;
    std::set<int> uf_given{0}, ut_given{0};
    for (const auto& s : o.uframes) {
        const auto [n, pose] = parse_numbered_pose_option(s, "--uframe", 1, 61, "the frame table");
        if (!uf_given.insert(n).second) throw UsageError(message("--uframe gives UF ", n, " twice"));
        frames.set_uframe(n, pose);
    }
    for (const auto& s : o.utools) {
        const auto [n, pose] = parse_numbered_pose_option(s, "--utool", 1, 29, "the frame table");
        if (!ut_given.insert(n).second) throw UsageError(message("--utool gives UT ", n, " twice"));
        frames.set_utool(n, pose);
    }
    Progress progress;
    progress.stage("reading " + o.file);
    fanuc::Program prog = fanuc::read_ls(o.file);
    // every frame a Cartesian group-1 point uses must be given: the compensation needs the real
    // target, a frame left out would silently count as the identity
    for (const auto& p : prog.positions) {
        for (const auto& g : p.groups) {
            if (g.group != 1 || g.representation != fanuc::Representation::Cartesian || !g.taught) continue;
            const int uf = g.uframe.value_or(0), ut = g.utool.value_or(0);
            if (uf_given.count(uf) == 0) {
                throw UsageError(message(point_name(p), " is in UF ", uf, ": give its value, --uframe ", uf,
                                         "=X,Y,Z,W,P,R (as the controller's UFRAME[", uf, "] shows it)"));
            }
            if (ut_given.count(ut) == 0) {
                throw UsageError(message(point_name(p), " uses UT ", ut, ": give its value, --utool ", ut,
                                         "=X,Y,Z,W,P,R (the identified tool, as UTOOL[", ut, "])"));
            }
        }
    }
    progress.stage("compensating " + o.file);
    const fanuc::EditReport r = fanuc::compensate(prog, cal, robot, frames);
    progress.done();
    report::ProgramEditOptions what;
    what.edit = "compensation for the identified robot (" + o.calibration + ")";
    const std::string html = o.report.empty()
                                 ? std::string()
                                 : report::program_edit_report(prog, r, report_info("ls compensate", o.file), what);
    const std::string written = finish_output(prog, out, o.out);
    if (!o.report.empty()) std::cerr << "cellframe: " << printable(write_report(o.report, html, o.out.force)) << "\n";
    const MotionsNotEdited not_edited = motions_not_edited(prog);
    if (o.json) {
        json head = {{"command", "ls compensate"},        {"input", o.file},
                     {"output", output_json(out, o.out)}, {"calibration", o.calibration},
                     {"robot", utf8(robot.name())},       {"motions_not_edited", to_json(not_edited)}};
        print_report_json(head, r, prog);
        note_motions_not_edited(not_edited, "compensated");
        return;
    }
    std::cout << "Compensate " << printable(prog.name) << " (" << printable(o.file) << ") for the calibrated "
              << printable(robot.name()) << " (" << printable(o.calibration)
              << "): each Cartesian point gets the value the controller's nominal model turns into the joints "
                 "the real robot needs\n";
    if (cal.flange_p_targets.size() > 1) {
        std::cout << "  (the calibration's " << cal.flange_p_targets.size()
                  << " targets served the identification only: each point's TCP is its tool, --utool)\n";
    }
    print_report(prog, r, o.brief);
    std::cout << written << "\n";
    note_motions_not_edited(not_edited, "compensated");
}

}  // namespace

void add_calibrate_commands(CLI::App& app, Action& action) {
    auto* cal = app.add_subcommand(
        "calibrate",
        "Robot calibration (chapter 5, DynaCal): identify the robot's joint parameters from measured positions "
        "(laser tracker) or cable lengths, print before/after accuracy and write the calibration file");
    cal->require_subcommand(0, 1);
    auto co = std::make_shared<CalibrateOptions>();
    cal->add_option("measurements", co->file,
                    "CSV of the measurements: name,j1,j2,j3,j4,j5,j6,mx,my,mz (tracker) or "
                    "name,j1,...,j6,length (cable); several targets: a column target (1, 2, ...) before mx or "
                    "length; docs/cli.md")
        ->type_name("MEASUREMENTS.csv");
    cal->add_option("--robot", co->robot, "The robot: a preset (" + robot_preset_names() + ") or a model file")
        ->type_name("NAME|FILE.json");
    cal->add_option("--device", co->device,
                    "tracker (3D positions) or cable (lengths); checks the file holds that kind (default: from "
                    "the header)")
        ->type_name("tracker|cable");
    cal->add_option("-o,--output", co->out, "Write the calibration file (JSON, atomically)")->type_name("CAL.json");
    cal->add_option("--min-poses", co->min_poses, "Refuse fewer poses than this (default 30, the chapter's minimum)")
        ->check(CLI::Range(1, 100000));
    cal->add_flag("--force", co->force, "Replace an existing output file");
    cal->add_flag("--json", co->json, "Print JSON (full double precision)");
    cal->add_flag("--csv", co->csv,
                  "Print the parameters as CSV (name,unit,nominal,value,sigma,status,reason; full precision)");
    cal->add_option("--validate", co->validate,
                    "CSV of measurements at poses NOT used in the fit, in a layout of the measurements: prints the "
                    "accuracy there before and after (the honest figure; also in --json and --report)")
        ->type_name("VALIDATION.csv");
    add_report_option(*cal, co->report);
    cal->footer(
        "Example: cellframe calibrate --robot lrmate200id tracker.csv -o cal.json\n"
        "Example: cellframe calibrate --robot lrmate200id tracker.csv --validate check.csv   (20 other poses)\n"
        "Example: cellframe calibrate --robot lrmate200id tracker3.csv -o cal.json   (header "
        "name,j1,...,j6,target,mx,my,mz)\n"
        "Example: cellframe calibrate plan --robot lrmate200id --count 40 -o poses.csv");
    cal->callback([cal, co, &action] {
        if (!cal->get_subcommands().empty()) return;
        action = [co] {
            if (co->file.empty()) {
                throw UsageError(
                    "missing MEASUREMENTS.csv: the measured positions (name,j1,j2,j3,j4,j5,j6,mx,my,mz) or cable "
                    "lengths (name,j1,...,j6,length); or 'calibrate plan' to choose the poses first");
            }
            if (co->robot.empty()) {
                throw UsageError(message("missing --robot NAME|FILE.json: the robot that was measured (",
                                         robot_preset_names(), " or a model file)"));
            }
            run_calibrate(*co);
        };
    });

    auto* plan = cal->add_subcommand(
        "plan", "Propose calibration poses (a joint list to run) that excite every identifiable parameter");
    auto po = std::make_shared<PlanOptions>();
    plan->add_option("--robot", po->robot, "The robot: a preset (" + robot_preset_names() + ") or a model file")
        ->required()
        ->type_name("NAME|FILE.json");
    plan->add_option("--count", po->count, "Number of poses (default 40)")->check(CLI::Range(1, 10000));
    plan->add_option("--candidates", po->candidates, "Random candidate joint sets to choose from (default 400)")
        ->check(CLI::Range(1, 100000));
    plan->add_option("--seed", po->seed, "Seed of the candidates (default 1: the same plan every time)");
    plan->add_option("--device", po->device, "tracker (default) or cable")->type_name("tracker|cable");
    plan->add_option("--anchor", po->anchor, "cable: the fixed point in R, roughly (mm)")->type_name("X,Y,Z");
    plan->add_option("-o,--output", po->out, "Write the poses as CSV name,j1,...,j6")->type_name("POSES.csv");
    plan->add_option("--ls", po->ls,
                     "Write the poses also as a FANUC joint program (J P[i] 10% FINE, points C1..Cn; the program "
                     "is named after the file)")
        ->type_name("PROG.ls");
    plan->add_flag("--force", po->force, "Replace an existing output file");
    plan->add_flag("--json", po->json, "Print JSON (full double precision)");
    plan->add_flag("--csv", po->csv, "Print the poses as CSV (name,j1..j6, deg; full precision), the layout of -o");
    plan->footer(
        "Example: cellframe calibrate plan --robot lrmate200id --count 40 -o poses.csv\n"
        "Example: cellframe calibrate plan --robot lrmate200id --count 40 -o poses.csv --ls CAL_POSES.ls");
    plan->callback([po, &action] { action = [po] { run_plan(*po); }; });
}

void add_ls_compensate_command(CLI::App& ls, Action& action) {
    auto* s = ls.add_subcommand("compensate",
                                "Compensate a program for a calibrated robot (chapter 5): Cartesian points become the "
                                "values that make the real robot reach them");
    auto o = std::make_shared<CompensateOptions>();
    s->add_option("file", o->file, "The .LS program")->required()->type_name("FILE.LS");
    s->add_option("--robot", o->robot, "The robot: a preset (" + robot_preset_names() + ") or a model file")
        ->required()
        ->type_name("NAME|FILE.json");
    s->add_option("--calibration", o->calibration, "The calibration file of 'cellframe calibrate -o'")
        ->required()
        ->type_name("CAL.json");
    s->add_option("--uframe", o->uframes, "A user frame the points use, as the controller shows it (repeatable)")
        ->type_name("N=X,Y,Z,W,P,R");
    s->add_option("--utool", o->utools, "A tool the points use, as identified (repeatable)")
        ->type_name("N=X,Y,Z,W,P,R");
    add_output_options(*s, o->out);
    add_report_option(*s, o->report);
    s->add_flag("--brief", o->brief, "Summary only");
    s->add_flag("--json", o->json, "Print JSON (full double precision)");
    s->footer(
        "Example: cellframe ls compensate PICK.LS --robot lrmate200id --calibration cal.json "
        "--uframe 1=600,0,-200,0,0,0 --utool 1=0,0,150,0,0,0 -o PICK_C.LS");
    s->callback([o, &action] { action = [o] { run_compensate(*o); }; });
}

}  // namespace cellframe::cli
