// SPDX-License-Identifier: MIT
#pragma once

// Models built in code for the io tests (no parser needed).

#include <fuzzy/model/engine.hpp>

#include <limits>
#include <string>
#include <vector>

namespace fuzzy::test {

using model::ConditionNode;
using model::VariableId;

struct Cond {
    std::vector<ConditionNode> nodes;
};

class Builder {
public:
    model::Engine e;

    VariableId input(std::string name, double lo, double hi) { return add(std::move(name), model::VariableKind::input, lo, hi); }
    VariableId output(std::string name, double lo, double hi) { return add(std::move(name), model::VariableKind::output, lo, hi); }

    model::Variable& var(VariableId id) { return e.variable(id); }

    void term(VariableId v, std::string name, model::Membership shape, double height = 1.0) {
        model::Term t;
        t.name = std::move(name);
        t.shape = std::move(shape);
        t.height = height;
        var(v).terms.push_back(std::move(t));
    }

    model::TermId term_id(VariableId v, const std::string& name) {
        const auto& terms = var(v).terms;
        for (std::size_t i = 0; i < terms.size(); ++i)
            if (terms[i].name == name) return static_cast<model::TermId>(i);
        return model::TermId::none;
    }

    Cond is(VariableId v, const std::string& term, std::vector<model::Hedge> hedges = {}) {
        ConditionNode n;
        n.kind = ConditionNode::Kind::proposition;
        n.variable = v;
        n.term = term_id(v, term);
        n.hedges = std::move(hedges);
        return Cond{{n}};
    }
    static Cond degree(VariableId v) {
        ConditionNode n;
        n.kind = ConditionNode::Kind::degree;
        n.variable = v;
        return Cond{{n}};
    }
    static Cond both(Cond a, Cond b) { return join(std::move(a), std::move(b), ConditionNode::Kind::conjunction); }
    static Cond either(Cond a, Cond b) { return join(std::move(a), std::move(b), ConditionNode::Kind::disjunction); }
    static Cond negate(Cond a) {
        ConditionNode n;
        n.kind = ConditionNode::Kind::negation;
        n.a = static_cast<std::uint32_t>(a.nodes.size() - 1);
        a.nodes.push_back(n);
        return a;
    }

    model::RuleBlock& block(std::string name) {
        model::RuleBlock b;
        b.name = std::move(name);
        e.blocks.push_back(std::move(b));
        return e.blocks.back();
    }

    model::Consequent then(VariableId v, const std::string& term, double weight = 1.0) {
        model::Consequent c;
        c.variable = v;
        c.term = term_id(v, term);
        c.weight = weight;
        return c;
    }

    void rule(Cond c, std::vector<model::Consequent> then, double weight = 1.0) {
        model::Rule r;
        r.nodes = std::move(c.nodes);
        r.consequents = std::move(then);
        r.weight = weight;
        auto& rules = e.blocks.back().rules;
        r.label = std::to_string(rules.size() + 1);
        rules.push_back(std::move(r));
    }

private:
    VariableId add(std::string name, model::VariableKind kind, double lo, double hi) {
        model::Variable v;
        v.name = std::move(name);
        v.kind = kind;
        v.range_low = lo;
        v.range_high = hi;
        v.range_given = true;
        const auto id = static_cast<VariableId>(e.variables.size());
        e.variables.push_back(std::move(v));
        (kind == model::VariableKind::input ? e.inputs : e.outputs).push_back(id);
        return id;
    }
    static Cond join(Cond a, Cond b, ConditionNode::Kind kind) {
        const auto offset = static_cast<std::uint32_t>(a.nodes.size());
        for (auto n : b.nodes) {
            if (n.kind != ConditionNode::Kind::proposition && n.kind != ConditionNode::Kind::degree) {
                n.a += offset;
                n.b += offset;
            }
            a.nodes.push_back(n);
        }
        ConditionNode j;
        j.kind = kind;
        j.a = offset - 1;
        j.b = static_cast<std::uint32_t>(a.nodes.size() - 1);
        a.nodes.push_back(j);
        return a;
    }
};

/// The classic tipper: two inputs, one Mamdani output, AND/OR mixed.
inline model::Engine tipper() {
    Builder b;
    b.e.name = "tipper";
    const auto service = b.input("service", 0, 10);
    const auto food = b.input("food", 0, 10);
    const auto tip = b.output("tip", 0, 30);
    b.term(service, "poor", model::Gaussian{0, 1.5});
    b.term(service, "good", model::Gaussian{5, 1.5});
    b.term(service, "excellent", model::Gaussian{10, 1.5});
    b.term(food, "rancid", model::Trapezoid{0, 0, 1, 3});
    b.term(food, "delicious", model::Trapezoid{7, 9, 10, 10});
    b.term(tip, "cheap", model::Triangle{0, 5, 10});
    b.term(tip, "average", model::Triangle{10, 15, 20});
    b.term(tip, "generous", model::Triangle{20, 25, 30});
    b.var(tip).default_value = 0;
    b.block("No1");
    b.rule(Builder::either(b.is(service, "poor"), b.is(food, "rancid")), {b.then(tip, "cheap")});
    b.rule(b.is(service, "good"), {b.then(tip, "average")});
    b.rule(Builder::either(b.is(service, "excellent"), b.is(food, "delicious")), {b.then(tip, "generous")}, 0.5);
    return b.e;
}

/// Every shape, hedge, condition kind and setting the model has (JSON must keep all of it).
inline model::Engine everything() {
    Builder b;
    b.e.name = "everything";
    b.e.nsum_mode = model::NormalizedSumMode::pointwise;
    b.e.dialect = model::Dialect::jfuzzylogic;
    const auto x = b.input("x", 0, 10);
    const auto w = b.input("w", -std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity());
    b.var(w).range_given = false;
    b.var(w).initial_value = 0.25;
    const auto y = b.output("y", 0, 10);
    const auto z = b.output("z", -1, 1);
    b.term(x, "tri", model::Triangle{0, 1, 2}, 0.75);
    b.term(x, "trap", model::Trapezoid{1, 2, 3, 4});
    b.term(x, "rect", model::Rectangle{2, 3});
    b.term(x, "ramp", model::Ramp{4, 3});
    b.term(x, "pts", model::Points{{0, 1, 2}, {0, 1, 0}});
    b.term(x, "one", model::Singleton{5});
    b.term(x, "gauss", model::Gaussian{5, 1});
    b.term(x, "gprod", model::GaussianProduct{5, 1, 6, 2});
    b.term(x, "g2", model::Gauss2{4, 1, 6, 2});
    b.term(x, "bell", model::Bell{5, 2, 3});
    b.term(x, "cos", model::Cosine{5, 4});
    b.term(x, "sig", model::Sigmoid{5, 2});
    b.term(x, "dsig", model::SigmoidDifference{4, 2, 3, 6, true});
    b.term(x, "psig", model::SigmoidProduct{4, 2, -3, 6});
    b.term(x, "pi", model::PiShape{1, 2, 3, 4});
    b.term(x, "s", model::SShape{1, 2});
    b.term(x, "zs", model::ZShape{1, 2});
    b.term(x, "spike", model::Spike{5, 1});
    b.term(x, "bin", model::Binary{5, std::numeric_limits<double>::infinity()});
    b.term(x, "conc", model::Concave{5, 6});
    b.term(w, "low", model::Points{{0, 1}, {1, 0}});
    b.var(x).terms[4].bindings.push_back({2, w, false}); // pts: x1 bound to w
    b.term(y, "s1", model::Singletons{{1, 2}, {0.5, 1}});
    b.term(y, "mid", model::Triangle{2, 5, 8});
    b.var(y).accumulation = model::SNorm::bounded_sum;
    b.var(y).resolution = 250;
    b.var(y).defuzzifier = model::Defuzzifier::bisector;
    b.var(y).no_change = true;
    b.var(y).lock_range = true;
    b.term(z, "c", model::Constant{0.5});
    model::Linear lin;
    lin.coefficients = {1.5, -2};
    lin.inputs = {x, w};
    lin.constant = 0.25;
    b.term(z, "lin", lin);
    model::Function f;
    f.expr.text = "sin(x) + w";
    f.expr.tape = {{model::Expression::Op::variable, 0, x}, {model::Expression::Op::sin, 0, VariableId::none},
                   {model::Expression::Op::variable, 0, w}, {model::Expression::Op::add, 0, VariableId::none}};
    b.term(z, "fn", f);
    b.var(z).defuzzifier = model::Defuzzifier::weighted_sum;
    b.var(z).default_value = std::numeric_limits<double>::quiet_NaN();
    auto& blk = b.block("main");
    blk.conjunction = model::TNorm::product;
    blk.disjunction = model::SNorm::algebraic_sum;
    blk.activation = model::TNorm::product;
    blk.accumulation = model::SNorm::normalized_sum;
    b.rule(Builder::both(b.is(x, "tri", {model::Hedge::very, model::Hedge::somewhat}),
                         Builder::either(Builder::negate(b.is(x, "gauss")), Builder::degree(w))),
           {b.then(y, "mid", 0.5), b.then(z, "lin")}, 0.75);
    auto c = b.then(y, "s1");
    c.hedges = {model::Hedge::negation};
    c.weight_variable = w;
    b.rule(b.is(x, "trap", {model::Hedge::negation, model::Hedge::any}), {c});
    b.e.blocks.back().rules.back().weight_variable = w;
    auto& second = b.block("second");
    second.enabled = false;
    b.rule(b.is(x, "bell"), {b.then(z, "fn")});
    return b.e;
}

/// An engine FLL expresses exactly, as the FLL reader builds it (accumulation per output,
/// negations as hedges, labels 1, 2, ...).
inline model::Engine fll_friendly() {
    Builder b;
    b.e.name = "friendly";
    b.e.dialect = model::Dialect::fuzzylite;
    b.e.nsum_mode = model::NormalizedSumMode::pointwise;
    const auto a = b.input("a", 0, 1);
    const auto c = b.input("c", -5, 5);
    const auto out = b.output("out", 0, 1);
    const auto ts = b.output("ts", -10, 10);
    b.term(a, "low", model::Ramp{1, 0});
    b.term(a, "high", model::Ramp{0, 1}, 0.9);
    b.term(a, "pts", model::Points{{0, 0.5, 1}, {0, 1, 0}});
    b.term(c, "neg", model::ZShape{-5, 0});
    b.term(c, "pos", model::SShape{0, 5});
    b.term(c, "mid", model::Bell{0, 2, 3});
    b.term(out, "small", model::Triangle{0, 0.25, 0.5});
    b.term(out, "big", model::Trapezoid{0.4, 0.6, 1, 1});
    b.var(out).accumulation = model::SNorm::maximum;
    b.var(out).resolution = 200;
    b.term(ts, "k", model::Constant{3});
    model::Linear lin;
    lin.coefficients = {2, -1};
    lin.inputs = {a, c};
    lin.constant = 0.5;
    b.term(ts, "lin", lin);
    b.var(ts).defuzzifier = model::Defuzzifier::weighted_average;
    b.var(ts).no_change = true;
    auto& blk = b.block("rules");
    blk.conjunction = model::TNorm::product;
    blk.disjunction = model::SNorm::algebraic_sum;
    b.rule(Builder::either(b.is(a, "low", {model::Hedge::very}), Builder::both(b.is(c, "neg"), b.is(a, "pts"))),
           {b.then(out, "small")});
    b.rule(b.is(c, "pos", {model::Hedge::negation, model::Hedge::somewhat}), {b.then(out, "big"), b.then(ts, "lin")}, 0.5);
    b.rule(b.is(c, "mid"), {b.then(ts, "k")});
    return b.e;
}

} // namespace fuzzy::test
