// SPDX-License-Identifier: MIT
#pragma once

// The private layout of a CompiledEngine and of a Workspace. Everything here is flat arrays of
// PODs indexed by 32-bit ids; evaluate() walks them without allocating or comparing strings.

#include <fuzzy/compile/compiled_engine.hpp>
#include <fuzzy/model/engine.hpp>

#include "eval/defuzzify_pl.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace fuzzy::detail {

inline constexpr std::uint32_t no_index = 0xffffffffu;

/// One step of a rule antecedent. Children are absolute indices into the node array; the
/// value of node i lands in WorkspaceData::nodes[i].
struct Node {
    enum class Op : std::uint8_t {
        membership,      ///< memberships[a]
        output_degree,   ///< accumulated degree of term b in output a's activated set (fuzzylite chaining)
        variable_degree, ///< the value of variable a, clamped to [0, 1] (IEC imported degree)
        hedge,           ///< hedge(code) of nodes[a]
        negate,          ///< 1 − nodes[a]
        t_norm,          ///< T-norm(code) of nodes[a], nodes[b]
        s_norm,          ///< S-norm(code) of nodes[a], nodes[b]
    };
    Op op;
    std::uint8_t code = 0;
    std::uint32_t a = 0;
    std::uint32_t b = 0;
};

struct Consequent {
    std::uint32_t output = 0;       ///< index into CompiledData::outputs
    std::uint32_t term = 0;
    std::uint32_t hedge_begin = 0, hedge_end = 0; ///< into CompiledData::hedges
    double weight = 1.0;
    std::uint32_t weight_variable = no_index;
};

struct Rule {
    /// How evaluate() computes the antecedent: through the nodes, or (flat forms, found at
    /// compile time) straight from the memberships in rule_leaves[leaf_begin, leaf_end).
    enum class Form : std::uint8_t {
        nodes,
        leaf,    ///< one membership
        minimum, ///< MIN of the leaves (any tree of MIN: the order does not matter)
        maximum, ///< MAX of the leaves
        product, ///< ((l₀·l₁)·l₂)…, the order the nodes multiply in
    };
    Form form = Form::nodes;
    /// One consequent, no hedges, every weight 1 (no weight variables): the consequent's degree
    /// is the rule's.
    bool simple = false;
    std::uint32_t leaf_begin = 0, leaf_end = 0;
    std::uint32_t node_begin = 0, node_end = 0; ///< root = node_end − 1
    std::uint32_t consequent_begin = 0, consequent_end = 0;
    double weight = 1.0;
    std::uint32_t weight_variable = no_index;
};

/// A simple rule with a flat antecedent, as the block's tight loop reads it.
struct FlatRule {
    std::uint32_t leaf_begin = 0, leaf_end = 0; ///< into CompiledData::rule_leaves
    std::uint32_t output = 0, term = 0;
    std::uint32_t activated_begin = 0;          ///< the output's first activated slot
    Rule::Form form = Rule::Form::leaf;
};

struct Block {
    std::uint32_t rule_begin = 0, rule_end = 0;
    /// Every rule is simple and flat: evaluate() runs flat_rules[flat_begin, flat_begin + size).
    bool flat = false;
    std::uint32_t flat_begin = 0;
    model::TNorm activation = model::TNorm::minimum;
    bool enabled = true;
    /// Outputs whose last writer is this block: defuzzified right after it, so later blocks
    /// can read their crisp values.
    std::vector<std::uint32_t> finished_outputs;
};

/// A variable's term as the evaluator sees it.
struct Term {
    /// The shapes evaluate() reads from `p` instead of visiting `shape` (same formulas).
    enum class Kind : std::uint8_t { other, triangle, trapezoid, constant, points, linear, singleton };
    model::Membership shape;
    Kind kind = Kind::other;
    double p[4] = {0.0, 0.0, 0.0, 0.0};
    double height = 1.0;
    bool bound = false; ///< has parameters bound to variables: use the workspace's copy
    std::uint32_t bound_index = no_index;
    /// Output terms of a piecewise_linear output: height·μ on the range as vertices in
    /// CompiledData::pl_vertices (count 0: the term is 0 on the range or has no area).
    std::uint32_t pl_begin = 0, pl_count = 0;
};

struct Output {
    model::VariableId variable{};
    model::Defuzzifier defuzzifier = model::Defuzzifier::centroid;
    model::SNorm accumulation = model::SNorm::maximum;
    model::TNorm activation = model::TNorm::minimum;
    std::uint32_t resolution = 0;
    double low = 0.0, high = 1.0;
    double default_value = 0.0;
    bool no_change = false;
    bool lock_range = false;
    bool enabled = true;
    bool tsukamoto = false;     ///< weighted defuzzifier over monotonic terms
    bool merge_singletons = false; ///< jFuzzyLogic COGS: equal x merged by ACCU
    bool fuzzify_after = false; ///< later blocks read its crisp value through its terms
    /// Exact, MAX of MIN/PROD-activated piecewise-linear terms, centroid, bisector or one of the
    /// maxima: defuzzified
    /// by eval::pl from the terms' precomputed vertices.
    bool piecewise_linear = false;
    std::uint32_t term_begin = 0, term_end = 0;          ///< into CompiledData::terms
    std::uint32_t activated_begin = 0, activated_capacity = 0; ///< slots in the workspace
    std::size_t scratch = 0;    ///< doubles the defuzzifier needs
};

struct CompiledData {
    model::Engine model;
    std::vector<std::string> input_names, output_names;
    std::vector<std::uint32_t> input_variables;   ///< input index → variable id
    struct InputLock { double low = 0.0, high = 0.0; bool on = false; };
    std::vector<InputLock> input_locks;           ///< input index → its LOCK-RANGE clamp
    std::vector<std::uint32_t> output_of_variable; ///< variable id → output index or no_index

    std::vector<Term> terms;                 ///< every variable's terms, variable by variable
    std::vector<std::uint32_t> term_base;    ///< variable id → first slot in terms / memberships
    /// Variables whose memberships are computed up front (inputs); per variable the slot range.
    std::vector<std::uint32_t> fuzzified_variables;
    std::vector<model::ParameterBinding> bindings; ///< all bindings, grouped by bound term
    std::vector<std::uint32_t> binding_begin;      ///< bound term → first binding (size + 1)
    std::vector<std::uint32_t> bound_term_slot;    ///< bound term → its index in terms

    std::vector<Node> nodes;
    std::vector<std::uint32_t> rule_leaves; ///< membership slots of flat rules
    std::vector<FlatRule> flat_rules;       ///< the rules of flat blocks, in order
    std::vector<model::Hedge> hedges;
    std::vector<Consequent> consequents;
    std::vector<Rule> rules;
    std::vector<Block> blocks;
    std::vector<Output> outputs;
    std::vector<std::uint32_t> unwritten_outputs; ///< outputs no rule writes: always their DEFAULT

    bool fuzzylite_thresholds = false; ///< drop activations ≤ 1e-6 like fuzzylite's Op::isGt
    std::vector<eval::pl::Vertex> pl_vertices; ///< of the terms of piecewise_linear outputs
    std::size_t max_pl_terms = 0;              ///< terms of the largest piecewise_linear output
    std::size_t max_scratch = 0;
    std::size_t activated_slots = 0;
};

} // namespace fuzzy::detail
