// SPDX-License-Identifier: MIT
#pragma once

#include <fuzzy/model/engine.hpp>

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace fuzzy {

struct CompileOptions {
    /// fuzzylite-compatible midpoint sampling for every integral defuzzifier; 0 keeps each
    /// output's own setting (exact unless its METHOD gives a resolution).
    std::uint32_t resolution = 0;
    /// Whether evaluate() may skip the terms and rules that are zero, on engines whose shape allows
    /// it (one block of flat rules, Mamdani MAX or Takagi-Sugeno outputs; docs/architecture.md).
    /// automatic: when the rule base is large enough for the skipping to pay for its bookkeeping.
    /// Mamdani outputs are bit-identical either way; Takagi-Sugeno sums are added in another order
    /// (equal to rounding).
    enum class Sparse : std::uint8_t { automatic, never, always };
    Sparse sparse_evaluation = Sparse::automatic;
    /// Whether evaluate() may run the straight evaluator of small Takagi-Sugeno engines (one block
    /// of flat rules, one weighted-average or weighted-sum output over Constant, Singleton or
    /// Linear terms; docs/architecture.md) when the sparse evaluator is not taken. Bit-identical
    /// to the general path either way.
    bool small_takagi_sugeno = true;
    /// Whether the small Takagi-Sugeno evaluator may run a version of itself made for the
    /// engine's kinds of input terms, rule form and z (the common ones): no dispatch on them at
    /// run time. Bit-identical to its general version either way.
    bool small_takagi_sugeno_fixed = true;
    /// Whether evaluate() may run the rule-table evaluator (enabled blocks of flat MIN, PROD or
    /// MAX rules with plain conclusions over the inputs, exact piecewise-linear Mamdani outputs,
    /// Takagi-Sugeno ones beside them; docs/architecture.md): it computes only the input terms
    /// that are not 0 at the input and looks up the rules of their combinations by index. It is
    /// taken before the sparse and small Takagi-Sugeno evaluators. automatic and always: whenever
    /// the engine allows it. Bit-identical to the general path either way.
    enum class RuleTable : std::uint8_t { automatic, never, always };
    RuleTable rule_table_evaluation = RuleTable::automatic;
    /// Whether evaluate() may run the weighted evaluator (one block, no bound parameters, no rule
    /// reading an output, every output weighted-average or weighted-sum over Takagi-Sugeno or
    /// Tsukamoto terms; docs/architecture.md) when neither of the above is taken: the degree·z
    /// sums are added as the conclusions fire instead of from the activated terms afterwards.
    /// Bit-identical to the general path either way.
    bool weighted_outputs = true;
    /// Whether compile() prepares what the exact defuzzifier of curved Mamdani outputs computes
    /// without the degrees (each term's own breakpoints and its values there; for sums without a
    /// clip, every term at the quadrature nodes; docs/numerics.md) instead of on every call. The
    /// same numbers either way, except that the smooth sums then integrate over the breakpoints of
    /// all the output's terms, not only the activated ones (equal within the error bound).
    bool prepare_curved_outputs = true;
    /// On the weighted evaluator: whether a rule is skipped (its degree written as +0, its
    /// conclusions not visited) when a membership it cannot fire without is 0 — a leaf of a
    /// MIN, PROD or T-norm antecedent whose hedges keep 0 at 0, over Triangle and Trapezoid
    /// input terms with values in [0, 1], no input ±0 (docs/performance.md, "The weighted
    /// evaluator"). Bit-identical either way.
    bool skip_zero_rules = true;
    /// Whether the rule-table evaluator computes Gaussian and Bell input terms from their
    /// compiled parameters (the general path's formulas, bit for bit) instead of through
    /// eval::shapes::evaluate. Bit-identical either way.
    bool table_curved_terms = true;
    /// Whether the rule-table evaluator cuts an input's line at the ends of its Ramp terms and
    /// computes them as the linear pieces they are between those ends (eval::shapes::ramp's
    /// quotient, bit for bit) instead of through eval::shapes::evaluate. Bit-identical either way.
    bool table_ramp_terms = true;
    /// Whether the exact centroid of a piecewise-linear output whose terms form a fuzzy
    /// partition in term order (every term a triangle or trapezoid overlapping only its
    /// neighbours) is summed from the terms' compiled closed forms as the terms are visited,
    /// instead of through a list for the piecewise-linear defuzzifier (docs/performance.md).
    /// Bit-identical either way.
    bool partition_centroid = true;
    /// Whether an antecedent that is memberships joined by one algebraic sum (OR : ASUM), left
    /// to right, is computed straight from the memberships on the general path instead of
    /// through the rule's nodes (the same formula in the same order). Bit-identical either way.
    bool flat_algebraic_sum = true;
    /// On the weighted evaluator: whether an engine whose rules all conclude plain Tsukamoto terms
    /// (no hedges, no weights) fires its conclusions output by output after the rules, each
    /// output's sums in locals and one loop per run of one inverse kind, instead of rule by rule
    /// (docs/performance.md, "The weighted evaluator", round 5). Bit-identical either way.
    bool weighted_inverses = true;
    /// With weighted_inverses: whether an engine whose rules' antecedents are each one membership
    /// runs a smaller evaluator of its own, the degrees copied from the
    /// memberships and Bells sharing a whole exponent computed with it as a constant
    /// (docs/performance.md, "The weighted evaluator", round 6). Bit-identical either way.
    bool weighted_inverse_leaves = true;
};

namespace detail {
struct CompiledData;
} // namespace detail

/// An engine lowered to flat immutable arrays: every term's membership evaluated once per
/// evaluation and shared by all rules, rule antecedents as a node tape, output terms as PODs.
/// Immutable after construction: share one instance between any number of threads, each with
/// its own Workspace. Cheap to move; copying shares the immutable data.
class CompiledEngine {
public:
    CompiledEngine(CompiledEngine&&) noexcept = default;
    CompiledEngine& operator=(CompiledEngine&&) noexcept = default;
    CompiledEngine(const CompiledEngine&) = default;
    CompiledEngine& operator=(const CompiledEngine&) = default;
    ~CompiledEngine();

    [[nodiscard]] const std::string& name() const noexcept;
    [[nodiscard]] std::size_t input_count() const noexcept;
    [[nodiscard]] std::size_t output_count() const noexcept;
    [[nodiscard]] const std::string& input_name(std::size_t i) const;
    [[nodiscard]] const std::string& output_name(std::size_t i) const;
    /// Index in the input (output) vector; nullopt when there is no such variable.
    [[nodiscard]] std::optional<std::size_t> find_input(std::string_view name) const noexcept;
    [[nodiscard]] std::optional<std::size_t> find_output(std::string_view name) const noexcept;
    /// The checked model it was compiled from (for explain, plot and the writers).
    [[nodiscard]] const model::Engine& model() const noexcept;

    [[nodiscard]] const detail::CompiledData& data() const noexcept { return *data_; }

private:
    friend CompiledEngine compile(const model::Engine&, const CompileOptions&);
    explicit CompiledEngine(std::shared_ptr<const detail::CompiledData> data);
    std::shared_ptr<const detail::CompiledData> data_;
};

/// Lowers a checked model. Cannot fail on a model produced by semantic::check.
[[nodiscard]] CompiledEngine compile(const model::Engine& engine, const CompileOptions& options = {});

} // namespace fuzzy
