// `cellframe convert`: a pose between FANUC xyzwpr, a 4x4 matrix and other vendors' conventions
// (core/conventions.hpp, docs/conventions.md).

#include <cellframe/core/conventions.hpp>
#include <cellframe/core/pose.hpp>

#include <cctype>
#include <cstddef>
#include <functional>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "common.hpp"
#include "json.hpp"

namespace cellframe::cli {

namespace {

/// One way of writing a pose: its fields (names, units, decimals to print) and conversions.
struct Convention {
    std::string name;
    std::string description;
    std::vector<std::string> fields;
    std::vector<int> decimals;
    std::function<Pose(const std::vector<double>&)> from;
    std::function<std::vector<double>(const Pose&)> to;
};

const std::vector<Convention>& conventions() {
    static const std::vector<Convention> all = [] {
        std::vector<Convention> c;
        const std::vector<int> d6{3, 3, 3, 3, 3, 3};
        c.push_back({"fanuc",
                     "FANUC X Y Z (mm) W P R (deg), R = Rz(R)Ry(P)Rx(W)",
                     {"X", "Y", "Z", "W", "P", "R"},
                     d6,
                     [](const std::vector<double>& v) {
                         return Pose::from_xyzwpr({v[0], v[1], v[2], v[3], v[4], v[5]});
                     },
                     [](const Pose& T) {
                         const Xyzwpr x = T.xyzwpr();
                         return std::vector<double>{x.x, x.y, x.z, x.w, x.p, x.r};
                     }});
        c.push_back({"kuka",
                     "KUKA X Y Z (mm) A B C (deg), R = Rz(A)Ry(B)Rx(C)",
                     {"X", "Y", "Z", "A", "B", "C"},
                     d6,
                     [](const std::vector<double>& v) {
                         return from_kuka({v[0], v[1], v[2], v[3], v[4], v[5]});
                     },
                     [](const Pose& T) {
                         const auto k = to_kuka(T);
                         return std::vector<double>{k.x, k.y, k.z, k.a, k.b, k.c};
                     }});
        c.push_back({"abb",
                     "ABB pos X Y Z (mm) + orient quaternion q1 q2 q3 q4 (w x y z)",
                     {"X", "Y", "Z", "q1", "q2", "q3", "q4"},
                     {3, 3, 3, 6, 6, 6, 6},
                     [](const std::vector<double>& v) {
                         return from_abb({v[0], v[1], v[2], v[3], v[4], v[5], v[6]});
                     },
                     [](const Pose& T) {
                         const auto a = to_abb(T);
                         return std::vector<double>{a.x, a.y, a.z, a.q1, a.q2, a.q3, a.q4};
                     }});
        c.push_back({"yaskawa",
                     "Yaskawa X Y Z (mm) Rx Ry Rz (deg), R = Rz(Rz)Ry(Ry)Rx(Rx)",
                     {"X", "Y", "Z", "Rx", "Ry", "Rz"},
                     d6,
                     [](const std::vector<double>& v) {
                         return from_yaskawa({v[0], v[1], v[2], v[3], v[4], v[5]});
                     },
                     [](const Pose& T) {
                         const auto y = to_yaskawa(T);
                         return std::vector<double>{y.x, y.y, y.z, y.rx, y.ry, y.rz};
                     }});
        c.push_back({"staubli",
                     "Staubli x y z (mm) rx ry rz (deg), R = Rx(rx)Ry(ry)Rz(rz)",
                     {"x", "y", "z", "rx", "ry", "rz"},
                     d6,
                     [](const std::vector<double>& v) {
                         return from_staubli({v[0], v[1], v[2], v[3], v[4], v[5]});
                     },
                     [](const Pose& T) {
                         const auto s = to_staubli(T);
                         return std::vector<double>{s.x, s.y, s.z, s.rx, s.ry, s.rz};
                     }});
        c.push_back({"ur",
                     "Universal Robots p[x y z (m), rx ry rz (rotation vector, rad)]",
                     {"x", "y", "z", "rx", "ry", "rz"},
                     {6, 6, 6, 6, 6, 6},
                     [](const std::vector<double>& v) {
                         return from_ur({v[0], v[1], v[2], v[3], v[4], v[5]});
                     },
                     [](const Pose& T) {
                         const auto u = to_ur(T);
                         return std::vector<double>{u.x_m, u.y_m, u.z_m, u.rx_rad, u.ry_rad, u.rz_rad};
                     }});
        c.push_back({"kawasaki",
                     "Kawasaki X Y Z (mm) O A T (deg), R = Rz(O)Ry(A)Rz(T)",
                     {"X", "Y", "Z", "O", "A", "T"},
                     d6,
                     [](const std::vector<double>& v) {
                         return from_kawasaki({v[0], v[1], v[2], v[3], v[4], v[5]});
                     },
                     [](const Pose& T) {
                         const auto k = to_kawasaki(T);
                         return std::vector<double>{k.x, k.y, k.z, k.o, k.a, k.t};
                     }});
        c.push_back({"mitsubishi",
                     "Mitsubishi X Y Z (mm) A B C (deg), R = Rz(C)Ry(B)Rx(A)",
                     {"X", "Y", "Z", "A", "B", "C"},
                     d6,
                     [](const std::vector<double>& v) {
                         return from_mitsubishi({v[0], v[1], v[2], v[3], v[4], v[5]});
                     },
                     [](const Pose& T) {
                         const auto m = to_mitsubishi(T);
                         return std::vector<double>{m.x, m.y, m.z, m.a, m.b, m.c};
                     }});
        c.push_back({"doosan",
                     "Doosan X Y Z (mm) A B C (deg), R = Rz(A)Ry(B)Rz(C)",
                     {"X", "Y", "Z", "A", "B", "C"},
                     d6,
                     [](const std::vector<double>& v) {
                         return from_doosan({v[0], v[1], v[2], v[3], v[4], v[5]});
                     },
                     [](const Pose& T) {
                         const auto d = to_doosan(T);
                         return std::vector<double>{d.x, d.y, d.z, d.a, d.b, d.c};
                     }});
        std::vector<std::string> mf;
        for (int r = 1; r <= 4; ++r) {
            for (int k = 1; k <= 4; ++k) mf.push_back("m" + std::to_string(r) + std::to_string(k));
        }
        c.push_back({"matrix",
                     "4x4 homogeneous matrix, 16 numbers row by row (rotation, translation in mm; last row 0 0 0 1)",
                     mf, std::vector<int>(16, 6),
                     [](const std::vector<double>& v) {
                         Eigen::Matrix4d M;
                         for (int r = 0; r < 4; ++r) {
                             for (int k = 0; k < 4; ++k) M(r, k) = v[static_cast<std::size_t>(4 * r + k)];
                         }
                         return Pose::from_matrix(M);
                     },
                     [](const Pose& T) {
                         const Eigen::Matrix4d M = T.matrix();
                         std::vector<double> out;
                         for (int r = 0; r < 4; ++r) {
                             for (int k = 0; k < 4; ++k) out.push_back(M(r, k));
                         }
                         return out;
                     }});
        return c;
    }();
    return all;
}

std::string names_list() {
    std::string s;
    for (const auto& c : conventions()) s += (s.empty() ? "" : "|") + c.name;
    return s;
}

const Convention& find_convention(std::string name, const char* option) {
    for (auto& ch : name) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
    if (name == "xyzwpr") name = "fanuc";
    if (name == "staeubli") name = "staubli";
    for (const auto& c : conventions()) {
        if (c.name == name) return c;
    }
    throw UsageError(
        message(option, " ", name, " is not a known convention: use one of ", names_list(), " (or xyzwpr)"));
}

struct ConvertOptions {
    std::string from, to = "all";
    bool json = false, invert = false, project = false;
    int decimals = -1;
    CLI::App* sub = nullptr;
};

void run_convert(const ConvertOptions& o) {
    const Convention& from = find_convention(o.from, "--from");
    std::vector<const Convention*> targets;
    if (o.to == "all") {
        for (const auto& c : conventions()) targets.push_back(&c);
    } else {
        std::string rest = o.to;
        std::size_t pos = 0;
        while (pos <= rest.size()) {
            const std::size_t comma = rest.find(',', pos);
            const std::string name = rest.substr(pos, comma == std::string::npos ? std::string::npos : comma - pos);
            targets.push_back(&find_convention(name, "--to"));
            if (comma == std::string::npos) break;
            pos = comma + 1;
        }
    }
    std::vector<double> values;
    for (const auto& arg : o.sub->remaining()) {
        if (arg.size() > 1 && arg[0] == '-' && (std::isalpha(static_cast<unsigned char>(arg[1])) || arg[1] == '-')) {
            throw UsageError(message("unknown option ", arg, " for convert"));
        }
        const auto v = parse_number_list(arg, "the values");
        values.insert(values.end(), v.begin(), v.end());
    }
    if (values.size() != from.fields.size()) {
        std::string f;
        for (const auto& n : from.fields) f += (f.empty() ? "" : ",") + n;
        throw UsageError(message("--from ", from.name, " expects ", from.fields.size(), " numbers (", f, "; ",
                                 from.description, "), got ", values.size()));
    }
    if (o.project && from.name != "matrix") throw UsageError("--project applies to --from matrix only");
    if (o.decimals > 12) throw UsageError("--decimals is at most 12");

    Pose T;
    if (o.project) {
        Eigen::Matrix4d M;
        for (int r = 0; r < 4; ++r) {
            for (int k = 0; k < 4; ++k) M(r, k) = values[static_cast<std::size_t>(4 * r + k)];
        }
        T = Pose::project_from_matrix(M);
    } else {
        T = from.from(values);
    }
    if (o.invert) T = T.inverse();

    if (o.json) {
        json j;
        j["command"] = "convert";
        j["from"] = from.name;
        j["input"] = values;
        j["inverted"] = o.invert;
        j["pose"] = to_json(T);
        json out = json::object();
        for (const Convention* c : targets) {
            const auto v = c->to(T);
            if (c->name == "matrix") {
                json m = json::array();
                for (int r = 0; r < 4; ++r) {
                    json row = json::array();
                    for (int k = 0; k < 4; ++k) row.push_back(v[static_cast<std::size_t>(4 * r + k)]);
                    m.push_back(row);
                }
                out[c->name] = m;
            } else {
                json x = json::object();
                for (std::size_t i = 0; i < v.size(); ++i) x[c->fields[i]] = v[i];
                out[c->name] = x;
            }
        }
        j["to"] = out;
        print_json(j);
        return;
    }
    std::cout << "Input (" << from.description << ")" << (o.invert ? ", inverted" : "") << "\n";
    for (const Convention* c : targets) {
        const auto v = c->to(T);
        if (c->name == "matrix") {
            std::cout << "  " << pad("matrix", 11);
            for (int r = 0; r < 4; ++r) {
                if (r > 0) std::cout << "  " << pad("", 11);
                for (int k = 0; k < 4; ++k) {
                    const int d = o.decimals >= 0 ? o.decimals : 6;
                    std::cout << " " << num_w(v[static_cast<std::size_t>(4 * r + k)], d + 7, d);
                }
                std::cout << "\n";
            }
            continue;
        }
        std::cout << "  " << pad(c->name, 11);
        for (std::size_t i = 0; i < v.size(); ++i) {
            const int d = o.decimals >= 0 ? o.decimals : c->decimals[i];
            std::cout << " " << c->fields[i] << " " << num_w(v[i], d + 6, d);
        }
        std::cout << "\n";
    }
}

}  // namespace

void add_convert_command(CLI::App& app, Action& action) {
    auto o = std::make_shared<ConvertOptions>();
    std::string conv_help;
    for (const auto& c : conventions()) conv_help += "\n  " + pad(c.name, 11) + c.description;
    CLI::App* s = app.add_subcommand("convert",
                                     "Convert a pose between FANUC xyzwpr, a 4x4 matrix and other vendors' "
                                     "conventions (values after the options, blanks or commas between them)");
    o->sub = s;
    s->add_option("--from", o->from, "Convention of the input values: " + names_list() + " (xyzwpr = fanuc)")
        ->required()
        ->type_name("NAME");
    s->add_option("--to", o->to, "Convention(s) to print, comma-separated, or all (default)")->type_name("NAME[,NAME]");
    s->add_flag("--invert", o->invert, "Print the inverse pose (b_T_a for an input a_T_b)");
    s->add_flag("--project", o->project,
                "With --from matrix: take the nearest rotation (SVD) of a noisy matrix instead of refusing it");
    s->add_option("--decimals", o->decimals,
                  "Decimals to print (default: 3 for mm and deg, 6 for m, rad, quaternions, matrices)")
        ->type_name("N")
        ->check(CLI::Range(0, 12));
    s->add_flag("--json", o->json, "Print JSON (full double precision)");
    s->allow_extras();
    s->footer(
        "VALUES: the numbers of the input pose, separated by blanks or commas (write -0.5, not -.5).\n"
        "Conventions:" +
        conv_help + "\nExample: cellframe convert --from fanuc --to kuka,abb 550,0,300,180,0,90");
    s->callback([&action, o] { action = [o] { run_convert(*o); }; });
}

}  // namespace cellframe::cli
