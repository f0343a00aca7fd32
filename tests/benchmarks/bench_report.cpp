// Reports of a 100,000-point program (issue 16: under 2 s to write; docs/performance.md, "Reports").
// Run: cmake --build build --target bench_report && build/tests/benchmarks/bench_report
// Baseline: the shift itself and the program's text (what `ls shift` costs without --report).

#include <benchmark/benchmark.h>

#include <cellframe/fanuc/ls.hpp>
#include <cellframe/fanuc/ls_edit.hpp>
#include <cellframe/report/reports.hpp>

#include <cstdint>
#include <filesystem>
#include <random>
#include <string>

namespace {

using namespace cellframe;
using namespace cellframe::fanuc;

constexpr int point_count = 100000;

/// A program with `n` Cartesian points (GP1, UF 1, UT 1), one motion line per point.
const Program& synthetic_program() {
    static const Program prog = [] {
        Program p = parse_ls("/PROG  BENCH\n/ATTR\nDEFAULT_GROUP\t= 1,*,*,*,*;\n/MN\n/POS\n/END\n", "bench");
        std::string text;
        std::mt19937_64 rng(20261216);
        std::uniform_real_distribution<double> mm(-2000.0, 2000.0);
        std::uniform_real_distribution<double> deg(-180.0, 180.0);
        for (int i = 1; i <= point_count; ++i) {
            MnLine line;
            const std::string num = std::to_string(i);
            line.text = num + ":L P[" + num + "] 500mm/sec CNT50    ;";
            line.eol = "\n";
            p.mn_lines.push_back(line);
            Position pos;
            pos.number = i;
            PositionGroup g;
            g.group = 1;
            g.uframe = 1;
            g.utool = 1;
            g.config = Config::parse("N U T, 0, 0, 0");
            g.xyzwpr = {mm(rng), mm(rng), mm(rng), deg(rng), deg(rng) / 2.0, deg(rng)};
            pos.groups.push_back(g);
            p.positions.push_back(std::move(pos));
        }
        return parse_ls(to_ls_text(p), "BENCH.LS");  // as read from a file: /MN instructions parsed
    }();
    return prog;
}

const Pose offset = Pose::from_xyzwpr({1.2, -0.8, 0.0, 0.0, 0.0, 0.3});

/// Baseline: copy the program, shift every point, make the text of the edited program.
void BM_ShiftAndText(benchmark::State& state) {
    for (auto _ : state) {
        Program prog = synthetic_program();
        EditReport r = shift(prog, offset);
        std::string text = to_ls_text(prog);
        benchmark::DoNotOptimize(text.data());
    }
    state.counters["points"] = point_count;
}
BENCHMARK(BM_ShiftAndText)->Unit(benchmark::kMillisecond);

/// The report alone of the shift of every point (the page's text).
void BM_ProgramEditReport(benchmark::State& state) {
    Program prog = synthetic_program();
    const EditReport r = shift(prog, offset);
    report::ProgramEditOptions opt;
    opt.offset = offset;
    std::size_t bytes = 0;
    for (auto _ : state) {
        std::string html = report::program_edit_report(prog, r, {}, opt);
        bytes = html.size();
        benchmark::DoNotOptimize(html.data());
    }
    state.counters["points"] = point_count;
    state.counters["MB"] = static_cast<double>(bytes) / 1e6;
}
BENCHMARK(BM_ProgramEditReport)->Unit(benchmark::kMillisecond);

/// What `ls shift --report` adds to the baseline, end to end: the shift, the program's text, the
/// report and writing it atomically (fanuc::write_text, fsync included).
void BM_ShiftTextAndWrittenReport(benchmark::State& state) {
    const std::filesystem::path out = std::filesystem::temp_directory_path() / "cellframe_bench_report.html";
    report::ProgramEditOptions opt;
    opt.offset = offset;
    for (auto _ : state) {
        Program prog = synthetic_program();
        EditReport r = shift(prog, offset);
        std::string text = to_ls_text(prog);
        benchmark::DoNotOptimize(text.data());
        write_text(report::program_edit_report(prog, r, {}, opt), out);
    }
    std::filesystem::remove(out);
    state.counters["points"] = point_count;
}
BENCHMARK(BM_ShiftTextAndWrittenReport)->Unit(benchmark::kMillisecond);

}  // namespace
