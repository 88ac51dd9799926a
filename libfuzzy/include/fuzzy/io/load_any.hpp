// SPDX-License-Identifier: MIT
#pragma once

// One entry point for every rule-file format fuzzyc reads.

#include <fuzzy/diagnostic.hpp>
#include <fuzzy/load.hpp>
#include <fuzzy/model/engine.hpp>
#include <fuzzy/source.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace fuzzy::io {

enum class Format : std::uint8_t { by_extension, fcl, json, fll, fis };

/// `fcl`, `json`, `fll`, `fis`; nullopt for anything else.
[[nodiscard]] std::optional<Format> parse_format(std::string_view name) noexcept;
[[nodiscard]] std::string_view format_name(Format format) noexcept;
/// By the file name's extension (case-insensitive); FCL when the extension is not known.
[[nodiscard]] Format format_of_path(std::string_view path) noexcept;

/// Reads a rule file of any format into a checked model. FCL goes through load_model with
/// `options` (its dialect, resolution and lint flags); JSON, FLL and FIS are read directly, hold
/// one engine, and get the model-level lint checks (semantic::lint) when `options.lint` is set.
/// A resolution in `options` overrides every output's. Diagnostics go to `sink`
/// (file-unreadable when the file cannot be read); nullopt on any error.
[[nodiscard]] std::optional<model::Library> load_any(const std::string& path, SourceManager& sources,
                                                     DiagnosticSink& sink, Format format = Format::by_extension,
                                                     const LoadOptions& options = {});

/// Same, for a file already in `sources`.
[[nodiscard]] std::optional<model::Library> load_any(const SourceFile& file, DiagnosticSink& sink,
                                                     Format format = Format::by_extension,
                                                     const LoadOptions& options = {});

} // namespace fuzzy::io
