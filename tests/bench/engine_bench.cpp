// SPDX-License-Identifier: MIT
// Benchmarks of the compiled engine, side by side with fuzzylite 6.0 on the same engines and
// inputs when libfuzzylite-dev is available. Run:
//   build/tests/bench/engine_bench --benchmark_counters_tabular=true
#include <fuzzy/compile/compiled_engine.hpp>
#include <fuzzy/eval/evaluate.hpp>
#include <fuzzy/eval/inspect.hpp>
#include <fuzzy/io/fll.hpp>
#include <fuzzy/load.hpp>
#include <fuzzy/semantic/check.hpp>
#include <fuzzy/syntax/parse.hpp>

#ifdef FUZZY_BENCH_BATCH
#include <fuzzy/eval/batch.hpp>
#endif
#ifdef FUZZY_BENCH_WITH_FUZZYLITE
#include <fl/Headers.h>
#endif

#include <benchmark/benchmark.h>

#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <random>
#include <sstream>

namespace fs = std::filesystem;
using namespace fuzzy;

namespace {

struct Case {
    std::string name;
    std::string path;
    model::Dialect dialect;
};

std::vector<Case> cases() {
    std::vector<Case> list = {
        {"pitch_table1", std::string(FUZZY_SOURCE_DIR) + "/rules/auv/pitch_paper.fcl", model::Dialect::iec},
        {"tipper", std::string(FUZZY_SOURCE_DIR) + "/rules/tipper.fcl", model::Dialect::iec},
    };
    const fs::path corpus = fs::path(FUZZY_SHARED_DIR) / "corpus" / "fuzzylite";
    if (fs::exists(corpus)) {
        std::vector<fs::path> files;
        for (const auto& e : fs::recursive_directory_iterator(corpus))
            if (e.path().extension() == ".fcl") files.push_back(e.path());
        std::sort(files.begin(), files.end());
        for (const auto& f : files)
            list.push_back({"fuzzylite/" + fs::relative(f, corpus).replace_extension().string(), f.string(),
                            model::Dialect::fuzzylite});
    }
    return list;
}

std::vector<std::vector<double>> random_inputs(const CompiledEngine& engine, std::size_t rows) {
    std::mt19937_64 random(7);
    const auto& m = engine.model();
    std::vector<std::vector<double>> data(rows, std::vector<double>(engine.input_count()));
    for (auto& row : data)
        for (std::size_t i = 0; i < row.size(); ++i) {
            const auto [lo, hi] = display_range(m.variable(m.inputs[i]));
            row[i] = std::uniform_real_distribution<double>(lo, hi)(random);
        }
    return data;
}

/// The case's file in its dialect, without lint, at `resolution` (0: the file's own).
CompiledEngine load_case(const Case& c, std::uint32_t resolution = 0) {
    LoadOptions options;
    options.dialect = c.dialect;
    options.resolution = resolution;
    options.lint = false;
    return load_or_throw(c.path, options);
}

void bench_ours(benchmark::State& state, const Case& c, std::uint32_t resolution) {
    const CompiledEngine engine = load_case(c, resolution);
    const auto rows = random_inputs(engine, 256);
    Workspace ws(engine);
    std::vector<double> out(engine.output_count());
    std::size_t r = 0;
    for (auto _ : state) {
        evaluate(engine, rows[r], out, ws);
        benchmark::DoNotOptimize(out.data());
        if (++r == rows.size()) r = 0; // not r % size: a 64-bit division per call would be timed too
    }
    state.SetItemsProcessed(state.iterations());
}

#ifdef FUZZY_BENCH_WITH_FUZZYLITE
/// fuzzylite on the same engine: our model written as FLL (fuzzylite's own format), its default
/// resolution (100 samples) for integral defuzzifiers.
void bench_fuzzylite(benchmark::State& state, const Case& c) {
    const CompiledEngine engine = load_case(c);
    DiagnosticBag diags;
    const std::string fll = io::to_fll(engine.model(), diags);
    std::unique_ptr<fl::Engine> fl_engine(fl::FllImporter().fromString(fll));
    const auto rows = random_inputs(engine, 256);
    std::vector<fl::InputVariable*> inputs;
    for (std::size_t i = 0; i < engine.input_count(); ++i) inputs.push_back(fl_engine->getInputVariable(engine.input_name(i)));
    std::size_t r = 0;
    for (auto _ : state) {
        for (std::size_t i = 0; i < inputs.size(); ++i) inputs[i]->setValue(rows[r][i]);
        fl_engine->process();
        benchmark::DoNotOptimize(fl_engine.get());
        if (++r == rows.size()) r = 0; // not r % size: a 64-bit division per call would be timed too
    }
    state.SetItemsProcessed(state.iterations());
}
#endif

#ifdef FUZZY_BENCH_BATCH
void bench_batch(benchmark::State& state, const Case& c) {
    const CompiledEngine engine = load_case(c);
    const auto rows = random_inputs(engine, 4096);
    RowMatrix in(static_cast<Eigen::Index>(rows.size()), static_cast<Eigen::Index>(engine.input_count())), out;
    for (std::size_t r = 0; r < rows.size(); ++r)
        for (std::size_t i = 0; i < rows[r].size(); ++i) in(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(i)) = rows[r][i];
    BatchOptions batch;
    batch.threads = static_cast<unsigned>(state.range(0));
    for (auto _ : state) {
        evaluate_batch(engine, in, out, batch);
        benchmark::DoNotOptimize(out.data());
    }
    state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(rows.size()));
}
#endif

/// parse + check + compile of a generated engine with n rules (2 inputs × 100 terms each).
void bench_build(benchmark::State& state) {
    const auto n = static_cast<std::size_t>(state.range(0));
    std::ostringstream fcl;
    fcl << "FUNCTION_BLOCK big\nVAR_INPUT a : REAL; b : REAL; END_VAR\nVAR_OUTPUT y : REAL; END_VAR\n";
    for (const char* v : {"a", "b"}) {
        fcl << "FUZZIFY " << v << "\n  RANGE := (0 .. 100);\n";
        for (int t = 0; t < 100; ++t) fcl << "  TERM t" << t << " := TRIAN " << t - 1 << " " << t << " " << t + 1 << ";\n";
        fcl << "END_FUZZIFY\n";
    }
    fcl << "DEFUZZIFY y\n  RANGE := (0 .. 100);\n";
    for (int t = 0; t < 100; ++t) fcl << "  TERM o" << t << " := TRIAN " << t - 1 << " " << t << " " << t + 1 << ";\n";
    fcl << "  METHOD : COG;\n  DEFAULT := 0;\nEND_DEFUZZIFY\nRULEBLOCK r\n  AND : MIN;\n";
    for (std::size_t k = 0; k < n; ++k)
        fcl << "  RULE " << k << " : IF a IS t" << k % 100 << " AND b IS t" << (k / 100) % 100 << " THEN y IS o" << (k * 7) % 100 << ";\n";
    fcl << "END_RULEBLOCK\nEND_FUNCTION_BLOCK\n";
    const std::string text = fcl.str();
    for (auto _ : state) {
        SourceManager sources;
        DiagnosticBag diags;
        LoadOptions options;
        options.lint = false;
        auto engine = load_string(text, "big.fcl", sources, diags, options);
        if (!engine) state.SkipWithError("generated engine did not load");
        benchmark::DoNotOptimize(engine);
    }
    state.counters["rules"] = static_cast<double>(n);
}

int register_all() {
    for (const auto& c : cases()) {
        benchmark::RegisterBenchmark(("exact/" + c.name).c_str(), [c](benchmark::State& s) { bench_ours(s, c, 0); });
        benchmark::RegisterBenchmark(("sampled100/" + c.name).c_str(), [c](benchmark::State& s) { bench_ours(s, c, 100); });
#ifdef FUZZY_BENCH_WITH_FUZZYLITE
        benchmark::RegisterBenchmark(("peer_fuzzylite/" + c.name).c_str(), [c](benchmark::State& s) { bench_fuzzylite(s, c); });
#endif
    }
#ifdef FUZZY_BENCH_BATCH
    const auto all = cases();
    benchmark::RegisterBenchmark("batch/pitch_table1", [c = all.front()](benchmark::State& s) { bench_batch(s, c); })
        ->Arg(1)
        ->Arg(2)
        ->UseRealTime();
#endif
    benchmark::RegisterBenchmark("build/rules", bench_build)->Arg(1000)->Arg(10000)->Arg(100000)->Unit(benchmark::kMillisecond);
    return 0;
}

const int registered = register_all();

/// The console report, and after it the ratio of each engine's fuzzylite time to our exact and
/// 100-sample times measured in this run (CPU time per iteration, so a loaded machine inflates
/// both sides alike).
class RatioReporter : public benchmark::ConsoleReporter {
public:
    void ReportRuns(const std::vector<Run>& runs) override {
        for (const auto& run : runs)
            if (!run.error_occurred && run.run_type == Run::RT_Iteration) cpu_[run.benchmark_name()] = run.GetAdjustedCPUTime();
        ConsoleReporter::ReportRuns(runs);
    }

    void print_ratios() const {
        bool header = false;
        for (const auto& [name, theirs] : cpu_) {
            if (name.rfind("peer_fuzzylite/", 0) != 0) continue;
            const std::string engine = name.substr(std::string("peer_fuzzylite/").size());
            const auto exact = cpu_.find("exact/" + engine), sampled = cpu_.find("sampled100/" + engine);
            if (exact == cpu_.end()) continue;
            if (!header) std::printf("\n%-50s %14s %18s\n", "engine", "exact speedup", "sampled100 speedup");
            header = true;
            std::printf("%-50s %13.1fx", engine.c_str(), theirs / exact->second);
            if (sampled != cpu_.end()) std::printf(" %17.1fx", theirs / sampled->second);
            std::printf("\n");
        }
    }

private:
    std::map<std::string, double> cpu_;
};

} // namespace

int main(int argc, char** argv) {
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
    RatioReporter reporter;
    benchmark::RunSpecifiedBenchmarks(&reporter);
    reporter.print_ratios();
    benchmark::Shutdown();
    return 0;
}
