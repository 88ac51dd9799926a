// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <optional>
#include <string_view>

namespace fuzzy::model {

/// T-norms (AND, activation). Formulas in docs/language.md.
enum class TNorm : std::uint8_t {
    minimum,            ///< MIN     min(a, b)
    product,            ///< PROD    a·b
    bounded_difference, ///< BDIF    max(0, a + b − 1)
    drastic_product,    ///< DPROD   b if a = 1, a if b = 1, else 0
    einstein_product,   ///< EPROD   a·b / (2 − (a + b − a·b))
    hamacher_product,   ///< HPROD   a·b / (a + b − a·b), 0 when a = b = 0
    nilpotent_minimum,  ///< NMIN    min(a, b) if a + b > 1, else 0
};

/// S-norms (OR, accumulation).
enum class SNorm : std::uint8_t {
    maximum,            ///< MAX     max(a, b)
    algebraic_sum,      ///< ASUM    a + b − a·b
    bounded_sum,        ///< BSUM    min(1, a + b)
    drastic_sum,        ///< DSUM    b if a = 0, a if b = 0, else 1
    einstein_sum,       ///< ESUM    (a + b) / (1 + a·b)
    hamacher_sum,       ///< HSUM    (a + b − 2ab) / (1 − ab), 1 when a = b = 1
    nilpotent_maximum,  ///< NMAX    max(a, b) if a + b < 1, else 1
    normalized_sum,     ///< NSUM    IEC: (Σμ) / max(1, max over x of Σμ)   (dialects: pointwise)
    unbounded_sum,      ///< USUM / SUM   a + b (may exceed 1)
};

enum class Hedge : std::uint8_t {
    negation,  ///< not        1 − μ
    very,      ///< very       μ²
    somewhat,  ///< somewhat   √μ
    extremely, ///< extremely  2μ² if μ ≤ 0.5, else 1 − 2(1 − μ)²
    seldom,    ///< seldom     √(μ/2) if μ ≤ 0.5, else 1 − √((1 − μ)/2)
    any,       ///< any        1 (ignores μ)
};

enum class Defuzzifier : std::uint8_t {
    centroid,            ///< COG
    bisector,            ///< COA: the x that splits the area in two halves
    mean_of_maximum,     ///< MM / MOM
    smallest_of_maximum, ///< LM / SOM
    largest_of_maximum,  ///< RM / LOM
    weighted_average,    ///< COGS (Takagi-Sugeno, Tsukamoto, singletons)
    weighted_sum,        ///< COGSS / weighted sum
};

[[nodiscard]] constexpr bool is_integral(Defuzzifier d) noexcept {
    return d != Defuzzifier::weighted_average && d != Defuzzifier::weighted_sum;
}

/// How NSUM accumulates: IEC 61131-7 normalises by the global maximum of the sum; jFuzzyLogic
/// and fuzzylite normalise pointwise, (a+b)/max(1,a+b).
enum class NormalizedSumMode : std::uint8_t { global, pointwise };

[[nodiscard]] std::string_view keyword(TNorm n) noexcept;
[[nodiscard]] std::string_view keyword(SNorm n) noexcept;
[[nodiscard]] std::string_view keyword(Hedge h) noexcept;
[[nodiscard]] std::string_view keyword(Defuzzifier d) noexcept;

/// The De Morgan dual, when the pair exists (MIN↔MAX, PROD↔ASUM, BDIF↔BSUM, DPROD↔DSUM,
/// EPROD↔ESUM, HPROD↔HSUM, NMIN↔NMAX).
[[nodiscard]] std::optional<SNorm> dual(TNorm n) noexcept;
[[nodiscard]] std::optional<TNorm> dual(SNorm n) noexcept;

} // namespace fuzzy::model
