// SPDX-License-Identifier: MIT
// The only translation unit that instantiates the grammar.

#include "syntax/grammar_def.hpp"

namespace fuzzy::syntax::parser {
BOOST_SPIRIT_INSTANTIATE(document_type, iterator_type, context_type)
} // namespace fuzzy::syntax::parser

namespace fuzzy::syntax {
const parser::document_type& document_grammar() { return parser::document; }
} // namespace fuzzy::syntax
