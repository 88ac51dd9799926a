// SPDX-License-Identifier: MIT
#include "bench_command.hpp"
#include "eval_command.hpp"

#include <fuzzy/eval/evaluate.hpp>
#include <fuzzy/eval/inspect.hpp>
#include <fuzzy/io/fll.hpp>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <chrono>
#include <fstream>
#include <iostream>
#include <memory>
#include <random>
#include <thread>

#ifdef FUZZYC_WITH_FUZZYLITE
#include <fl/Headers.h>
#endif

namespace fuzzyc {

void setup_bench_command(CLI::App& app, int& exit_code) {
    const auto [command, options] =
        add_command<BenchOptions>(app, exit_code, "bench", run_bench, "measure evaluations per second of the compiled engine");
    command->footer("Example:\n  fuzzyc bench rules/auv/pitch.fcl --seconds 2 --format json\n"
                    "  fuzzyc bench SimpleDimmer.fcl --data SimpleDimmer.fld --dialect fuzzylite --vs-fuzzylite\n\n"
                    "Inputs are the table's rows, or random values in each input's range. With\n"
                    "--vs-fuzzylite (when built with Debian's libfuzzylite-dev) the same file and inputs run\n"
                    "through fuzzylite in the same process and the ratio is printed.\n"
                    "Exit status: 0 ok, 1 errors in the rule file, 2 usage error, 3 I/O error.");
    command->add_option("FILE", options->file, "rule file")->required();
    command->add_option("--data", options->data, "table of inputs");
    command->add_option("--seconds", options->seconds, "how long to measure")->check(CLI::Range(0.01, 3600.0));
    add_input_options(*command, options->input);
    command->add_option("--format", options->format, "text or json")->check(CLI::IsMember({"text", "json"}));
    command->add_option("--seed", options->seed, "seed of the random inputs");
    command->add_flag("--vs-fuzzylite", options->vs_fuzzylite, "also run fuzzylite on the same file and inputs");
}

std::string machine_name() {
    std::ifstream cpuinfo("/proc/cpuinfo");
    std::string line, model = "unknown CPU";
    while (std::getline(cpuinfo, line)) {
        if (line.rfind("model name", 0) == 0) {
            model = line.substr(line.find(':') + 2);
            break;
        }
    }
    return fmt::format("{}, {} hardware threads", model, std::thread::hardware_concurrency());
}

namespace {

struct Timing {
    double ns_per_eval = 0;
    double evals_per_s = 0;
    std::uint64_t evaluations = 0;
};

/// Runs `once(row)` over the rows repeatedly for about `seconds`, in batches so the clock is
/// read rarely.
template <class F>
Timing measure(std::size_t rows, double seconds, F&& once) {
    using clock = std::chrono::steady_clock;
    for (std::size_t r = 0; r < std::min<std::size_t>(rows, 1000); ++r) once(r); // warm up
    std::uint64_t count = 0;
    const auto start = clock::now();
    double elapsed = 0;
    std::size_t batch = std::max<std::size_t>(rows, 64);
    while (elapsed < seconds) {
        // A wrapping index, not i % rows: a 64-bit division per call would be measured too.
        for (std::size_t i = 0, r = 0; i < batch; ++i) {
            once(r);
            if (++r == rows) r = 0;
        }
        count += batch;
        elapsed = std::chrono::duration<double>(clock::now() - start).count();
    }
    return {elapsed * 1e9 / static_cast<double>(count), static_cast<double>(count) / elapsed, count};
}

} // namespace

int run_bench(const BenchOptions& options) {
    fuzzy::SourceManager sources;
    int exit_code = exit_ok;
    auto engine = load_engine(options.file, options.input, sources, exit_code);
    if (!engine) return exit_code;
    const auto& model = engine->model();
    const std::size_t n_in = engine->input_count();

    std::vector<std::vector<double>> rows;
    if (!options.data.empty()) {
        bool io_error = false;
        auto table = read_table(options.data, io_error);
        if (!table) return io_error ? exit_io : exit_findings;
        std::vector<std::size_t> column(n_in, static_cast<std::size_t>(-1));
        for (std::size_t c = 0; c < table->columns.size(); ++c)
            if (auto i = engine->find_input(table->columns[c])) column[*i] = c;
        for (std::size_t i = 0; i < n_in; ++i)
            if (column[i] == static_cast<std::size_t>(-1)) {
                std::cerr << fmt::format("fuzzyc: error: input '{}' is not a column of '{}'\n", engine->input_name(i),
                                         options.data);
                return exit_findings;
            }
        for (const auto& t : table->rows) {
            std::vector<double> row(n_in);
            for (std::size_t i = 0; i < n_in; ++i) row[i] = t[column[i]];
            rows.push_back(std::move(row));
        }
    } else {
        std::mt19937_64 random(options.seed);
        for (int r = 0; r < 1024; ++r) {
            std::vector<double> row(n_in);
            for (std::size_t i = 0; i < n_in; ++i) {
                const auto [lo, hi] = fuzzy::display_range(model.variable(model.inputs[i]));
                row[i] = std::uniform_real_distribution<double>(lo, hi)(random);
            }
            rows.push_back(std::move(row));
        }
    }
    if (rows.empty()) {
        std::cerr << "fuzzyc: error: no input rows to measure\n";
        return exit_findings;
    }

    fuzzy::Workspace ws(*engine);
    std::vector<double> out(engine->output_count());
    double sink = 0;
    const Timing ours = measure(rows.size(), options.seconds, [&](std::size_t r) {
        fuzzy::evaluate(*engine, rows[r], out, ws);
        sink += out.empty() ? 0.0 : out[0];
    });

    nlohmann::ordered_json json;
    json["file"] = options.file;
    json["engine"] = model.name;
    json["machine"] = machine_name();
    json["rows"] = rows.size();
    json["mode"] = options.input.resolution ? fmt::format("sampled, resolution {}", options.input.resolution) : "exact";
    json["ns_per_eval"] = ours.ns_per_eval;
    json["evals_per_s"] = ours.evals_per_s;
    json["evaluations"] = ours.evaluations;
    std::string text = fmt::format("{}: {} ({} input rows, {})\nmachine: {}\nfuzzyc:    {:10.1f} ns/eval  {:12.0f} evals/s\n",
                                   options.file, model.name, rows.size(), json["mode"].get<std::string>(),
                                   machine_name(), ours.ns_per_eval, ours.evals_per_s);
    if (options.vs_fuzzylite) {
#ifdef FUZZYC_WITH_FUZZYLITE
        // fuzzylite gets our checked model written in its own FLL, so it runs the very engine we
        // run (any dialect, rule tables expanded), at its own default resolution.
        std::unique_ptr<fl::Engine> fl_engine;
        fuzzy::DiagnosticBag diags;
        const std::string fll = fuzzy::io::to_fll(model, diags);
        if (diags.has_errors()) {
            // A construct FLL cannot express (a Linear term of a Mamdani output, say): fuzzylite
            // would run another engine than ours, so there is nothing to compare.
            print_diagnostics(diags.diagnostics(), sources);
            std::cerr << fmt::format("fuzzyc: error: '{}' cannot be written as FLL, so fuzzylite cannot run it\n",
                                     options.file);
            return exit_findings;
        }
        try {
            fl_engine.reset(fl::FllImporter().fromString(fll));
        } catch (const std::exception& e) {
            std::cerr << fmt::format("fuzzyc: error: fuzzylite cannot load '{}': {}\n", options.file, e.what());
            return exit_findings;
        }
        std::vector<fl::InputVariable*> fl_inputs(n_in, nullptr);
        for (std::size_t i = 0; i < n_in; ++i) {
            if (!fl_engine->hasInputVariable(engine->input_name(i))) {
                std::cerr << fmt::format("fuzzyc: error: fuzzylite's engine has no input '{}'\n", engine->input_name(i));
                return exit_findings;
            }
            fl_inputs[i] = fl_engine->getInputVariable(engine->input_name(i));
        }
        fl::OutputVariable* fl_first = fl_engine->numberOfOutputVariables() ? fl_engine->getOutputVariable(0) : nullptr;
        const Timing theirs = measure(rows.size(), options.seconds, [&](std::size_t r) {
            for (std::size_t i = 0; i < n_in; ++i) fl_inputs[i]->setValue(rows[r][i]);
            fl_engine->process();
            sink += fl_first ? fl_first->getValue() : 0.0;
        });
        json["fuzzylite"] = {{"version", fl::fuzzylite::version()},
                             {"ns_per_eval", theirs.ns_per_eval},
                             {"evals_per_s", theirs.evals_per_s}};
        json["speedup"] = theirs.ns_per_eval / ours.ns_per_eval;
        text += fmt::format("fuzzylite: {:10.1f} ns/eval  {:12.0f} evals/s  (fuzzylite {})\nspeedup:   {:.1f}x\n",
                            theirs.ns_per_eval, theirs.evals_per_s, fl::fuzzylite::version(),
                            theirs.ns_per_eval / ours.ns_per_eval);
#else
        std::cerr << "fuzzyc: error: this fuzzyc was built without libfuzzylite-dev; --vs-fuzzylite is unavailable\n";
        return exit_usage;
#endif
    }
    if (sink == 12345.678) text += " "; // keep the results observable
    if (options.format == "json")
        std::cout << json.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) << '\n';
    else
        std::cout << text;
    return exit_ok;
}

} // namespace fuzzyc
