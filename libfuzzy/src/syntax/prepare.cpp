// SPDX-License-Identifier: MIT
#include "syntax/prepare.hpp"

#include "syntax/parser_state.hpp"

#include <array>
#include <cstdio>
#include <limits>

namespace fuzzy::syntax::parser {

// ---------------------------------------------------------------------------------------------
// Keyword tables

namespace {

char upper(char c) noexcept { return (c >= 'a' && c <= 'z') ? static_cast<char>(c - 'a' + 'A') : c; }

constexpr std::array<std::string_view, 16> block_keywords = {
    "FUNCTION_BLOCK", "END_FUNCTION_BLOCK", "VAR_INPUT", "VAR_OUTPUT", "VAR", "END_VAR",
    "FUZZIFY", "END_FUZZIFY", "DEFUZZIFY", "END_DEFUZZIFY", "RULEBLOCK", "END_RULEBLOCK",
    "OPTION", "OPTIONS", "END_OPTION", "END_OPTIONS"};

constexpr std::array<std::string_view, 7> block_start_keywords = {
    "FUNCTION_BLOCK", "END_FUNCTION_BLOCK", "VAR_INPUT", "VAR_OUTPUT", "VAR", "FUZZIFY", "DEFUZZIFY"};

constexpr std::array<std::string_view, 10> statement_keywords = {
    "TERM", "RULE", "RULETABLE", "END_RULETABLE", "METHOD", "ACCU", "ACT", "DEFAULT", "RANGE", "LOCK"};

constexpr std::array<std::string_view, 8> rule_keywords = {"IF", "THEN", "IS", "AND", "OR", "NOT", "WITH",
                                                           "ENABLED"};

template <std::size_t N>
bool contains(const std::array<std::string_view, N>& words, std::string_view word) noexcept {
    for (std::string_view w : words) {
        if (iequals(w, word)) return true;
    }
    return false;
}

bool is_glued_rule(std::string_view word) noexcept {
    if (word.size() <= 4 || !iequals(word.substr(0, 4), "RULE")) return false;
    for (char c : word.substr(4)) {
        if (!is_digit(c)) return false;
    }
    return true;
}

} // namespace

bool iequals(std::string_view a, std::string_view b) noexcept {
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i) {
        if (upper(a[i]) != upper(b[i])) return false;
    }
    return true;
}

bool is_block_keyword(std::string_view word) noexcept { return contains(block_keywords, word); }

bool is_statement_keyword(std::string_view word) noexcept {
    return contains(statement_keywords, word) || is_glued_rule(word);
}

bool is_reserved_word(std::string_view word) noexcept {
    return contains(block_keywords, word) || contains(statement_keywords, word) || contains(rule_keywords, word);
}

// ---------------------------------------------------------------------------------------------
// ParserState

void ParserState::report(DiagId id, SourceSpan span, std::string message) {
    report(make_diagnostic(id, span, std::move(message)));
}

void ParserState::report(Diagnostic d) {
    const SourceSpan span = d.span;
    if (!reported_.emplace(static_cast<std::uint16_t>(d.id), span.begin).second) return;
    if (d.severity == Severity::error) {
        if (errors_ >= error_limit) return;
        ++errors_;
        if (errors_ == error_limit) {
            sink_.report(std::move(d));
            sink_.report(make_diagnostic(DiagId::syntax_error, span,
                                         "too many errors; the rest of the file is not checked"));
            return;
        }
    }
    sink_.report(std::move(d));
}

void ParserState::report_expected(const char* where, const std::string& which) {
    const SourceSpan at = token_at(where);
    if (which == "\x01nesting") {
        report(DiagId::nesting_too_deep, at,
               "parentheses nested deeper than " + std::to_string(options_.max_nesting_depth) + " levels");
        return;
    }
    if (which == "\x01chain") {
        report(DiagId::nesting_too_deep, at,
               "expression has more than " + std::to_string(max_chain_operators) + " operators in a row");
        return;
    }
    const std::size_t sep = which.find('\x1f');
    const std::string what = which.substr(0, sep);
    const std::string noun = sep == std::string::npos ? std::string() : which.substr(sep + 1);
    const std::string_view before = token_before(text_.data() + at.begin);
    std::string message = "expected " + what;
    const auto after = [&] {
        if (!before.empty()) message += " after '" + std::string(before) + "'";
    };
    const auto in_rule = [&] {
        if (noun == "@table" || noun == "@table_after") {
            message += " in rule table";
        } else {
            message += " in rule";
        }
        if (!rule_label.empty()) message += " " + rule_label;
    };
    if (noun.empty()) {
        after();
    } else if (noun == "@rule" || noun == "@table") {
        in_rule();
    } else if (noun == "@rule_after" || noun == "@table_after") {
        after();
        in_rule();
    } else if (!before.empty()) {
        message += " after " + noun + " '" + std::string(before) + "'";
    }
    const std::string_view found = token_text(at);
    if (found.empty()) {
        message += ", found the end of the file";
    }
    report(DiagId::expected_token, at, std::move(message));
}

SourceSpan ParserState::token_at(const char* it) const noexcept {
    const char* last = end();
    while (it != last && is_blank(*it)) ++it;
    const char* stop = it;
    if (it != last) {
        if (is_word_char(*it) || ((*it == '.') && it + 1 != last && is_digit(it[1]))) {
            while (stop != last && (is_word_char(*stop) || *stop == '.')) {
                if (*stop == '.' && stop + 1 != last && stop[1] == '.') break;
                ++stop;
            }
        } else if (last - it >= 2 && ((it[0] == ':' && it[1] == '=') || (it[0] == '.' && it[1] == '.'))) {
            stop = it + 2;
        } else {
            stop = it + 1;
        }
    }
    return span(it, stop);
}

std::string_view ParserState::token_before(const char* it) const noexcept {
    const char* first = begin();
    while (it != first && is_blank(it[-1])) --it;
    if (it == first) return {};
    const char* stop = it;
    if (is_word_char(it[-1])) {
        while (it != first && (is_word_char(it[-1]) || it[-1] == '.')) --it;
    } else if (it - first >= 2 && ((it[-2] == ':' && it[-1] == '=') || (it[-2] == '.' && it[-1] == '.'))) {
        it -= 2;
    } else {
        --it;
    }
    return std::string_view(it, static_cast<std::size_t>(stop - it));
}

namespace {

/// Calls `stop(word_begin, word_end)` for each word and `punct(p)` for each other non-blank
/// character from `it`; returns where one of them asked to stop, or the end.
template <typename OnWord, typename OnPunct>
const char* scan_tokens(const char* it, const char* first, const char* last, OnWord on_word, OnPunct on_punct) {
    while (it != last) {
        const char c = *it;
        if (is_word_start(c) && (it == first || !is_word_char(it[-1]))) {
            const char* w = it;
            while (w != last && is_word_char(*w)) ++w;
            if (const char* stop = on_word(it, w)) return stop;
            it = w;
        } else if (is_blank(c) || is_word_char(c)) {
            ++it;
        } else {
            if (const char* stop = on_punct(it)) return stop;
            ++it;
        }
    }
    return last;
}

const char* next_token(const char* it, const char* last) noexcept {
    while (it != last && is_blank(*it)) ++it;
    return it;
}

} // namespace

bool ParserState::at_statement_start(const char* it) const noexcept {
    const char* last = end();
    if (it == last) return true;
    if (!is_word_start(*it)) return false;
    const char* w = it;
    while (w != last && is_word_char(*w)) ++w;
    const std::string_view word(it, static_cast<std::size_t>(w - it));
    if (is_block_keyword(word) || is_statement_keyword(word)) return true;
    if (iequals(word, "AND") || iequals(word, "OR") || iequals(word, "ENABLED")) {
        const char* n = next_token(w, last);
        return n != last && *n == ':' && !(n + 1 != last && n[1] == '=');
    }
    return false;
}

bool ParserState::at_block_keyword(const char* it) const noexcept {
    const char* last = end();
    if (it == last) return true;
    const char* w = it;
    while (w != last && is_word_char(*w)) ++w;
    return w != it && is_block_keyword(std::string_view(it, static_cast<std::size_t>(w - it)));
}

bool ParserState::at_function_block_boundary(const char* it) const noexcept {
    const char* last = end();
    if (it == last) return true;
    const char* w = it;
    while (w != last && is_word_char(*w)) ++w;
    const std::string_view word(it, static_cast<std::size_t>(w - it));
    return iequals(word, "FUNCTION_BLOCK") || iequals(word, "END_FUNCTION_BLOCK");
}

const char* ParserState::statement_sync(const char* it) const noexcept {
    return scan_tokens(
        it, begin(), end(),
        [this](const char* w, const char*) -> const char* { return at_statement_start(w) ? w : nullptr; },
        [](const char* p) -> const char* { return *p == ';' ? p + 1 : nullptr; });
}

const char* ParserState::block_sync(const char* it) const noexcept {
    return scan_tokens(
        it, begin(), end(),
        [](const char* w, const char* e) -> const char* {
            return contains(block_start_keywords, std::string_view(w, static_cast<std::size_t>(e - w)))
                           || iequals(std::string_view(w, static_cast<std::size_t>(e - w)), "RULEBLOCK")
                           || iequals(std::string_view(w, static_cast<std::size_t>(e - w)), "OPTION")
                           || iequals(std::string_view(w, static_cast<std::size_t>(e - w)), "OPTIONS")
                       ? w
                       : nullptr;
        },
        [](const char*) -> const char* { return nullptr; });
}

const char* ParserState::table_sync(const char* it) const noexcept {
    return scan_tokens(
        it, begin(), end(),
        [](const char* w, const char* e) -> const char* {
            const std::string_view word(w, static_cast<std::size_t>(e - w));
            if (iequals(word, "END_RULETABLE")) return e;
            return iequals(word, "RULETABLE") || is_block_keyword(word) ? w : nullptr;
        },
        [](const char*) -> const char* { return nullptr; });
}

const char* ParserState::function_block_sync(const char* it) const noexcept {
    return scan_tokens(
        it, begin(), end(),
        [](const char* w, const char* e) -> const char* {
            return iequals(std::string_view(w, static_cast<std::size_t>(e - w)), "FUNCTION_BLOCK") ? w : nullptr;
        },
        [](const char*) -> const char* { return nullptr; });
}

// ---------------------------------------------------------------------------------------------
// Text preparation

namespace {

bool is_token_char(char c) noexcept {
    if (is_word_char(c) || is_blank(c)) return true;
    switch (c) {
    case '(': case ')': case ',': case ';': case ':': case '=': case '.': case '+': case '-':
    case '*': case '/': case '^': case '%': case '|':
        return true;
    default:
        return false;
    }
}

void blank(std::string& text, std::size_t from, std::size_t to) {
    for (std::size_t i = from; i < to; ++i) {
        if (text[i] != '\n') text[i] = ' ';
    }
}

} // namespace

std::size_t utf8_length(const unsigned char* p, const unsigned char* last, std::uint32_t& code) noexcept {
    const unsigned char c = *p;
    std::size_t n = 0;
    if (c < 0x80) {
        code = c;
        return 1;
    }
    if ((c & 0xE0) == 0xC0) {
        n = 2;
        code = c & 0x1F;
    } else if ((c & 0xF0) == 0xE0) {
        n = 3;
        code = c & 0x0F;
    } else if ((c & 0xF8) == 0xF0) {
        n = 4;
        code = c & 0x07;
    } else {
        return 0;
    }
    if (static_cast<std::size_t>(last - p) < n) return 0;
    for (std::size_t i = 1; i < n; ++i) {
        if ((p[i] & 0xC0) != 0x80) return 0;
        code = (code << 6) | (p[i] & 0x3F);
    }
    // overlong forms, UTF-16 surrogates and code points past U+10FFFF are not UTF-8
    if (code < 0x80 || (n == 3 && code < 0x800) || (n == 4 && code < 0x10000) || code > 0x10FFFF ||
        (code >= 0xD800 && code <= 0xDFFF))
        return 0;
    return n;
}

bool screen_text(const SourceFile& file, DiagnosticSink& sink, std::uint64_t max_file_bytes) {
    const std::string& source = file.text();
    const FileId id = file.id();
    if (source.size() > max_file_bytes || source.size() >= std::numeric_limits<std::uint32_t>::max()) {
        sink.report(make_diagnostic(DiagId::file_too_large, SourceSpan::file_only(id),
                                    "file is " + std::to_string(source.size()) + " bytes, more than the limit of "
                                        + std::to_string(max_file_bytes)));
        return false;
    }
    const std::size_t start = bom_length(source);
    bool only_blanks = true;
    for (std::size_t i = start; i < source.size() && only_blanks; ++i) only_blanks = is_blank(source[i]);
    if (only_blanks) {
        sink.report(make_diagnostic(DiagId::empty_file, SourceSpan::file_only(id), "file is empty"));
        return false;
    }

    // binary: any NUL, or more than a tenth of the bytes neither text nor valid UTF-8
    {
        const auto* p = reinterpret_cast<const unsigned char*>(source.data());
        const auto* last = p + source.size();
        std::size_t bad = 0;
        std::size_t first_bad = source.size();
        for (const unsigned char* q = p; q != last;) {
            std::uint32_t code = 0;
            const std::size_t n = utf8_length(q, last, code);
            const bool control = n == 1 && (code < 0x20 || code == 0x7F) && !is_blank(static_cast<char>(code));
            if (n == 0 || control || code == 0) {
                if (first_bad == source.size()) first_bad = static_cast<std::size_t>(q - p);
                if (code == 0 && n == 1) {
                    const auto at = static_cast<std::uint32_t>(q - p);
                    sink.report(make_diagnostic(DiagId::binary_file, SourceSpan{id, at, at + 1},
                                                "file looks binary (it contains a NUL byte), not a rule file"));
                    return false;
                }
                ++bad;
                ++q;
            } else {
                q += n;
            }
        }
        if (bad * 10 > source.size()) {
            const auto at = static_cast<std::uint32_t>(first_bad);
            sink.report(make_diagnostic(DiagId::binary_file, SourceSpan{id, at, at + 1},
                                        "file looks binary (mostly non-text bytes), not a rule file"));
            return false;
        }
    }

    return true;
}

std::optional<PreparedText> prepare(const SourceFile& file, DiagnosticSink& sink, const ParseOptions& options) {
    if (!screen_text(file, sink, options.max_file_bytes)) return std::nullopt;
    const std::string& source = file.text();
    const FileId id = file.id();
    const std::size_t start = bom_length(source);

    PreparedText prepared;
    prepared.text = source;
    std::string& text = prepared.text;
    blank(text, 0, start);

    const auto add_comment = [&](std::size_t from, std::size_t to) {
        prepared.comments.push_back(
            Comment{source.substr(from, to - from),
                    SourceSpan{id, static_cast<std::uint32_t>(from), static_cast<std::uint32_t>(to)}});
        blank(text, from, to);
    };
    const auto line_end = [&](std::size_t from) {
        std::size_t e = source.find('\n', from);
        if (e == std::string::npos) e = source.size();
        if (e > from && source[e - 1] == '\r') --e;
        return e;
    };

    bool line_start = true; // only blanks so far on this line
    for (std::size_t i = start; i < source.size();) {
        const char c = source[i];
        const char n = i + 1 < source.size() ? source[i + 1] : '\0';
        if ((c == '(' && n == '*') || (c == '/' && n == '*')) {
            const char* close = c == '(' ? "*)" : "*/";
            const std::size_t e = source.find(close, i + 2);
            if (e == std::string::npos) {
                const auto at = static_cast<std::uint32_t>(i);
                sink.report(make_diagnostic(DiagId::unterminated_comment, SourceSpan{id, at, at + 2},
                                            std::string("comment opened with '") + c + "*' is never closed"));
                prepared.had_errors = true;
                blank(text, i, source.size());
                break;
            }
            add_comment(i, e + 2);
            i = e + 2;
            line_start = false;
            continue;
        }
        if ((c == '/' && n == '/') || c == '#' || (c == '%' && line_start)) {
            const std::size_t e = line_end(i);
            add_comment(i, e);
            i = e;
            continue;
        }
        if (c == '\n') {
            line_start = true;
        } else if (!is_blank(c)) {
            line_start = false;
        }
        ++i;
    }

    // invalid characters: report each run once, and blank them so the grammar goes on
    std::size_t reported = 0;
    const auto* bytes = reinterpret_cast<const unsigned char*>(text.data());
    for (std::size_t i = 0; i < text.size();) {
        if (is_token_char(text[i])) {
            ++i;
            continue;
        }
        const std::size_t run = i;
        std::string shown;
        while (i < text.size() && !is_token_char(text[i])) {
            std::uint32_t code = 0;
            std::size_t len = utf8_length(bytes + i, bytes + text.size(), code);
            if (len == 0) {
                len = 1;
                code = 0xFFFFFFFFu; // not UTF-8: shown as a byte
            }
            if (shown.empty()) {
                char buffer[32];
                if (code >= 0x21 && code < 0x7F) {
                    std::snprintf(buffer, sizeof buffer, "'%c'", static_cast<char>(code));
                } else if (len > 1) {
                    std::snprintf(buffer, sizeof buffer, "'%s' (U+%04X)", text.substr(i, len).c_str(),
                                  static_cast<unsigned>(code));
                } else {
                    std::snprintf(buffer, sizeof buffer, "0x%02X", static_cast<unsigned>(bytes[i]));
                }
                shown = buffer;
            }
            i += len;
        }
        if (reported < 20) {
            sink.report(make_diagnostic(
                DiagId::invalid_character,
                SourceSpan{id, static_cast<std::uint32_t>(run), static_cast<std::uint32_t>(i)},
                "invalid character " + shown));
        }
        ++reported;
        prepared.had_errors = true;
        blank(text, run, i);
    }
    return prepared;
}

} // namespace fuzzy::syntax::parser
