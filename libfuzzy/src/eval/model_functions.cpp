// SPDX-License-Identifier: MIT
// The free functions declared in model/membership.hpp and model/operators.hpp.

#include <fuzzy/model/membership.hpp>
#include <fuzzy/model/operators.hpp>

namespace fuzzy::model {

bool is_piecewise_linear(const Membership& m) noexcept {
    return std::holds_alternative<Triangle>(m) || std::holds_alternative<Trapezoid>(m) ||
           std::holds_alternative<Rectangle>(m) || std::holds_alternative<Ramp>(m) ||
           std::holds_alternative<Points>(m) || std::holds_alternative<Singleton>(m) ||
           std::holds_alternative<Singletons>(m) || std::holds_alternative<Binary>(m) ||
           std::holds_alternative<Constant>(m);
}

bool is_crisp_value(const Membership& m) noexcept {
    return std::holds_alternative<Constant>(m) || std::holds_alternative<Linear>(m) ||
           std::holds_alternative<Function>(m) || std::holds_alternative<Singleton>(m) ||
           std::holds_alternative<Singletons>(m);
}

bool is_monotonic(const Membership& m) noexcept {
    return std::holds_alternative<Ramp>(m) || std::holds_alternative<Sigmoid>(m) ||
           std::holds_alternative<SShape>(m) || std::holds_alternative<ZShape>(m) ||
           std::holds_alternative<Concave>(m);
}

std::string_view keyword(TNorm n) noexcept {
    switch (n) {
    case TNorm::minimum: return "MIN";
    case TNorm::product: return "PROD";
    case TNorm::bounded_difference: return "BDIF";
    case TNorm::drastic_product: return "DPROD";
    case TNorm::einstein_product: return "EPROD";
    case TNorm::hamacher_product: return "HPROD";
    case TNorm::nilpotent_minimum: return "NMIN";
    }
    return {};
}

std::string_view keyword(SNorm n) noexcept {
    switch (n) {
    case SNorm::maximum: return "MAX";
    case SNorm::algebraic_sum: return "ASUM";
    case SNorm::bounded_sum: return "BSUM";
    case SNorm::drastic_sum: return "DSUM";
    case SNorm::einstein_sum: return "ESUM";
    case SNorm::hamacher_sum: return "HSUM";
    case SNorm::nilpotent_maximum: return "NMAX";
    case SNorm::normalized_sum: return "NSUM";
    case SNorm::unbounded_sum: return "SUM";
    }
    return {};
}

std::string_view keyword(Hedge h) noexcept {
    switch (h) {
    case Hedge::negation: return "not";
    case Hedge::very: return "very";
    case Hedge::somewhat: return "somewhat";
    case Hedge::extremely: return "extremely";
    case Hedge::seldom: return "seldom";
    case Hedge::any: return "any";
    }
    return {};
}

std::string_view keyword(Defuzzifier d) noexcept {
    switch (d) {
    case Defuzzifier::centroid: return "COG";
    case Defuzzifier::bisector: return "COA";
    case Defuzzifier::mean_of_maximum: return "MM";
    case Defuzzifier::smallest_of_maximum: return "LM";
    case Defuzzifier::largest_of_maximum: return "RM";
    case Defuzzifier::weighted_average: return "COGS";
    case Defuzzifier::weighted_sum: return "COGSS";
    }
    return {};
}

std::optional<SNorm> dual(TNorm n) noexcept {
    switch (n) {
    case TNorm::minimum: return SNorm::maximum;
    case TNorm::product: return SNorm::algebraic_sum;
    case TNorm::bounded_difference: return SNorm::bounded_sum;
    case TNorm::drastic_product: return SNorm::drastic_sum;
    case TNorm::einstein_product: return SNorm::einstein_sum;
    case TNorm::hamacher_product: return SNorm::hamacher_sum;
    case TNorm::nilpotent_minimum: return SNorm::nilpotent_maximum;
    }
    return std::nullopt;
}

std::optional<TNorm> dual(SNorm n) noexcept {
    switch (n) {
    case SNorm::maximum: return TNorm::minimum;
    case SNorm::algebraic_sum: return TNorm::product;
    case SNorm::bounded_sum: return TNorm::bounded_difference;
    case SNorm::drastic_sum: return TNorm::drastic_product;
    case SNorm::einstein_sum: return TNorm::einstein_product;
    case SNorm::hamacher_sum: return TNorm::hamacher_product;
    case SNorm::nilpotent_maximum: return TNorm::nilpotent_minimum;
    case SNorm::normalized_sum: case SNorm::unbounded_sum: return std::nullopt;
    }
    return std::nullopt;
}

} // namespace fuzzy::model
