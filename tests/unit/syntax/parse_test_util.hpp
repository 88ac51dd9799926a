// SPDX-License-Identifier: MIT
#pragma once

#include <fuzzy/diagnostic.hpp>
#include <fuzzy/source.hpp>
#include <fuzzy/syntax/parse.hpp>

#include <gtest/gtest.h>

#include <memory>
#include <optional>
#include <string>
#include <variant>

namespace fuzzy::syntax::test {

/// One parse of an in-memory file, keeping the file and the diagnostics for assertions.
struct Parsed {
    std::unique_ptr<SourceManager> sources = std::make_unique<SourceManager>();
    const SourceFile* file = nullptr;
    DiagnosticBag diagnostics;
    std::optional<Document> document;

    [[nodiscard]] LineColumn at(const SourceSpan& span) const { return file->line_column(span.begin); }
    [[nodiscard]] std::string text(const SourceSpan& span) const { return std::string(file->slice(span)); }
    [[nodiscard]] std::string dump() const {
        std::string out;
        for (const Diagnostic& d : diagnostics.diagnostics()) {
            const LineColumn lc = file->line_column(d.span.begin);
            out += std::to_string(lc.line) + ":" + std::to_string(lc.column) + ": [" +
                   std::string(diag_name(d.id)) + "] " + d.message + "\n";
        }
        return out;
    }
    [[nodiscard]] bool has(DiagId id, std::uint32_t line, std::uint32_t column) const {
        for (const Diagnostic& d : diagnostics.diagnostics()) {
            const LineColumn lc = file->line_column(d.span.begin);
            if (d.id == id && lc.line == line && lc.column == column) return true;
        }
        return false;
    }
    [[nodiscard]] std::size_t count(DiagId id) const {
        std::size_t n = 0;
        for (const Diagnostic& d : diagnostics.diagnostics()) n += d.id == id ? 1 : 0;
        return n;
    }
};

inline Parsed parse_text(std::string text, const ParseOptions& options = {}) {
    Parsed p;
    p.file = &p.sources->add("test.fcl", std::move(text));
    p.document = parse(*p.file, p.diagnostics, options);
    return p;
}

/// Wraps `body` in a function block.
inline std::string in_block(const std::string& body) {
    return "FUNCTION_BLOCK test\n" + body + "\nEND_FUNCTION_BLOCK\n";
}

} // namespace fuzzy::syntax::test
