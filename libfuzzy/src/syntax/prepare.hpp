// SPDX-License-Identifier: MIT
#pragma once

// Before the grammar runs: refuse files that are empty, binary or too large, collect comments,
// and blank comments, a byte-order mark and invalid characters with spaces so the grammar sees
// only tokens and whitespace while every byte offset stays that of the original file.

#include <fuzzy/diagnostic.hpp>
#include <fuzzy/source.hpp>
#include <fuzzy/syntax/ast.hpp>
#include <fuzzy/syntax/parse.hpp>

#include <optional>
#include <string>
#include <vector>

namespace fuzzy::syntax::parser {

struct PreparedText {
    std::string text;              ///< same length as the file
    std::vector<Comment> comments;
    bool had_errors = false;       ///< errors were reported, but parsing can still go on
};

/// nullopt when the file cannot be parsed at all (the reason has been reported).
[[nodiscard]] std::optional<PreparedText> prepare(const SourceFile& file, DiagnosticSink& sink,
                                                  const ParseOptions& options);

} // namespace fuzzy::syntax::parser
