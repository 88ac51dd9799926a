// SPDX-License-Identifier: MIT
#pragma once

// Defuzzification of an aggregated Mamdani/Larsen output, exact (resolution 0) or sampled as
// fuzzylite 6.0 does (resolution > 0), and the weighted defuzzifiers of Takagi-Sugeno and
// Tsukamoto outputs. See docs/numerics.md. Everything is noexcept and allocation-free: working
// memory comes from the caller's scratch span, sized once by scratch_size().

#include <fuzzy/model/engine.hpp>
#include <fuzzy/model/membership.hpp>
#include <fuzzy/model/operators.hpp>

#include <cstddef>
#include <cstdint>
#include <span>

namespace fuzzy::eval {

struct CurvedOutput; // eval/defuzzify_curved.hpp

/// Activated::term of a term without prepared data.
inline constexpr std::uint32_t no_term = 0xffffffffu;

/// One activated consequent: the term's shape, its height, and the rule's firing degree times
/// its weight. The same term may appear once per rule.
struct Activated {
    const model::Membership* shape;
    double height;
    double degree;
    /// The term's index in Aggregation::curved when `shape` is the shape that was prepared there
    /// (not a copy with bound parameters); no_term otherwise.
    std::uint32_t term = no_term;
};

/// How the activated terms are aggregated and over which universe.
struct Aggregation {
    model::TNorm activation = model::TNorm::minimum;
    model::SNorm accumulation = model::SNorm::maximum;
    model::NormalizedSumMode nsum = model::NormalizedSumMode::pointwise;
    double low = 0.0;
    double high = 1.0;
    /// 0 = exact; > 0 = fuzzylite 6.0's sampled algorithms with this many samples.
    std::uint32_t resolution = 0;
    /// The engine's variable values, read by Function shapes (fuzzylite Function terms).
    std::span<const double> variable_values = {};
    /// false: always the general breakpoint sweep, never a specialised exact path (tests compare
    /// the two); curved_fast_path = false turns off only the curved-shape one.
    bool fast_paths = true;
    bool curved_fast_path = true;
    /// What prepare_curved() computed once for this output's terms (compile time), read by the
    /// curved fast path through Activated::term; null: everything is computed per call.
    const CurvedOutput* curved = nullptr;
};

/// Optional diagnostics of an exact defuzzification.
struct DefuzzifyReport {
    /// Upper estimate of the absolute error of ∫μ (Gauss–Kronrod |K15 − G7| summed over the
    /// pieces); 0 when every piece was integrated in closed form or by an exact Gauss rule.
    double area_error = 0.0;
    double area = 0.0;         ///< ∫μ over [low, high] (not normalised by IEC NSUM)
    std::uint32_t pieces = 0;  ///< smooth pieces integrated
    /// every piece was integrated exactly: piecewise polynomial, or closed-form Gaussian,
    /// Cosine and Spike moments (docs/numerics.md); false once Gauss–Kronrod was needed
    bool exact = true;
    /// evaluations of the aggregate by adaptive rules (the smooth sums' prepared first panels
    /// are not counted); 0 elsewhere
    std::uint32_t evaluations = 0;
};

/// Defuzzifies μ(x) = ACCU_i ACT(degreeᵢ, heightᵢ·μᵢ(x)) on [low, high], accumulated from 0.
/// `defuzzifier` must be integral (centroid, bisector, mean/smallest/largest of maximum).
/// Returns NaN when nothing is activated, the area (or the maximum) is zero, or the range is
/// not finite; the caller then applies the output's DEFAULT. `scratch` must hold
/// scratch_size(...) doubles; with less, the result is NaN.
[[nodiscard]] double defuzzify(model::Defuzzifier defuzzifier, std::span<const Activated> terms,
                               const Aggregation& aggregation, std::span<double> scratch,
                               DefuzzifyReport* report = nullptr) noexcept;

/// The positional form of the above.
[[nodiscard]] double defuzzify(model::Defuzzifier defuzzifier, std::span<const Activated> terms,
                               model::TNorm activation, model::SNorm accumulation,
                               model::NormalizedSumMode nsum, double low, double high,
                               std::uint32_t resolution, std::span<double> scratch) noexcept;

/// Doubles of scratch defuzzify() needs for an output with these terms when at most
/// `max_activated` Activated entries are passed. Called once at compile time. Pass the number
/// of consequents that conclude on this output (one Activated per rule and consequent): the
/// default, 0, means each term at most once, which is too small when several rules share a
/// term (defuzzify then returns NaN rather than overrun).
[[nodiscard]] std::size_t scratch_size(std::span<const model::Term> output_terms,
                                       std::size_t max_activated = 0) noexcept;
/// The same bound for an explicit list of activated terms.
[[nodiscard]] std::size_t scratch_size(std::span<const Activated> terms) noexcept;

/// One Takagi-Sugeno / Tsukamoto contribution: the rule's degree and the term's crisp value z
/// (crisp_value(), or tsukamoto() for monotonic terms).
struct Weighted {
    double degree;
    double value;
};

struct WeightedOptions {
    /// jFuzzyLogic COGS: contributions at the same value are first combined with
    /// `accumulation` (e.g. MAX keeps the larger degree), then averaged.
    bool merge_equal_values = false;
    model::SNorm accumulation = model::SNorm::maximum;
};

/// weighted_average: Σ wᵢzᵢ / Σ wᵢ; weighted_sum: Σ wᵢzᵢ (fuzzylite 6.0). Entries with a zero
/// degree are ignored. NaN when nothing is left or the weights sum to zero (average).
[[nodiscard]] double weighted(model::Defuzzifier defuzzifier, std::span<const Weighted> items,
                              const WeightedOptions& options = {}) noexcept;

} // namespace fuzzy::eval
