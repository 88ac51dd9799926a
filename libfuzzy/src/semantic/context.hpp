// SPDX-License-Identifier: MIT
#pragma once

// Shared state of one semantic::check run: the sink, the options, and small helpers for
// reporting. Private to the semantic stage.

#include <fuzzy/diagnostic.hpp>
#include <fuzzy/model/engine.hpp>
#include <fuzzy/semantic/check.hpp>
#include <fuzzy/syntax/ast.hpp>

#include <algorithm>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

namespace fuzzy::semantic::detail {

[[nodiscard]] bool iequals(std::string_view a, std::string_view b) noexcept;
[[nodiscard]] std::string to_lower(std::string_view s);
/// Shortest round-trip form of a number, for messages (`6.2`, `-inf`, `nan`).
[[nodiscard]] std::string number_text(double value);

/// Everything the checker knows about a variable besides the model value.
struct VariableInfo {
    const syntax::FuzzifyBlock* fuzzify = nullptr;
    const syntax::DefuzzifyBlock* defuzzify = nullptr;
    SourceSpan header_span; ///< the variable's name in its FUZZIFY/DEFUZZIFY header
    bool method_given = false;
    SourceSpan method_span;
    SourceSpan accumulation_span;
    SourceSpan range_span;
    std::vector<bool> term_used; ///< per term, set by rules
    bool used_in_rules = false;  ///< read by an antecedent, a weight, a term or a binding
    bool assigned = false;       ///< written by a conclusion
    bool terms_valid = true;     ///< every term checked without error
};

class Context {
public:
    Context(DiagnosticSink& sink, const CheckOptions& options) : sink_(sink), options_(options) {}

    [[nodiscard]] const CheckOptions& options() const noexcept { return options_; }
    [[nodiscard]] model::Dialect dialect() const noexcept { return options_.dialect; }
    [[nodiscard]] bool failed() const noexcept { return errors_ > 0; }
    [[nodiscard]] std::size_t error_count() const noexcept { return errors_; }

    void report(Diagnostic diagnostic);
    /// Reports a lint warning only when linting is on.
    void lint(Diagnostic diagnostic);
    void error(DiagId id, SourceSpan span, std::string message);
    void warning(DiagId id, SourceSpan span, std::string message);

    /// Reports an unknown name with a "did you mean" note and fix-it when a candidate is close.
    /// `where` gives the declaration span of a candidate (or an invalid span when it has none).
    /// Keywords (shapes, norms, methods, hedges, functions) are compared case-insensitively.
    template <class Where>
    void unknown_name(DiagId id, SourceSpan span, std::string message, std::string_view word,
                      const std::vector<std::string>& candidates, Where&& where) {
        Diagnostic d = make_diagnostic(id, span, std::move(message));
        std::optional<std::string> best;
        if (is_keyword(id)) {
            std::vector<std::string> folded;
            folded.reserve(candidates.size());
            for (const auto& c : candidates) folded.push_back(to_lower(c));
            if (auto hit = closest_match(to_lower(word), folded)) {
                const auto at = std::find(folded.begin(), folded.end(), *hit) - folded.begin();
                best = candidates[static_cast<std::size_t>(at)];
            }
        } else {
            best = closest_match(word, candidates);
        }
        if (best) {
            SourceSpan at = where(*best);
            d.notes.push_back({at.is_valid() ? at : span, "did you mean '" + *best + "'?"});
            d.fix = FixIt{span, *best};
        }
        report(std::move(d));
    }

private:
    static bool is_keyword(DiagId id) noexcept {
        return id == DiagId::unknown_shape || id == DiagId::unknown_operator || id == DiagId::unknown_method ||
               id == DiagId::unknown_hedge || id == DiagId::unknown_function;
    }

    DiagnosticSink& sink_;
    const CheckOptions& options_;
    std::size_t errors_ = 0;
};

/// The checker's working state for one FUNCTION_BLOCK.
struct EngineState {
    model::Engine engine;
    std::vector<VariableInfo> info; ///< parallel to engine.variables
    std::unordered_map<std::string, std::uint32_t> by_name;
    /// For each model rule block, the syntax block it came from.
    std::vector<const syntax::RuleBlock*> rule_blocks;
    /// Per model rule block: given AND/OR settings (for lints).
    struct BlockSettings {
        SourceSpan and_span, or_span, accu_span;
        bool and_given = false, or_given = false, accu_given = false;
    };
    std::vector<BlockSettings> block_settings;
    bool hedge_extension_reported = false;
    /// Built from a model read without a syntax tree (JSON, FLL, FIS): every output has its
    /// defuzzification settings, and rule_blocks holds null pointers.
    bool from_model = false;

    [[nodiscard]] const model::Variable* find(std::string_view name) const;
    [[nodiscard]] model::VariableId find_id(std::string_view name) const;
    [[nodiscard]] std::vector<std::string> variable_names() const;
    [[nodiscard]] SourceSpan declaration_of(std::string_view name) const;
};

[[nodiscard]] std::optional<model::TermId> find_term(const model::Variable& v, std::string_view name);
[[nodiscard]] std::vector<std::string> term_names(const model::Variable& v);

} // namespace fuzzy::semantic::detail
