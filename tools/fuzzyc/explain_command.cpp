// SPDX-License-Identifier: MIT
#include "explain_command.hpp"

#include <fuzzy/eval/evaluate.hpp>
#include <fuzzy/eval/inspect.hpp>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdlib>
#include <iostream>
#include <memory>

namespace fuzzyc {

void setup_explain_command(CLI::App& app, int& exit_code) {
    const auto [command, options] =
        add_command<ExplainOptions>(app, exit_code, "explain", run_explain, "show why the outputs are what they are for given inputs");
    command->footer("Example:\n  fuzzyc explain rules/tipper.fcl --set service=3 --set food=7\n\n"
                    "Prints each input's membership in each term, each rule's firing degree with its source\n"
                    "line, the activated terms and the aggregated set of each output, and its value.\n"
                    "Exit status: 0 ok, 1 errors in the rule file, 2 usage error, 3 unreadable file.");
    command->add_option("FILE", options->file, "rule file")->required();
    command->add_option("--set", options->sets, "an input value, NAME=VALUE (every input needs one)");
    add_input_options(*command, options->input);
    command->add_option("--format", options->format, "text or json")->check(CLI::IsMember({"text", "json"}));
    command->add_option("--samples", options->samples, "points of each aggregated set to show")
        ->check(CLI::Range(2, 100000));
}

std::optional<std::vector<double>> parse_assignments(const fuzzy::CompiledEngine& engine,
                                                     const std::vector<std::string>& sets, bool require_all,
                                                     std::vector<bool>* given) {
    std::vector<double> values(engine.input_count(), std::nan(""));
    std::vector<bool> seen(engine.input_count(), false);
    for (const auto& set : sets) {
        const auto eq = set.find('=');
        char* end = nullptr;
        const std::string number = eq == std::string::npos ? "" : set.substr(eq + 1);
        const double value = std::strtod(number.c_str(), &end);
        if (eq == std::string::npos || number.empty() || *end != '\0') {
            std::cerr << fmt::format("fuzzyc: error: --set expects NAME=VALUE, got '{}'\n", set);
            return std::nullopt;
        }
        const auto i = engine.find_input(set.substr(0, eq));
        if (!i) {
            std::cerr << fmt::format("fuzzyc: error: '{}' is not an input of '{}'\n", set.substr(0, eq), engine.name());
            return std::nullopt;
        }
        values[*i] = value;
        seen[*i] = true;
    }
    if (require_all) {
        for (std::size_t i = 0; i < seen.size(); ++i) {
            if (!seen[i]) {
                std::cerr << fmt::format("fuzzyc: error: no value for input '{}' (use --set {}=VALUE)\n",
                                         engine.input_name(i), engine.input_name(i));
                return std::nullopt;
            }
        }
    }
    if (given) *given = seen;
    return values;
}

namespace {

std::string method_name(const fuzzy::model::Variable& v, std::uint32_t resolution) {
    std::string name(fuzzy::model::keyword(v.defuzzifier));
    if (fuzzy::model::is_integral(v.defuzzifier))
        name += resolution ? fmt::format(", sampled at {} points", resolution) : ", exact";
    return name;
}

std::string source_of(const fuzzy::SourceManager& sources, const fuzzy::SourceSpan& span, int& line) {
    const fuzzy::SourceFile* file = sources.get(span.file);
    if (!file) return {};
    line = static_cast<int>(file->line_column(span.begin).line);
    std::string text(file->slice(span));
    for (auto& c : text)
        if (c == '\n' || c == '\r' || c == '\t') c = ' ';
    return text;
}

} // namespace

int run_explain(const ExplainOptions& options) {
    fuzzy::SourceManager sources;
    int exit_code = exit_ok;
    auto engine = load_engine(options.file, options.input, sources, exit_code);
    if (!engine) return exit_code;
    const auto inputs = parse_assignments(*engine, options.sets, true);
    if (!inputs) return exit_usage;

    fuzzy::Workspace ws(*engine);
    std::vector<double> outputs(engine->output_count());
    fuzzy::evaluate(*engine, *inputs, outputs, ws);
    const auto& model = engine->model();

    nlohmann::ordered_json json;
    json["engine"] = model.name;
    auto number = [](double v) { return std::isfinite(v) ? nlohmann::ordered_json(v) : nlohmann::ordered_json(); };
    std::string text = fmt::format("{} ({})\n\ninputs\n", model.name, options.file);
    for (std::size_t i = 0; i < engine->input_count(); ++i) {
        const auto id = model.inputs[i];
        const auto& var = model.variable(id);
        text += fmt::format("  {} = {}\n", var.name, format_number((*inputs)[i]));
        nlohmann::ordered_json terms;
        for (std::size_t t = 0; t < var.terms.size(); ++t) {
            const double mu = ws.membership(id, static_cast<fuzzy::model::TermId>(t));
            text += fmt::format("    {:<14} {}\n", var.terms[t].name, format_number(mu));
            terms[var.terms[t].name] = number(mu);
        }
        json["inputs"][var.name] = {{"value", number((*inputs)[i])}, {"memberships", terms}};
    }

    const auto degrees = ws.rule_degrees();
    const auto order = fuzzy::rule_order(*engine);
    json["rules"] = nlohmann::ordered_json::array();
    std::size_t last_block = static_cast<std::size_t>(-1);
    for (std::size_t r = 0; r < order.size(); ++r) {
        const auto& block = model.blocks[order[r].block];
        const auto& rule = block.rules[order[r].rule];
        if (order[r].block != last_block) {
            text += fmt::format("\nrules (block {})\n", block.name.empty() ? "<unnamed>" : block.name);
            last_block = order[r].block;
        }
        int line = 0;
        const std::string source = source_of(sources, rule.span, line);
        const std::string label = rule.label.empty() ? fmt::format("#{}", order[r].rule + 1) : rule.label;
        text += fmt::format("  {:>4}  line {:<4} {:<15} {}\n", label, line, format_number(degrees[r]), source);
        json["rules"].push_back({{"block", block.name},
                                 {"rule", label},
                                 {"line", line},
                                 {"degree", number(degrees[r])},
                                 {"weight", rule.weight},
                                 {"text", source}});
    }

    text += "\noutputs\n";
    for (std::size_t o = 0; o < engine->output_count(); ++o) {
        const auto& var = model.variable(model.outputs[o]);
        text += fmt::format("  {} = {}   ({})\n", var.name, format_number(outputs[o]), method_name(var, var.resolution));
        const auto activated = fuzzy::activated_terms(*engine, ws, o);
        nlohmann::ordered_json act = nlohmann::ordered_json::array();
        if (activated.empty()) text += "    no rule fired: the value is the DEFAULT\n";
        for (const auto& a : activated) {
            const auto& name = var.terms[fuzzy::model::index(a.term)].name;
            text += fmt::format("    activated {:<12} {}\n", name, format_number(a.degree));
            act.push_back({{"term", name}, {"degree", number(a.degree)}});
        }
        nlohmann::ordered_json samples = nlohmann::ordered_json::array();
        if (fuzzy::model::is_integral(var.defuzzifier) && !activated.empty()) {
            const auto [lo, hi] = fuzzy::display_range(var);
            text += "    aggregated set:";
            for (int k = 0; k < options.samples; ++k) {
                const double x = lo + (hi - lo) * k / (options.samples - 1);
                const double mu = fuzzy::aggregated_membership(*engine, ws, o, x);
                samples.push_back({number(x), number(mu)});
                if (k % 8 == 0) text += "\n     ";
                text += fmt::format(" {}:{}", format_number(x), fmt::format("{:.3f}", mu));
            }
            text += "\n";
        }
        json["outputs"][var.name] = {{"value", number(outputs[o])},
                                     {"method", method_name(var, var.resolution)},
                                     {"activated", act},
                                     {"aggregated", samples}};
    }
    if (options.format == "json")
        std::cout << json.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) << '\n';
    else
        std::cout << text;
    return exit_ok;
}

} // namespace fuzzyc
