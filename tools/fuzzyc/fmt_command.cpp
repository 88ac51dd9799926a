// SPDX-License-Identifier: MIT
#include "fmt_command.hpp"

#include <fuzzy/io/fcl.hpp>
#include <fuzzy/io/format.hpp>
#include <fuzzy/syntax/parse.hpp>

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

namespace fuzzyc {

namespace {

std::vector<std::string> split_lines(const std::string& text) {
    std::vector<std::string> lines;
    std::size_t start = 0;
    while (start < text.size()) {
        const auto nl = text.find('\n', start);
        if (nl == std::string::npos) {
            lines.push_back(text.substr(start));
            break;
        }
        lines.push_back(text.substr(start, nl - start));
        start = nl + 1;
    }
    return lines;
}

} // namespace

std::string unified_diff(const std::string& before, const std::string& after, const std::string& old_name,
                         const std::string& new_name) {
    if (before == after) return {};
    const auto a = split_lines(before);
    const auto b = split_lines(after);
    const std::size_t n = a.size(), m = b.size();
    // lcs[i][j]: length of the LCS of a[i..] and b[j..]
    std::vector<std::vector<std::uint32_t>> lcs(n + 1, std::vector<std::uint32_t>(m + 1, 0));
    for (std::size_t i = n; i-- > 0;)
        for (std::size_t j = m; j-- > 0;)
            lcs[i][j] = a[i] == b[j] ? lcs[i + 1][j + 1] + 1 : std::max(lcs[i + 1][j], lcs[i][j + 1]);
    struct Op {
        char kind; // ' ', '-', '+'
        std::size_t a, b; // line indexes before the op
    };
    std::vector<Op> ops;
    std::size_t i = 0, j = 0;
    while (i < n || j < m) {
        if (i < n && j < m && a[i] == b[j]) ops.push_back({' ', i++, j++});
        else if (i < n && (j == m || lcs[i + 1][j] >= lcs[i][j + 1])) ops.push_back({'-', i++, j});
        else ops.push_back({'+', i, j++});
    }
    std::ostringstream out;
    out << "--- " << old_name << "\n+++ " << new_name << "\n";
    constexpr std::size_t context = 3;
    std::size_t k = 0;
    while (k < ops.size()) {
        if (ops[k].kind == ' ') {
            ++k;
            continue;
        }
        // a hunk: from `context` lines before this change to `context` lines after the last change
        // that is at most 2*context unchanged lines away
        std::size_t first = k >= context ? k - context : 0;
        std::size_t last = k;
        std::size_t scan = k;
        while (scan < ops.size()) {
            if (ops[scan].kind != ' ') {
                last = scan;
                ++scan;
                continue;
            }
            std::size_t run = scan;
            while (run < ops.size() && ops[run].kind == ' ') ++run;
            if (run == ops.size() || run - scan > 2 * context) break;
            scan = run;
        }
        const std::size_t end = std::min(ops.size(), last + 1 + context);
        std::size_t a_count = 0, b_count = 0;
        for (std::size_t x = first; x < end; ++x) {
            if (ops[x].kind != '+') ++a_count;
            if (ops[x].kind != '-') ++b_count;
        }
        const std::size_t a_start = a_count ? ops[first].a + 1 : ops[first].a;
        const std::size_t b_start = b_count ? ops[first].b + 1 : ops[first].b;
        out << "@@ -" << a_start << ',' << a_count << " +" << b_start << ',' << b_count << " @@\n";
        for (std::size_t x = first; x < end; ++x) {
            const auto& op = ops[x];
            out << op.kind << (op.kind == '+' ? b[op.b] : a[op.a]) << '\n';
        }
        k = end;
    }
    return out.str();
}

void setup_fmt_command(CLI::App& app, int& exit_code) {
    const auto [command, options] =
        add_command<FmtOptions>(app, exit_code, "fmt", run_fmt, "format rule files in the canonical IEC FCL layout (JSON, FLL, FIS to stdout as FCL)");
    command->footer("Example:\n  fuzzyc fmt rules/tipper.fcl            # formatted text to stdout\n"
                    "  fuzzyc fmt --check rules/*.fcl         # diff and exit 1 when not formatted\n"
                    "  fuzzyc fmt --write rules/auv/*.fcl     # rewrite in place\n\n"
                    "Layout only: keywords upper case, one statement per line, 4-space indentation,\n"
                    "aligned TERM names and rule tables; numbers, shapes and comments are kept as written.\n\n"
                    "JSON, FLL and FIS files (by extension, or --from) are written to stdout as canonical FCL;\n"
                    "--write and --check refuse them, since the result would change the file's format.\n\n"
                    "Exit status: 0 formatted (or written), 1 --check found unformatted files or a file has\n"
                    "errors, 2 usage error (--write or --check on a non-FCL file), 3 a file could not be read.");
    command->add_option("FILE", options->files, "rule files (FCL; JSON, FLL and FIS to stdout as FCL)")->required();
    command->add_option("--from", options->from, "format of the files, overriding their extension (.fcl .json .fll .fis)")
        ->check(CLI::IsMember({"fcl", "json", "fll", "fis"}));
    auto* check = command->add_flag("--check", options->check,
                                     "do not write: print a diff and exit 1 when a file is not formatted");
    command->add_flag("--write", options->write, "rewrite the files in place")->excludes(check);
}

namespace {

/// fmt of a JSON, FLL or FIS file: its model as canonical IEC FCL on stdout. Nothing is written
/// in place, and there is no FCL layout to check.
int format_model(const std::string& path, fuzzy::io::Format format, const FmtOptions& options,
                 fuzzy::SourceManager& sources) {
    const auto name = fuzzy::io::format_name(format);
    std::string upper(name);
    for (char& c : upper) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    if (options.write || options.check) {
        std::cerr << fmt::format("fuzzyc: error: '{}' is {}, not FCL: {} would {} (its canonical FCL goes to "
                                 "stdout without {}: 'fuzzyc fmt {} > NAME.fcl')\n",
                                 path, upper, options.write ? "--write" : "--check",
                                 options.write ? "replace it with FCL" : "compare it with FCL",
                                 options.write ? "--write" : "--check", path);
        return exit_usage;
    }
    fuzzy::DiagnosticBag bag;
    fuzzy::LoadOptions load;
    load.lint = false;
    const auto library = fuzzy::io::load_any(path, sources, bag, format, load);
    if (!library) {
        print_diagnostics(bag.diagnostics(), sources);
        return has_io_error(bag.diagnostics()) ? exit_io : exit_findings;
    }
    fuzzy::DiagnosticBag out;
    const std::string text = fuzzy::io::to_fcl(*library, fuzzy::io::FclWriteOptions{}, out);
    print_diagnostics(out.diagnostics(), sources);
    if (out.has_errors()) return exit_findings; // canonical FCL expresses every model; kept for safety
    // The writer's FCL, laid out by the formatter: the same text `fmt` gives for that FCL file.
    const fuzzy::SourceFile& written = sources.add(path + " (as FCL)", text);
    fuzzy::DiagnosticBag reparse;
    const auto document = fuzzy::syntax::parse(written, reparse);
    std::cout << (document && !reparse.has_errors() ? fuzzy::io::format_fcl(*document, written) : text);
    return exit_ok;
}

} // namespace

int run_fmt(const FmtOptions& options) {
    fuzzy::SourceManager sources;
    int status = exit_ok;
    for (const auto& path : options.files) {
        const auto format = options.from.empty() ? fuzzy::io::format_of_path(path)
                                                 : fuzzy::io::parse_format(options.from).value_or(fuzzy::io::Format::fcl);
        if (format != fuzzy::io::Format::fcl) {
            status = std::max(status, format_model(path, format, options, sources));
            continue;
        }
        const fuzzy::SourceFile* file = sources.load(path);
        if (file == nullptr) {
            std::cerr << fmt::format("fuzzyc: error: cannot read '{}'\n", path);
            status = exit_io;
            continue;
        }
        fuzzy::DiagnosticBag bag;
        const auto document = fuzzy::syntax::parse(*file, bag);
        if (!document || bag.has_errors()) {
            print_diagnostics(bag.diagnostics(), sources);
            if (status == exit_ok) status = exit_findings;
            continue;
        }
        const std::string formatted = fuzzy::io::format_fcl(*document, *file);
        if (options.check) {
            const auto diff = unified_diff(file->text(), formatted, path, path + " (formatted)");
            if (!diff.empty()) {
                std::cout << diff;
                if (status == exit_ok) status = exit_findings;
            }
        } else if (options.write) {
            if (formatted == file->text()) continue;
            std::ofstream out(path, std::ios::binary | std::ios::trunc);
            out << formatted;
            if (!out) {
                std::cerr << fmt::format("fuzzyc: error: cannot write '{}'\n", path);
                status = exit_io;
            }
        } else {
            std::cout << formatted;
        }
    }
    return status;
}

} // namespace fuzzyc
