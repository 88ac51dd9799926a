// SPDX-License-Identifier: MIT
#pragma once

// What the grammar shares with the code that runs it: the iterator and context types (X3's
// config.hpp) and the per-parse state reached from semantic actions and error handlers.

#include <fuzzy/diagnostic.hpp>
#include <fuzzy/source.hpp>
#include <fuzzy/syntax/parse.hpp>

#include <boost/spirit/home/x3.hpp>

#include <cstdint>
#include <functional>
#include <set>
#include <string>
#include <string_view>
#include <utility>

namespace fuzzy::syntax::parser {

namespace x3 = boost::spirit::x3;

/// The grammar reads the prepared text (comments blanked, offsets unchanged).
using iterator_type = const char*;

/// Everything one parse needs besides the text; reached through `x3::get<state_tag>(ctx)`.
class ParserState {
public:
    ParserState(const SourceFile& file, std::string_view prepared, DiagnosticSink& sink,
                const ParseOptions& options)
        : file_(file), text_(prepared), sink_(sink), options_(options) {}

    [[nodiscard]] FileId file() const noexcept { return file_.id(); }
    [[nodiscard]] const char* begin() const noexcept { return text_.data(); }
    [[nodiscard]] const char* end() const noexcept { return text_.data() + text_.size(); }
    [[nodiscard]] std::uint32_t offset(const char* it) const noexcept {
        return static_cast<std::uint32_t>(it - text_.data());
    }
    [[nodiscard]] SourceSpan span(const char* first, const char* last) const noexcept {
        return SourceSpan{file_.id(), offset(first), offset(last)};
    }
    /// The original text (with its comments) of a span.
    [[nodiscard]] std::string_view original(const SourceSpan& span) const noexcept {
        return file_.slice(span);
    }
    [[nodiscard]] const ParseOptions& options() const noexcept { return options_; }

    /// Reports once per (diagnostic, position): backtracking may visit a token twice. After
    /// `error_limit` errors the rest are dropped, so hostile input cannot flood the sink.
    void report(DiagId id, SourceSpan span, std::string message);
    void report(Diagnostic diagnostic);
    [[nodiscard]] std::size_t error_count() const noexcept { return errors_; }
    [[nodiscard]] bool gave_up() const noexcept { return errors_ >= error_limit; }

    /// Reports a failed expectation; `which` is "what\x1fnoun" (see primitives.hpp) or the
    /// nesting marker.
    void report_expected(const char* where, const std::string& which);

    /// The span of the token that starts at or after `it` (end of file: an empty span there).
    [[nodiscard]] SourceSpan token_at(const char* it) const noexcept;
    [[nodiscard]] std::string_view token_text(const SourceSpan& span) const noexcept {
        return text_.substr(span.begin, span.size());
    }
    /// At a keyword that starts a statement or a block (`it` at a token start).
    [[nodiscard]] bool at_statement_start(const char* it) const noexcept;
    /// At a keyword that starts or ends a block, or at the end.
    [[nodiscard]] bool at_block_keyword(const char* it) const noexcept;
    /// At FUNCTION_BLOCK, END_FUNCTION_BLOCK or the end.
    [[nodiscard]] bool at_function_block_boundary(const char* it) const noexcept;
    /// The text of the token that ends at or before `it`, for "after 'cold'" in messages.
    [[nodiscard]] std::string_view token_before(const char* it) const noexcept;
    /// Where to resume after an error at `it`: just past the next `;`, or at the next keyword
    /// that starts a statement or block. Always beyond `it` unless `it` is the end.
    [[nodiscard]] const char* statement_sync(const char* it) const noexcept;
    /// Like statement_sync, but only stops before a keyword that starts a block (or
    /// END_FUNCTION_BLOCK).
    [[nodiscard]] const char* block_sync(const char* it) const noexcept;
    /// Just past the next END_RULETABLE, or before the next RULETABLE or block keyword.
    [[nodiscard]] const char* table_sync(const char* it) const noexcept;
    /// The next FUNCTION_BLOCK keyword, or the end.
    [[nodiscard]] const char* function_block_sync(const char* it) const noexcept;

    std::uint32_t depth = 0;     ///< current parenthesis nesting
    std::uint32_t chain_operators = 0; ///< binary operators in the current expression chain
    static constexpr std::uint32_t max_chain_operators = 500;
    std::string rule_label;      ///< label of the rule being parsed, for "in rule 3"

    static constexpr std::size_t error_limit = 100;

private:
    const SourceFile& file_;
    std::string_view text_;
    DiagnosticSink& sink_;
    const ParseOptions& options_;
    std::set<std::pair<std::uint16_t, std::uint32_t>> reported_;
    std::size_t errors_ = 0;
};

struct state_tag;

using skipper_type = x3::ascii::space_type;
using phrase_context_type = x3::phrase_parse_context<skipper_type>::type;
using context_type = x3::context<state_tag, std::reference_wrapper<ParserState>, phrase_context_type>;

/// True for the words the grammar reserves (case-insensitive): they never parse as names.
[[nodiscard]] bool is_reserved_word(std::string_view word) noexcept;
/// True for the keywords a statement or block starts with (where recovery resumes).
[[nodiscard]] bool is_statement_keyword(std::string_view word) noexcept;
[[nodiscard]] bool is_block_keyword(std::string_view word) noexcept;
[[nodiscard]] bool iequals(std::string_view a, std::string_view b) noexcept;

[[nodiscard]] inline bool is_word_start(char c) noexcept {
    return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || c == '_';
}
[[nodiscard]] inline bool is_word_char(char c) noexcept {
    return is_word_start(c) || (c >= '0' && c <= '9');
}
[[nodiscard]] inline bool is_digit(char c) noexcept { return c >= '0' && c <= '9'; }
[[nodiscard]] inline bool is_blank(char c) noexcept {
    return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f';
}

} // namespace fuzzy::syntax::parser
