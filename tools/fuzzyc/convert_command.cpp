// SPDX-License-Identifier: MIT
#include "convert_command.hpp"

#include <fuzzy/io/fcl.hpp>
#include <fuzzy/io/fis.hpp>
#include <fuzzy/io/fll.hpp>
#include <fuzzy/io/json.hpp>
#include <fuzzy/io/load_any.hpp>

#include <fmt/format.h>

#include <fstream>
#include <iostream>
#include <memory>

namespace fuzzyc {

void setup_convert_command(CLI::App& app, int& exit_code) {
    const auto [command, options] =
        add_command<ConvertOptions>(app, exit_code, "convert", run_convert, "convert a rule file between FCL dialects, JSON, FLL and FIS");
    command->footer(
        "Examples:\n"
        "  fuzzyc convert rules/tipper.fcl --to fcl --dialect fuzzylite -o tipper.fuzzylite.fcl\n"
        "  fuzzyc convert mamdani_tip_calculator.fis --to json -o tip.json\n"
        "  fuzzyc convert jfl/tipper.fcl --input-dialect jfuzzylogic --to fll\n\n"
        "FILE is read by its extension (.fcl .json .fll .fis; anything else is FCL) unless --from is\n"
        "given. What the target cannot express is an error [not-expressible] and nothing is written;\n"
        "details that are dropped (an initial value, a renamed identifier) are warnings [lossy-conversion].\n"
        "Exit status: 0 converted (warnings allowed), 1 errors in FILE or constructs the target cannot\n"
        "express, 2 usage error, 3 FILE unreadable or OUT not writable.");
    command->add_option("FILE", options->file, "rule file to convert")->required();
    command->add_option("--to", options->to, "format to write")
        ->required()
        ->check(CLI::IsMember({"fcl", "json", "fll", "fis"}));
    command->add_option("--dialect", options->dialect, "FCL dialect to write with --to fcl")
        ->check(CLI::IsMember({"iec", "jfuzzylogic", "fuzzylite"}))
        ->capture_default_str();
    command->add_option("-o,--output", options->output, "output file (default: stdout)");
    command->add_option("--from", options->input.from, "format of FILE, overriding its extension")
        ->check(CLI::IsMember({"fcl", "json", "fll", "fis"}));
    command->add_option("--input-dialect", options->input.dialect,
                        "whose meaning applies when reading FCL (precedence, defaults, NSUM)")
        ->check(CLI::IsMember({"iec", "jfuzzylogic", "fuzzylite"}))
        ->capture_default_str();
    command->add_option("--block", options->input.block,
                        "the FUNCTION_BLOCK to convert (default: every block for FCL, the first otherwise)");
}

int run_convert(const ConvertOptions& options) {
    fuzzy::SourceManager sources;
    fuzzy::DiagnosticBag bag;
    auto load = to_load_options(options.input);
    load.lint = false;
    auto library = fuzzy::io::load_any(options.file, sources, bag, input_format(options.input), load);
    if (!library) {
        print_diagnostics(bag.diagnostics(), sources);
        return has_io_error(bag.diagnostics()) ? exit_io : exit_findings;
    }
    std::vector<const fuzzy::model::Engine*> engines;
    if (!options.input.block.empty()) {
        const auto* e = library->find(options.input.block);
        if (e == nullptr) {
            std::cerr << fmt::format("fuzzyc: error: '{}' has no function block named '{}'\n", options.file,
                                     options.input.block);
            return exit_findings;
        }
        engines.push_back(e);
    } else {
        for (const auto& e : library->engines) engines.push_back(&e);
    }
    if (engines.empty()) {
        std::cerr << fmt::format("fuzzyc: error: '{}' has no function block\n", options.file);
        return exit_findings;
    }
    fuzzy::DiagnosticBag out;
    std::string text;
    if (options.to == "fcl") {
        fuzzy::io::FclWriteOptions fcl;
        InputOptions target;
        target.dialect = options.dialect;
        fcl.dialect = to_load_options(target).dialect;
        if (fcl.dialect == fuzzy::model::Dialect::fuzzylite) fcl.indent = 2;
        for (std::size_t i = 0; i < engines.size(); ++i) {
            if (i > 0) {
                text += '\n';
                if (fcl.dialect == fuzzy::model::Dialect::fuzzylite)
                    std::cerr << "fuzzyc: warning: fuzzylite reads only the first FUNCTION_BLOCK of a file\n";
            }
            text += fuzzy::io::to_fcl(*engines[i], fcl, out);
        }
    } else {
        if (engines.size() > 1)
            std::cerr << fmt::format("fuzzyc: warning: {} holds one engine; writing the first, '{}' (use --block)\n",
                                     options.to, engines.front()->name);
        const auto& e = *engines.front();
        if (options.to == "json") text = fuzzy::io::to_json_text(e);
        else if (options.to == "fll") text = fuzzy::io::to_fll(e, out);
        else text = fuzzy::io::to_fis(e, out);
    }
    print_diagnostics(out.diagnostics(), sources);
    if (out.has_errors()) {
        std::cerr << fmt::format("fuzzyc: error: {} construct{} cannot be written as {}{}; nothing written\n",
                                 out.error_count(), out.error_count() == 1 ? "" : "s", options.to,
                                 options.to == "fcl" ? " (" + options.dialect + ")" : std::string());
        return exit_findings;
    }
    if (options.output.empty() || options.output == "-") {
        std::cout << text;
        return std::cout.good() ? exit_ok : exit_io;
    }
    std::ofstream file(options.output, std::ios::binary);
    file << text;
    if (!file.good()) {
        std::cerr << fmt::format("fuzzyc: error: cannot write '{}'\n", options.output);
        return exit_io;
    }
    return exit_ok;
}

} // namespace fuzzyc
