// SPDX-License-Identifier: MIT
#include "plot_command.hpp"
#include "explain_command.hpp"

#include <fuzzy/eval/evaluate.hpp>
#include <fuzzy/eval/inspect.hpp>

#include <svgplot.hpp>

#include <fmt/format.h>

#include <cmath>
#include <fstream>
#include <iostream>
#include <memory>
#include <tuple>

namespace fuzzyc {

bool write_output(const std::string& path, const std::string& text) {
    if (path.empty() || path == "-") {
        std::cout << text;
        return true;
    }
    std::ofstream out(path, std::ios::binary);
    out << text;
    if (!out) {
        std::cerr << fmt::format("fuzzyc: error: cannot write '{}'\n", path);
        return false;
    }
    return true;
}

void setup_plot_command(CLI::App& app, int& exit_code) {
    const auto [command, options] =
        add_command<PlotOptions>(app, exit_code, "plot", run_plot, "draw the terms of the variables as SVG");
    command->footer("Examples:\n  fuzzyc plot rules/tipper.fcl -o tipper.svg\n"
                    "  fuzzyc plot rules/tipper.fcl --var tip --set service=3 --set food=7 -o tip.svg\n\n"
                    "With --set (every input), inputs are marked at their value and outputs show the\n"
                    "aggregated set shaded and the defuzzified value.\n"
                    "Exit status: 0 ok, 1 errors in the rule file, 2 usage error, 3 I/O error.");
    command->add_option("FILE", options->file, "rule file")->required();
    command->add_option("--var", options->variable, "only this variable");
    command->add_option("--set", options->sets, "an input value, NAME=VALUE");
    add_input_options(*command, options->input);
    command->add_option("-o,--output", options->out, "the SVG file to write (- for stdout)")->required();
    command->add_option("--samples", options->samples, "points per curve")->check(CLI::Range(10, 100000));
}

void setup_surface_command(CLI::App& app, int& exit_code) {
    const auto [command, options] =
        add_command<SurfaceOptions>(app, exit_code, "surface", run_surface, "the control surface of one output over two inputs");
    command->footer("Example:\n  fuzzyc surface rules/tipper.fcl --x service --y food --z tip --grid 60 -o surface.svg\n\n"
                    "Other inputs take their --set value (default: the middle of their range).\n"
                    "Exit status: 0 ok, 1 errors in the rule file, 2 usage error, 3 I/O error.");
    command->add_option("FILE", options->file, "rule file")->required();
    command->add_option("--x", options->x, "input on the horizontal axis")->required();
    command->add_option("--y", options->y, "input on the vertical axis")->required();
    command->add_option("--z", options->z, "output shown as colour")->required();
    command->add_option("--set", options->sets, "values of the other inputs, NAME=VALUE");
    add_input_options(*command, options->input);
    command->add_option("--grid", options->grid, "grid points per axis")->check(CLI::Range(2, 2000));
    command->add_option("--format", options->format, "svg, or csv for the grid values")->check(CLI::IsMember({"svg", "csv"}));
    command->add_option("-o,--output", options->out, "file to write (- for stdout)");
}

namespace {

std::vector<double> sample_points(double lo, double hi, int n, const fuzzy::model::Variable& var) {
    std::vector<double> xs;
    for (int i = 0; i < n; ++i) xs.push_back(lo + (hi - lo) * i / (n - 1));
    // Include the points' vertices so corners are drawn sharp.
    for (const auto& t : var.terms)
        if (const auto* p = std::get_if<fuzzy::model::Points>(&t.shape))
            for (const double x : p->x)
                if (x >= lo && x <= hi) xs.push_back(x);
    std::sort(xs.begin(), xs.end());
    return xs;
}

} // namespace

int run_plot(const PlotOptions& options) {
    fuzzy::SourceManager sources;
    int exit_code = exit_ok;
    auto engine = load_engine(options.file, options.input, sources, exit_code);
    if (!engine) return exit_code;
    const auto& model = engine->model();
    std::vector<bool> given;
    const auto inputs = parse_assignments(*engine, options.sets, false, &given);
    if (!inputs) return exit_usage;
    const bool evaluated = !options.sets.empty();
    if (evaluated && std::find(given.begin(), given.end(), false) != given.end()) {
        std::cerr << "fuzzyc: error: --set needs a value for every input to show the outputs\n";
        return exit_usage;
    }
    fuzzy::Workspace ws(*engine);
    std::vector<double> outputs(engine->output_count());
    if (evaluated) fuzzy::evaluate(*engine, *inputs, outputs, ws);

    std::vector<svgplot::Panel> panels;
    bool found = options.variable.empty();
    for (std::size_t v = 0; v < model.variables.size(); ++v) {
        const auto& var = model.variables[v];
        if (!options.variable.empty() && var.name != options.variable) continue;
        found = true;
        const bool is_output = var.kind == fuzzy::model::VariableKind::output;
        svgplot::Panel panel;
        panel.title = fmt::format("{} {}", is_output ? "output" : "input", var.name);
        panel.x_label = var.name;
        panel.y_label = "membership";
        const auto [lo, hi] = fuzzy::display_range(var);
        panel.x_limits = std::pair{lo, hi};
        panel.y_limits = std::pair{0.0, 1.05};
        const auto xs = sample_points(lo, hi, options.samples, var);
        for (const auto& term : var.terms) {
            svgplot::Series s;
            s.label = term.name;
            if (fuzzy::model::is_crisp_value(term.shape)) {
                // Singletons and Takagi-Sugeno terms are drawn as spikes where they have a position.
                if (const auto* c = std::get_if<fuzzy::model::Constant>(&term.shape)) s.x = {c->value, c->value}, s.y = {0, 1};
                else if (const auto* p = std::get_if<fuzzy::model::Singleton>(&term.shape)) s.x = {p->x, p->x}, s.y = {0, term.height};
                else continue;
            } else {
                s.x = xs;
                for (const double x : xs) s.y.push_back(fuzzy::term_membership(term, x));
            }
            panel.series.push_back(std::move(s));
        }
        if (evaluated) {
            if (!is_output) {
                if (const auto i = engine->find_input(var.name))
                    panel.markers.push_back({(*inputs)[*i], fmt::format("{} = {}", var.name, format_number((*inputs)[*i])),
                                             "#000000", true, false});
            } else if (const auto o = engine->find_output(var.name)) {
                if (fuzzy::model::is_integral(var.defuzzifier)) {
                    svgplot::Series agg;
                    agg.label = "aggregated";
                    agg.color = "#555555";
                    agg.fill = true;
                    agg.fill_opacity = 0.35;
                    agg.x = xs;
                    for (const double x : xs) agg.y.push_back(fuzzy::aggregated_membership(*engine, ws, *o, x));
                    panel.series.push_back(std::move(agg));
                }
                panel.markers.push_back({outputs[*o], fmt::format("{} = {}", var.name, format_number(outputs[*o])),
                                         "#d62728", false, false});
            }
        }
        panels.push_back(std::move(panel));
    }
    if (!found) {
        std::cerr << fmt::format("fuzzyc: error: '{}' has no variable '{}'\n", model.name, options.variable);
        return exit_usage;
    }
    return write_output(options.out, svgplot::render(panels)) ? exit_ok : exit_io;
}

int run_surface(const SurfaceOptions& options) {
    fuzzy::SourceManager sources;
    int exit_code = exit_ok;
    auto engine = load_engine(options.file, options.input, sources, exit_code);
    if (!engine) return exit_code;
    const auto& model = engine->model();
    auto names = [](std::size_t n, auto&& name_of) {
        std::string list;
        for (std::size_t i = 0; i < n; ++i) list += fmt::format("{}'{}'", i ? ", " : "", name_of(i));
        return list.empty() ? std::string("none") : list;
    };
    const std::string inputs_list = names(engine->input_count(), [&](std::size_t i) { return engine->input_name(i); });
    const std::string outputs_list = names(engine->output_count(), [&](std::size_t o) { return engine->output_name(o); });
    if (engine->input_count() < 2) {
        std::cerr << fmt::format("fuzzyc: error: a surface needs two inputs, but '{}' has {} ({}); "
                                 "use 'fuzzyc plot' to draw its terms\n",
                                 model.name, engine->input_count(), inputs_list);
        return exit_usage;
    }
    if (engine->output_count() == 0) {
        std::cerr << fmt::format("fuzzyc: error: a surface draws an output, but '{}' has none\n", model.name);
        return exit_usage;
    }
    const auto xi = engine->find_input(options.x), yi = engine->find_input(options.y);
    const auto zo = engine->find_output(options.z);
    for (const auto& [flag, name, found] : {std::tuple{"--x", options.x, xi.has_value()}, std::tuple{"--y", options.y, yi.has_value()}}) {
        if (found) continue;
        std::cerr << fmt::format("fuzzyc: error: {} '{}' is not an input of '{}' (its inputs: {})\n", flag, name,
                                 model.name, inputs_list);
        return exit_usage;
    }
    if (*xi == *yi) {
        std::cerr << fmt::format("fuzzyc: error: --x and --y both name '{}'; a surface needs two different inputs\n",
                                 options.x);
        return exit_usage;
    }
    if (!zo) {
        std::cerr << fmt::format("fuzzyc: error: --z '{}' is not an output of '{}' (its outputs: {})\n", options.z,
                                 model.name, outputs_list);
        return exit_usage;
    }
    std::vector<bool> given;
    auto inputs = parse_assignments(*engine, options.sets, false, &given);
    if (!inputs) return exit_usage;
    for (std::size_t i = 0; i < inputs->size(); ++i) {
        if (!given[i]) {
            const auto [lo, hi] = fuzzy::display_range(model.variable(model.inputs[i]));
            (*inputs)[i] = (lo + hi) / 2;
        }
    }
    const auto [x0, x1] = fuzzy::display_range(model.variable(model.inputs[*xi]));
    const auto [y0, y1] = fuzzy::display_range(model.variable(model.inputs[*yi]));
    svgplot::Heatmap map;
    map.title = fmt::format("{}: {} over {} and {}", model.name, options.z, options.x, options.y);
    map.x_label = options.x;
    map.y_label = options.y;
    map.z_label = options.z;
    for (int i = 0; i < options.grid; ++i) map.x.push_back(x0 + (x1 - x0) * i / (options.grid - 1));
    for (int j = 0; j < options.grid; ++j) map.y.push_back(y0 + (y1 - y0) * j / (options.grid - 1));
    fuzzy::Workspace ws(*engine);
    std::vector<double> out(engine->output_count());
    std::string csv = fmt::format("{},{},{}\n", options.x, options.y, options.z);
    for (const double y : map.y) {
        for (const double x : map.x) {
            (*inputs)[*xi] = x;
            (*inputs)[*yi] = y;
            fuzzy::evaluate(*engine, *inputs, out, ws);
            map.z.push_back(out[*zo]);
            csv += fmt::format("{},{},{}\n", format_value(x), format_value(y), format_value(out[*zo]));
        }
    }
    const std::string text = options.format == "csv" ? csv : svgplot::render_heatmap(map);
    return write_output(options.out, text) ? exit_ok : exit_io;
}

} // namespace fuzzyc
