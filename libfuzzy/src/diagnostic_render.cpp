// SPDX-License-Identifier: MIT
#include <fuzzy/diagnostic_render.hpp>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <ostream>
#include <vector>

namespace fuzzy {
namespace {

std::string_view severity_word(Severity s) noexcept {
    switch (s) {
    case Severity::note: return "note";
    case Severity::warning: return "warning";
    case Severity::error: return "error";
    }
    return "error";
}

// Prints `FILE:L:C: sev: message [name]`, the source line and a caret with tildes under the span.
void render_one(std::ostream& out, const SourceManager& sources, const SourceSpan& span, Severity severity,
                std::string_view message, std::string_view name, const RenderOptions& options) {
    const SourceFile* file = span.is_valid() ? sources.get(span.file) : nullptr;
    if (file == nullptr) {
        out << fmt::format("fuzzyc: {}: {}", severity_word(severity), message);
    } else if (span.begin == 0 && span.end == 0 && file->text().empty()) {
        out << fmt::format("{}: {}: {}", file->path(), severity_word(severity), message);
    } else {
        const LineColumn lc = file->line_column(span.begin);
        out << fmt::format("{}:{}:{}: {}: {}", file->path(), lc.line, lc.column, severity_word(severity), message);
    }
    if (!name.empty()) out << " [" << name << ']';
    out << '\n';
    if (!options.show_source_line || file == nullptr) return;
    const LineColumn lc = file->line_column(span.begin);
    std::string_view line = file->line_text(lc.line);
    if (line.empty() && span.size() == 0) return;
    // Very long lines (generated files) are quoted as a window around the column, so one
    // diagnostic never prints megabytes.
    constexpr std::uint32_t max_quoted = 200;
    std::uint32_t column = lc.column;
    std::string prefix, suffix;
    if (line.size() > max_quoted) {
        const std::uint32_t start = column > 81 ? column - 81 : 0;
        const std::uint32_t length = std::min<std::uint32_t>(max_quoted, static_cast<std::uint32_t>(line.size()) - start);
        if (start > 0) prefix = "...";
        if (start + length < line.size()) suffix = "...";
        line = line.substr(start, length);
        column = column - start + static_cast<std::uint32_t>(prefix.size());
    }
    const std::string number = fmt::format("{:>5}", lc.line);
    out << number << " | " << prefix << line << suffix << '\n';
    std::string marker(number.size(), ' ');
    marker += " | ";
    marker += std::string(prefix.size(), ' ');
    for (std::uint32_t i = static_cast<std::uint32_t>(prefix.size()) + 1; i < column && i - 1 - prefix.size() < line.size(); ++i)
        marker += line[i - 1 - prefix.size()] == '\t' ? '\t' : ' ';
    marker += '^';
    // Tildes until the end of the span or of the quoted line, whichever comes first.
    const std::uint32_t line_end_col = static_cast<std::uint32_t>(line.size() + prefix.size()) + 1;
    const std::uint32_t span_cols = span.size() > 0 ? span.size() : 1;
    const std::uint32_t end_col = std::min(column + span_cols, line_end_col);
    for (std::uint32_t c = column + 1; c < end_col; ++c) marker += '~';
    out << marker << '\n';
}

} // namespace

void render_text(std::ostream& out, const std::vector<Diagnostic>& diagnostics, const SourceManager& sources,
                 const RenderOptions& options) {
    const bool has_primary_error = std::any_of(diagnostics.begin(), diagnostics.end(), [](const Diagnostic& d) {
        return d.severity == Severity::error && !d.follow_on;
    });
    const Diagnostic* previous = nullptr;
    // At most this many warnings of one kind are printed; the rest are counted in a closing note.
    constexpr std::size_t max_per_kind = 100;
    std::vector<std::size_t> shown(static_cast<std::size_t>(DiagId::count_), 0);
    for (const auto& d : diagnostics) {
        if (options.hide_follow_on && d.follow_on && has_primary_error) continue;
        if (previous != nullptr && previous->span == d.span && previous->message == d.message) continue;
        if (d.severity == Severity::warning && ++shown[static_cast<std::size_t>(d.id)] > max_per_kind) continue;
        render_one(out, sources, d.span, d.severity, d.message, diag_name(d.id), options);
        for (const auto& note : d.notes) {
            render_one(out, sources, note.span.is_valid() ? note.span : d.span, Severity::note, note.message, {},
                       options);
        }
        previous = &d;
    }
    for (std::size_t id = 0; id < shown.size(); ++id) {
        if (shown[id] > max_per_kind)
            out << fmt::format("fuzzyc: note: {} more '{}' warnings not shown\n", shown[id] - max_per_kind,
                               diag_name(static_cast<DiagId>(id)));
    }
}

std::string render_json(const std::vector<Diagnostic>& diagnostics, const SourceManager& sources) {
    auto locate = [&](const SourceSpan& span, nlohmann::json& j) {
        const SourceFile* file = span.is_valid() ? sources.get(span.file) : nullptr;
        j["file"] = file ? file->path() : "";
        if (file) {
            const LineColumn b = file->line_column(span.begin);
            const LineColumn e = file->line_column(span.end);
            j["line"] = b.line;
            j["column"] = b.column;
            j["end_line"] = e.line;
            j["end_column"] = e.column;
        }
    };
    nlohmann::json all = nlohmann::json::array();
    for (const auto& d : diagnostics) {
        nlohmann::json j;
        locate(d.span, j);
        j["severity"] = severity_word(d.severity);
        j["code"] = diag_name(d.id);
        j["message"] = d.message;
        j["follow_on"] = d.follow_on;
        nlohmann::json notes = nlohmann::json::array();
        for (const auto& note : d.notes) {
            nlohmann::json n;
            locate(note.span, n);
            n["message"] = note.message;
            notes.push_back(std::move(n));
        }
        j["notes"] = std::move(notes);
        if (d.fix) {
            nlohmann::json f;
            locate(d.fix->span, f);
            f["replacement"] = d.fix->replacement;
            j["fix"] = std::move(f);
        }
        all.push_back(std::move(j));
    }
    // names and quoted text come from the file: bytes that are not UTF-8 become U+FFFD, never a throw
    return all.dump(2, ' ', false, nlohmann::json::error_handler_t::replace);
}

} // namespace fuzzy
