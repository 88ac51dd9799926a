// SPDX-License-Identifier: MIT
#pragma once

// Before the grammar runs: refuse files that are empty, binary or too large, collect comments,
// and blank comments, a byte-order mark and invalid characters with spaces so the grammar sees
// only tokens and whitespace while every byte offset stays that of the original file.

#include <fuzzy/diagnostic.hpp>
#include <fuzzy/source.hpp>
#include <fuzzy/syntax/ast.hpp>
#include <fuzzy/syntax/parse.hpp>

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace fuzzy::syntax::parser {

struct PreparedText {
    std::string text;              ///< same length as the file
    std::vector<Comment> comments;
    bool had_errors = false;       ///< errors were reported, but parsing can still go on
};

/// The refusals every text format shares: a file too large, empty (or only a byte-order mark)
/// or binary (a NUL byte, or more than a tenth of its bytes neither text nor UTF-8). False when
/// the file is refused; the reason has been reported.
[[nodiscard]] bool screen_text(const SourceFile& file, DiagnosticSink& sink, std::uint64_t max_file_bytes);

/// 3 when `text` starts with the UTF-8 byte-order mark (EF BB BF), which every reader skips; else 0.
[[nodiscard]] inline std::size_t bom_length(std::string_view text) noexcept {
    return text.substr(0, 3) == "\xEF\xBB\xBF" ? 3 : 0;
}

/// Length (1 to 4) of the UTF-8 sequence at `p`, before `last`, and its code point; 0 when the
/// bytes there are not UTF-8 (truncated, overlong, a UTF-16 surrogate or past U+10FFFF).
[[nodiscard]] std::size_t utf8_length(const unsigned char* p, const unsigned char* last, std::uint32_t& code) noexcept;

/// nullopt when the file cannot be parsed at all (the reason has been reported).
[[nodiscard]] std::optional<PreparedText> prepare(const SourceFile& file, DiagnosticSink& sink,
                                                  const ParseOptions& options);

} // namespace fuzzy::syntax::parser
