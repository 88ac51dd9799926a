// SPDX-License-Identifier: MIT
#include "semantic/names.hpp"

#include "semantic/context.hpp"

#include <array>
#include <utility>

namespace fuzzy::semantic::detail {
namespace {

using model::Defuzzifier;
using model::Hedge;
using model::SNorm;
using model::TNorm;

constexpr std::array<std::pair<std::string_view, TNorm>, 17> tnorms{{
    {"MIN", TNorm::minimum},
    {"PROD", TNorm::product},
    {"BDIF", TNorm::bounded_difference},
    {"DPROD", TNorm::drastic_product},
    {"DMIN", TNorm::drastic_product},
    {"EPROD", TNorm::einstein_product},
    {"HPROD", TNorm::hamacher_product},
    {"HAMACHER", TNorm::hamacher_product},
    {"NMIN", TNorm::nilpotent_minimum},
    {"NIPMIN", TNorm::nilpotent_minimum},
    {"Minimum", TNorm::minimum},
    {"AlgebraicProduct", TNorm::product},
    {"BoundedDifference", TNorm::bounded_difference},
    {"DrasticProduct", TNorm::drastic_product},
    {"EinsteinProduct", TNorm::einstein_product},
    {"HamacherProduct", TNorm::hamacher_product},
    {"NilpotentMinimum", TNorm::nilpotent_minimum},
}};

constexpr std::array<std::pair<std::string_view, SNorm>, 23> snorms{{
    {"MAX", SNorm::maximum},
    {"ASUM", SNorm::algebraic_sum},
    {"PROBOR", SNorm::algebraic_sum},
    {"BSUM", SNorm::bounded_sum},
    {"NSUM", SNorm::normalized_sum},
    {"DSUM", SNorm::drastic_sum},
    {"DMAX", SNorm::drastic_sum},
    {"ESUM", SNorm::einstein_sum},
    {"EINSTEIN", SNorm::einstein_sum},
    {"HSUM", SNorm::hamacher_sum},
    {"NMAX", SNorm::nilpotent_maximum},
    {"NIPMAX", SNorm::nilpotent_maximum},
    {"SUM", SNorm::unbounded_sum},
    {"USUM", SNorm::unbounded_sum},
    {"Maximum", SNorm::maximum},
    {"AlgebraicSum", SNorm::algebraic_sum},
    {"BoundedSum", SNorm::bounded_sum},
    {"DrasticSum", SNorm::drastic_sum},
    {"EinsteinSum", SNorm::einstein_sum},
    {"HamacherSum", SNorm::hamacher_sum},
    {"NilpotentMaximum", SNorm::nilpotent_maximum},
    {"NormalizedSum", SNorm::normalized_sum},
    {"UnboundedSum", SNorm::unbounded_sum},
}};

constexpr std::array<std::pair<std::string_view, Defuzzifier>, 19> defuzzifiers{{
    {"COG", Defuzzifier::centroid},
    {"COA", Defuzzifier::bisector},
    {"MM", Defuzzifier::mean_of_maximum},
    {"MOM", Defuzzifier::mean_of_maximum},
    {"LM", Defuzzifier::smallest_of_maximum},
    {"SOM", Defuzzifier::smallest_of_maximum},
    {"RM", Defuzzifier::largest_of_maximum},
    {"LOM", Defuzzifier::largest_of_maximum},
    {"COGS", Defuzzifier::weighted_average},
    {"COGF", Defuzzifier::weighted_average},
    {"COGSS", Defuzzifier::weighted_sum},
    {"Centroid", Defuzzifier::centroid},
    {"Bisector", Defuzzifier::bisector},
    {"MeanOfMaximum", Defuzzifier::mean_of_maximum},
    {"SmallestOfMaximum", Defuzzifier::smallest_of_maximum},
    {"LargestOfMaximum", Defuzzifier::largest_of_maximum},
    {"WeightedAverage", Defuzzifier::weighted_average},
    {"WeightedSum", Defuzzifier::weighted_sum},
    {"WeightedAverageCustom", Defuzzifier::weighted_average},
}};

constexpr std::array<std::pair<std::string_view, Hedge>, 6> hedges{{
    {"not", Hedge::negation},
    {"very", Hedge::very},
    {"somewhat", Hedge::somewhat},
    {"extremely", Hedge::extremely},
    {"seldom", Hedge::seldom},
    {"any", Hedge::any},
}};

template <class Table>
auto lookup(const Table& table, std::string_view name) noexcept
    -> std::optional<typename Table::value_type::second_type> {
    for (const auto& [key, value] : table) {
        if (iequals(key, name)) return value;
    }
    return std::nullopt;
}

template <class Table>
std::vector<std::string> names(const Table& table) {
    std::vector<std::string> out;
    for (const auto& entry : table) out.emplace_back(entry.first);
    return out;
}

} // namespace

std::optional<TNorm> tnorm_from_name(std::string_view name) noexcept { return lookup(tnorms, name); }
std::optional<SNorm> snorm_from_name(std::string_view name) noexcept { return lookup(snorms, name); }
std::optional<Defuzzifier> defuzzifier_from_name(std::string_view name) noexcept {
    return lookup(defuzzifiers, name);
}
std::optional<Hedge> hedge_from_name(std::string_view name) noexcept { return lookup(hedges, name); }

std::vector<std::string> tnorm_names() { return names(tnorms); }
std::vector<std::string> snorm_names() { return names(snorms); }
std::vector<std::string> defuzzifier_names() { return names(defuzzifiers); }
std::vector<std::string> hedge_names() { return names(hedges); }

// The canonical spellings and De Morgan pairs live with the model (model/operators.hpp).
std::string_view name_of(TNorm n) noexcept { return model::keyword(n); }
std::string_view name_of(SNorm n) noexcept { return model::keyword(n); }
std::string_view name_of(Defuzzifier d) noexcept { return model::keyword(d); }
std::optional<SNorm> dual_of(TNorm n) noexcept { return model::dual(n); }
std::optional<TNorm> dual_of(SNorm n) noexcept { return model::dual(n); }

std::optional<SNorm> jfl_pair(TNorm n) noexcept {
    if (n == TNorm::hamacher_product) return SNorm::einstein_sum;
    return dual_of(n);
}

std::optional<TNorm> jfl_pair(SNorm n) noexcept {
    if (n == SNorm::einstein_sum) return TNorm::hamacher_product;
    return dual_of(n);
}

} // namespace fuzzy::semantic::detail
