// SPDX-License-Identifier: MIT
#pragma once

// Structural equality of two models, ignoring source spans; the first difference as text.

#include <fuzzy/model/engine.hpp>

#include <cmath>
#include <sstream>
#include <string>
#include <type_traits>

namespace fuzzy::test {

inline bool same_number(double a, double b) { return (std::isnan(a) && std::isnan(b)) || a == b; }

namespace detail {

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
    template <class T>
    void eq(const std::string& where, const T& a, const T& b) {
        if (!(a == b)) fail(where, "differs");
    }

    void shape(const std::string& w, const model::Membership& a, const model::Membership& b) {
        if (a.index() != b.index()) return fail(w, "shape kinds differ");
        std::visit(
            [&](const auto& sa) {
                using T = std::decay_t<decltype(sa)>;
                const auto& sb = std::get<T>(b);
                if constexpr (std::is_same_v<T, model::Points> || std::is_same_v<T, model::Singletons>) {
                    nums(w + ".x", sa.x, sb.x);
                    nums(w + ".y", sa.y, sb.y);
                } else if constexpr (std::is_same_v<T, model::Linear>) {
                    nums(w + ".coefficients", sa.coefficients, sb.coefficients);
                    eq(w + ".inputs", sa.inputs, sb.inputs);
                    num(w + ".constant", sa.constant, sb.constant);
                } else if constexpr (std::is_same_v<T, model::Function>) {
                    eq(w + ".text", sa.expr.text, sb.expr.text);
                    if (sa.expr.tape.size() != sb.expr.tape.size()) return fail(w, "tapes differ");
                    for (std::size_t i = 0; i < sa.expr.tape.size(); ++i) {
                        eq(w + ".op", sa.expr.tape[i].op, sb.expr.tape[i].op);
                        num(w + ".value", sa.expr.tape[i].value, sb.expr.tape[i].value);
                        eq(w + ".variable", sa.expr.tape[i].variable, sb.expr.tape[i].variable);
                    }
                } else if constexpr (std::is_same_v<T, model::SigmoidDifference>) {
                    num(w + ".left", sa.left, sb.left);
                    num(w + ".rising", sa.rising, sb.rising);
                    num(w + ".falling", sa.falling, sb.falling);
                    num(w + ".right", sa.right, sb.right);
                    eq(w + ".clamped", sa.clamped, sb.clamped);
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

    void engine(const model::Engine& a, const model::Engine& b) {
        eq("name", a.name, b.name);
        eq("dialect", a.dialect, b.dialect);
        eq("nsum_mode", a.nsum_mode, b.nsum_mode);
        eq("inputs", a.inputs, b.inputs);
        eq("outputs", a.outputs, b.outputs);
        if (a.variables.size() != b.variables.size()) return fail("variables", "counts differ");
        for (std::size_t i = 0; i < a.variables.size(); ++i) {
            const auto& va = a.variables[i];
            const auto& vb = b.variables[i];
            const std::string w = "variable '" + va.name + "'";
            eq(w + ".name", va.name, vb.name);
            eq(w + ".kind", va.kind, vb.kind);
            num(w + ".range_low", va.range_low, vb.range_low);
            num(w + ".range_high", va.range_high, vb.range_high);
            eq(w + ".range_given", va.range_given, vb.range_given);
            eq(w + ".enabled", va.enabled, vb.enabled);
            eq(w + ".lock_range", va.lock_range, vb.lock_range);
            num(w + ".initial_value", va.initial_value, vb.initial_value);
            if (va.kind == model::VariableKind::output) {
                eq(w + ".defuzzifier", va.defuzzifier, vb.defuzzifier);
                eq(w + ".resolution", va.resolution, vb.resolution);
                eq(w + ".accumulation", va.accumulation, vb.accumulation);
                num(w + ".default_value", va.default_value, vb.default_value);
                eq(w + ".no_change", va.no_change, vb.no_change);
            }
            if (va.terms.size() != vb.terms.size()) return fail(w, "term counts differ");
            for (std::size_t t = 0; t < va.terms.size(); ++t) {
                const auto& ta = va.terms[t];
                const auto& tb = vb.terms[t];
                const std::string tw = w + " term '" + ta.name + "'";
                eq(tw + ".name", ta.name, tb.name);
                num(tw + ".height", ta.height, tb.height);
                shape(tw, ta.shape, tb.shape);
                if (ta.bindings.size() != tb.bindings.size()) return fail(tw, "binding counts differ");
                for (std::size_t k = 0; k < ta.bindings.size(); ++k) {
                    eq(tw + ".slot", ta.bindings[k].slot, tb.bindings[k].slot);
                    eq(tw + ".variable", ta.bindings[k].variable, tb.bindings[k].variable);
                    eq(tw + ".negated", ta.bindings[k].negated, tb.bindings[k].negated);
                }
            }
        }
        if (a.blocks.size() != b.blocks.size()) return fail("blocks", "counts differ");
        for (std::size_t i = 0; i < a.blocks.size(); ++i) {
            const auto& ba = a.blocks[i];
            const auto& bb = b.blocks[i];
            const std::string w = "block " + std::to_string(i);
            eq(w + ".name", ba.name, bb.name);
            eq(w + ".conjunction", ba.conjunction, bb.conjunction);
            eq(w + ".disjunction", ba.disjunction, bb.disjunction);
            eq(w + ".activation", ba.activation, bb.activation);
            eq(w + ".accumulation", ba.accumulation, bb.accumulation);
            eq(w + ".enabled", ba.enabled, bb.enabled);
            if (ba.rules.size() != bb.rules.size()) return fail(w, "rule counts differ");
            for (std::size_t r = 0; r < ba.rules.size(); ++r) {
                const auto& ra = ba.rules[r];
                const auto& rb = bb.rules[r];
                const std::string rw = w + " rule " + std::to_string(r + 1);
                eq(rw + ".label", ra.label, rb.label);
                num(rw + ".weight", ra.weight, rb.weight);
                eq(rw + ".weight_variable", ra.weight_variable, rb.weight_variable);
                if (ra.nodes.size() != rb.nodes.size()) return fail(rw, "condition sizes differ");
                for (std::size_t n = 0; n < ra.nodes.size(); ++n) {
                    const auto& na = ra.nodes[n];
                    const auto& nb = rb.nodes[n];
                    eq(rw + ".kind", na.kind, nb.kind);
                    eq(rw + ".variable", na.variable, nb.variable);
                    eq(rw + ".term", na.term, nb.term);
                    eq(rw + ".hedges", na.hedges, nb.hedges);
                    if (na.kind != model::ConditionNode::Kind::proposition &&
                        na.kind != model::ConditionNode::Kind::degree) {
                        eq(rw + ".a", na.a, nb.a);
                        if (na.kind != model::ConditionNode::Kind::negation) eq(rw + ".b", na.b, nb.b);
                    }
                }
                if (ra.consequents.size() != rb.consequents.size()) return fail(rw, "conclusion counts differ");
                for (std::size_t c = 0; c < ra.consequents.size(); ++c) {
                    eq(rw + ".then.variable", ra.consequents[c].variable, rb.consequents[c].variable);
                    eq(rw + ".then.term", ra.consequents[c].term, rb.consequents[c].term);
                    eq(rw + ".then.hedges", ra.consequents[c].hedges, rb.consequents[c].hedges);
                    num(rw + ".then.weight", ra.consequents[c].weight, rb.consequents[c].weight);
                    eq(rw + ".then.weight_variable", ra.consequents[c].weight_variable,
                       rb.consequents[c].weight_variable);
                }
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
