// SPDX-License-Identifier: MIT
#pragma once

// The public face of the grammar (X3's rexpr_full layout): the start rule, defined in
// grammar_def.hpp and instantiated once, in grammar.cpp.

#include "syntax/parser_state.hpp"

#include <fuzzy/syntax/ast.hpp>

namespace fuzzy::syntax::parser {

struct document_class;
using document_type = x3::rule<document_class, Document>;
BOOST_SPIRIT_DECLARE(document_type)

} // namespace fuzzy::syntax::parser

namespace fuzzy::syntax {
/// The start rule: a whole rule file.
[[nodiscard]] const parser::document_type& document_grammar();
} // namespace fuzzy::syntax
