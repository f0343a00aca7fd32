// Reports a person looks at (docs/reports.md): one self-contained HTML page per kind of result,
// made through the library (cellframe::report), written atomically with fanuc::write_text.
//
//   report_gallery [DIR]     writes DIR/program_edit.html, tool_teach.html, frame_teach.html,
//                            calibration.html, vision_offset.html, cell_alignment.html
//                            (DIR defaults to ./report_pages)
//
// Every input is simulated here: a program of 60 points shifted by a fixture offset, six touches
// of a reference point with one bad touch, a user frame from three points, a calibration of an
// LR Mate 200iD with a laser tracker, a fixed-camera vision offset, and two cells aligned on four
// fixture points. The build's browser test renders these pages in Chromium (tests/browser/).

#include <cellframe/cellframe.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

using namespace cellframe;

namespace {

double uniform(std::mt19937_64& rng, double a) { return std::uniform_real_distribution<double>(-a, a)(rng); }

void write(const std::filesystem::path& dir, const std::string& name, const std::string& html) {
    fanuc::write_text(html, dir / name);
    std::printf("  %s (%zu bytes)\n", (dir / name).string().c_str(), html.size());
}

/// A pick-and-place program: 60 Cartesian points of UF 1 on a pallet, a joint home point, an
/// untaught point and an approach point of UF 2.
std::string pallet_program() {
    std::string mn = "/MN\n   1:  UFRAME_NUM=1 ;\n   2:  UTOOL_NUM=1 ;\n   3:J P[61:HOME] 100% FINE    ;\n";
    std::string pos = "/POS\n";
    int line = 4;
    const auto cart = [](int p, int uf, double x, double y, double z) {
        return "P[" + std::to_string(p) + "]{\n   GP1:\n\tUF : " + std::to_string(uf) +
               ", UT : 1,\t\tCONFIG : 'N U T, 0, 0, 0',\n\tX = " + fanuc::format_ls_field(x) +
               "  mm,\tY = " + fanuc::format_ls_field(y) + "  mm,\tZ = " + fanuc::format_ls_field(z) +
               "  mm,\n\tW = " + fanuc::format_ls_field(180) + " deg,\tP = " + fanuc::format_ls_field(0) +
               " deg,\tR = " + fanuc::format_ls_field(0) + " deg\n};\n";
    };
    int p = 1;
    for (int row = 0; row < 5; ++row) {
        for (int col = 0; col < 6; ++col) {
            const double x = 100.0 + 80.0 * col, y = 50.0 + 70.0 * row;
            pos += cart(p, 1, x, y, 150.0);     // approach
            pos += cart(p + 1, 1, x, y, 20.0);  // place
            mn += std::to_string(line++) + ":L P[" + std::to_string(p) + "] 1000mm/sec CNT50    ;\n";
            mn += std::to_string(line++) + ":L P[" + std::to_string(p + 1) + "] 200mm/sec FINE    ;\n";
            mn += std::to_string(line++) + ":L P[" + std::to_string(p) + "] 1000mm/sec CNT50    ;\n";
            p += 2;
        }
    }
    pos +=
        "P[61:\"HOME\"]{\n   GP1:\n\tUF : 1, UT : 1,\n\tJ1=     0.000 deg,\tJ2=     0.000 deg,\tJ3=     0.000 "
        "deg,\n\tJ4=     0.000 deg,\tJ5=   -90.000 deg,\tJ6=     0.000 deg\n};\n";
    pos +=
        "P[62]{\n   GP1:\n\tUF : F, UT : F,\t\tCONFIG : 'N U T, 0, 0, 0',\n\tX = ********  mm,\tY = ********  "
        "mm,\tZ = ********  mm,\n\tW = ******** deg,\tP = ******** deg,\tR = ******** deg\n};\n";
    pos += cart(63, 2, 0, 0, 300);
    mn += std::to_string(line++) + ":J P[61:HOME] 100% FINE    ;\n";
    mn += std::to_string(line++) + ":  UFRAME_NUM=2 ;\n";
    mn += std::to_string(line++) + ":J P[63] 100% FINE    ;\n";
    mn += std::to_string(line++) + ":J P[62] 100% FINE    ;\n";
    return "/PROG  PALLET\n/ATTR\nCOMMENT\t\t= \"pallet <A&B>\";\nDEFAULT_GROUP\t= 1,*,*,*,*;\n" + mn + pos + "/END\n";
}

std::vector<Joints> random_joints(std::mt19937_64& rng, std::size_t n) {
    std::vector<Joints> out;
    for (std::size_t i = 0; i < n; ++i) {
        const double j5 = std::uniform_real_distribution<double>(10.0, 110.0)(rng) * (uniform(rng, 1.0) < 0 ? -1 : 1);
        out.push_back({uniform(rng, 150.0), 20.0 + uniform(rng, 60.0), uniform(rng, 60.0), uniform(rng, 180.0), j5,
                       uniform(rng, 180.0)});
    }
    return out;
}

}  // namespace

int main(int argc, char** argv) {
    const std::filesystem::path dir = argc > 1 ? argv[1] : "report_pages";
    std::filesystem::create_directories(dir);
    std::mt19937_64 rng(16);
    std::printf("Reports written:\n");

    // 1. a program shifted because its fixture moved (frame offset in UF 1, Eq. 15)
    {
        fanuc::Program prog = fanuc::parse_ls(pallet_program(), "PALLET.LS");
        const Pose offset = Pose::from_xyzwpr({35.0, -20.0, 0.0, 0.0, 0.0, 6.0});
        fanuc::PointSelection sel;
        sel.uframe = 1;
        const fanuc::EditReport rep = fanuc::shift(prog, offset, sel);
        report::ProgramEditOptions opt;
        opt.edit = "frame offset P' = O * P in UF 1 (the pallet moved)";
        opt.offset = offset;
        write(dir, "program_edit.html",
              report::program_edit_report(prog, rep, {"", {{"program", "PALLET.LS"}, {"selection", "UF 1"}}}, opt));
    }

    // 2. a TCP from six touches, one of them 1.2 mm off
    {
        const Pose tool = Pose::from_xyzwpr({12.0, -4.0, 185.0, 0.0, 0.0, 0.0});
        const Eigen::Vector3d ref(900.0, 150.0, 250.0);
        const double approach[6][3] = {{180, 0, 0},     {150, 20, 0},    {180, 40, 90},
                                       {-140, -10, 45}, {170, -30, -60}, {160, 25, 150}};
        std::vector<Pose> touches;
        for (const auto& a : approach) {
            const Pose orient = Pose::from_xyzwpr({0, 0, 0, a[0], a[1], a[2]});
            const Pose base_T_tool = Pose::from_rotation_translation(orient.rotation(), ref);
            Pose flange = base_T_tool * tool.inverse();
            flange = Pose::from_rotation_translation(
                flange.rotation(), flange.translation() + Eigen::Vector3d(uniform(rng, 0.05), uniform(rng, 0.05), 0));
            touches.push_back(flange);
        }
        touches[4] = Pose::from_rotation_translation(touches[4].rotation(),
                                                     touches[4].translation() + Eigen::Vector3d(1.2, 0.0, 0.0));
        const TeachTolerances tol;
        const ToolFit fit = teach_tool_points(touches, tol);
        write(dir, "tool_teach.html", report::tool_teach_report(touches, fit, tol, {"", {{"method", "points"}}}));
    }

    // 3. a user frame from three points
    {
        const std::vector<Eigen::Vector3d> pts = {{1200, -300, 400}, {1500, -280, 401}, {1190, 0, 399}};
        const UserFrameFit fit = teach_user_frame_three_point(pts[0], pts[1], pts[2]);
        write(dir, "frame_teach.html", report::frame_teach_report(pts, fit, {"", {{"method", "three"}}}));
    }

    // 4. a calibration with a laser tracker, validated on poses apart
    {
        const Robot robot = robots::fanuc_lrmate_200id();
        DhChain truth = dh_chain_of(robot, DhConvention::Modified);
        for (std::size_t i = 0; i < truth.joints.size(); ++i) {
            DhJoint& j = truth.joints[i];
            j.a_mm += uniform(rng, 1.0);
            j.d_mm += uniform(rng, 1.0);
            j.alpha_deg += uniform(rng, 0.1);
            j.theta_offset_deg += uniform(rng, 0.1);
            if (i == 2) j.beta_deg += uniform(rng, 0.1);
        }
        const Pose device_T_base = Pose::from_xyzwpr({2400.0, -350.0, 150.0, 2.0, -1.5, 160.0});
        const Eigen::Vector3d flange_p_target(18.0, -12.0, 95.0);
        std::normal_distribution<double> noise(0.0, 0.02);
        const auto measure = [&](const Joints& q) {
            return PointMeasurement{q, device_T_base * (forward(truth, q) * flange_p_target) +
                                           Eigen::Vector3d(noise(rng), noise(rng), noise(rng))};
        };
        const std::vector<Joints> candidates = random_joints(rng, 300);
        const PosePlan plan = plan_calibration_poses(robot, candidates, 40);
        std::vector<PointMeasurement> data;
        for (std::size_t i : plan.selected) data.push_back(measure(candidates[i]));
        const Calibration cal = calibrate(robot, data);
        std::vector<PointMeasurement> validation;
        for (const Joints& q : random_joints(rng, 12)) validation.push_back(measure(q));
        report::ValidationSet v;
        v.before = evaluate(cal, validation, ModelChoice::Nominal);
        v.after = evaluate(cal, validation);
        write(dir, "calibration.html", report::calibration_report(cal, {"", {{"device", "laser tracker"}}}, {}, v));
    }

    // 5. a fixed-camera vision offset (Eq. 16): the part moved 12 mm and turned 8 deg
    {
        const Pose ref = vision_pose({250.0, 120.0, 0.0}, 0.0, 0.0, 0.0);
        const Pose found = vision_pose({262.0, 112.0, 8.0}, 0.0, 0.0, 0.0);
        const Pose O = fixed_camera_offset(ref, found);
        const report::NamedFrame frames[] = {
            {"UF_cal", Pose::identity()}, {"reference part", ref}, {"found part", found}};
        write(dir, "vision_offset.html",
              report::offset_report(O, "in UF_cal (= the vision frame): P' = O * P, Offset,PR[x]", frames, {}, {},
                                    {"Vision offset, fixed camera", {{"mode", "fixed"}}}));
    }

    // 6. two cells aligned on four fixture points measured in both (Eq. 22)
    {
        const std::vector<Eigen::Vector3d> fixture = {{0, 0, 0}, {600, 0, 0}, {0, 400, 0}, {600, 400, 150}};
        const Pose baseA_T_fix = Pose::from_xyzwpr({1400, -250, 300, 0, 0, 12});
        const Pose baseB_T_fix = Pose::from_xyzwpr({1350, -180, 305, 0.2, -0.1, 10});
        std::vector<Eigen::Vector3d> in_a, in_b;
        for (const auto& f : fixture) {
            in_a.push_back(baseA_T_fix * f +
                           Eigen::Vector3d(uniform(rng, 0.05), uniform(rng, 0.05), uniform(rng, 0.05)));
            in_b.push_back(baseB_T_fix * f +
                           Eigen::Vector3d(uniform(rng, 0.05), uniform(rng, 0.05), uniform(rng, 0.05)));
        }
        in_b[3].z() += 0.7;  // one point measured on the wrong feature
        const CellAlignment al = align_cells(fixture, in_a, in_b);
        const std::vector<std::string> names = {"F1", "F2", "F3", "F4"};
        const report::ResidualSet sets[] = {report::residual_set("fixture in cell A", al.fixture_in_a, names),
                                            report::residual_set("fixture in cell B", al.fixture_in_b, names)};
        std::vector<Warning> warnings = al.fixture_in_a.warnings;
        warnings.insert(warnings.end(), al.fixture_in_b.warnings.begin(), al.fixture_in_b.warnings.end());
        write(dir, "cell_alignment.html", report::alignment_report(al.baseB_T_baseA, sets, warnings, {}));
    }
    return 0;
}
