// SPDX-License-Identifier: MIT
#include "eval_command.hpp"

#include <fuzzy/eval/evaluate.hpp>
#include <fuzzy/reload.hpp>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>
#include <thread>

namespace fuzzyc {

void setup_eval_command(CLI::App& app, int& exit_code) {
    const auto [command, options] =
        add_command<EvalOptions>(app, exit_code, "eval", run_eval, "evaluate a rule file on given inputs or on a table of inputs");
    command->footer("Examples:\n"
                    "  fuzzyc eval rules/tipper.fcl --set service=3 --set food=7\n"
                    "  fuzzyc eval SimpleDimmer.fcl --data SimpleDimmer.fld --dialect fuzzylite --resolution 200\n"
                    "  sensor-feed | fuzzyc eval rules/auv/depth.fcl --watch --data -   # edit the file meanwhile\n\n"
                    "TABLE: first line names the input variables (any order, extra columns ignored), then one\n"
                    "row of numbers per evaluation, separated by blanks, commas or tabs; '-' reads stdin.\n"
                    "--watch reloads FILE whenever it is saved; a broken edit prints its diagnostics to stderr and\n"
                    "the last good rules keep running. Rows come from stdin (--data -, or when --set does not give\n"
                    "every input) until it ends; otherwise the --set values or the --data file are evaluated again\n"
                    "after each reload until interrupted (Ctrl-C).\n"
                    "Exit status: 0 ok, 1 errors in the rule file or the table, 2 usage error, 3 unreadable file.");
    command->add_option("FILE", options->file, "rule file")->required();
    command->add_option("--data", options->data, "table of inputs (a file, or - for stdin)");
    command->add_option("--set", options->sets, "an input value, NAME=VALUE (repeatable; overrides the table)");
    add_input_options(*command, options->input);
    command->add_option("--format", options->format, "table (blank-separated), csv or json (one object per row)")
        ->check(CLI::IsMember({"table", "csv", "json"}));
    command->add_flag("--watch", options->watch,
                      "keep running: reload FILE when it changes; evaluate stdin rows as they come, or the --set "
                      "values (or --data file) again after each reload");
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

/// One row of numbers; prints a located error and returns nullopt when it is malformed.
std::optional<std::vector<double>> parse_row(const std::vector<std::pair<std::string_view, std::size_t>>& fields,
                                             std::size_t columns, const std::string& name, std::size_t number) {
    if (fields.size() != columns) {
        std::cerr << fmt::format("{}:{}:1: error: row has {} values but the header names {} columns\n", name, number,
                                 fields.size(), columns);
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
    return row;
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
        auto row = parse_row(fields, table.columns.size(), name, number);
        if (!row) return std::nullopt;
        table.rows.push_back(std::move(*row));
    }
    if (table.columns.empty()) {
        std::cerr << fmt::format("{}: error: the table is empty (its first line must name the inputs)\n", name);
        return std::nullopt;
    }
    return table;
}

namespace {

/// The --set values by input index; nullopt (after a message) on a malformed or unknown name.
std::optional<std::vector<std::optional<double>>> fixed_inputs(const fuzzy::CompiledEngine& engine,
                                                               const std::vector<std::string>& sets) {
    std::vector<std::optional<double>> fixed(engine.input_count());
    for (const auto& set : sets) {
        const auto eq = set.find('=');
        double value = 0;
        if (eq == std::string::npos || !parse_double(std::string_view(set).substr(eq + 1), value)) {
            std::cerr << fmt::format("fuzzyc: error: --set expects NAME=VALUE, got '{}'\n", set);
            return std::nullopt;
        }
        const auto name = set.substr(0, eq);
        const auto i = engine.find_input(name);
        if (!i) {
            std::cerr << fmt::format("fuzzyc: error: '{}' is not an input of '{}'\n", name, engine.name());
            return std::nullopt;
        }
        fixed[*i] = value;
    }
    return fixed;
}

/// Which table column feeds each input (or nullopt where --set gives it); nullopt after a message
/// when an input has neither.
std::optional<std::vector<std::optional<std::size_t>>> columns_of(const fuzzy::CompiledEngine& engine,
                                                                  const std::vector<std::string>& columns,
                                                                  const std::vector<std::optional<double>>& fixed,
                                                                  const std::string& table_name) {
    std::vector<std::optional<std::size_t>> column_of(engine.input_count());
    for (std::size_t c = 0; c < columns.size(); ++c)
        if (const auto i = engine.find_input(columns[c]); i && !column_of[*i]) column_of[*i] = c;
    for (std::size_t i = 0; i < engine.input_count(); ++i) {
        if (!column_of[i] && !fixed[i]) {
            std::cerr << fmt::format("fuzzyc: error: input '{}' is neither a column of '{}' nor given with --set\n",
                                     engine.input_name(i), table_name);
            return std::nullopt;
        }
    }
    return column_of;
}

std::vector<double> input_row(const std::vector<std::optional<double>>& fixed,
                              const std::vector<std::optional<std::size_t>>& column_of, const std::vector<double>& values) {
    std::vector<double> row(fixed.size());
    for (std::size_t i = 0; i < fixed.size(); ++i) row[i] = fixed[i] ? *fixed[i] : values[*column_of[i]];
    return row;
}

/// Writes the header and the rows of one output format.
class RowPrinter {
public:
    RowPrinter(std::string format) : format_(std::move(format)), separator_(format_ == "csv" ? "," : " ") {}

    void header(const fuzzy::CompiledEngine& engine) const {
        if (format_ == "json") return;
        std::string line;
        for (std::size_t i = 0; i < engine.input_count(); ++i) line += (line.empty() ? "" : separator_) + engine.input_name(i);
        for (std::size_t o = 0; o < engine.output_count(); ++o) line += (line.empty() ? "" : separator_) + engine.output_name(o);
        std::cout << line << '\n';
    }

    void row(const fuzzy::CompiledEngine& engine, const std::vector<double>& in, const std::vector<double>& out) {
        if (format_ == "json") {
            nlohmann::ordered_json j;
            auto number = [](double v) { return std::isfinite(v) ? nlohmann::ordered_json(v) : nlohmann::ordered_json(); };
            for (std::size_t i = 0; i < in.size(); ++i) j[engine.input_name(i)] = number(in[i]);
            for (std::size_t o = 0; o < out.size(); ++o) j[engine.output_name(o)] = number(out[o]);
            std::cout << j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) << '\n';
            return;
        }
        line_.clear();
        for (std::size_t i = 0; i < in.size(); ++i) line_ += (i ? separator_ : "") + format_value(in[i]);
        for (std::size_t o = 0; o < out.size(); ++o) line_ += (line_.empty() && o == 0 ? "" : separator_) + format_value(out[o]);
        std::cout << line_ << '\n';
    }

private:
    std::string format_;
    std::string separator_;
    std::string line_;
};

std::atomic<bool> interrupted{false};

void on_interrupt(int) { interrupted = true; }

/// `eval --watch`: the engine follows FILE; rows stream from stdin, or the fixed rows are
/// evaluated again after every reload.
int run_watch(const EvalOptions& options) {
    if (!options.input.from.empty() && fuzzy::io::parse_format(options.input.from) != fuzzy::io::format_of_path(options.file)) {
        std::cerr << "fuzzyc: error: --watch reads FILE by its extension; --from cannot override it\n";
        return exit_usage;
    }
    const std::string path = options.file;
    fuzzy::ReloadOptions reload;
    reload.load = to_load_options(options.input);
    reload.load.lint = false;
    reload.on_reload = [path](const fuzzy::ReloadEvent& e) {
        switch (e.status) {
        case fuzzy::ReloadStatus::reloaded:
        case fuzzy::ReloadStatus::interface_changed:
            std::cerr << fmt::format("fuzzyc: reloaded '{}'\n", path) << e.message;
            break;
        case fuzzy::ReloadStatus::failed:
            std::cerr << e.message
                      << fmt::format("fuzzyc: '{}' has errors; still running the last good rules\n", path);
            break;
        case fuzzy::ReloadStatus::interface_refused:
            std::cerr << e.message;
            break;
        }
    };
    std::string diagnostics;
    const auto rules = fuzzy::ReloadingEngine::open(path, reload, diagnostics);
    if (!rules) {
        std::cerr << diagnostics;
        return diagnostics.find("[file-unreadable]") != std::string::npos ? exit_io : exit_findings;
    }
    fuzzy::ReloadingEvaluator evaluator(*rules);
    const fuzzy::CompiledEngine& first = evaluator.engine();
    const auto fixed = fixed_inputs(first, options.sets);
    if (!fixed) return exit_usage;
    const bool all_set = std::all_of(fixed->begin(), fixed->end(), [](const auto& v) { return v.has_value(); });
    RowPrinter printer(options.format);
    std::vector<double> out(first.output_count());

    if (options.data == "-" || (options.data.empty() && !all_set)) {
        // Rows as they come: the first line names the columns, like a --data table.
        printer.header(first);
        std::cout.flush();
        std::vector<std::string> columns;
        std::optional<std::vector<std::optional<std::size_t>>> column_of;
        std::string line;
        std::size_t number = 0;
        int status = exit_ok;
        while (std::getline(std::cin, line)) {
            ++number;
            const auto fields = split_fields(line);
            if (fields.empty() || fields.front().first.front() == '#') continue;
            if (columns.empty()) {
                for (const auto& [field, at] : fields) columns.emplace_back(field);
                column_of = columns_of(first, columns, *fixed, "<stdin>");
                if (!column_of) return exit_findings;
                continue;
            }
            const auto values = parse_row(fields, columns.size(), "<stdin>", number);
            if (!values) {
                status = exit_findings; // a bad row is skipped; the session goes on
                continue;
            }
            evaluator.refresh();
            const auto in = input_row(*fixed, *column_of, *values);
            evaluator.evaluate(in, out);
            printer.row(evaluator.engine(), in, out);
            std::cout.flush();
        }
        return status;
    }

    // Fixed rows: the --set values, or the rows of a --data file, again after every reload.
    std::vector<std::vector<double>> rows;
    if (!options.data.empty()) {
        bool io_error = false;
        auto table = read_table(options.data, io_error);
        if (!table) return io_error ? exit_io : exit_findings;
        const auto column_of = columns_of(first, table->columns, *fixed, options.data);
        if (!column_of) return exit_findings;
        for (const auto& values : table->rows) rows.push_back(input_row(*fixed, *column_of, values));
    } else {
        std::vector<double> row;
        for (const auto& v : *fixed) row.push_back(*v);
        rows.push_back(std::move(row));
    }
    std::signal(SIGINT, on_interrupt);
    std::signal(SIGTERM, on_interrupt);
    printer.header(first);
    for (bool changed = true; !interrupted; changed = evaluator.refresh()) {
        if (changed) {
            for (const auto& in : rows) {
                evaluator.evaluate(in, out);
                printer.row(evaluator.engine(), in, out);
            }
            std::cout.flush();
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    return exit_ok;
}

} // namespace

int run_eval(const EvalOptions& options) {
    if (options.watch) return run_watch(options);
    fuzzy::SourceManager sources;
    int exit_code = exit_ok;
    auto engine = load_engine(options.file, options.input, sources, exit_code);
    if (!engine) return exit_code;

    const std::size_t n_in = engine->input_count();
    const auto fixed = fixed_inputs(*engine, options.sets);
    if (!fixed) return exit_usage;

    // One input row per table row, or a single row from --set.
    std::vector<std::vector<double>> rows;
    if (!options.data.empty()) {
        bool io_error = false;
        auto table = read_table(options.data, io_error);
        if (!table) return io_error ? exit_io : exit_findings;
        const auto column_of = columns_of(*engine, table->columns, *fixed, options.data);
        if (!column_of) return exit_findings;
        for (const auto& values : table->rows) rows.push_back(input_row(*fixed, *column_of, values));
    } else {
        std::vector<double> row(n_in);
        for (std::size_t i = 0; i < n_in; ++i) {
            if (!(*fixed)[i]) {
                std::cerr << fmt::format("fuzzyc: error: no value for input '{}' (use --set {}=VALUE or --data)\n",
                                         engine->input_name(i), engine->input_name(i));
                return exit_usage;
            }
            row[i] = *(*fixed)[i];
        }
        rows.push_back(std::move(row));
    }

    fuzzy::Workspace workspace(*engine);
    std::vector<double> out(engine->output_count());
    RowPrinter printer(options.format);
    printer.header(*engine);
    for (const auto& row : rows) {
        fuzzy::evaluate(*engine, row, out, workspace);
        printer.row(*engine, row, out);
    }
    return exit_ok;
}

} // namespace fuzzyc
