// SPDX-License-Identifier: MIT
#pragma once

// fuzzylite language (FLL): `Engine:`, `InputVariable:`, `OutputVariable:`, `RuleBlock:` sections
// of `key: value` lines, as fuzzylite 6 reads and writes them.

#include <fuzzy/diagnostic.hpp>
#include <fuzzy/model/engine.hpp>
#include <fuzzy/source.hpp>

#include <optional>
#include <string>

namespace fuzzy::io {

/// Writes FLL. Constructs FLL cannot express are `not-expressible` errors in `sink`.
/// Exact integral defuzzifiers (resolution 0) are written without a resolution, so fuzzylite
/// uses its default and fuzzyc reads them back as exact.
[[nodiscard]] std::string to_fll(const model::Engine& engine, DiagnosticSink& sink);

/// Reads FLL into a model; errors are located (file:line:col) in `sink`; nullopt on any error.
[[nodiscard]] std::optional<model::Engine> from_fll(const SourceFile& file, DiagnosticSink& sink);

} // namespace fuzzy::io
