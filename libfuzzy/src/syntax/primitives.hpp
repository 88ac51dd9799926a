// SPDX-License-Identifier: MIT
#pragma once

// The grammar's own X3 primitives: tokens (keywords, names, numbers) that record byte-offset spans,
// and the directives that carry our error reporting (expect, soft, missing, junk, guarded, spanned).
// Every message here is in the user's words; X3 rule names never reach the user.

#include "syntax/parser_state.hpp"

#include <fuzzy/syntax/ast.hpp>

#include <array>
#include <charconv>
#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>

namespace fuzzy::syntax::parser {

template <typename Context>
ParserState& state_of(const Context& context) {
    return x3::get<state_tag>(context).get();
}

template <typename Value, typename Attribute>
void store(Value&& value, Attribute& attribute) {
    if constexpr (!std::is_same_v<Attribute, x3::unused_type>) {
        attribute = std::forward<Value>(value);
    }
}

/// What every primitive here declares to X3: its attribute (x3::unused_type for none).
template <typename Derived, typename Attribute>
struct primitive_parser : x3::parser<Derived> {
    using attribute_type = Attribute;
    static bool const has_attribute = !std::is_same_v<Attribute, x3::unused_type>;
};

inline std::string_view text_of(const char* first, const char* end) noexcept {
    return {first, static_cast<std::size_t>(end - first)};
}

inline const char* scan_word(const char* it, const char* last) noexcept {
    while (it != last && is_word_char(*it)) ++it;
    return it;
}

/// Stores [first, end) as an Identifier with its span and moves `first` past it.
template <typename It, typename Ctx, typename Attr>
bool take_word(It& first, const It end, const Ctx& context, Attr& attr) {
    store(Identifier{std::string(first, end), state_of(context).span(first, end)}, attr);
    first = end;
    return true;
}

/// The message text an expectation carries through x3::expectation_failure::which().
/// `noun` may be "" ("after 'x'"), a noun ("after term name 'x'"), "@rule" ("in rule 3") or
/// "@rule_after" ("after 'x' in rule 3"); the handler formats it (see ParserState::expected()).
inline constexpr char nesting_marker[] = "\x01nesting";
inline constexpr char chain_marker[] = "\x01chain";
inline constexpr char field_separator = '\x1f';

// ---------------------------------------------------------------------------------------------
// Tokens

/// A case-insensitive keyword that ends at a word boundary. Its attribute is the keyword as
/// written, with its span.
struct keyword_parser : primitive_parser<keyword_parser, Identifier> {
    std::array<std::string_view, 5> words{};
    template <typename... Words>
    constexpr explicit keyword_parser(Words... w) : words{std::string_view(w)...} {}

    [[nodiscard]] bool matches(std::string_view text) const noexcept {
        for (std::string_view w : words) {
            if (!w.empty() && iequals(text, w)) return true;
        }
        return false;
    }

    template <typename It, typename Ctx, typename RCtx, typename Attr>
    bool parse(It& first, const It& last, const Ctx& context, RCtx&, Attr& attr) const {
        x3::skip_over(first, last, context);
        const It end = scan_word(first, last);
        if (end == first || !matches(text_of(first, end))) {
            return false;
        }
        return take_word(first, end, context, attr);
    }
};

/// `kw("AND", "OR")`: any one of up to five keywords.
template <typename... Words>
constexpr keyword_parser kw(Words... words) { return keyword_parser{words...}; }

/// `RULE`, also glued to its number (`RULE1`, IEC Annex D): the attribute holds the glued number
/// (empty text when there is none).
struct rule_keyword_parser : primitive_parser<rule_keyword_parser, Identifier> {
    template <typename It, typename Ctx, typename RCtx, typename Attr>
    bool parse(It& first, const It& last, const Ctx& context, RCtx&, Attr& attr) const {
        x3::skip_over(first, last, context);
        const It end = scan_word(first, last);
        if (end - first < 4 || !iequals(std::string_view(first, 4), "RULE")) return false;
        Identifier label;
        for (It p = first + 4; p != end; ++p) {
            if (!is_digit(*p)) return false;
        }
        if (end - first > 4) label = Identifier{std::string(first + 4, end), state_of(context).span(first + 4, end)};
        store(std::move(label), attr);
        first = end;
        return true;
    }
};

/// A name: `[A-Za-z_][A-Za-z0-9_]*`, not a reserved word. A dotted name (`color.brown`, a struct
/// member in IEC Annex D) is accepted with a warning.
struct name_parser : primitive_parser<name_parser, Identifier> {
    template <typename It, typename Ctx, typename RCtx, typename Attr>
    bool parse(It& first, const It& last, const Ctx& context, RCtx&, Attr& attr) const {
        x3::skip_over(first, last, context);
        if (first == last || !is_word_start(*first)) return false;
        It end = scan_word(first, last);
        if (is_reserved_word(text_of(first, end))) return false;
        bool dotted = false;
        while (end != last && *end == '.' && end + 1 != last && is_word_start(end[1])) {
            end = scan_word(end + 1, last);
            dotted = true;
        }
        if (dotted) {
            ParserState& state = state_of(context);
            state.report(DiagId::dotted_identifier, state.span(first, end),
                         "dotted name '" + std::string(first, end) + "' is an extension of IEC 61131-7 (a structure member)");
        }
        return take_word(first, end, context, attr);
    }
};

/// Any word, reserved or not (setting values such as `RANGE` in `LOCK : RANGE`, type names).
struct word_parser : primitive_parser<word_parser, Identifier> {
    template <typename It, typename Ctx, typename RCtx, typename Attr>
    bool parse(It& first, const It& last, const Ctx& context, RCtx&, Attr& attr) const {
        x3::skip_over(first, last, context);
        if (first == last || !is_word_start(*first)) return false;
        return take_word(first, scan_word(first, last), context, attr);
    }
};

/// A rule or rule-table label: a name or a number (`RULE 1 :`, `RULE r1 :`, `RULE 1.5 :`).
struct label_parser : primitive_parser<label_parser, Identifier> {
    template <typename It, typename Ctx, typename RCtx, typename Attr>
    bool parse(It& first, const It& last, const Ctx& context, RCtx&, Attr& attr) const {
        x3::skip_over(first, last, context);
        It end = first;
        while (end != last && (is_word_char(*end) || (*end == '.' && end != first && end + 1 != last && is_word_char(end[1])))) ++end;
        if (end == first) return false;
        if (is_reserved_word(text_of(first, end))) return false;
        return take_word(first, end, context, attr);
    }
};

/// A number in IEC 61131-3 REAL form (digits may be grouped with `_`), also `.5`, `5.`, `nan`,
/// `inf` and, when signed, a leading `+` or `-` glued to it. `0..10` reads as `0`, `..`, `10`.
struct number_parser : primitive_parser<number_parser, Number> {
    bool is_signed = true;
    constexpr explicit number_parser(bool signed_) : is_signed(signed_) {}

    static const char* digits(const char* p, const char* last) noexcept {
        if (p == last || !is_digit(*p)) return p;
        ++p;
        while (p != last) {
            if (is_digit(*p)) {
                ++p;
            } else if (*p == '_' && p + 1 != last && is_digit(p[1])) {
                p += 2;
            } else {
                break;
            }
        }
        return p;
    }

    template <typename It, typename Ctx, typename RCtx, typename Attr>
    bool parse(It& first, const It& last, const Ctx& context, RCtx&, Attr& attr) const {
        x3::skip_over(first, last, context);
        It p = first;
        bool negative = false;
        if (is_signed && p != last && (*p == '+' || *p == '-')) {
            negative = *p == '-';
            ++p;
        }
        ParserState& state = state_of(context);
        double value = 0.0;
        if (p != last && is_word_start(*p)) {
            const It end = scan_word(p, last);
            const std::string_view word = text_of(p, end);
            if (iequals(word, "nan")) {
                value = std::numeric_limits<double>::quiet_NaN();
            } else if (iequals(word, "inf") || iequals(word, "infinity")) {
                value = std::numeric_limits<double>::infinity();
            } else {
                return false;
            }
            store(Number{negative ? -value : value, state.span(first, end)}, attr);
            first = end;
            return true;
        }
        const It int_end = digits(p, last);
        It end = int_end;
        if (end != last && *end == '.' && !(end + 1 != last && end[1] == '.')) {
            const It frac_end = digits(end + 1, last);
            if (int_end == p && frac_end == end + 1) return false; // a lone '.'
            end = frac_end;
        } else if (int_end == p) {
            return false;
        }
        if (end != last && (*end == 'e' || *end == 'E')) {
            It q = end + 1;
            if (q != last && (*q == '+' || *q == '-')) ++q;
            const It exp_end = digits(q, last);
            if (exp_end != q) end = exp_end;
        }
        std::string clean;
        for (It c = p; c != end; ++c) {
            if (*c != '_') clean.push_back(*c);
        }
        const auto [ptr, ec] = std::from_chars(clean.data(), clean.data() + clean.size(), value);
        (void)ptr;
        const auto continues = [&](It c) {
            return c != last && (is_word_char(*c) || (*c == '.' && !(c + 1 != last && c[1] == '.')));
        };
        if (continues(end)) {
            // `5abc`, `1e`, `1.2.3`: one bad number, not a number followed by a name
            It bad = end;
            while (continues(bad)) ++bad;
            state.report(DiagId::invalid_number, state.span(first, bad),
                         "invalid number '" + std::string(first, bad) + "'");
            value = std::numeric_limits<double>::quiet_NaN();
            end = bad;
        } else if (ec == std::errc::result_out_of_range) {
            state.report(DiagId::invalid_number, state.span(first, end),
                         "number '" + std::string(first, end) + "' is out of range");
        }
        store(Number{negative ? -value : value, state.span(first, end)}, attr);
        first = end;
        return true;
    }
};

/// `:=`, or `=` with a warning (jFuzzyLogic's own tests/junit_functions.fcl writes `DEFAULT = 0`).
struct assign_parser : primitive_parser<assign_parser, x3::unused_type> {
    template <typename It, typename Ctx, typename RCtx, typename Attr>
    bool parse(It& first, const It& last, const Ctx& context, RCtx&, Attr&) const {
        x3::skip_over(first, last, context);
        if (last - first >= 2 && first[0] == ':' && first[1] == '=') {
            first += 2;
            return true;
        }
        if (first != last && *first == '=') {
            ParserState& state = state_of(context);
            state.report(DiagId::equals_assignment, state.span(first, first + 1), "'=' used for ':='");
            ++first;
            return true;
        }
        return false;
    }
};

/// The span of a `-` cell in a rule table.
struct dash_parser : primitive_parser<dash_parser, SourceSpan> {
    template <typename It, typename Ctx, typename RCtx, typename Attr>
    bool parse(It& first, const It& last, const Ctx& context, RCtx&, Attr& attr) const {
        x3::skip_over(first, last, context);
        if (first == last || *first != '-') return false;
        if (first + 1 != last && (is_digit(first[1]) || first[1] == '.')) return false;
        store(state_of(context).span(first, first + 1), attr);
        ++first;
        return true;
    }
};

/// Succeeds, consuming nothing, where a statement may end without `;`: before a keyword that
/// starts a statement or a block, or at the end of the file.
struct boundary_parser : primitive_parser<boundary_parser, x3::unused_type> {
    template <typename It, typename Ctx, typename RCtx, typename Attr>
    bool parse(It& first, const It& last, const Ctx& context, RCtx&, Attr&) const {
        It p = first;
        x3::skip_over(p, last, context);
        return p == last || state_of(context).at_statement_start(p);
    }
};

/// OPTION ... END_OPTION (or OPTIONS/END_OPTIONS): the body is kept as written.
struct opaque_parser : primitive_parser<opaque_parser, std::string> {
    template <typename It, typename Ctx, typename RCtx, typename Attr>
    bool parse(It& first, const It& last, const Ctx& context, RCtx&, Attr& attr) const {
        ParserState& state = state_of(context);
        It p = first;
        while (p != last) {
            if (is_word_start(*p) && (p == state.begin() || !is_word_char(p[-1]))) {
                const It end = scan_word(p, last);
                const std::string_view word = text_of(p, end);
                if (iequals(word, "END_OPTION") || iequals(word, "END_OPTIONS")) {
                    store(std::string(state.original(state.span(first, p))), attr);
                    first = end;
                    return true;
                }
                p = end;
            } else {
                ++p;
            }
        }
        state.report(DiagId::expected_token, state.token_at(last), "expected 'END_OPTION' to close the OPTION block");
        store(std::string(state.original(state.span(first, last))), attr);
        first = last;
        return true;
    }
};

// ---------------------------------------------------------------------------------------------
// Directives

/// An X3 directive: parses its subject the way `Action` says (see expect, soft, guarded, chain
/// and spanned below; each is an action and a function that wraps a parser in it).
template <typename Subject, typename Action>
struct directive_parser : x3::unary_parser<Subject, directive_parser<Subject, Action>> {
    using base_type = x3::unary_parser<Subject, directive_parser<Subject, Action>>;
    static bool const is_pass_through_unary = true;

    [[no_unique_address]] Action action;
    constexpr directive_parser(const Subject& subject, const Action& a) : base_type(subject), action(a) {}

    template <typename It, typename Ctx, typename RCtx, typename Attr>
    bool parse(It& first, const It& last, const Ctx& context, RCtx& rcontext, Attr& attr) const {
        return action.parse(this->subject, first, last, context, rcontext, attr);
    }
};

template <typename Action, typename P>
constexpr auto directive(const P& p, const Action& action) {
    using subject = std::decay_t<decltype(x3::as_parser(p))>;
    return directive_parser<subject, Action>(x3::as_parser(p), action);
}

/// What a failed expectation does: end the statement (expect) or report and carry on (soft).
enum class OnMismatch : std::uint8_t { fail_statement, carry_on };

template <OnMismatch Mode>
struct expectation_action {
    const char* what;
    const char* noun;

    template <typename Subject, typename It, typename Ctx, typename RCtx, typename Attr>
    bool parse(const Subject& subject, It& first, const It& last, const Ctx& context, RCtx& rcontext, Attr& attr) const {
        if (subject.parse(first, last, context, rcontext, attr)) return true;
        std::string which = std::string(what) + field_separator + noun;
        if constexpr (Mode == OnMismatch::fail_statement) {
            throw x3::expectation_failure<It>(first, std::move(which));
        } else {
            state_of(context).report_expected(first, which);
            return true;
        }
    }
};

/// `expect(p, what, noun)`: p must match here; otherwise the enclosing statement reports
/// "expected WHAT ..." at the offending token and recovers (see the rule classes' on_error).
template <typename P>
constexpr auto expect(const P& p, const char* what, const char* noun = "") {
    return directive(p, expectation_action<OnMismatch::fail_statement>{what, noun});
}

/// `soft(p, what, noun)`: like expect, but reports and carries on without consuming anything
/// (a missing block name does not hide the errors in the block's body).
template <typename P>
constexpr auto soft(const P& p, const char* what, const char* noun = "") {
    return directive(p, expectation_action<OnMismatch::carry_on>{what, noun});
}

/// Sets a counter of the ParserState for one scope and restores it on the way out, also when an
/// expectation failure unwinds through.
class ScopedCount {
public:
    ScopedCount(std::uint32_t& counter, std::uint32_t value) : counter_(counter), saved_(counter) {
        counter_ = value;
    }
    ~ScopedCount() { counter_ = saved_; }
    ScopedCount(const ScopedCount&) = delete;
    ScopedCount& operator=(const ScopedCount&) = delete;

private:
    std::uint32_t& counter_;
    std::uint32_t saved_;
};

struct guarded_action {
    template <typename Subject, typename It, typename Ctx, typename RCtx, typename Attr>
    bool parse(const Subject& subject, It& first, const It& last, const Ctx& context, RCtx& rcontext, Attr& attr) const {
        ParserState& state = state_of(context);
        if (state.depth >= state.options().max_nesting_depth) {
            // report at the `(`, `-` or `^` that opened the level one too many
            It at = first;
            while (at != state.begin() && is_blank(at[-1])) --at;
            if (at != state.begin()) --at;
            throw x3::expectation_failure<It>(at, nesting_marker);
        }
        const ScopedCount level(state.depth, state.depth + 1);
        return subject.parse(first, last, context, rcontext, attr);
    }
};

struct chain_action {
    template <typename Subject, typename It, typename Ctx, typename RCtx, typename Attr>
    bool parse(const Subject& subject, It& first, const It& last, const Ctx& context, RCtx& rcontext, Attr& attr) const {
        const ScopedCount count(state_of(context).chain_operators, 0);
        return subject.parse(first, last, context, rcontext, attr);
    }
};

struct spanned_action {
    template <typename Subject, typename It, typename Ctx, typename RCtx, typename Attr>
    bool parse(const Subject& subject, It& first, const It& last, const Ctx& context, RCtx& rcontext, Attr& attr) const {
        x3::skip_over(first, last, context);
        const It start = first;
        if (!subject.parse(first, last, context, rcontext, attr)) return false;
        rcontext.span = state_of(context).span(start, first);
        return true;
    }
};

/// Counts nesting (put it after the `(`, `-` or `^` that opens a level, so that merely trying an
/// alternative does not count); beyond ParseOptions::max_nesting_depth the statement fails with
/// nesting-too-deep instead of overflowing the stack.
template <typename P>
constexpr auto guarded(const P& p) { return directive(p, guarded_action{}); }

/// Gives each operator chain of an expression its own operator count (restored on exit), so
/// that `1+1+...` cannot build a tree deeper than ParserState::max_chain_operators.
template <typename P>
constexpr auto chain(const P& p) { return directive(p, chain_action{}); }

/// Sets the enclosing rule's attribute `.span` to what its body matched (X3 gives on_success no
/// attribute when the body has semantic actions, so spans are recorded here).
template <typename P>
constexpr auto spanned(const P& p) { return directive(p, spanned_action{}); }

// ---------------------------------------------------------------------------------------------
// Recovery

/// Reports a missing end keyword (`expected 'END_FUZZIFY' to close the FUZZIFY block`) at the
/// token found instead; consumes nothing.
struct missing_parser : primitive_parser<missing_parser, x3::unused_type> {
    const char* message;
    constexpr explicit missing_parser(const char* m) : message(m) {}

    template <typename It, typename Ctx, typename RCtx, typename Attr>
    bool parse(It& first, const It& last, const Ctx& context, RCtx& rcontext, Attr&) const {
        ParserState& state = state_of(context);
        const SourceSpan at = state.token_at(first);
        std::string text = message;
        const std::string_view found = state.token_text(at);
        text += found.empty() ? std::string(", found the end of the file") : ", found '" + std::string(found) + "'";
        Diagnostic d = make_diagnostic(DiagId::expected_token, at, std::move(text));
        if (const std::optional<SourceSpan> opened = opened_at(rcontext)) {
            d.notes.push_back(Note{*opened, "the block begins here"});
        }
        state.report(std::move(d));
        (void)last;
        return true;
    }

    /// Where the block being closed was named (its variable, name or keyword).
    template <typename Block>
    static std::optional<SourceSpan> opened_at(const Block& block) {
        if constexpr (requires { block.variable.span; }) {
            if (block.variable.span.is_valid()) return block.variable.span;
        } else if constexpr (requires { block.keyword.span; }) {
            if (block.keyword.span.is_valid()) return block.keyword.span;
        } else if constexpr (requires { block.name->span; }) {
            if (block.name) return block.name->span;
        }
        return std::nullopt;
    }
};

constexpr missing_parser missing(const char* message) { return missing_parser{message}; }

/// Where junk is found, which decides where recovery resumes.
enum class JunkLevel : std::uint8_t { statement, block, file };

/// Reports one unexpected token and skips to where parsing can resume. Fails (so the enclosing
/// loop ends) at the boundary of its level: a block keyword inside a block, a function block
/// boundary inside a function block, the end of the file at top level.
struct junk_parser : primitive_parser<junk_parser, x3::unused_type> {
    JunkLevel level;
    const char* where;
    constexpr junk_parser(JunkLevel l, const char* w) : level(l), where(w) {}

    template <typename It, typename Ctx, typename RCtx, typename Attr>
    bool parse(It& first, const It& last, const Ctx& context, RCtx&, Attr&) const {
        x3::skip_over(first, last, context);
        if (first == last) return false;
        ParserState& state = state_of(context);
        if (level == JunkLevel::statement && state.at_block_keyword(first)) return false;
        if (level == JunkLevel::block && state.at_function_block_boundary(first)) return false;
        if (state.gave_up()) {
            first = last;
            return true;
        }
        const SourceSpan token = state.token_at(first);
        const std::string text(state.token_text(token));
        if (level == JunkLevel::file) {
            state.report(DiagId::expected_token, token, "expected 'FUNCTION_BLOCK', found '" + text + "'");
        } else {
            state.report(DiagId::unexpected_token, token, "unexpected '" + text + "' " + where);
        }
        const It after = state.begin() + token.end;
        switch (level) {
        case JunkLevel::statement: first = state.statement_sync(after); break;
        case JunkLevel::block: first = state.block_sync(after); break;
        case JunkLevel::file: first = state.function_block_sync(after); break;
        }
        return true;
    }
};

// ---------------------------------------------------------------------------------------------
// Rule classes

/// A rule class that, on a syntax error its body lets escape, reports it and resumes where
/// `Sync` says (or, when that would not move, where `Fallback` says after the offending token).
template <auto Sync, auto Fallback>
struct recovering_class {
    template <typename It, typename Exception, typename Ctx>
    x3::error_handler_result on_error(It& first, const It& last, const Exception& failure,
                                      const Ctx& context) const {
        ParserState& state = state_of(context);
        state.report_expected(failure.where(), failure.which());
        It resume = state.gave_up() ? last : (state.*Sync)(failure.where());
        if (resume <= first) resume = (state.*Fallback)(state.begin() + state.token_at(first).end);
        first = resume;
        return x3::error_handler_result::accept;
    }
};

/// A statement: on a syntax error, report it and resume at the next statement.
using statement_class = recovering_class<&ParserState::statement_sync, &ParserState::statement_sync>;
/// A rule table: on a syntax error, skip the rest of the table (up to END_RULETABLE).
using table_class = recovering_class<&ParserState::table_sync, &ParserState::statement_sync>;
/// A block: on an error that escapes its statements, resume at the next block.
using block_class = recovering_class<&ParserState::block_sync, &ParserState::block_sync>;

} // namespace fuzzy::syntax::parser
