// Robot models as files (kinematics/robot_file.hpp; docs/kinematics.md, "Robot model file"): a
// preset written as a model file, edited for a cell (a narrower J1 range, a different name) and
// read back; a model of a non-FANUC arm from its own file; and a bad field, refused by name.

#include <cellframe/core/error.hpp>
#include <cellframe/core/format.hpp>
#include <cellframe/kinematics/robot_file.hpp>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>

namespace cf = cellframe;

int main() {
    const auto dir = std::filesystem::temp_directory_path() / "cellframe_example_robot_model_file";
    std::filesystem::create_directories(dir);

    // 1. A preset as a model file: the starting point of a cell's own model.
    const cf::Robot preset = cf::robot_preset("lrmate200id");
    const std::string text = cf::robot_to_json(preset.model());
    std::cout << "The model file of the preset lrmate200id:\n" << text << "\n";

    // 2. A cell's model: the preset with J1 limited to ±90 deg and its own name. A file may start
    //    from a preset and give only what differs.
    {
        std::ofstream f(dir / "cell3.json");
        f << R"({"preset": "lrmate200id", "name": "Cell 3 LR Mate",
  "limits": {"min_deg": [-90, -100, -140.43, -190, -125, -360], "max_deg": [90, 145, 280, 190, 125, 360]}})";
    }
    const cf::Robot cell = cf::load_robot((dir / "cell3.json").string());
    const cf::Joints q{100, 20, -30, 40, -50, 60};
    std::cout << cell.name() << ": J1 limits " << cf::format_number(cell.model().limits.min_deg[0], 1) << " to "
              << cf::format_number(cell.model().limits.max_deg[0], 1) << " deg; J1 = 100 deg is "
              << (cell.within_limits(q) ? "within" : "beyond")
              << " them (the preset: " << (preset.within_limits(q) ? "within" : "beyond") << ")\n";
    std::cout << "  same kinematics as the preset: flange at " << cell.forward(q) << " and " << preset.forward(q)
              << "\n\n";

    // 3. A non-FANUC arm from its geometry: an ABB IRB 2400/10 (J2 and J3 independent, the base frame
    //    at the foot, no 180 deg offset on J6).
    {
        std::ofstream f(dir / "irb2400.json");
        f << R"({"name": "ABB IRB 2400/10",
  "geometry": {"a1": 100, "a2": -135, "b": 0, "c1": 615, "c2": 705, "c3": 755, "c4": 85},
  "mapping": {"offset_deg": [0, 0, 90, 0, 0, 0], "sign": [1, 1, 1, 1, 1, 1], "j2_j3_coupled": false},
  "limits": {"min_deg": [-180, -100, -60, -200, -120, -400], "max_deg": [180, 110, 65, 200, 120, 400]},
  "base_T_foot": [0, 0, 0, 0, 0, 0]})";
    }
    const cf::Robot abb = cf::read_robot_file(dir / "irb2400.json");
    std::cout << abb.name() << " at zero joints: flange at " << abb.forward({0, 0, 0, 0, 0, 0})
              << " (ABB's home position: X 940, Z 1455)\n\n";

    // 4. A bad field is refused with its name, its place in the file, the value and what is expected.
    try {
        (void)cf::robot_from_json(R"({"preset": "m10ia", "mapping": {"sign": [1, 1, 0, 1, 1, 1]}})", "typo.json");
        std::cout << "accepted a sign of 0?\n";
        return 1;
    } catch (const cf::Error& e) {
        std::cout << "Refused: " << e.what() << "\n";
    }
    std::filesystem::remove_all(dir);
    return 0;
}
