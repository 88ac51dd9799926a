// SPDX-License-Identifier: MIT
#pragma once

// `fuzzyc fmt`: canonical FCL layout of a parsed rule file. The formatter changes layout only —
// numbers, shape keywords and expressions are copied from the source text — and keeps every
// comment (before the statement that follows it, or after its statement on the same line; a
// comment inside a statement, e.g. between a term's points, goes right after it on its line).

#include <fuzzy/source.hpp>
#include <fuzzy/syntax/ast.hpp>

#include <string>

namespace fuzzy::io {

/// The formatted text of `document`, which was parsed from `file` (upper-case keywords, one
/// statement per line, 4-space indentation, aligned TERM names and rule tables). Idempotent.
[[nodiscard]] std::string format_fcl(const syntax::Document& document, const SourceFile& file);

} // namespace fuzzy::io
