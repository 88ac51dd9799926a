// SPDX-License-Identifier: MIT
#pragma once

// The private layout of a CompiledEngine and of a Workspace. Everything here is flat arrays of
// PODs indexed by 32-bit ids; evaluate() walks them without allocating or comparing strings.

#include <fuzzy/compile/compiled_engine.hpp>
#include <fuzzy/model/engine.hpp>

#include "eval/crisp.hpp"
#include "eval/defuzzify_curved.hpp"
#include "eval/defuzzify_pl.hpp"

#include <cstdint>
#include <span>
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
        /// ((l₀ ⊕ l₁) ⊕ l₂)…, a ⊕ b = a + b − a·b (eval::s_norm's algebraic sum), the order of the
        /// nodes (CompileOptions::flat_algebraic_sum). Only the general path runs it: the
        /// sparse, rule-table, small Takagi-Sugeno and weighted evaluators take such rules as nodes.
        algebraic_sum,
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
    /// The shapes evaluate() reads from `p` instead of visiting `shape` (same formulas). bell:
    /// center, width, 2·slope and eval::shapes::bell_whole_exponent(slope); gaussian: mean, sd
    /// (these two last: slot_membership tests kind >= bell).
    enum class Kind : std::uint8_t { other, triangle, trapezoid, constant, points, linear, singleton, bell, gaussian };
    model::Membership shape;
    Kind kind = Kind::other;
    std::uint32_t tape_begin = 0; ///< checked_function: its first step (here, it fills the padding after kind)
    double p[4] = {0.0, 0.0, 0.0, 0.0};
    double height = 1.0;
    bool bound = false; ///< has parameters bound to variables: use the workspace's copy
    /// A Function whose tape eval::expression::checked accepts: its crisp value is
    /// eval::expression::run_steps from CompiledData::tape_steps[tape_begin], the tape's
    /// eval::expression::compile_steps (evaluate_expression's value, without its checks).
    bool checked_function = false;
    /// On a pl_partition output: the support overlaps that of the term before (slot − 1).
    bool pl_overlaps_previous = false;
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
    /// A piecewise_linear centroid whose terms with area are eval::pl::partition_of (every subset
    /// a partition in term order; CompileOptions::partition_centroid): evaluate() feeds their
    /// closed forms straight to eval::pl::Partition, without the list for eval::pl::defuzzify.
    bool pl_partition = false;
    std::uint32_t term_begin = 0, term_end = 0;          ///< into CompiledData::terms
    std::uint32_t activated_begin = 0, activated_capacity = 0; ///< slots in the workspace
    std::size_t scratch = 0;    ///< doubles the defuzzifier needs
    /// eval::prepare_curved of the terms (CompileOptions::prepare_curved_outputs; bound terms not
    /// prepared); empty when not prepared.
    eval::CurvedOutput curved;
};

/// The operators and range of an output as eval::defuzzify takes them (no variable values, nothing
/// prepared).
inline eval::Aggregation aggregation_of(const Output& out, model::NormalizedSumMode nsum) noexcept {
    eval::Aggregation a;
    a.activation = out.activation;
    a.accumulation = out.accumulation;
    a.nsum = nsum;
    a.low = out.low;
    a.high = out.high;
    a.resolution = out.resolution;
    return a;
}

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

/// An input term of a small Takagi-Sugeno engine (CompiledData::small_ts), as its evaluator
/// computes it: the kind picks an eval::shapes formula at compile time, p holds its parameters
/// (with what the formula computes from them alone hoisted, bit for bit).
struct SmallTsTerm {
    enum class Kind : std::uint8_t {
        triangle,   ///< p: a, b, c (a, c not infinite: shapes::triangle<true>)
        trapezoid,  ///< p: a, b, c, d (a, d not infinite: shapes::trapezoid<true>)
        ramp,       ///< p: start, end
        gaussian,   ///< p: mean, 2·sd² (finite, non-zero: gauss_hoisted)
        bell,       ///< p: center, width, e = 2·slope, eval::pow_exponent_head(e) (fast_pow)
        bell_whole, ///< p: center, width, 2·slope; whole: bell_whole_exponent (squarings)
        pi_shape,   ///< p: bottom left, top left, top right, bottom right (finite)
        s_z,        ///< SShape or ZShape, p: start, end, u, s (u = 0, s = 1 for S; 1, −1 for Z: s_or_z)
        other,      ///< eval::shapes::evaluate(*shape)
    };
    Kind kind = Kind::other;
    double p[4] = {0.0, 0.0, 0.0, 0.0};
    double height = 1.0;
    std::uint32_t slot = 0;     ///< into the memberships
    std::uint32_t variable = 0; ///< into the variable values
    unsigned whole = 0;         ///< bell_whole: the exponent 2·slope
    const model::Membership* shape = nullptr; ///< other: the term's shape (into terms)
};

/// A run of small_ts_terms of one kind: the evaluator's loop over it has no dispatch inside.
/// [begin, end) points into CompiledData::small_ts_terms, which compile() fills before the groups
/// and never changes after.
struct SmallTsGroup {
    SmallTsTerm::Kind kind = SmallTsTerm::Kind::other;
    const SmallTsTerm* begin = nullptr;
    const SmallTsTerm* end = nullptr;
};

/// One product coefficient·value of a Linear consequent.
struct SmallTsProduct {
    double coefficient = 0.0;
    std::uint32_t variable = 0;
};

/// A rule of a small Takagi-Sugeno engine: its antecedent and its z = z0 + Σ products
/// [z_begin, z_end) in order (a Constant or Singleton has none; a Linear's constant is z0).
struct SmallTsRule {
    /// The membership slots of the leaves (leaf, min2, max2: a rule of one leaf repeats it;
    /// product2: a rule of one leaf has slot terms.size(), the workspace's 1), or for the general
    /// form leaf[0], leaf[1] = leaf_begin, leaf_end into rule_leaves.
    std::uint32_t leaf[4] = {0, 0, 0, 0};
    double z0 = 0.0;
    /// Into CompiledData::small_ts_products, which compile() fills before the rules and never
    /// changes after.
    const SmallTsProduct* z_begin = nullptr;
    const SmallTsProduct* z_end = nullptr;
    Rule::Form form = Rule::Form::leaf;   ///< general form only
    /// SmallTsZ::dense*: the coefficients of values[0 .. small_ts_dense) (into small_ts_dense_coefficients).
    const double* dense = nullptr;
};

/// How z is computed for every rule: z0 alone (Constant, Singleton); z0 + Σ c[i]·values[i] over
/// the first small_ts_dense variables (every Linear has one coefficient per input, inputs first,
/// the usual fuzzylite Linear; dense1 to dense8 for 1 to 8 of them, unrolled); or the products.
enum class SmallTsZ : std::uint8_t { constant, dense1, dense2, dense3, dense4, dense5, dense6, dense7, dense8, dense, products };

/// How every rule of a small Takagi-Sugeno engine computes its degree: one membership, MIN or
/// MAX of two (or one leaf), PROD of two (or one leaf, times 1), three or four, or (general)
/// Rule::Form over its leaves, with the NaN test of products that can be 0·∞.
enum class SmallTsForm : std::uint8_t { leaf, min2, max2, product2, product3, product4, general };

/// A combination of input-term groups, rule form and z kinds for which evaluate() has a small
/// Takagi-Sugeno evaluator of its own (CompiledData::small_ts_fixed): no dispatch on the group's
/// kind nor on the rule loop, the one or two groups inline. finite_z is the z kind of the rule
/// loop when every input is finite (CompiledData::small_ts_finite_kernel). Only for plain inputs
/// (small_ts_plain_inputs) and an output that no term reads.
struct SmallTsFixed {
    SmallTsTerm::Kind first = SmallTsTerm::Kind::other;
    SmallTsTerm::Kind second = SmallTsTerm::Kind::other; ///< groups == 2
    unsigned groups = 1;
    SmallTsForm form = SmallTsForm::general;
    SmallTsZ z = SmallTsZ::products;
    SmallTsZ finite_z = SmallTsZ::products;
};

/// The combinations that have an evaluator of their own: those of the Takagi-Sugeno engines of
/// the fuzzylite and MATLAB examples (one kind of input term, or Trapezoids with Gaussians, or
/// Pi shapes with their S and Z ends; one leaf, MIN, MAX or products of two or four).
inline constexpr SmallTsFixed small_ts_fixed_kernels[] = {
    {SmallTsTerm::Kind::triangle, SmallTsTerm::Kind::other, 1, SmallTsForm::leaf, SmallTsZ::constant, SmallTsZ::constant},
    {SmallTsTerm::Kind::triangle, SmallTsTerm::Kind::other, 1, SmallTsForm::leaf, SmallTsZ::dense1, SmallTsZ::dense1},
    {SmallTsTerm::Kind::trapezoid, SmallTsTerm::Kind::other, 1, SmallTsForm::min2, SmallTsZ::constant, SmallTsZ::constant},
    {SmallTsTerm::Kind::trapezoid, SmallTsTerm::Kind::other, 1, SmallTsForm::min2, SmallTsZ::dense2, SmallTsZ::constant},
    {SmallTsTerm::Kind::ramp, SmallTsTerm::Kind::other, 1, SmallTsForm::leaf, SmallTsZ::constant, SmallTsZ::constant},
    {SmallTsTerm::Kind::s_z, SmallTsTerm::Kind::other, 1, SmallTsForm::leaf, SmallTsZ::dense3, SmallTsZ::dense3},
    {SmallTsTerm::Kind::pi_shape, SmallTsTerm::Kind::s_z, 2, SmallTsForm::leaf, SmallTsZ::dense7, SmallTsZ::dense7},
    {SmallTsTerm::Kind::gaussian, SmallTsTerm::Kind::other, 1, SmallTsForm::leaf, SmallTsZ::dense1, SmallTsZ::dense1},
    {SmallTsTerm::Kind::gaussian, SmallTsTerm::Kind::other, 1, SmallTsForm::leaf, SmallTsZ::dense5, SmallTsZ::dense5},
    {SmallTsTerm::Kind::gaussian, SmallTsTerm::Kind::other, 1, SmallTsForm::product2, SmallTsZ::constant, SmallTsZ::constant},
    {SmallTsTerm::Kind::bell, SmallTsTerm::Kind::other, 1, SmallTsForm::product2, SmallTsZ::dense2, SmallTsZ::dense2},
    {SmallTsTerm::Kind::bell_whole, SmallTsTerm::Kind::other, 1, SmallTsForm::product2, SmallTsZ::dense2, SmallTsZ::dense2},
    {SmallTsTerm::Kind::bell_whole, SmallTsTerm::Kind::other, 1, SmallTsForm::product4, SmallTsZ::dense4, SmallTsZ::dense4},
    {SmallTsTerm::Kind::trapezoid, SmallTsTerm::Kind::gaussian, 2, SmallTsForm::max2, SmallTsZ::dense2, SmallTsZ::constant},
};

/// A term of an input variable on one open interval between two breaks of the rule-table
/// evaluator (CompiledData::table): height·μ there is a constant, or
/// height·(y0 + (dy·(x − x0))/dx), which is the shape's own formula on that interval bit for bit
/// (a Triangle's, Trapezoid's or Points' side; dy = ±1 for the first two), or anything else
/// (other: the shape is evaluated).
struct TablePiece {
    /// gaussian: x0 = mean, dx = 2·sd² (finite, non-zero: shapes::gauss_hoisted); bell: x0 =
    /// center, dx = width, dy = 2·slope, value = pow_exponent_head(dy) (shapes::bell_fractional);
    /// bell_whole: the same with value = its whole exponent (shapes::bell); other:
    /// shapes::evaluate of the term. (CompileOptions::table_curved_terms off: Gaussians and Bells
    /// are other.)
    enum class Kind : std::uint8_t { constant, linear, other, gaussian, bell, bell_whole };
    Kind kind = Kind::other;
    std::uint32_t slot = 0; ///< the term's slot in terms / memberships
    double value = 0.0;     ///< constant: height·μ; linear: y0
    double x0 = 0.0, dy = 0.0, dx = 1.0;
    double height = 1.0;
};

/// An input of a rule-table engine. Its line is cut at the finite vertices of its Triangle,
/// Trapezoid and Points terms and at the support ends of the others, X₀ < … < X_{K−1}; list k
/// (k ≤ K) holds the pieces of the terms not 0 on the open interval (X_{k−1}, X_k) (X₋₁ = −∞,
/// X_K = +∞, both included), list K + 1 every term as `other` (x at a break).
struct TableVariable {
    std::uint32_t variable = 0;
    std::uint32_t input = 0; ///< index into the inputs of evaluate()
    double lock_low = 0.0, lock_high = 0.0; ///< its LOCK-RANGE clamp, when lock_on
    bool lock_on = false;
    std::uint32_t slot_begin = 0, slot_end = 0;
    /// Into CompiledData::table_breaks: the breaks, then NaN up to 2^levels − 1 entries (a
    /// branch-free binary search counts the breaks ≤ x in `levels` steps); a NaN before them
    /// (the test for x at the break below needs no test for k = 0).
    std::uint32_t break_begin = 0, break_count = 0, levels = 0;
    std::uint32_t list_begin = 0; ///< into table_lists: break_count + 3 offsets
};

/// What the walk over the combinations reads of a TablePiece (same index).
struct TableCandidate {
    std::uint32_t slot = 0; ///< the term's slot in memberships
    std::uint32_t term = 0; ///< the term's index in its variable
};

/// Rules of a rule-table engine over one sequence of inputs: MIN or PROD of one membership of
/// each, in this order (PROD multiplies left to right, as the nodes do). The rule of the terms
/// (t₀, …, t_{n−1}) is table_cells[cell_begin + Σ tᵢ·strideᵢ], no_index when there is none.
struct TableGroup {
    std::uint32_t dim_begin = 0, dim_count = 0; ///< into table_dims
    std::uint32_t cell_begin = 0;
    Rule::Form form = Rule::Form::minimum;       ///< minimum or product (leaf: one dimension)
    /// table_dims[dim_begin]'s variable and stride and table_dims[dim_begin + 1]'s variable (0
    /// when there is none): what the walk of one or two inputs reads, without table_dims.
    std::uint32_t variable0 = 0, stride0 = 0, variable1 = 0;
};

/// Inputs of a rule-table rule at most (more: the evaluator is not used).
inline constexpr std::uint32_t table_max_dims = 16;

struct TableDim {
    std::uint32_t variable = 0; ///< index into table_variables
    std::uint32_t stride = 0;
};

/// A conclusion of a rule-table engine's rule: MAX of the degree into the output's term.
struct TableConclusion {
    std::uint32_t output = 0;    ///< outputs.size() for none (a sink nobody reads)
    std::uint32_t term_slot = 0; ///< its slot in terms; terms.size() for none
    std::uint64_t bit = 0;       ///< 1 << (index of the term in the output)
    /// Takagi-Sugeno outputs (weighted average or sum): Σ degree·z and Σ degree instead, z the
    /// Constant's or Singleton's (finite) `z` or the Linear term's value.
    SparseConsequent::Z z_kind = SparseConsequent::Z::none;
    double z = 0.0;
};

/// A rule of a rule-table engine: its first conclusion that counts, the others in
/// CompiledData::table_conclusions. Conclusions to terms without area (pl_count 0) are left out:
/// defuzzify_best gives NaN with or without them.
struct TableRule {
    TableConclusion first;
    std::uint32_t extra_begin = 0, extra_end = 0;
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
    /// Plain, constant, and its rule's running degree is still the fired degree when it is reached
    /// (no conclusion before it with hedges, or the hedges do not carry over): its level is not 0.
    bool fast = false;
    std::uint32_t output = 0, term = 0;
    std::uint32_t activated_begin = 0; ///< the output's first activated slot
    std::uint32_t hedge_begin = 0, hedge_end = 0; ///< into CompiledData::hedges, applied last to first
    std::uint32_t weight_variable = no_index;
    double weight = 1.0;
    double z = 0.0; ///< constant
    /// Tsukamoto: what the inverse needs that does not depend on the degree (Ramp start and
    /// end − start; Sigmoid inflection, −slope, and in low and high its values at degrees 0 and 1;
    /// SShape and ZShape start, end; Concave inflection, end), the term's height.
    double p0 = 0.0, p1 = 0.0, height = 1.0, low = 0.0, high = 0.0;
    const model::Membership* shape = nullptr; ///< linear, function, value: the term's shape in terms
    const eval::expression::Step* tape = nullptr; ///< function: its Term's steps in tape_steps
};

/// An antecedent of an engine on the weighted evaluator, by rule. `chain`: hedged memberships
/// joined by one T-norm or S-norm, left to right (((l₀ ∘ l₁) ∘ l₂) …, NaN in gives NaN as in the
/// nodes), each leaf its membership under its hedges; `flat`: the rule's flat form; `nodes`: the
/// node interpreter.
struct WeightedRule {
    enum class Kind : std::uint8_t { flat, chain, nodes };
    Kind kind = Kind::nodes;
    /// Membership slots (bit s: slot s < 64) any of which being 0 makes the rule's degree +0
    /// exactly (CompileOptions::skip_zero_rules): evaluate() then writes the degree without
    /// computing it. 0: the rule is always computed.
    std::uint64_t guard = 0;
    Node::Op op = Node::Op::membership; ///< chain: t_norm, s_norm, or membership for one leaf
    std::uint8_t code = 0;               ///< chain: the norm
    Rule::Form form = Rule::Form::nodes; ///< flat: the rule's form
    bool simple = false;                 ///< the Rule's `simple`
    bool weighted = false;               ///< the rule has a weight other than 1 or a weight variable
    bool fast = false;                   ///< every conclusion is WeightedConsequent::fast
    /// Not simple, every conclusion plain and to a Tsukamoto term: each at the fired degree (not
    /// 0), its crisp value the inverse.
    bool inverses = false;
    /// Chain: into CompiledData::weighted_slots; flat: the Rule's range of rule_leaves.
    std::uint32_t leaf_begin = 0, leaf_end = 0;
    std::uint32_t consequent_begin = 0, consequent_end = 0; ///< the Rule's
};

/// A hedged membership of a chain: memberships[slot] under weighted_hedges[hedge_begin, hedge_end),
/// applied in that order.
struct WeightedLeaf {
    std::uint32_t slot = 0;
    std::uint32_t hedge_begin = 0, hedge_end = 0;
    /// The membership is in [0, 1] and every hedge keeps +0 at +0: at +0 the hedges are not run.
    bool zero_stays = false;
};

/// A run of CompiledData::weighted_hedged [begin, end) that share their hedges: one loop each,
/// `very`, `extremely` and `very very` without a dispatch per hedge, another single hedge with
/// one dispatch per run.
struct WeightedHedgeRun {
    enum class Kind : std::uint8_t { any_hedges, very, extremely, very_very, single };
    Kind kind = Kind::any_hedges;
    model::Hedge hedge = model::Hedge::very; ///< single
    std::uint32_t begin = 0, end = 0;
};

/// A conclusion of an engine on the weighted evaluator's inverse form (CompiledData::weighted_inverse):
/// its rule, its term and its WeightedConsequent's prepared parameters (p0, p1; `a` the Sigmoid's
/// value at degree 0 or the term's height, `b` the Sigmoid's value at degree 1 or, for SShapes and
/// ZShapes whose second root is past the shape, height·1 or height·0; `z_shape` which of the two
/// such a shape is).
struct WeightedInverse {
    std::uint32_t rule = 0, term = 0;
    double p0 = 0.0, p1 = 0.0, a = 1.0, b = 0.0;
    bool z_shape = false;
};

/// Consecutive conclusions of one output to terms of one inverse kind: CompiledData::weighted_inverses
/// [begin, end). `sigmoid_above`: a Sigmoid whose degree is known to exceed fuzzylite's 1e-6
/// (fuzzylite thresholds), so it is never is_eq to 0. `shape_past`: SShapes and ZShapes
/// (WeightedInverse::z_shape) whose second root's membership is the constant in WeightedInverse::b
/// (eval::inverse::second_root_past), in one run: one loop for both, as tsukamoto.fcl's
/// S | Z | S conclusions are.
struct WeightedInverseRun {
    enum class Kind : std::uint8_t { ramp, sigmoid, sigmoid_above, s_shape, z_shape, shape_past, concave };
    Kind kind = Kind::ramp;
    std::uint32_t begin = 0, end = 0;
};

/// An output of an engine on the weighted evaluator's inverse form, in weighted_finish order: its
/// conclusions' runs, CompiledData::weighted_inverse_runs [run_begin, run_end).
struct WeightedInverseOutput {
    std::uint32_t output = 0, activated_begin = 0;
    std::uint32_t run_begin = 0, run_end = 0;
    std::uint32_t variable = 0; ///< the output's variable id
    /// The defuzzifier's step: 0 the output is disabled (NaN), 1 weighted average, 2 weighted sum.
    std::uint8_t mode = 0;
    bool lock_range = false; ///< the Output's
};

struct CompiledData;
struct WorkspaceData;

/// The small Takagi-Sugeno evaluator that evaluate() runs for an engine (CompiledData::small_ts).
using SmallTsEvaluator = void (*)(const CompiledData&, std::span<const double>, std::span<double>, WorkspaceData&) noexcept;

/// By CompiledData::small_ts_fixed: the general small Takagi-Sugeno evaluator for 0, else the
/// one made for small_ts_fixed_kernels[fixed − 1] (eval/evaluate.cpp).
SmallTsEvaluator small_ts_evaluator(std::uint8_t fixed) noexcept;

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
    /// The degree a rule must exceed to fire: fuzzylite fires a rule only when Op::isGt(degree, 0)
    /// holds, with its global tolerance 1e-6; 0 in the other dialects.
    double fire_threshold() const noexcept { return fuzzylite_thresholds ? 1e-6 : 0.0; }
    std::vector<eval::pl::Vertex> pl_vertices; ///< of the terms of piecewise_linear outputs
    std::vector<eval::expression::Step> tape_steps; ///< of the checked Function terms (Term::tape_begin)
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

    /// The small Takagi-Sugeno evaluator (CompileOptions::small_takagi_sugeno; compile() tries it
    /// before the sparse evaluator, which then does not take the engine):
    /// one enabled block of flat rules, one enabled output written by it, weighted_average or
    /// weighted_sum, not Tsukamoto nor merged singletons, every term Constant or Singleton with a
    /// finite value or Linear, no bound parameters. evaluate() then runs the rules and sums their
    /// degree·z in one loop and writes no activated array (inspect.cpp rebuilds it, sparse_last).
    bool small_ts = false;
    bool small_ts_sum = false;                     ///< weighted_sum (else weighted_average)
    SmallTsForm small_ts_form = SmallTsForm::general;
    SmallTsZ small_ts_z = SmallTsZ::products;
    std::uint8_t small_ts_kernel = 0;   ///< small_ts_form · 11 + small_ts_z: the rule loop evaluate() runs
    /// The rule loop when every input is finite: with Constant z when every Linear coefficient is
    /// 0 (then c·x is ±0 and z0 + ±0 = z0 for z0 not −0), else small_ts_kernel.
    std::uint8_t small_ts_finite_kernel = 0;
    double small_ts_threshold = 0.0;    ///< 1e-6 in the fuzzylite dialect (fuzzylite_thresholds), else 0
    bool small_ts_reads_output = true;  ///< a Linear reads the output variable (NaN while the rules run)
    std::uint32_t small_ts_dense = 0;    ///< SmallTsZ::dense*: the Linear terms' coefficient count
    std::vector<double> small_ts_dense_coefficients; ///< filled before the rules point into it
    bool small_ts_plain_inputs = false; ///< input i is variable i, none has LOCK-RANGE
    /// The rules' products can be NaN (0·∞: an input term's height or value may be infinite).
    bool small_ts_nan_degrees = true;
    std::vector<SmallTsRule> small_ts_rules; ///< rule order
    std::vector<SmallTsProduct> small_ts_products;
    /// The input terms grouped by kind. Their shape pointers are into terms, which compile()
    /// fills before them and never changes after (CompiledData lives in one shared_ptr).
    std::vector<SmallTsTerm> small_ts_terms;
    std::vector<SmallTsGroup> small_ts_groups;
    bool small_ts_one_group = false;   ///< one group (the usual engine): small_ts_group, no group loop
    SmallTsGroup small_ts_group;       ///< small_ts_groups[0]
    SmallTsGroup small_ts_second_group; ///< small_ts_groups[1], if any
    /// 1 + the index of the engine's combination in small_ts_fixed_kernels: evaluate() runs the
    /// evaluator made for it (CompileOptions::small_takagi_sugeno_fixed); 0: the general one.
    std::uint8_t small_ts_fixed = 0;
    /// small_ts_evaluator(small_ts_fixed): evaluate() tail-calls it.
    SmallTsEvaluator small_ts_evaluate = nullptr;
    /// What settle() reads of outputs[0], and its variable, here (no pointer to the output held
    /// across the loops).
    struct SmallTsOutput {
        std::uint32_t variable = 0;
        bool no_change = false, lock_range = false;
        double default_value = 0.0, low = 0.0, high = 1.0;
    } small_ts_output;

    /// The rule-table evaluator (CompileOptions::rule_table_evaluation; sparse and small_ts are
    /// then off): enabled blocks of flat rules with plain conclusions (no hedges, weights 1) that
    /// read inputs only, no bound parameters, every input term non-negative with a known
    /// support, every output exact piecewise-linear (MAX, MIN or PROD, eval::pl) with at most
    /// 64 terms or Takagi-Sugeno over finite Constants, Singletons and Linears of the inputs
    /// whose rules the walk visits in rule order (so the sums are added in the general path's
    /// order). evaluate() computes per input only the terms not 0 on the input's interval, walks
    /// per group the cartesian product of those terms, finds the rules by index and takes the
    /// MAX of their degrees per output term; MAX rules (table_always) run every time.
    bool table = false;
    std::vector<TableVariable> table_variables; ///< the inputs, in fuzzified_variables order
    std::vector<double> table_breaks;
    std::vector<std::uint32_t> table_lists;      ///< per variable break_count + 3 offsets into table_pieces
    std::vector<TablePiece> table_pieces;
    std::vector<TableCandidate> table_candidates; ///< by piece
    std::vector<TableGroup> table_groups;
    std::vector<TableDim> table_dims;
    std::vector<std::uint32_t> table_cells;      ///< rule index or no_index
    std::vector<std::uint32_t> table_always;     ///< rules of MAX form, in rule order
    std::vector<TableRule> table_rules;          ///< by rule
    std::vector<TableConclusion> table_conclusions;
    /// By term slot, for the terms of outputs: the term's eval::pl::Input (degree 0), its form
    /// pointing into terms (filled before, never changed after).
    std::vector<eval::pl::Input> table_pl_inputs;
    std::vector<SparseOutput> table_outputs;     ///< by output: maximum, or the Takagi-Sugeno kind
    bool table_sums = false;                     ///< some output is Takagi-Sugeno
    double table_threshold = 0.0;                ///< fire_threshold(), loaded without a branch
    bool table_gaussians = false;                ///< some table piece is TablePiece::Kind::gaussian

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
    /// By fuzzified variable: Term::Kind::triangle, trapezoid, bell or gaussian when all its terms
    /// are of that kind (one loop without slot_membership's switch, the curved ones inline), else
    /// other.
    std::vector<Term::Kind> weighted_input_kinds;
    /// Each distinct hedged membership of the chains, computed once per evaluation into
    /// memberships[weighted_hedged_base + k] (slots after the terms' and the constant 1's).
    std::vector<WeightedLeaf> weighted_hedged;
    std::vector<WeightedHedgeRun> weighted_hedge_runs;
    std::uint32_t weighted_hedged_base = 0;
    std::vector<model::Hedge> weighted_hedges;
    /// The chains' leaves: membership slots, a hedged one's in weighted_hedged's range.
    std::vector<std::uint32_t> weighted_slots;
    /// 1 + the largest slot a guard names (0: no guards): evaluate() collects which memberships
    /// below it are 0 as a mask.
    std::uint32_t weighted_guard_end = 0;
    /// The rules by 64 (chunk c: rules 64c to 64c + 63, bit r − 64c each): all of them, and per
    /// slot below weighted_guard_end the rules with the slot in their guard,
    /// weighted_skips[slot · chunks + c]. evaluate() skips the OR of the masks of the zero
    /// memberships and runs the others.
    std::vector<std::uint64_t> weighted_all_rules;
    std::vector<std::uint64_t> weighted_skips;
    /// One chunk, and every leaf of a guarded rule is a term of an input whose terms are all
    /// Triangles or all Trapezoids: evaluate() ORs the masks while it computes those inputs'
    /// memberships, from weighted_slot_skips (by slot, every term's: 0 for the slots of no guard),
    /// and tests only those inputs for ±0.
    bool weighted_fused_guards = false;
    std::vector<std::uint64_t> weighted_slot_skips;
    /// By fuzzified input: 1 when its terms are all Triangles or all Trapezoids with heights in
    /// [+0, 1] and ordered parameters of magnitude at most 2¹⁰²² (each height·μ is +0 outside its
    /// support, and never NaN for an input that is not).
    std::vector<std::uint8_t> weighted_unit_inputs;
    /// CompileOptions::weighted_inverses: every rule WeightedRule::inverses without a weight. The
    /// rules then only write their degrees, and each output's conclusions (weighted_inverses, in
    /// rule order: the general path's activated order) fire after them by runs of one kind.
    bool weighted_inverse = false;
    std::vector<WeightedInverse> weighted_inverses;
    std::vector<WeightedInverseRun> weighted_inverse_runs;
    std::vector<WeightedInverseOutput> weighted_inverse_outputs;
    /// weighted_inverse and every rule's antecedent one leaf (WeightedRule::Kind::flat): rule r's
    /// degree is memberships[weighted_inverse_leaves[r]] (never NaN there: a NaN
    /// membership falls back to the general path). Else empty.
    std::vector<std::uint32_t> weighted_inverse_leaves;
    /// weighted_inverse_leaves, by fuzzified input: the whole exponent (bell_whole_exponent) that
    /// all its terms share when they are all Bells with a finite center, height and non-zero width
    /// (so never NaN at a number) and it is 2, 4, 6 or 8; else 0.
    std::vector<std::uint8_t> weighted_inverse_bell_whole;
    /// weighted_inverse: some input term is a Linear or a Function, which could read an output
    /// (so the outputs' values are NaN while the inputs are fuzzified, as on the general path).
    bool weighted_inverse_inputs_read = true;
};

} // namespace fuzzy::detail
