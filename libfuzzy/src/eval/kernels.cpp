// SPDX-License-Identifier: MIT
#include "eval/kernels.hpp"

#include <type_traits>
#include <variant>

namespace fuzzy::eval {

std::size_t kernel_scratch_size(const std::vector<model::Term>& terms, std::size_t activated, std::uint32_t resolution) {
    (void)resolution;
    return scratch_size(std::span<const model::Term>(terms.data(), terms.size()), activated);
}

} // namespace fuzzy::eval

namespace fuzzy::eval {

namespace {

template <class... Fields>
void set_field(std::uint32_t slot, double value, Fields&... fields) noexcept {
    std::uint32_t i = 0;
    ((i++ == slot ? (void)(fields = value) : (void)0), ...);
}

void set_pair(std::vector<double>& x, std::vector<double>& y, std::uint32_t slot, double value) noexcept {
    const std::size_t k = slot / 2;
    if (k >= x.size() || k >= y.size()) return;
    (slot % 2 == 0 ? x[k] : y[k]) = value;
}

} // namespace

void set_parameter(model::Membership& shape, std::uint32_t slot, double value) noexcept {
    using namespace model;
    std::visit(
        [&](auto& s) {
            using T = std::decay_t<decltype(s)>;
            if constexpr (std::is_same_v<T, Triangle>) set_field(slot, value, s.a, s.b, s.c);
            else if constexpr (std::is_same_v<T, Trapezoid>) set_field(slot, value, s.a, s.b, s.c, s.d);
            else if constexpr (std::is_same_v<T, Rectangle> || std::is_same_v<T, Ramp> || std::is_same_v<T, SShape> ||
                               std::is_same_v<T, ZShape>)
                set_field(slot, value, s.start, s.end);
            else if constexpr (std::is_same_v<T, Points> || std::is_same_v<T, Singletons>) set_pair(s.x, s.y, slot, value);
            else if constexpr (std::is_same_v<T, Singleton>) set_field(slot, value, s.x);
            else if constexpr (std::is_same_v<T, Gaussian>) set_field(slot, value, s.mean, s.sd);
            else if constexpr (std::is_same_v<T, GaussianProduct> || std::is_same_v<T, Gauss2>)
                set_field(slot, value, s.mean_a, s.sd_a, s.mean_b, s.sd_b);
            else if constexpr (std::is_same_v<T, Bell>) set_field(slot, value, s.center, s.width, s.slope);
            else if constexpr (std::is_same_v<T, Cosine> || std::is_same_v<T, Spike>) set_field(slot, value, s.center, s.width);
            else if constexpr (std::is_same_v<T, Sigmoid>) set_field(slot, value, s.inflection, s.slope);
            else if constexpr (std::is_same_v<T, SigmoidDifference> || std::is_same_v<T, SigmoidProduct>)
                set_field(slot, value, s.left, s.rising, s.falling, s.right);
            else if constexpr (std::is_same_v<T, PiShape>)
                set_field(slot, value, s.bottom_left, s.top_left, s.top_right, s.bottom_right);
            else if constexpr (std::is_same_v<T, Binary>) set_field(slot, value, s.start, s.direction);
            else if constexpr (std::is_same_v<T, Concave>) set_field(slot, value, s.inflection, s.end);
            else if constexpr (std::is_same_v<T, Constant>) set_field(slot, value, s.value);
        },
        shape);
}

} // namespace fuzzy::eval
