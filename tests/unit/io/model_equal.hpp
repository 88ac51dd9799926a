// SPDX-License-Identifier: MIT
#pragma once

// Structural equality of two models, ignoring source spans; the first difference as text.

#include <fuzzy/model/engine.hpp>

#include <cmath>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

namespace fuzzy::test {

inline bool same_number(double a, double b) { return (std::isnan(a) && std::isnan(b)) || a == b; }

namespace detail {

/// One member of a model struct, named as the difference text names it.
template <class T, class M>
struct Field {
    const char* name;
    M T::*member;
};
// Spelled out: clang before 17 does not deduce an aggregate's template arguments (P1816).
template <class T, class M>
Field(const char*, M T::*) -> Field<T, M>;

struct Differ {
    std::ostringstream why;
    bool ok = true;

    void fail(const std::string& where, const std::string& what) {
        if (ok) why << where << ": " << what;
        ok = false;
    }
    void num(const std::string& where, double a, double b) {
        if (!same_number(a, b)) fail(where, std::to_string(a) + " != " + std::to_string(b));
    }
    void nums(const std::string& where, const std::vector<double>& a, const std::vector<double>& b) {
        if (a.size() != b.size()) return fail(where, "sizes differ");
        for (std::size_t i = 0; i < a.size(); ++i) num(where + "[" + std::to_string(i) + "]", a[i], b[i]);
    }
    /// Numbers as numbers (NaN equals NaN), anything else with ==.
    template <class T>
    void same(const std::string& where, const T& a, const T& b) {
        if constexpr (std::is_same_v<T, double>) {
            num(where, a, b);
        } else if constexpr (std::is_same_v<T, std::vector<double>>) {
            nums(where, a, b);
        } else if (!(a == b)) {
            fail(where, "differs");
        }
    }
    /// `where.name` (`name` at the top) for each field, in order.
    template <class T, class... M>
    void fields(const std::string& where, const T& a, const T& b, const Field<T, M>&... f) {
        (same(where.empty() ? std::string(f.name) : where + "." + f.name, a.*f.member, b.*f.member), ...);
    }

    void shape(const std::string& w, const model::Membership& a, const model::Membership& b) {
        if (a.index() != b.index()) return fail(w, "shape kinds differ");
        std::visit(
            [&](const auto& sa) {
                using T = std::decay_t<decltype(sa)>;
                const auto& sb = std::get<T>(b);
                if constexpr (std::is_same_v<T, model::Points> || std::is_same_v<T, model::Singletons>) {
                    fields(w, sa, sb, Field{"x", &T::x}, Field{"y", &T::y});
                } else if constexpr (std::is_same_v<T, model::Linear>) {
                    fields(w, sa, sb, Field{"coefficients", &T::coefficients}, Field{"inputs", &T::inputs},
                           Field{"constant", &T::constant});
                } else if constexpr (std::is_same_v<T, model::Function>) {
                    same(w + ".text", sa.expr.text, sb.expr.text);
                    if (sa.expr.tape.size() != sb.expr.tape.size()) return fail(w, "tapes differ");
                    using Node = model::Expression::Node;
                    for (std::size_t i = 0; i < sa.expr.tape.size(); ++i) {
                        fields(w, sa.expr.tape[i], sb.expr.tape[i], Field{"op", &Node::op}, Field{"value", &Node::value},
                               Field{"variable", &Node::variable});
                    }
                } else if constexpr (std::is_same_v<T, model::SigmoidDifference>) {
                    fields(w, sa, sb, Field{"left", &T::left}, Field{"rising", &T::rising}, Field{"falling", &T::falling},
                           Field{"right", &T::right}, Field{"clamped", &T::clamped});
                } else {
                    // every other shape is a struct of doubles
                    constexpr std::size_t n = sizeof(T) / sizeof(double);
                    const auto* pa = reinterpret_cast<const double*>(&sa);
                    const auto* pb = reinterpret_cast<const double*>(&sb);
                    for (std::size_t i = 0; i < n; ++i) num(w + "[" + std::to_string(i) + "]", pa[i], pb[i]);
                }
            },
            a);
    }

    void variable(const std::string& w, const model::Variable& va, const model::Variable& vb) {
        using V = model::Variable;
        fields(w, va, vb, Field{"name", &V::name}, Field{"kind", &V::kind}, Field{"range_low", &V::range_low},
               Field{"range_high", &V::range_high}, Field{"range_given", &V::range_given},
               Field{"enabled", &V::enabled}, Field{"lock_range", &V::lock_range},
               Field{"initial_value", &V::initial_value});
        if (va.kind == model::VariableKind::output) {
            fields(w, va, vb, Field{"defuzzifier", &V::defuzzifier}, Field{"resolution", &V::resolution},
                   Field{"accumulation", &V::accumulation}, Field{"default_value", &V::default_value},
                   Field{"no_change", &V::no_change});
        }
        if (va.terms.size() != vb.terms.size()) return fail(w, "term counts differ");
        for (std::size_t t = 0; t < va.terms.size(); ++t) {
            const auto& ta = va.terms[t];
            const auto& tb = vb.terms[t];
            const std::string tw = w + " term '" + ta.name + "'";
            fields(tw, ta, tb, Field{"name", &model::Term::name}, Field{"height", &model::Term::height});
            shape(tw, ta.shape, tb.shape);
            if (ta.bindings.size() != tb.bindings.size()) return fail(tw, "binding counts differ");
            using B = model::ParameterBinding;
            for (std::size_t k = 0; k < ta.bindings.size(); ++k) {
                fields(tw, ta.bindings[k], tb.bindings[k], Field{"slot", &B::slot}, Field{"variable", &B::variable},
                       Field{"negated", &B::negated});
            }
        }
    }

    void rule(const std::string& rw, const model::Rule& ra, const model::Rule& rb) {
        fields(rw, ra, rb, Field{"label", &model::Rule::label}, Field{"weight", &model::Rule::weight},
               Field{"weight_variable", &model::Rule::weight_variable});
        if (ra.nodes.size() != rb.nodes.size()) return fail(rw, "condition sizes differ");
        using N = model::ConditionNode;
        for (std::size_t n = 0; n < ra.nodes.size(); ++n) {
            const auto& na = ra.nodes[n];
            const auto& nb = rb.nodes[n];
            fields(rw, na, nb, Field{"kind", &N::kind}, Field{"variable", &N::variable}, Field{"term", &N::term},
                   Field{"hedges", &N::hedges});
            if (na.kind != N::Kind::proposition && na.kind != N::Kind::degree) {
                same(rw + ".a", na.a, nb.a);
                if (na.kind != N::Kind::negation) same(rw + ".b", na.b, nb.b);
            }
        }
        if (ra.consequents.size() != rb.consequents.size()) return fail(rw, "conclusion counts differ");
        using C = model::Consequent;
        for (std::size_t c = 0; c < ra.consequents.size(); ++c) {
            fields(rw + ".then", ra.consequents[c], rb.consequents[c], Field{"variable", &C::variable},
                   Field{"term", &C::term}, Field{"hedges", &C::hedges}, Field{"weight", &C::weight},
                   Field{"weight_variable", &C::weight_variable});
        }
    }

    void engine(const model::Engine& a, const model::Engine& b) {
        using E = model::Engine;
        fields("", a, b, Field{"name", &E::name}, Field{"dialect", &E::dialect}, Field{"nsum_mode", &E::nsum_mode},
               Field{"inputs", &E::inputs}, Field{"outputs", &E::outputs});
        if (a.variables.size() != b.variables.size()) return fail("variables", "counts differ");
        for (std::size_t i = 0; i < a.variables.size(); ++i) {
            variable("variable '" + a.variables[i].name + "'", a.variables[i], b.variables[i]);
        }
        if (a.blocks.size() != b.blocks.size()) return fail("blocks", "counts differ");
        for (std::size_t i = 0; i < a.blocks.size(); ++i) {
            const auto& ba = a.blocks[i];
            const auto& bb = b.blocks[i];
            const std::string w = "block " + std::to_string(i);
            using R = model::RuleBlock;
            fields(w, ba, bb, Field{"name", &R::name}, Field{"conjunction", &R::conjunction},
                   Field{"disjunction", &R::disjunction}, Field{"activation", &R::activation},
                   Field{"accumulation", &R::accumulation}, Field{"enabled", &R::enabled});
            if (ba.rules.size() != bb.rules.size()) return fail(w, "rule counts differ");
            for (std::size_t r = 0; r < ba.rules.size(); ++r) {
                rule(w + " rule " + std::to_string(r + 1), ba.rules[r], bb.rules[r]);
            }
        }
    }
};

} // namespace detail

/// Empty when equal; otherwise where the first difference is.
inline std::string model_difference(const model::Engine& a, const model::Engine& b) {
    detail::Differ d;
    d.engine(a, b);
    return d.ok ? std::string() : d.why.str();
}

} // namespace fuzzy::test
