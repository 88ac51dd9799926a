// SPDX-License-Identifier: MIT
#pragma once

// Shared by the writers and readers of src/io: number text, fuzzylite's shape and norm names,
// rule text in every dialect, and a small parser for fuzzylite rule and function text.

#include <fuzzy/diagnostic.hpp>
#include <fuzzy/model/engine.hpp>
#include <fuzzy/source.hpp>

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace fuzzy::io::detail {

/// Shortest text that reads back to the same double; `nan`, `inf`, `-inf`.
[[nodiscard]] std::string number(double value);
/// Parses a whole token as a double (accepts nan, inf, -inf, +inf); nullopt otherwise.
[[nodiscard]] std::optional<double> parse_number(std::string_view text);

/// fuzzylite's class name of a shape and its parameters in fuzzylite's order (without height).
/// Linear gets one coefficient per engine input plus the constant; nullopt when the Linear
/// refers to a variable that is not an engine input.
struct ShapeText {
    std::string_view name;
    std::vector<double> parameters;
};
[[nodiscard]] std::optional<ShapeText> fuzzylite_shape(const model::Membership& shape, const model::Engine& engine);
/// The model's kind name of a shape (triangle, gaussian_product, ...), for messages and JSON.
[[nodiscard]] std::string_view shape_kind(const model::Membership& shape) noexcept;

/// Builds a shape from fuzzylite's class name and parameters (Function excluded). The trailing
/// extra parameter, when present, is returned as the height. Sets `error` to a message on failure.
struct ShapeResult {
    std::optional<model::Membership> shape;
    double height = 1.0;
    std::string error;
};
[[nodiscard]] ShapeResult shape_from_fuzzylite(std::string_view name, const std::vector<double>& p,
                                               const model::Engine& engine);

[[nodiscard]] std::string_view fuzzylite_tnorm(model::TNorm n) noexcept;
[[nodiscard]] std::string_view fuzzylite_snorm(model::SNorm n) noexcept;
[[nodiscard]] std::string_view fuzzylite_defuzzifier(model::Defuzzifier d) noexcept;
[[nodiscard]] std::optional<model::TNorm> tnorm_from_fuzzylite(std::string_view name) noexcept;
[[nodiscard]] std::optional<model::SNorm> snorm_from_fuzzylite(std::string_view name) noexcept;
[[nodiscard]] std::optional<model::Defuzzifier> defuzzifier_from_fuzzylite(std::string_view name) noexcept;

/// FCL keywords (IEC and fuzzylite's FclImporter share them).
[[nodiscard]] std::string_view fcl_tnorm(model::TNorm n) noexcept;
[[nodiscard]] std::string_view fcl_snorm(model::SNorm n) noexcept;
[[nodiscard]] std::string_view fcl_defuzzifier(model::Defuzzifier d) noexcept;
[[nodiscard]] std::string_view hedge_word(model::Hedge h) noexcept;

/// How rule text is spelled.
struct RuleStyle {
    bool upper_keywords = true; ///< IF/IS/AND/OR/NOT/THEN/WITH, else lower case
    bool not_as_hedge = false;  ///< fuzzylite: `x is not t`; else `x IS NOT t`
    bool consequent_and = false; ///< fuzzylite joins conclusions with `and`, FCL with `,`
    bool per_consequent_with = true;
};
/// The antecedent text; mixed AND/OR are always parenthesised so that IEC and jFuzzyLogic
/// precedence read it the same way.
[[nodiscard]] std::string condition_text(const model::Engine& engine, const model::Rule& rule,
                                         const RuleStyle& style);
/// `IF ... THEN ... [WITH w]` (without RULE label or `;`).
[[nodiscard]] std::string rule_text(const model::Engine& engine, const model::Rule& rule, const RuleStyle& style);

/// Rebuilds the antecedent of `rule` with every NOT pushed onto its propositions (as a leading
/// `not` hedge, two cancelling), by De Morgan with the block's AND/OR pair: what fuzzylite, which
/// has only the `not` hedge, can express. False with `why` set when a negated AND/OR needs a
/// De Morgan pair the block lacks, or the rule uses a bare variable as a degree.
[[nodiscard]] bool push_negations(const model::RuleBlock& block, model::Rule& rule, std::string& why);

/// Parses fuzzylite rule text (`if a is [hedges] t and (b is u or c is v) then x is y and z is w
/// with 0.5`; keywords case-insensitive). `offset` is where `text` starts in `file`, to locate errors.
[[nodiscard]] std::optional<model::Rule> parse_rule_text(std::string_view text, std::uint32_t offset,
                                                         const model::Engine& engine, FileId file,
                                                         DiagnosticSink& sink);

/// Parses an arithmetic expression (fuzzylite Function syntax) into a postfix tape; variable
/// names resolve against `engine`, `x` is the membership argument when not a variable.
[[nodiscard]] std::optional<model::Expression> parse_expression(std::string_view text, const model::Engine& engine,
                                                                std::string& error);

/// Reports an error located at [begin, end) of `file`.
void report(DiagnosticSink& sink, DiagId id, FileId file, std::size_t begin, std::size_t end, std::string message);

/// The checks every line-based reader (FLL, FIS) makes before reading: the shared refusals of
/// `syntax::parser::screen_text` (too large, empty, binary). False when the file is refused.
[[nodiscard]] bool screen_file(const SourceFile& file, DiagnosticSink& sink);

/// Reports each run of bytes in `text` (at byte `offset` of `file`) that is not UTF-8 as an
/// invalid-character error, the first 20 of a file only; `reported` counts them across calls.
/// Returns how many runs this call found.
std::size_t report_invalid_utf8(DiagnosticSink& sink, FileId file, std::string_view text, std::size_t offset,
                                std::size_t& reported);

/// A located diagnostic on a model element (its span may be invalid for models built in code).
void report_at(DiagnosticSink& sink, DiagId id, const SourceSpan& span, std::string message);

/// A copy of `engine` whose variable and term names are identifiers ([A-Za-z][A-Za-z0-9_]*),
/// as FCL and FLL need (MATLAB names like 'Food-Quality' are not); each rename is a
/// lossy-conversion warning naming `format`.
[[nodiscard]] model::Engine with_identifier_names(const model::Engine& engine, DiagnosticSink& sink,
                                                  std::string_view format);

[[nodiscard]] bool is_case_insensitive_equal(std::string_view a, std::string_view b) noexcept;

} // namespace fuzzy::io::detail
