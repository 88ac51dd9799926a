// SPDX-License-Identifier: MIT
#include "compile_command.hpp"
#include "bench_command.hpp"

#include <fuzzy/compile/lookup_table.hpp>
#include <fuzzy/eval/evaluate.hpp>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <chrono>
#include <iostream>
#include <memory>
#include <random>

namespace fuzzyc {

void setup_compile_command(CLI::App& app, int& exit_code) {
    const auto [command, options] =
        add_command<CompileCommandOptions>(app, exit_code, "compile", run_compile, "compile a rule file and report its compiled form");
    command->footer("Example:\n  fuzzyc compile rules/auv/pitch.fcl --table 129\n\n"
                    "With --table N, the engine is also tabulated on an N-point grid per input and evaluated by\n"
                    "multilinear interpolation: the report gives the table's memory, its maximum interpolation\n"
                    "error against the exact engine, and the speed of both.\n"
                    "Exit status: 0 ok, 1 errors in the rule file (or the engine cannot be tabulated), 2 usage, 3 I/O.");
    command->add_option("FILE", options->file, "rule file")->required();
    add_input_options(*command, options->input);
    command->add_option("--table", options->table, "tabulate on N points per input")->check(CLI::Range(2u, 100000u));
    command->add_option("--format", options->format, "text or json")->check(CLI::IsMember({"text", "json"}));
}

namespace {

template <class F>
double ns_per_call(F&& f) {
    using clock = std::chrono::steady_clock;
    std::size_t calls = 0;
    const auto start = clock::now();
    double elapsed = 0;
    while (elapsed < 0.3) {
        for (int i = 0; i < 1024; ++i) f(calls++);
        elapsed = std::chrono::duration<double>(clock::now() - start).count();
    }
    return elapsed * 1e9 / static_cast<double>(calls);
}

} // namespace

int run_compile(const CompileCommandOptions& options) {
    fuzzy::SourceManager sources;
    int exit_code = exit_ok;
    auto engine = load_engine(options.file, options.input, sources, exit_code);
    if (!engine) return exit_code;
    nlohmann::ordered_json json;
    json["engine"] = engine->name();
    json["inputs"] = engine->input_count();
    json["outputs"] = engine->output_count();
    std::size_t rules = 0;
    for (const auto& b : engine->model().blocks) rules += b.rules.size();
    json["rules"] = rules;
    std::string text = fmt::format("{}: {} inputs, {} outputs, {} rules\n", engine->name(), engine->input_count(),
                                   engine->output_count(), rules);
    if (options.table > 0) {
        fuzzy::LookupTableOptions table_options;
        table_options.points_per_axis = options.table;
        std::unique_ptr<fuzzy::LookupTable> table;
        try {
            table = std::make_unique<fuzzy::LookupTable>(*engine, table_options);
        } catch (const std::invalid_argument& e) {
            std::cerr << fmt::format("fuzzyc: error: {}\n", e.what());
            return exit_findings;
        }
        const auto& model = engine->model();
        std::mt19937_64 random(1);
        std::vector<std::vector<double>> rows(1024, std::vector<double>(engine->input_count()));
        for (auto& row : rows)
            for (std::size_t i = 0; i < row.size(); ++i) {
                const auto& var = model.variable(model.inputs[i]);
                row[i] = std::uniform_real_distribution<double>(var.range_low, var.range_high)(random);
            }
        fuzzy::Workspace ws(*engine);
        std::vector<double> out(engine->output_count());
        double sink = 0;
        const double exact_ns = ns_per_call([&](std::size_t k) {
            fuzzy::evaluate(*engine, rows[k % rows.size()], out, ws);
            sink += out.empty() ? 0 : out[0];
        });
        const double table_ns = ns_per_call([&](std::size_t k) {
            table->evaluate(rows[k % rows.size()], out);
            sink += out.empty() ? 0 : out[0];
        });
        json["table"] = {{"points_per_axis", options.table},
                         {"memory_bytes", table->memory_bytes()},
                         {"max_error", table->max_error()},
                         {"exact_ns_per_eval", exact_ns},
                         {"table_ns_per_eval", table_ns},
                         {"machine", machine_name()}};
        text += fmt::format("lookup table: {} points per input, {:.1f} KiB\n", options.table,
                            table->memory_bytes() / 1024.0);
        for (std::size_t o = 0; o < engine->output_count(); ++o)
            text += fmt::format("  max interpolation error of {}: {:.3g}\n", engine->output_name(o), table->max_error()[o]);
        text += fmt::format("  exact engine {:.1f} ns/eval, table {:.1f} ns/eval ({})\n", exact_ns, table_ns, machine_name());
        if (sink == 1.2345) text += " ";
    }
    if (options.format == "json")
        std::cout << json.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) << '\n';
    else
        std::cout << text;
    return exit_ok;
}

} // namespace fuzzyc
