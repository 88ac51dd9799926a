// SPDX-License-Identifier: MIT
#include <fuzzy/syntax/parse.hpp>

#include "syntax/grammar.hpp"
#include "syntax/prepare.hpp"

#include <exception>
#include <new>

namespace fuzzy::syntax {

namespace {

/// Counts the errors passing through, so parse() knows whether to return a document.
class CountingSink final : public DiagnosticSink {
public:
    explicit CountingSink(DiagnosticSink& next) : next_(next) {}
    void report(Diagnostic diagnostic) override {
        if (diagnostic.severity == Severity::error) ++errors_;
        next_.report(std::move(diagnostic));
    }
    [[nodiscard]] std::size_t errors() const noexcept { return errors_; }

private:
    DiagnosticSink& next_;
    std::size_t errors_ = 0;
};

} // namespace

std::optional<Document> parse(const SourceFile& file, DiagnosticSink& sink, const ParseOptions& options) {
    CountingSink counting(sink);
    try {
        std::optional<parser::PreparedText> prepared = parser::prepare(file, counting, options);
        if (!prepared) return std::nullopt;

        parser::ParserState state(file, prepared->text, counting, options);
        Document document;
        document.file = file.id();
        document.comments = std::move(prepared->comments);

        const parser::skipper_type skipper{};
        const auto skipper_context = parser::x3::make_context<parser::x3::skipper_tag>(skipper);
        std::reference_wrapper<parser::ParserState> state_ref(state);
        const parser::context_type context = parser::x3::make_context<parser::state_tag>(state_ref, skipper_context);

        const char* first = state.begin();
        const char* const last = state.end();
        parser::x3::unused_type unused;
        const bool ok = document_grammar().parse(first, last, context, unused, document);
        if (ok && document.function_blocks.empty() && counting.errors() == 0) {
            counting.report(make_diagnostic(DiagId::expected_token, SourceSpan::file_only(file.id()),
                                            "file has no FUNCTION_BLOCK"));
        }
        if (counting.errors() > 0) return std::nullopt;
        return document;
    } catch (const std::bad_alloc&) {
        counting.report(make_diagnostic(DiagId::file_too_large, SourceSpan::file_only(file.id()),
                                        "out of memory while parsing"));
    } catch (const std::exception& e) {
        counting.report(make_diagnostic(DiagId::syntax_error, SourceSpan::file_only(file.id()),
                                        std::string("internal parser error: ") + e.what()));
    }
    return std::nullopt;
}

} // namespace fuzzy::syntax
