// SPDX-License-Identifier: MIT
#include <fuzzy/eval/inspect.hpp>

#include "compile/compiled_data.hpp"
#include "eval/kernels.hpp"
#include "eval/workspace_data.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <variant>

namespace fuzzy {

double term_membership(const model::Term& term, double x) noexcept {
    return term.height * eval::membership(term.shape, x);
}

namespace {

/// The output's activated terms of the last evaluation, in rule order. The sparse and small
/// Takagi-Sugeno evaluators keep no activated array: their rules are flat with plain conclusions,
/// so the list is the conclusions of the rules that fired.
std::vector<ActivatedTerm> activated_list(const detail::CompiledData& d, const detail::WorkspaceData& w, std::size_t output) {
    std::vector<ActivatedTerm> result;
    if (w.sparse_last) {
        const double threshold = d.fire_threshold();
        for (std::uint32_t r = 0; r < d.rules.size(); ++r) {
            const double degree = w.rule_degrees[r];
            if (!(degree > threshold)) continue;
            for (std::uint32_t c = d.rules[r].consequent_begin; c < d.rules[r].consequent_end; ++c)
                if (d.consequents[c].output == output)
                    result.push_back({static_cast<model::TermId>(d.consequents[c].term), degree});
        }
        return result;
    }
    const auto& out = d.outputs[output];
    for (std::uint32_t i = 0; i < w.activated_count[output]; ++i) {
        const auto slot = out.activated_begin + i;
        result.push_back({static_cast<model::TermId>(w.activated_term[slot]), w.activated_degree[slot]});
    }
    return result;
}

double pointwise(const detail::CompiledData& d, const detail::WorkspaceData& w, std::size_t output, double x) {
    const auto& out = d.outputs[output];
    double mu = 0.0;
    bool first = true;
    for (const auto& a : activated_list(d, w, output)) {
        const auto term_slot = out.term_begin + model::index(a.term);
        const auto& term = d.terms[term_slot];
        const auto& shape = term.bound ? w.bound_shapes[term.bound_index] : term.shape;
        const double m = term.height * eval::membership(shape, x);
        const double activated = eval::t_norm(out.activation, a.degree, m);
        mu = first ? eval::s_norm(out.accumulation, 0.0, activated) : eval::s_norm(out.accumulation, mu, activated);
        first = false;
    }
    return mu;
}

} // namespace

std::vector<ActivatedTerm> activated_terms(const CompiledEngine& engine, const Workspace& workspace,
                                           std::size_t output) {
    const auto& d = engine.data();
    if (output >= d.outputs.size()) return {};
    return activated_list(d, workspace.data(), output);
}

double aggregated_membership(const CompiledEngine& engine, const Workspace& workspace, std::size_t output, double x) {
    const auto& d = engine.data();
    const auto& w = workspace.data();
    if (output >= d.outputs.size()) return 0.0;
    const auto& out = d.outputs[output];
    if (out.accumulation == model::SNorm::normalized_sum && d.model.nsum_mode == model::NormalizedSumMode::global) {
        // IEC NSUM: the plain sum normalised by max(1, its maximum over the range).
        const auto activated = activated_list(d, w, output);
        auto sum = [&](double at) {
            double s = 0.0;
            for (const auto& a : activated) {
                const auto& term = d.terms[out.term_begin + model::index(a.term)];
                const auto& shape = term.bound ? w.bound_shapes[term.bound_index] : term.shape;
                s += eval::t_norm(out.activation, a.degree, term.height * eval::membership(shape, at));
            }
            return s;
        };
        double peak = 1.0;
        constexpr int samples = 2000;
        for (int i = 0; i <= samples; ++i) peak = std::max(peak, sum(out.low + (out.high - out.low) * i / samples));
        return sum(x) / peak;
    }
    return pointwise(d, w, output, x);
}

std::vector<RuleRef> rule_order(const CompiledEngine& engine) {
    std::vector<RuleRef> refs;
    const auto& model = engine.model();
    for (std::size_t b = 0; b < model.blocks.size(); ++b)
        for (std::size_t r = 0; r < model.blocks[b].rules.size(); ++r) refs.push_back({b, r});
    return refs;
}

} // namespace fuzzy

namespace fuzzy {

namespace {

template <class... Ts>
struct Overloaded : Ts... {
    using Ts::operator()...;
};
template <class... Ts>
Overloaded(Ts...) -> Overloaded<Ts...>;

// The x interval where a shape does something interesting.
constexpr double none = std::numeric_limits<double>::quiet_NaN();

std::pair<double, double> shape_span(const model::Membership& m) {
    return std::visit(
        Overloaded{
            [](const model::Triangle& s) { return std::pair{s.a, s.c}; },
            [](const model::Trapezoid& s) { return std::pair{s.a, s.d}; },
            [](const model::Rectangle& s) { return std::pair{s.start, s.end}; },
            [](const model::Ramp& s) { return std::pair{std::min(s.start, s.end), std::max(s.start, s.end)}; },
            [](const model::Points& s) {
                return s.x.empty() ? std::pair{none, none} : std::pair{s.x.front(), s.x.back()};
            },
            [](const model::Singleton& s) { return std::pair{s.x, s.x}; },
            [](const model::Singletons& s) {
                return s.x.empty() ? std::pair{none, none}
                                   : std::pair{*std::min_element(s.x.begin(), s.x.end()), *std::max_element(s.x.begin(), s.x.end())};
            },
            [](const model::Gaussian& s) { return std::pair{s.mean - 4 * s.sd, s.mean + 4 * s.sd}; },
            [](const model::GaussianProduct& s) {
                return std::pair{std::min(s.mean_a, s.mean_b) - 4 * s.sd_a, std::max(s.mean_a, s.mean_b) + 4 * s.sd_b};
            },
            [](const model::Gauss2& s) {
                return std::pair{std::min(s.mean_a, s.mean_b) - 4 * s.sd_a, std::max(s.mean_a, s.mean_b) + 4 * s.sd_b};
            },
            [](const model::Bell& s) { return std::pair{s.center - 3 * s.width, s.center + 3 * s.width}; },
            [](const model::Cosine& s) { return std::pair{s.center - s.width / 2, s.center + s.width / 2}; },
            [](const model::Sigmoid& s) {
                const double w = s.slope != 0 ? 6 / std::abs(s.slope) : 1;
                return std::pair{s.inflection - w, s.inflection + w};
            },
            [](const model::SigmoidDifference& s) { return std::pair{std::min(s.left, s.right), std::max(s.left, s.right)}; },
            [](const model::SigmoidProduct& s) { return std::pair{std::min(s.left, s.right), std::max(s.left, s.right)}; },
            [](const model::PiShape& s) { return std::pair{s.bottom_left, s.bottom_right}; },
            [](const model::SShape& s) { return std::pair{s.start, s.end}; },
            [](const model::ZShape& s) { return std::pair{s.start, s.end}; },
            [](const model::Spike& s) { return std::pair{s.center - s.width, s.center + s.width}; },
            [](const model::Binary& s) { return std::pair{s.start, s.start}; },
            [](const model::Concave& s) { return std::pair{std::min(s.inflection, s.end), std::max(s.inflection, s.end)}; },
            [](const model::Constant& s) { return std::pair{s.value, s.value}; },
            [](const auto&) { return std::pair{none, none}; },
        },
        m);
}

} // namespace

std::pair<double, double> display_range(const model::Variable& variable) {
    if (std::isfinite(variable.range_low) && std::isfinite(variable.range_high) && variable.range_high > variable.range_low)
        return {variable.range_low, variable.range_high};
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (const auto& term : variable.terms) {
        const auto [a, b] = shape_span(term.shape);
        if (std::isfinite(a)) lo = std::min(lo, a);
        if (std::isfinite(b)) hi = std::max(hi, b);
    }
    if (!std::isfinite(lo) || !std::isfinite(hi)) return {0.0, 1.0};
    if (hi - lo < 1e-12) return {lo - 1, hi + 1};
    const double pad = (hi - lo) * 0.05;
    return {lo - pad, hi + pad};
}

} // namespace fuzzy
