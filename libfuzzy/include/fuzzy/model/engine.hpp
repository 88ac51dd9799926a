// SPDX-License-Identifier: MIT
#pragma once

// The checked model: names resolved to ids, every default made explicit, every value validated.
// Produced by semantic::check, consumed by compile and by the writers (fmt, convert, plot).

#include <fuzzy/model/ids.hpp>
#include <fuzzy/model/membership.hpp>
#include <fuzzy/model/operators.hpp>
#include <fuzzy/source.hpp>

#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace fuzzy::model {

/// Which tool's meaning applies where the dialects disagree (docs/language.md, "Dialects").
enum class Dialect : std::uint8_t { iec, jfuzzylogic, fuzzylite };

/// A shape parameter bound to a variable's current value (IEC on-line adaptation, e.g.
/// jFuzzyLogic `TERM low := (0, 0) (mid, 1) (high, 0);`). `slot` indexes the shape's parameters
/// in declaration order (for Points: x0, y0, x1, y1, ...).
struct ParameterBinding {
    std::uint32_t slot = 0;
    VariableId variable = VariableId::none;
    bool negated = false;
};

struct Term {
    std::string name;
    Membership shape;
    double height = 1.0;
    std::vector<ParameterBinding> bindings;
    SourceSpan span;      ///< the whole TERM statement
    SourceSpan name_span;
};

enum class VariableKind : std::uint8_t { input, output };

struct Variable {
    std::string name;
    VariableKind kind = VariableKind::input;
    /// The universe. Inputs without RANGE keep ±inf. Outputs always have a finite range after
    /// check (given, or estimated from the terms as jFuzzyLogic does; missing-range lints that).
    double range_low = -std::numeric_limits<double>::infinity();
    double range_high = std::numeric_limits<double>::infinity();
    bool range_given = false;
    std::vector<Term> terms;
    bool enabled = true;

    // outputs only
    Defuzzifier defuzzifier = Defuzzifier::centroid;
    /// Samples for the fuzzylite-compatible integral defuzzifiers; 0 = exact.
    std::uint32_t resolution = 0;
    /// Accumulation given in DEFUZZIFY (fuzzylite, IEC examples); else the rule block's applies.
    std::optional<SNorm> accumulation;
    double default_value = std::numeric_limits<double>::quiet_NaN();
    bool no_change = false;      ///< DEFAULT := NC / LOCK : PREVIOUS
    bool lock_range = false;     ///< LOCK : RANGE — clamp the output (or input) to the range
    double initial_value = std::numeric_limits<double>::quiet_NaN(); ///< `:= init` in VAR

    SourceSpan span;      ///< the declaration
    SourceSpan name_span;
    SourceSpan block_span; ///< the FUZZIFY/DEFUZZIFY block, if any
};

/// A node of a rule antecedent, stored in Rule::nodes; children point backwards (postfix order,
/// the root is the last node).
struct ConditionNode {
    enum class Kind : std::uint8_t {
        proposition, ///< variable IS [hedges] term
        degree,      ///< a bare variable's value used as a degree (IEC imported degree)
        negation,    ///< 1 − child(a)
        conjunction, ///< T-norm(child(a), child(b))
        disjunction, ///< S-norm(child(a), child(b))
    };
    Kind kind = Kind::proposition;
    VariableId variable = VariableId::none;
    TermId term = TermId::none;
    std::vector<Hedge> hedges; ///< applied right to left: `very somewhat t` = very(somewhat(t))
    std::uint32_t a = 0, b = 0;
    SourceSpan span;
};

struct Consequent {
    VariableId variable = VariableId::none;
    TermId term = TermId::none;
    std::vector<Hedge> hedges;
    double weight = 1.0;                           ///< a per-conclusion WITH (IEC)
    VariableId weight_variable = VariableId::none; ///< WITH name
    SourceSpan span;
};

struct Rule {
    std::string label;
    std::vector<ConditionNode> nodes; ///< postfix; root = nodes.back()
    std::vector<Consequent> consequents;
    double weight = 1.0;
    VariableId weight_variable = VariableId::none;
    SourceSpan span;
    /// Set when the rule came from a RULETABLE cell: the table's span (the rule's span is the cell).
    std::optional<SourceSpan> table_span;
};

struct RuleBlock {
    std::string name;
    TNorm conjunction = TNorm::minimum;
    SNorm disjunction = SNorm::maximum;
    /// Activation (implication). Ignored by weighted defuzzifiers.
    TNorm activation = TNorm::minimum;
    /// Accumulation for outputs that give none in DEFUZZIFY.
    SNorm accumulation = SNorm::maximum;
    bool enabled = true;
    std::vector<Rule> rules;
    SourceSpan span;
};

struct Engine {
    std::string name;
    Dialect dialect = Dialect::iec;
    NormalizedSumMode nsum_mode = NormalizedSumMode::global;
    std::vector<Variable> variables;  ///< inputs and outputs, in declaration order
    std::vector<VariableId> inputs;   ///< the engine's input vector, in order
    std::vector<VariableId> outputs;  ///< the engine's output vector, in order
    std::vector<RuleBlock> blocks;    ///< evaluated in order; an output may feed a later block
    SourceSpan span;

    [[nodiscard]] const Variable& variable(VariableId id) const { return variables[index(id)]; }
    [[nodiscard]] Variable& variable(VariableId id) { return variables[index(id)]; }
    [[nodiscard]] std::optional<VariableId> find_variable(std::string_view name) const noexcept;
};

/// Every function block of a file, checked.
struct Library {
    std::vector<Engine> engines;
    [[nodiscard]] const Engine* find(std::string_view name) const noexcept;
};

} // namespace fuzzy::model
