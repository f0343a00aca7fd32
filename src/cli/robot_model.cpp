// `--robot NAME|FILE.json` of the `cellframe` command (robot_model.hpp): the library's presets and
// model files (kinematics/robot_file.hpp), with the command's usage errors.

#include "robot_model.hpp"

#include <filesystem>
#include <string>
#include <system_error>

#include "common.hpp"

namespace cellframe::cli {

std::string robot_preset_names() {
    std::string s;
    for (const auto& p : robot_presets()) s += (s.empty() ? "" : ", ") + std::string(p.name);
    return s;
}

Robot load_robot(const std::string& value, std::string_view option) {
    for (const auto& p : robot_presets()) {
        if (value == p.name || value == p.long_name) return p.make();
    }
    std::error_code ec;
    if (!std::filesystem::exists(value, ec)) {
        throw UsageError(message(option, ": '", printable(value), "' is neither a robot preset (", robot_preset_names(),
                                 ") nor an existing model file (FILE.json): check the name or the path"));
    }
    return read_robot_file(value);
}

json robot_model_json(const RobotModel& m) { return json::parse(robot_to_json(m)); }

}  // namespace cellframe::cli
