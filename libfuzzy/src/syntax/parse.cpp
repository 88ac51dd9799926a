// SPDX-License-Identifier: MIT
#include <fuzzy/syntax/parse.hpp>

#include "syntax/grammar.hpp"
#include "syntax/prepare.hpp"

#include <algorithm>
#include <exception>
#include <new>

namespace fuzzy::syntax {

namespace {

/// Counts the errors, and passes every diagnostic on in source order when flushed (the lexical
/// checks run before the grammar, so they are found out of order).
class OrderingSink final : public DiagnosticSink {
public:
    explicit OrderingSink(DiagnosticSink& next) : next_(next) {}
    OrderingSink(const OrderingSink&) = delete;
    OrderingSink& operator=(const OrderingSink&) = delete;
    ~OrderingSink() override { flush(); }

    void report(Diagnostic diagnostic) override {
        if (diagnostic.severity == Severity::error) ++errors_;
        held_.push_back(std::move(diagnostic));
    }
    [[nodiscard]] std::size_t errors() const noexcept { return errors_; }

    void flush() {
        std::stable_sort(held_.begin(), held_.end(), [](const Diagnostic& a, const Diagnostic& b) {
            return a.span.begin < b.span.begin;
        });
        for (Diagnostic& d : held_) next_.report(std::move(d));
        held_.clear();
    }

private:
    DiagnosticSink& next_;
    std::vector<Diagnostic> held_;
    std::size_t errors_ = 0;
};

} // namespace

std::optional<Document> parse(const SourceFile& file, DiagnosticSink& sink, const ParseOptions& options) {
    OrderingSink ordered(sink);
    try {
        std::optional<parser::PreparedText> prepared = parser::prepare(file, ordered, options);
        if (!prepared) return std::nullopt;

        parser::ParserState state(file, prepared->text, ordered, options);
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
        if (ok && document.function_blocks.empty() && ordered.errors() == 0) {
            ordered.report(make_diagnostic(DiagId::expected_token, SourceSpan::file_only(file.id()),
                                            "file has no FUNCTION_BLOCK"));
        }
        if (ordered.errors() > 0) return std::nullopt;
        return document;
    } catch (const std::bad_alloc&) {
        ordered.report(make_diagnostic(DiagId::file_too_large, SourceSpan::file_only(file.id()),
                                        "out of memory while parsing"));
    } catch (const std::exception& e) {
        ordered.report(make_diagnostic(DiagId::syntax_error, SourceSpan::file_only(file.id()),
                                        std::string("internal parser error: ") + e.what()));
    }
    return std::nullopt;
}

} // namespace fuzzy::syntax
