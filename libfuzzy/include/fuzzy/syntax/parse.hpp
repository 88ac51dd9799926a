// SPDX-License-Identifier: MIT
#pragma once

#include <fuzzy/diagnostic.hpp>
#include <fuzzy/source.hpp>
#include <fuzzy/syntax/ast.hpp>

#include <optional>

namespace fuzzy::syntax {

struct ParseOptions {
    std::uint32_t max_nesting_depth = 64;      ///< parentheses in conditions and expressions
    std::uint64_t max_file_bytes = 64u << 20;  ///< larger files are refused with file-too-large
};

/// Parses a rule file of any supported FCL dialect. Reports every syntax error it can find
/// (recovering at the next block or statement) into `sink`; returns nullopt if any error was
/// reported. Thread-safe; never throws on bad input.
[[nodiscard]] std::optional<Document> parse(const SourceFile& file, DiagnosticSink& sink,
                                            const ParseOptions& options = {});

} // namespace fuzzy::syntax
