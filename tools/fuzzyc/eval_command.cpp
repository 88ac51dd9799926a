// SPDX-License-Identifier: MIT
#include "eval_command.hpp"

#include <fuzzy/eval/evaluate.hpp>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

namespace fuzzyc {

void setup_eval_command(CLI::App& app, int& exit_code) {
    auto options = std::make_shared<EvalOptions>();
    auto* command = app.add_subcommand("eval", "evaluate a rule file on given inputs or on a table of inputs");
    command->footer("Examples:\n"
                    "  fuzzyc eval rules/tipper.fcl --set service=3 --set food=7\n"
                    "  fuzzyc eval SimpleDimmer.fcl --data SimpleDimmer.fld --dialect fuzzylite --resolution 200\n\n"
                    "TABLE: first line names the input variables (any order, extra columns ignored), then one\n"
                    "row of numbers per evaluation, separated by blanks, commas or tabs; '-' reads stdin.\n"
                    "Exit status: 0 ok, 1 errors in the rule file or the table, 2 usage error, 3 unreadable file.");
    command->add_option("FILE", options->file, "rule file")->required();
    command->add_option("--data", options->data, "table of inputs (a file, or - for stdin)");
    command->add_option("--set", options->sets, "an input value, NAME=VALUE (repeatable; overrides the table)");
    add_input_options(*command, options->input);
    command->add_option("--format", options->format, "table (blank-separated), csv or json (one object per row)")
        ->check(CLI::IsMember({"table", "csv", "json"}));
    command->callback([options, &exit_code] { exit_code = run_eval(*options); });
}

namespace {

bool parse_double(std::string_view text, double& value) {
    // strtod understands nan, inf and -inf; from_chars for doubles is not in GCC 12's libstdc++ everywhere.
    const std::string s(text);
    char* end = nullptr;
    value = std::strtod(s.c_str(), &end);
    return end != s.c_str() && *end == '\0';
}

std::vector<std::pair<std::string_view, std::size_t>> split_fields(std::string_view line) {
    std::vector<std::pair<std::string_view, std::size_t>> fields;
    std::size_t i = 0;
    while (i < line.size()) {
        while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == ',' || line[i] == '\r')) ++i;
        const std::size_t begin = i;
        while (i < line.size() && line[i] != ' ' && line[i] != '\t' && line[i] != ',' && line[i] != '\r') ++i;
        if (i > begin) fields.emplace_back(line.substr(begin, i - begin), begin);
    }
    return fields;
}

} // namespace

std::optional<Table> read_table(const std::string& path, bool& io_error) {
    std::string text;
    if (path == "-") {
        std::ostringstream s;
        s << std::cin.rdbuf();
        text = s.str();
    } else {
        std::ifstream in(path, std::ios::binary);
        if (!in) {
            std::cerr << fmt::format("fuzzyc: error: cannot read '{}'\n", path);
            io_error = true;
            return std::nullopt;
        }
        std::ostringstream s;
        s << in.rdbuf();
        text = s.str();
    }
    const std::string name = path == "-" ? "<stdin>" : path;
    Table table;
    std::istringstream lines(text);
    std::string line;
    std::size_t number = 0;
    while (std::getline(lines, line)) {
        ++number;
        const auto fields = split_fields(line);
        if (fields.empty() || fields.front().first.front() == '#') continue;
        if (table.columns.empty()) {
            for (const auto& [field, column] : fields) table.columns.emplace_back(field);
            continue;
        }
        if (fields.size() != table.columns.size()) {
            std::cerr << fmt::format("{}:{}:1: error: row has {} values but the header names {} columns\n", name,
                                     number, fields.size(), table.columns.size());
            return std::nullopt;
        }
        std::vector<double> row;
        for (const auto& [field, column] : fields) {
            double value = 0;
            if (!parse_double(field, value)) {
                std::cerr << fmt::format("{}:{}:{}: error: '{}' is not a number\n", name, number, column + 1, field);
                return std::nullopt;
            }
            row.push_back(value);
        }
        table.rows.push_back(std::move(row));
    }
    if (table.columns.empty()) {
        std::cerr << fmt::format("{}: error: the table is empty (its first line must name the inputs)\n", name);
        return std::nullopt;
    }
    return table;
}

int run_eval(const EvalOptions& options) {
    fuzzy::SourceManager sources;
    int exit_code = exit_ok;
    auto engine = load_engine(options.file, options.input, sources, exit_code);
    if (!engine) return exit_code;

    const std::size_t n_in = engine->input_count(), n_out = engine->output_count();
    std::vector<std::optional<double>> fixed(n_in);
    for (const auto& set : options.sets) {
        const auto eq = set.find('=');
        double value = 0;
        if (eq == std::string::npos || !parse_double(std::string_view(set).substr(eq + 1), value)) {
            std::cerr << fmt::format("fuzzyc: error: --set expects NAME=VALUE, got '{}'\n", set);
            return exit_usage;
        }
        const auto name = set.substr(0, eq);
        const auto i = engine->find_input(name);
        if (!i) {
            std::cerr << fmt::format("fuzzyc: error: '{}' is not an input of '{}'\n", name, engine->name());
            return exit_usage;
        }
        fixed[*i] = value;
    }

    // One input row per table row, or a single row from --set.
    std::vector<std::vector<double>> rows;
    if (!options.data.empty()) {
        bool io_error = false;
        auto table = read_table(options.data, io_error);
        if (!table) return io_error ? exit_io : exit_findings;
        std::vector<std::optional<std::size_t>> column_of(n_in);
        for (std::size_t c = 0; c < table->columns.size(); ++c)
            if (const auto i = engine->find_input(table->columns[c]); i && !column_of[*i]) column_of[*i] = c;
        for (std::size_t i = 0; i < n_in; ++i) {
            if (!column_of[i] && !fixed[i]) {
                std::cerr << fmt::format("fuzzyc: error: input '{}' is neither a column of '{}' nor given with --set\n",
                                         engine->input_name(i), options.data);
                return exit_findings;
            }
        }
        for (const auto& trow : table->rows) {
            std::vector<double> row(n_in);
            for (std::size_t i = 0; i < n_in; ++i) row[i] = fixed[i] ? *fixed[i] : trow[*column_of[i]];
            rows.push_back(std::move(row));
        }
    } else {
        std::vector<double> row(n_in);
        for (std::size_t i = 0; i < n_in; ++i) {
            if (!fixed[i]) {
                std::cerr << fmt::format("fuzzyc: error: no value for input '{}' (use --set {}=VALUE or --data)\n",
                                         engine->input_name(i), engine->input_name(i));
                return exit_usage;
            }
            row[i] = *fixed[i];
        }
        rows.push_back(std::move(row));
    }

    fuzzy::Workspace workspace(*engine);
    std::vector<double> out(n_out);
    const char* separator = options.format == "csv" ? "," : " ";
    if (options.format != "json") {
        std::string header;
        for (std::size_t i = 0; i < n_in; ++i) header += (header.empty() ? "" : separator) + engine->input_name(i);
        for (std::size_t o = 0; o < n_out; ++o) header += (header.empty() ? "" : separator) + engine->output_name(o);
        std::cout << header << '\n';
    }
    std::string line;
    for (const auto& row : rows) {
        fuzzy::evaluate(*engine, row, out, workspace);
        if (options.format == "json") {
            nlohmann::ordered_json j;
            auto number = [](double v) { return std::isfinite(v) ? nlohmann::ordered_json(v) : nlohmann::ordered_json(); };
            for (std::size_t i = 0; i < n_in; ++i) j[engine->input_name(i)] = number(row[i]);
            for (std::size_t o = 0; o < n_out; ++o) j[engine->output_name(o)] = number(out[o]);
            std::cout << j.dump() << '\n';
            continue;
        }
        line.clear();
        for (std::size_t i = 0; i < n_in; ++i) line += (i ? separator : "") + format_number(row[i]);
        for (std::size_t o = 0; o < n_out; ++o) line += separator + format_number(out[o]);
        std::cout << line << '\n';
    }
    return exit_ok;
}

} // namespace fuzzyc
