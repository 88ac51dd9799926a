// SPDX-License-Identifier: MIT
#pragma once

// The model as JSON (schema: docs/json-schema.json). Every field of the model except source
// spans survives a round trip: from_json_text(to_json_text(e)) is structurally equal to e.

#include <fuzzy/diagnostic.hpp>
#include <fuzzy/model/engine.hpp>
#include <fuzzy/source.hpp>

#include <optional>
#include <string>
#include <string_view>

namespace fuzzy::io {

/// Pretty-printed JSON text of one engine (2-space indentation, trailing newline).
/// Non-finite numbers are written as the strings "nan", "inf" and "-inf".
[[nodiscard]] std::string to_json_text(const model::Engine& engine);

/// Reads an engine; malformed JSON or values that break the schema are reported to `sink`
/// (with the JSON pointer of the offending value) and give nullopt.
[[nodiscard]] std::optional<model::Engine> from_json_text(std::string_view text, DiagnosticSink& sink);

/// Same, with diagnostics located in `file` (a JSON syntax error points at its byte).
[[nodiscard]] std::optional<model::Engine> from_json(const SourceFile& file, DiagnosticSink& sink);

} // namespace fuzzy::io
