// SPDX-License-Identifier: MIT
#include <fuzzy/io/fis.hpp>
#include <fuzzy/io/fll.hpp>
#include <fuzzy/io/json.hpp>
#include <fuzzy/io/load_any.hpp>
#include <fuzzy/semantic/check.hpp>

#include "io/io_util.hpp"

#include <fmt/format.h>

#include <cctype>

namespace fuzzy::io {

std::optional<Format> parse_format(std::string_view name) noexcept {
    if (detail::is_case_insensitive_equal(name, "fcl")) return Format::fcl;
    if (detail::is_case_insensitive_equal(name, "json")) return Format::json;
    if (detail::is_case_insensitive_equal(name, "fll")) return Format::fll;
    if (detail::is_case_insensitive_equal(name, "fis")) return Format::fis;
    return std::nullopt;
}

std::string_view format_name(Format format) noexcept {
    switch (format) {
    case Format::by_extension: return "auto";
    case Format::fcl: return "fcl";
    case Format::json: return "json";
    case Format::fll: return "fll";
    case Format::fis: return "fis";
    }
    return "";
}

Format format_of_path(std::string_view path) noexcept {
    const auto dot = path.rfind('.');
    const auto slash = path.find_last_of("/\\");
    if (dot == std::string_view::npos || (slash != std::string_view::npos && dot < slash)) return Format::fcl;
    return parse_format(path.substr(dot + 1)).value_or(Format::fcl);
}

std::optional<model::Library> load_any(const SourceFile& file, DiagnosticSink& sink, Format format,
                                       const LoadOptions& options) {
    if (format == Format::by_extension) format = format_of_path(file.path());
    if (format == Format::fcl) return load_model(file, sink, options);
    std::optional<model::Engine> engine;
    switch (format) {
    case Format::json: engine = from_json(file, sink); break;
    case Format::fll: engine = from_fll(file, sink); break;
    case Format::fis: engine = from_fis(file, sink); break;
    default: break;
    }
    if (!engine) return std::nullopt;
    if (options.lint) {
        semantic::CheckOptions lint_options;
        lint_options.lint = true;
        semantic::lint(*engine, sink, lint_options);
    }
    if (options.resolution != 0)
        for (auto& v : engine->variables) v.resolution = options.resolution;
    model::Library library;
    library.engines.push_back(std::move(*engine));
    return library;
}

std::optional<model::Library> load_any(const std::string& path, SourceManager& sources, DiagnosticSink& sink,
                                       Format format, const LoadOptions& options) {
    const SourceFile* file = sources.load(path);
    if (file == nullptr) {
        sink.report(make_diagnostic(DiagId::file_unreadable, {}, fmt::format("cannot read '{}'", path)));
        return std::nullopt;
    }
    return load_any(*file, sink, format, options);
}

} // namespace fuzzy::io
