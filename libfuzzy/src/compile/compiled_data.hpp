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
    /// A Function whose tape eval::expression::checked accepts: its crisp value is
    /// eval::expression::run, without evaluate_expression's checks (the same value).
    bool checked_function = false;
    std::uint32_t bound_index = no_index;
    /// Output terms of a piecewise_linear output: height·μ on the range as vertices in
    /// CompiledData::pl_vertices (count 0: the term is 0 on the range or has no area).
    std::uint32_t pl_begin = 0, pl_count = 0;
    /// eval::pl::form_of of those vertices: what the defuzzifier would otherwise recognise on
    /// every call (a trapezoid's closed-form coefficients).
    eval::pl::Form pl_form{};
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

/// An input variable of a sparse engine: where its terms can be non-zero. The sorted unique finite
/// ends of its terms' supports X₀ < … < X_{K−1} cut the line into the K + 1 intervals
/// (−∞, X₀), [X₀, X₁), …, [X_{K−1}, +∞]; interval k lists (CSR) the slots of the terms that can
/// be non-zero on it, a superset of those that are. A variable of curved terms has K = 0 and
/// lists every term.
struct SparseVariable {
    std::uint32_t variable = 0;
    std::uint32_t slot_begin = 0, slot_end = 0;
    std::uint32_t break_begin = 0, break_count = 0; ///< into CompiledData::sparse_breaks
    std::uint32_t interval_begin = 0;              ///< into sparse_intervals: break_count + 2 offsets
};

/// A consequent of a sparse engine's rule: where the rule's degree goes.
struct SparseConsequent {
    std::uint32_t output = 0;
    std::uint32_t term_slot = 0; ///< the term's slot in terms
    /// Takagi-Sugeno outputs: z is `z` (Constant, Singleton) or the Linear term's value.
    enum class Z : std::uint8_t { none, constant, linear };
    Z z_kind = Z::none;
    double z = 0.0;
};

/// A rule of a sparse engine: a flat antecedent and consequents without hedges or weights.
struct SparseRule {
    std::uint32_t leaf_begin = 0, leaf_end = 0; ///< into CompiledData::rule_leaves
    std::uint32_t rule = 0;                     ///< index into the rule degrees
    SparseConsequent first;                     ///< the first conclusion
    /// The others, into CompiledData::sparse_consequents.
    std::uint32_t consequent_begin = 0, consequent_end = 0;
    Rule::Form form = Rule::Form::leaf;
};

struct SparseOutput {
    enum class Kind : std::uint8_t { maximum, weighted_average, weighted_sum };
    Kind kind = Kind::maximum;
};

/// A rule of a small Takagi-Sugeno engine (CompiledData::small_ts): its antecedent and its z.
struct SmallTsRule {
    std::uint32_t leaf_begin = 0, leaf_end = 0; ///< into CompiledData::rule_leaves
    /// One leaf or MIN of two (the usual rules): the degree is min(memberships[a], memberships[b])
    /// (a = b for one leaf); otherwise (pair false) form over the leaves.
    bool pair = false;
    std::uint32_t a = 0, b = 0;
    Rule::Form form = Rule::Form::leaf;
    double z = 0.0;                              ///< Constant or Singleton: z
    const model::Linear* linear = nullptr;       ///< Linear: its term's coefficients, z computed
};

/// A conclusion of an engine on the weighted evaluator (CompiledData::weighted), by consequent:
/// its Consequent's fields and how its term's crisp value is found once the degree is known.
struct WeightedConsequent {
    enum class Z : std::uint8_t {
        later,    ///< the output's terms read other outputs: defuzzify_output when it is finished
        constant, ///< a finite Constant or Singleton: `z`
        value,    ///< any other term of a Takagi-Sugeno output: eval::crisp_value
        linear,   ///< a Linear of input variables
        function, ///< a Function of input variables whose tape eval::expression::checked accepts
        ramp, sigmoid, s_shape, z_shape, concave, ///< Tsukamoto: the inverse at the degree
    };
    Z z_kind = Z::later;
    /// No hedges, weight 1, no weight variable: the level is the running degree.
    bool plain = false;
    std::uint32_t output = 0, term = 0;
    std::uint32_t activated_begin = 0; ///< the output's first activated slot
    std::uint32_t hedge_begin = 0, hedge_end = 0; ///< into CompiledData::hedges, applied last to first
    std::uint32_t weight_variable = no_index;
    double weight = 1.0;
    double z = 0.0; ///< constant
    /// Tsukamoto: the shape's parameters (Ramp start, end; Sigmoid inflection, slope; SShape and
    /// ZShape start, end; Concave inflection, end), the term's height, the output's range.
    double p0 = 0.0, p1 = 0.0, height = 1.0, low = 0.0, high = 0.0;
    const model::Membership* shape = nullptr; ///< linear, function, value: the term's shape in terms
};

/// An antecedent of an engine on the weighted evaluator, by rule. `chain`: hedged memberships
/// joined by one T-norm or S-norm, left to right (((l₀ ∘ l₁) ∘ l₂) …, NaN in gives NaN as in the
/// nodes), each leaf its membership under its hedges; `flat`: the rule's flat form; `nodes`: the
/// node interpreter.
struct WeightedRule {
    enum class Kind : std::uint8_t { flat, chain, nodes };
    Kind kind = Kind::nodes;
    Node::Op op = Node::Op::membership; ///< chain: t_norm, s_norm, or membership for one leaf
    std::uint8_t code = 0;               ///< chain: the norm
    std::uint32_t leaf_begin = 0, leaf_end = 0; ///< chain: into CompiledData::weighted_leaves
};

/// A leaf of a chain: memberships[slot] under weighted_hedges[hedge_begin, hedge_end), applied in
/// that order.
struct WeightedLeaf {
    std::uint32_t slot = 0;
    std::uint32_t hedge_begin = 0, hedge_end = 0;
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

    /// The sparse evaluator (CompileOptions::sparse_evaluation): one block of flat rules without
    /// hedges or weights in their conclusions, every input term
    /// non-negative with known support, every output MAX-accumulated integral or Takagi-Sugeno
    /// (Constant, Singleton or Linear of the inputs). evaluate() then computes only the
    /// memberships that can be non-zero and runs only the rules whose pivot leaf is non-zero.
    bool sparse = false;
    std::vector<SparseVariable> sparse_variables; ///< the inputs, in fuzzified_variables order
    std::vector<double> sparse_breaks;
    std::vector<std::uint32_t> sparse_intervals;  ///< per variable break_count + 2 offsets into sparse_candidates
    std::vector<std::uint32_t> sparse_candidates; ///< term slots
    /// Rules grouped by pivot: a MIN, PROD or single-leaf rule is 0 when its pivot leaf is 0, so
    /// it runs only when memberships[slot] ≠ 0; its group is sparse_rules[pivot_begin[slot],
    /// pivot_begin[slot + 1]). The rules after pivot_begin.back() (MAX antecedents) always run.
    std::vector<SparseRule> sparse_rules;
    std::vector<SparseConsequent> sparse_consequents;
    std::vector<std::uint32_t> pivot_begin;        ///< by term slot, size terms + 1
    std::uint32_t sparse_always_begin = 0, sparse_rule_count = 0; ///< pivot_begin.back(), sparse_rules.size()
    std::vector<std::uint32_t> pivot_variables;    ///< indices into sparse_variables that hold pivots
    std::vector<SparseOutput> sparse_outputs;      ///< by output

    /// The small Takagi-Sugeno evaluator (CompileOptions::small_takagi_sugeno; not with sparse):
    /// one enabled block of flat rules, one enabled output written by it, weighted_average or
    /// weighted_sum, not Tsukamoto nor merged singletons, every term Constant or Singleton with a
    /// finite value or Linear, no bound parameters. evaluate() then runs the rules and sums their
    /// degree·z in one loop and writes no activated array (inspect.cpp rebuilds it, sparse_last).
    bool small_ts = false;
    bool small_ts_sum = false;                     ///< weighted_sum (else weighted_average)
    /// Rule order. Their Linear pointers are into terms, which compile() fills before them and
    /// never changes after (CompiledData lives in one shared_ptr, never copied).
    std::vector<SmallTsRule> small_ts_rules;

    /// The weighted evaluator (CompileOptions::weighted_outputs; not with sparse or small_ts): one
    /// enabled block, no bound parameters, no rule reading an output, every output weighted_average
    /// or weighted_sum (Takagi-Sugeno or Tsukamoto, not merged singletons). evaluate() then runs
    /// the rules as the general path does and adds degree·z to each output's sums as the
    /// conclusions fire; outputs whose terms read other outputs are finished by defuzzify_output.
    bool weighted = false;
    std::vector<WeightedConsequent> weighted_consequents; ///< by consequent
    std::vector<std::uint8_t> weighted_later;            ///< by output: its terms read outputs
    std::vector<std::uint32_t> weighted_finish;          ///< outputs in the general path's finishing order
    std::vector<WeightedRule> weighted_rules;             ///< by rule
    std::vector<WeightedLeaf> weighted_leaves;
    std::vector<model::Hedge> weighted_hedges;
};

} // namespace fuzzy::detail
