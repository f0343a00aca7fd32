// The C++ side of tests/python/test_core_cpp_agreement.py: prints, at full precision (17
// significant digits), the results of the library for the shared cases the Python test computes
// through the bindings; the two must agree to 1e-12. One case a line: "<key> v1 v2 ...".
// Usage: python_cpp_reference <tests/data/ls directory>

#include <cellframe/core/conventions.hpp>
#include <cellframe/core/pose.hpp>
#include <cellframe/fanuc/ls.hpp>
#include <cellframe/fanuc/ls_edit.hpp>
#include <cellframe/kinematics/robots.hpp>

#include <Eigen/Geometry>
#include <cstdio>
#include <string>
#include <vector>

namespace {

void print_row(const std::string& key, const double* v, int n) {
    std::printf("%s", key.c_str());
    for (int i = 0; i < n; ++i) std::printf(" %.17g", v[i]);
    std::printf("\n");
}

void print_xyzwpr(const std::string& key, const cellframe::Xyzwpr& v) {
    const double a[6] = {v.x, v.y, v.z, v.w, v.p, v.r};
    print_row(key, a, 6);
}

void print_matrix(const std::string& key, const cellframe::Pose& T) {
    const Eigen::Matrix4d M = T.matrix();
    double a[16];
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) a[4 * r + c] = M(r, c);
    print_row(key, a, 16);
}

}  // namespace

int main(int argc, char** argv) {
    using namespace cellframe;
    if (argc != 2) {
        std::fprintf(stderr, "usage: python_cpp_reference <tests/data/ls>\n");
        return 1;
    }
    // the xyzwpr cases of test_core_cpp_agreement.py (keep both lists the same)
    const std::vector<Xyzwpr> cases = {
        {550, 0, 300, 180, 0, 90},       {0, 0, 0, 0, 0, 0},
        {12.5, -7.25, 1000, 10, 20, 30}, {-300, 250, 80, 0, 90, 0},
        {100, 200, 300, 45, -90, 30},    {1, 2, 3, 180, 0, 180},
        {1, 2, 3, -180, 0, -180},        {-1e5, 2e5, 3e3, 179.999, 89.999, -0.001},
        {800, -250, -120, 0, 0, 30},     {0, 0, 185, 0, 0, 0},
    };
    for (std::size_t i = 0; i < cases.size(); ++i) {
        const Pose T = Pose::from_xyzwpr(cases[i]);
        const std::string k = std::to_string(i);
        print_matrix("matrix " + k, T);
        print_xyzwpr("xyzwpr " + k, T.xyzwpr());
        const Eigen::Quaterniond q = T.quaternion();
        const double qa[4] = {q.w(), q.x(), q.y(), q.z()};
        print_row("quaternion " + k, qa, 4);
        const KukaXyzabc kk = to_kuka(T);
        const double ka[6] = {kk.x, kk.y, kk.z, kk.a, kk.b, kk.c};
        print_row("kuka " + k, ka, 6);
        const UrPose u = to_ur(T);
        const double ua[6] = {u.x_m, u.y_m, u.z_m, u.rx_rad, u.ry_rad, u.rz_rad};
        print_row("ur " + k, ua, 6);
        const Eigen::Vector3d p = T * Eigen::Vector3d(10.0, -20.0, 30.5);
        print_row("point " + k, p.data(), 3);
        print_matrix("inverse " + k, T.inverse());
    }
    // forward and inverse kinematics of the presets
    const std::vector<Joints> joints = {{0, 0, 0, 0, 0, 0}, {10, 20, -30, 40, -50, 60}, {-45, 35, 15, -120, 30, 170}};
    const std::vector<std::pair<std::string, Robot>> presets = {{"lrmate200id", robots::fanuc_lrmate_200id()},
                                                                {"m10ia", robots::fanuc_m10ia()},
                                                                {"r2000ic165f", robots::fanuc_r2000ic_165f()}};
    for (const auto& [name, robot] : presets) {
        for (std::size_t j = 0; j < joints.size(); ++j) {
            const Pose T = robot.forward(joints[j]);
            print_matrix("fk " + name + " " + std::to_string(j), T);
            const IkSolutions sols = robot.inverse(T);
            for (std::size_t s = 0; s < sols.size(); ++s) {
                print_row("ik " + name + " " + std::to_string(j) + " " + std::to_string(s) + " " +
                              sols[s].config.to_string().substr(0, 5),
                          sols[s].joints_deg.data(), 6);
            }
        }
    }
    // a program shifted by a fixture offset (the Python test shifts the same file the same way)
    fanuc::Program prog = fanuc::read_ls(std::string(argv[1]) + "/basic_cartesian.ls");
    fanuc::shift(prog, Pose::from_xyzwpr({1.5, -0.8, 0.3, 0.2, -0.1, 0.7}));
    for (const auto& pos : prog.positions) {
        for (const auto& g : pos.groups) {
            if (g.taught && g.representation == fanuc::Representation::Cartesian)
                print_xyzwpr("shift P" + std::to_string(pos.number), g.xyzwpr);
        }
    }
    return 0;
}
