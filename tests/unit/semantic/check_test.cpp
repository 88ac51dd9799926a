// SPDX-License-Identifier: MIT
#include "builders.hpp"
#include "checked.hpp"

#include <fuzzy/semantic/check.hpp>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <iterator>

namespace fuzzy {
namespace {

using test::AND;
using test::Builder;
using test::OR;
using Kind = model::ConditionNode::Kind;

using Result = test::Checked;

Result run(const syntax::Document& doc, model::Dialect dialect = model::Dialect::iec, bool lint = true) {
    Result r;
    test::check_into(r, doc, dialect, lint);
    return r;
}

/// service, food → tip: the usual tipper, with hooks to change the rule block.
struct Tipper {
    Builder b;
    std::vector<syntax::BlockItem> items;

    Tipper() {
        items.push_back(b.inputs({"service", "food"}));
        items.push_back(b.outputs({"tip"}));
        items.push_back(b.fuzzify("service", {b.range(0, 10), b.shape("poor", "TRIAN", {0, 0, 5}),
                                              b.shape("good", "TRIAN", {0, 5, 10}),
                                              b.shape("excellent", "TRIAN", {5, 10, 10})}));
        items.push_back(b.fuzzify("food", {b.range(0, 10), b.shape("rancid", "TRAPE", {0, 0, 2, 6}),
                                           b.shape("delicious", "TRAPE", {4, 8, 10, 10})}));
        items.push_back(b.defuzzify("tip", {b.range(0, 30), b.shape("cheap", "TRIAN", {0, 5, 10}),
                                            b.shape("average", "TRIAN", {10, 15, 20}),
                                            b.shape("generous", "TRIAN", {20, 25, 30}), b.setting("METHOD", "COG"),
                                            b.default_value(0.0)}));
    }

    std::vector<syntax::RuleBlockItem> all_rules() {
        std::vector<syntax::RuleBlockItem> rules;
        rules.push_back(b.rule("1", b.chain({b.operand(b.prop("service", "poor")), b.operand(b.prop("food", "rancid"))}, {OR}),
                               {b.then("tip", "cheap")}));
        rules.push_back(b.rule("2", b.when("service", "good"), {b.then("tip", "average")}));
        rules.push_back(b.rule("3",
                               b.chain({b.operand(b.prop("service", "excellent")),
                                        b.operand(b.prop("food", "delicious"))},
                                       {OR}),
                               {b.then("tip", "generous")}));
        return rules;
    }

    syntax::Document doc(std::vector<syntax::RuleBlockItem> block_items) {
        auto all = items;
        all.push_back(b.block("No1", std::move(block_items)));
        return b.document(std::move(all));
    }

    /// All the rules after the block settings (KEYWORD, VALUE), in this order; the settings are
    /// built after the rules, the last one first.
    syntax::Document with_settings(std::initializer_list<std::pair<const char*, const char*>> settings) {
        auto rules = all_rules();
        for (auto it = std::rbegin(settings); it != std::rend(settings); ++it) {
            rules.insert(rules.begin(), b.setting(it->first, it->second));
        }
        return doc(std::move(rules));
    }
};

TEST(Check, TipperBuildsTheModel) {
    Tipper t;
    const auto r = run(t.with_settings({{"AND", "MIN"}}));
    ASSERT_TRUE(r.library) << r.dump();
    EXPECT_EQ(r.bag.error_count(), 0u);
    EXPECT_EQ(r.bag.warning_count(), 0u) << r.dump();
    const auto& e = r.engine();
    EXPECT_EQ(e.name, "fb");
    ASSERT_EQ(e.variables.size(), 3u);
    EXPECT_EQ(e.inputs.size(), 2u);
    ASSERT_EQ(e.outputs.size(), 1u);
    const auto& tip = e.variable(e.outputs[0]);
    EXPECT_EQ(tip.kind, model::VariableKind::output);
    EXPECT_EQ(tip.defuzzifier, model::Defuzzifier::centroid);
    EXPECT_EQ(tip.default_value, 0.0);
    EXPECT_TRUE(tip.range_given);
    ASSERT_EQ(tip.terms.size(), 3u);
    const auto* tri = std::get_if<model::Triangle>(&tip.terms[1].shape);
    ASSERT_NE(tri, nullptr);
    EXPECT_EQ(tri->a, 10);
    EXPECT_EQ(tri->c, 20);
    ASSERT_EQ(e.blocks.size(), 1u);
    const auto& block = e.blocks[0];
    EXPECT_EQ(block.conjunction, model::TNorm::minimum);
    EXPECT_EQ(block.disjunction, model::SNorm::maximum);
    EXPECT_EQ(block.activation, model::TNorm::minimum);
    EXPECT_EQ(block.accumulation, model::SNorm::maximum);
    EXPECT_EQ(e.nsum_mode, model::NormalizedSumMode::global);
    ASSERT_EQ(block.rules.size(), 3u);
    const auto& rule = block.rules[0];
    EXPECT_EQ(rule.label, "1");
    ASSERT_EQ(rule.nodes.size(), 3u);
    EXPECT_EQ(rule.nodes[2].kind, Kind::disjunction);
    EXPECT_EQ(rule.nodes[2].a, 0u);
    EXPECT_EQ(rule.nodes[2].b, 1u);
    ASSERT_EQ(rule.consequents.size(), 1u);
    EXPECT_EQ(rule.consequents[0].variable, e.outputs[0]);
    EXPECT_EQ(rule.consequents[0].term, model::TermId{0});
}

/// a OR b AND c: IEC reads a OR (b AND c), jFuzzyLogic (a OR b) AND c.
syntax::Document mixed(Tipper& t) {
    return t.doc({t.b.rule("1",
                           t.b.chain({t.b.operand(t.b.prop("service", "poor")),
                                      t.b.operand(t.b.prop("food", "rancid")),
                                      t.b.operand(t.b.prop("service", "good"))},
                                     {OR, AND}),
                           {t.b.then("tip", "cheap")})});
}

TEST(Check, IecBindsAndTighterThanOr) {
    Tipper t;
    const auto r = run(mixed(t), model::Dialect::iec);
    ASSERT_TRUE(r.library) << r.dump();
    const auto& nodes = r.engine().blocks[0].rules[0].nodes;
    ASSERT_EQ(nodes.size(), 5u);
    EXPECT_EQ(nodes[3].kind, Kind::conjunction); // food AND service-good
    EXPECT_EQ(nodes[3].a, 1u);
    EXPECT_EQ(nodes[3].b, 2u);
    EXPECT_EQ(nodes[4].kind, Kind::disjunction);
    EXPECT_EQ(nodes[4].a, 0u);
    EXPECT_EQ(nodes[4].b, 3u);
    EXPECT_EQ(r.count(DiagId::ambiguous_precedence), 1u);
}

TEST(Check, JFuzzyLogicReadsLeftToRight) {
    Tipper t;
    const auto r = run(mixed(t), model::Dialect::jfuzzylogic);
    ASSERT_TRUE(r.library) << r.dump();
    const auto& nodes = r.engine().blocks[0].rules[0].nodes;
    ASSERT_EQ(nodes.size(), 5u);
    EXPECT_EQ(nodes[2].kind, Kind::disjunction);
    EXPECT_EQ(nodes[4].kind, Kind::conjunction);
    EXPECT_EQ(nodes[4].a, 2u);
    EXPECT_EQ(nodes[4].b, 3u);
    EXPECT_EQ(r.engine().nsum_mode, model::NormalizedSumMode::pointwise);
}

TEST(Check, NegationsAndHedges) {
    Tipper t;
    auto cond = t.b.chain({t.b.operand(t.b.prop("service", "poor", true, {"very"}), 1)});
    const auto r = run(t.doc({t.b.rule("1", cond, {t.b.then("tip", "cheap")})}));
    ASSERT_TRUE(r.library) << r.dump();
    const auto& nodes = r.engine().blocks[0].rules[0].nodes;
    ASSERT_EQ(nodes.size(), 2u);
    EXPECT_EQ(nodes[0].kind, Kind::proposition);
    EXPECT_THAT(nodes[0].hedges, ::testing::ElementsAre(model::Hedge::negation, model::Hedge::very));
    EXPECT_EQ(nodes[1].kind, Kind::negation);
    EXPECT_EQ(nodes[1].a, 0u);
}

TEST(Check, IecPairsAMissingOperatorWithItsDual) {
    Tipper t;
    const auto r = run(t.with_settings({{"AND", "PROD"}}));
    ASSERT_TRUE(r.library) << r.dump();
    EXPECT_EQ(r.engine().blocks[0].conjunction, model::TNorm::product);
    EXPECT_EQ(r.engine().blocks[0].disjunction, model::SNorm::algebraic_sum);
    EXPECT_EQ(r.count(DiagId::non_dual_operators), 0u);
}

TEST(Check, NonDualPairIsAllowedButLinted) {
    Tipper t;
    const auto r = run(t.with_settings({{"AND", "MIN"}, {"OR", "BSUM"}}));
    ASSERT_TRUE(r.library) << r.dump();
    EXPECT_EQ(r.engine().blocks[0].conjunction, model::TNorm::minimum);
    EXPECT_EQ(r.engine().blocks[0].disjunction, model::SNorm::bounded_sum);
    EXPECT_EQ(r.count(DiagId::non_dual_operators), 1u);
}

TEST(Check, JFuzzyLogicDeMorganLastLineWins) {
    Tipper t;
    const auto r = run(t.with_settings({{"AND", "MIN"}, {"OR", "ASUM"}}), model::Dialect::jfuzzylogic);
    ASSERT_TRUE(r.library) << r.dump();
    const auto& block = r.engine().blocks[0];
    EXPECT_EQ(block.conjunction, model::TNorm::product);
    EXPECT_EQ(block.disjunction, model::SNorm::algebraic_sum);
    EXPECT_EQ(block.accumulation, model::SNorm::unbounded_sum); // missing ACCU → SUM
    EXPECT_EQ(r.count(DiagId::non_dual_operators), 0u);
}

TEST(Check, JFuzzyLogicHamacherPairsWithEinstein) {
    Tipper t;
    const auto r = run(t.with_settings({{"AND", "HAMACHER"}}), model::Dialect::jfuzzylogic);
    ASSERT_TRUE(r.library) << r.dump();
    EXPECT_EQ(r.engine().blocks[0].conjunction, model::TNorm::hamacher_product);
    EXPECT_EQ(r.engine().blocks[0].disjunction, model::SNorm::einstein_sum);
}

TEST(Check, ClassNamesAndAliasesOfNorms) {
    Tipper t;
    const auto r = run(t.with_settings({{"AND", "prod"}, {"OR", "probor"}, {"ACT", "AlgebraicProduct"},
                                        {"ACCU", "NormalizedSum"}}),
                       model::Dialect::fuzzylite);
    ASSERT_TRUE(r.library) << r.dump();
    const auto& block = r.engine().blocks[0];
    EXPECT_EQ(block.conjunction, model::TNorm::product);
    EXPECT_EQ(block.disjunction, model::SNorm::algebraic_sum);
    EXPECT_EQ(block.activation, model::TNorm::product);
    EXPECT_EQ(block.accumulation, model::SNorm::normalized_sum);
    EXPECT_EQ(r.engine().nsum_mode, model::NormalizedSumMode::pointwise);
}

TEST(Check, UnknownOperatorSuggestsTheClosest) {
    Tipper t;
    auto rules = t.all_rules();
    auto s = t.b.setting("AND", "PRDO");
    const SourceSpan value = s.values[0].span;
    rules.insert(rules.begin(), s);
    rules.insert(rules.begin(), t.b.setting("ACT", "MAX"));
    const auto r = run(t.doc(std::move(rules)));
    EXPECT_FALSE(r.library);
    const Diagnostic* d = r.first(DiagId::unknown_operator);
    ASSERT_NE(d, nullptr);
    EXPECT_EQ(r.count(DiagId::unknown_operator), 2u) << r.dump();
    // the order of reports follows the source: ACT first
    EXPECT_THAT(d->message, ::testing::HasSubstr("'MAX' is an s-norm"));
    const auto& second = r.bag.diagnostics()[1];
    EXPECT_EQ(second.span, value);
    ASSERT_TRUE(second.fix);
    EXPECT_EQ(second.fix->replacement, "PROD");
}

TEST(Check, UnknownTermHasDidYouMeanAndFixIt) {
    Builder b;
    auto decl = b.shape("pos_high", "TRIAN", {0, 5, 10});
    const SourceSpan high = decl.name.span;
    auto rule = b.rule("2", b.when("angle", "zero"), {b.then("power", "pos_big")});
    const SourceSpan big = rule.conclusions[0].term->span;
    auto doc = b.document({b.inputs({"angle"}), b.outputs({"power"}),
                           b.fuzzify("angle", {b.range(-90, 90), b.shape("zero", "TRIAN", {-10, 0, 10})}),
                           b.defuzzify("power", {b.range(-10, 10), decl, b.setting("METHOD", "COG")}),
                           b.block("No1", {rule})});
    const auto r = run(doc);
    EXPECT_FALSE(r.library);
    const Diagnostic* d = r.first(DiagId::unknown_term);
    ASSERT_NE(d, nullptr);
    EXPECT_EQ(d->message, "unknown term 'pos_big' for variable 'power'");
    EXPECT_EQ(d->span, big);
    ASSERT_EQ(d->notes.size(), 1u);
    EXPECT_EQ(d->notes[0].message, "did you mean 'pos_high'?");
    EXPECT_EQ(d->notes[0].span, high);
    ASSERT_TRUE(d->fix);
    EXPECT_EQ(d->fix->replacement, "pos_high");
    EXPECT_EQ(d->fix->span, big);
}

TEST(Check, ReportsEveryErrorAndKeepsGoing) {
    Builder b;
    auto doc = b.document({
        b.inputs({"x", "x"}), // duplicate-variable
        b.outputs({"y", "z"}),
        b.fuzzify("x", {b.range(10, 0),                                   // reversed-range
                        b.shape("a", "TRIAN", {0, 5}),                    // wrong-parameter-count
                        b.shape("b", "TRIAN", {5, 3, 10}),                // parameters-out-of-order
                        b.shape("c", "GAUSS", {5, 0}),                    // invalid-parameter
                        b.points("d", {{0, 0}, {5, 1}, {3, 0}}),         // points-not-ascending
                        b.points("e", {{0, 0}, {5, 1.5}}),               // degree-out-of-range
                        b.shape("f", "TRIAGNLE", {0, 1, 2}),              // unknown-shape
                        b.shape("g", "TRIAN", {0, 1, 2}), b.shape("g", "TRIAN", {0, 1, 2})}), // duplicate-term
        b.fuzzify("w", {b.shape("a", "TRIAN", {0, 1, 2})}),               // undeclared-variable
        b.defuzzify("y", {b.shape("lo", "TRIAN", {0, 1, 2}), b.setting("METHOD", "CGO")}), // unknown-method
        // z has no DEFUZZIFY: missing-defuzzify
        b.block("No1", {b.rule("1", b.when("x", "g"), {b.then("x", "g")}),          // not-an-output
                        b.rule("2", b.when("q", "g"), {b.then("y", "lo", 1.5)}),    // unknown-variable, weight
                        b.rule("3", b.chain({b.operand(b.prop("x", "g", false, {"vry"}))}), {b.then("y", "lo")})}),
    });
    const auto r = run(doc);
    EXPECT_FALSE(r.library);
    for (DiagId id : {DiagId::duplicate_variable, DiagId::reversed_range, DiagId::wrong_parameter_count,
                      DiagId::parameters_out_of_order, DiagId::invalid_parameter, DiagId::points_not_ascending,
                      DiagId::degree_out_of_range, DiagId::unknown_shape, DiagId::duplicate_term,
                      DiagId::undeclared_variable, DiagId::unknown_method, DiagId::missing_defuzzify,
                      DiagId::not_an_output, DiagId::unknown_variable, DiagId::weight_out_of_range,
                      DiagId::unknown_hedge}) {
        EXPECT_EQ(r.count(id), 1u) << diag_name(id) << "\n" << r.dump();
    }
    EXPECT_EQ(r.first(DiagId::wrong_parameter_count)->message, "'TRIAN' takes 3 parameters, got 2");
    EXPECT_EQ(r.first(DiagId::parameters_out_of_order)->message,
              "parameters of 'TRIAN' out of order: b 3 is less than a 5 (need a <= b <= c)");
    ASSERT_TRUE(r.first(DiagId::unknown_shape)->fix); // keywords are matched case-insensitively
    EXPECT_EQ(r.first(DiagId::unknown_shape)->fix->replacement, "Triangle");
    EXPECT_EQ(r.first(DiagId::unknown_method)->fix->replacement, "COG");
    EXPECT_EQ(r.first(DiagId::unknown_hedge)->fix->replacement, "very");
}

TEST(Check, JflShapeParameterOrders) {
    Builder b;
    auto doc = b.document({b.inputs({"x"}), b.outputs({"y"}),
                           b.fuzzify("x", {b.shape("bell", "GBELL", {2, 4, 6}), b.shape("cos", "COSINE", {2, 5}),
                                           b.shape("sig", "SIGM", {3, 5}), b.shape("ds", "dsigm", {1, 2, 3, 4}),
                                           b.shape("g2", "GAUSS2", {1, 0.5, 3, 0.7})}),
                           b.defuzzify("y", {b.range(0, 1), b.shape("t", "TRIAN", {0, 0.5, 1}), b.setting("METHOD", "COG")}),
                           b.block("b", {b.rule("1", b.when("x", "bell"), {b.then("y", "t")})})});
    const auto r = run(doc, model::Dialect::jfuzzylogic, false);
    ASSERT_TRUE(r.library) << r.dump();
    const auto& x = r.engine().variables[0];
    const auto& bell = std::get<model::Bell>(x.terms[0].shape);
    EXPECT_EQ(bell.center, 6);
    EXPECT_EQ(bell.width, 2);
    EXPECT_EQ(bell.slope, 4);
    const auto& cos = std::get<model::Cosine>(x.terms[1].shape);
    EXPECT_EQ(cos.center, 5);
    EXPECT_EQ(cos.width, 4);
    const auto& sig = std::get<model::Sigmoid>(x.terms[2].shape);
    EXPECT_EQ(sig.inflection, 5);
    EXPECT_EQ(sig.slope, 3);
    const auto& ds = std::get<model::SigmoidDifference>(x.terms[3].shape);
    EXPECT_EQ(ds.left, 2);
    EXPECT_EQ(ds.rising, 1);
    EXPECT_EQ(ds.falling, 3);
    EXPECT_EQ(ds.right, 4);
    EXPECT_TRUE(ds.clamped);
    EXPECT_TRUE(std::holds_alternative<model::Gauss2>(x.terms[4].shape));
}

TEST(Check, FuzzyliteAndMatlabShapes) {
    Builder b;
    auto doc = b.document(
        {b.inputs({"x", "z"}), b.outputs({"y"}),
         b.fuzzify("x", {b.shape("bell", "Bell", {6, 2, 4}), b.shape("cos", "Cosine", {5, 4}),
                         b.shape("tri", "Triangle", {0, 1, 2, 0.5}), b.shape("ds", "SigmoidDifference", {2, 1, 3, 4}),
                         b.shape("gm", "gaussmf", {0.5, 3}), b.shape("disc", "Discrete", {0, 0, 1, 1, 2, 0}),
                         b.shape("gp", "GaussianProduct", {3.5, 0.1, 3.3, 0.3})}),
         b.fuzzify("z", {b.shape("lo", "Ramp", {1, 0})}),
         b.defuzzify("y", {b.range(0, 10), b.shape("lin", "Linear", {1, 2, 3}), b.shape("c", "Constant", {4}),
                           b.setting("METHOD", "WeightedAverage")}),
         b.block("b", {b.rule("1", b.chain({b.operand(b.prop("x", "bell")), b.operand(b.prop("z", "lo"))}, {AND}),
                              {b.then("y", "lin")})})});
    const auto r = run(doc, model::Dialect::fuzzylite, false);
    ASSERT_TRUE(r.library) << r.dump();
    const auto& x = r.engine().variables[0];
    EXPECT_EQ(std::get<model::Bell>(x.terms[0].shape).center, 6);
    EXPECT_EQ(std::get<model::Cosine>(x.terms[1].shape).width, 4);
    EXPECT_EQ(x.terms[2].height, 0.5);
    EXPECT_FALSE(std::get<model::SigmoidDifference>(x.terms[3].shape).clamped);
    EXPECT_EQ(std::get<model::SigmoidDifference>(x.terms[3].shape).left, 2);
    EXPECT_EQ(std::get<model::Gaussian>(x.terms[4].shape).mean, 3);
    EXPECT_EQ(std::get<model::Gaussian>(x.terms[4].shape).sd, 0.5);
    EXPECT_THAT(std::get<model::Points>(x.terms[5].shape).x, ::testing::ElementsAre(0, 1, 2));
    const auto& y = r.engine().variables[2];
    const auto& lin = std::get<model::Linear>(y.terms[0].shape);
    EXPECT_THAT(lin.coefficients, ::testing::ElementsAre(1, 2));
    EXPECT_EQ(lin.constant, 3);
    EXPECT_EQ(lin.inputs.size(), 2u);
    EXPECT_EQ(std::get<model::Constant>(y.terms[1].shape).value, 4);
    EXPECT_EQ(y.defuzzifier, model::Defuzzifier::weighted_average);
}

TEST(Check, VariablesInPointsAreBindings) {
    Builder b;
    syntax::TermDecl t;
    t.name = b.id("low");
    syntax::PointsBody body;
    syntax::Point p0;
    p0.x = b.atom(0.0);
    p0.y = b.atom(0.0);
    syntax::Point p1;
    p1.x = b.atom("mid");
    p1.y = b.atom(1.0);
    body.points = {p0, p1};
    t.body = body;
    t.span = t.name.span;
    auto doc = b.document({b.inputs({"x", "mid"}), b.outputs({"y"}), b.fuzzify("x", {t}),
                           b.defuzzify("y", {b.range(0, 1), b.shape("t", "TRIAN", {0, 0.5, 1}), b.setting("METHOD", "COG")}),
                           b.block("b", {b.rule("1", b.when("x", "low"), {b.then("y", "t")})})});
    const auto r = run(doc, model::Dialect::jfuzzylogic);
    ASSERT_TRUE(r.library) << r.dump();
    const auto& term = r.engine().variables[0].terms[0];
    ASSERT_EQ(term.bindings.size(), 1u);
    EXPECT_EQ(term.bindings[0].slot, 2u);
    EXPECT_EQ(term.bindings[0].variable, model::VariableId{1});
    EXPECT_EQ(r.count(DiagId::unused_variable), 0u) << r.dump();
}

TEST(Check, ExpressionTermsBecomeLinearOrFunction) {
    Builder b;
    using K = syntax::Expr::Kind;
    auto linear = b.ebinary(K::add, b.ebinary(K::multiply, b.enumber(2), b.ename("x")), b.enumber(1));
    auto nonlinear = b.ecall("sin", {b.ename("x")});
    auto bad = b.ecall("sine", {b.ename("x")});
    auto doc = b.document({b.inputs({"x"}), b.outputs({"y"}), b.fuzzify("x", {b.shape("a", "TRIAN", {0, 1, 2})}),
                           b.defuzzify("y", {b.range(0, 1), b.expression("keep", linear), b.expression("wave", nonlinear),
                                             b.setting("METHOD", "COGS")}),
                           b.block("b", {b.rule("1", b.when("x", "a"), {b.then("y", "keep"), b.then("y", "wave")})})});
    const auto r = run(doc);
    ASSERT_TRUE(r.library) << r.dump();
    const auto& y = r.engine().variables[1];
    const auto& lin = std::get<model::Linear>(y.terms[0].shape);
    EXPECT_THAT(lin.coefficients, ::testing::ElementsAre(2));
    EXPECT_EQ(lin.constant, 1);
    const auto& fn = std::get<model::Function>(y.terms[1].shape);
    ASSERT_EQ(fn.expr.tape.size(), 2u);
    EXPECT_EQ(fn.expr.tape[0].op, model::Expression::Op::variable);
    EXPECT_EQ(fn.expr.tape[1].op, model::Expression::Op::sin);
    EXPECT_EQ(fn.expr.text, "sin(x)");

    auto doc2 = b.document({b.inputs({"x"}), b.outputs({"y"}), b.fuzzify("x", {b.shape("a", "TRIAN", {0, 1, 2})}),
                            b.defuzzify("y", {b.range(0, 1), b.expression("bad", bad), b.setting("METHOD", "COGS")})});
    const auto r2 = run(doc2);
    EXPECT_FALSE(r2.library);
    ASSERT_NE(r2.first(DiagId::unknown_function), nullptr);
    EXPECT_EQ(r2.first(DiagId::unknown_function)->fix->replacement, "sin");
}

TEST(Check, SingletonsWithCogUseWeightedAverage) {
    Builder b;
    auto doc = b.document({b.inputs({"x"}), b.outputs({"y"}), b.fuzzify("x", {b.shape("a", "TRIAN", {0, 1, 2})}),
                           b.defuzzify("y", {b.singleton("lo", 0), b.singleton("hi", 10), b.setting("METHOD", "COG")}),
                           b.block("b", {b.rule("1", b.when("x", "a"), {b.then("y", "lo"), b.then("y", "hi")})})});
    const auto r = run(doc);
    ASSERT_TRUE(r.library) << r.dump();
    EXPECT_EQ(r.count(DiagId::singleton_with_cog), 1u);
    const auto& y = r.engine().variables[1];
    EXPECT_EQ(y.defuzzifier, model::Defuzzifier::weighted_average);
    EXPECT_TRUE(std::holds_alternative<model::Singleton>(y.terms[0].shape));
    EXPECT_EQ(y.range_low, 0);
    EXPECT_EQ(y.range_high, 10);
}

TEST(Check, OutputKindsMustMatchTheMethod) {
    Builder b;
    auto doc = b.document({b.inputs({"x"}), b.outputs({"y", "z", "w"}),
                           b.fuzzify("x", {b.shape("a", "TRIAN", {0, 1, 2})}),
                           b.defuzzify("y", {b.range(0, 1), b.shape("c", "Constant", {1}), b.setting("METHOD", "COG")}),
                           b.defuzzify("z", {b.range(0, 1), b.shape("t", "TRIAN", {0, 0.5, 1}), b.setting("METHOD", "COGS")}),
                           b.defuzzify("w", {b.range(0, 1), b.shape("r", "Ramp", {0, 1}), b.setting("METHOD", "COGS")})});
    const auto r = run(doc, model::Dialect::fuzzylite, false);
    EXPECT_FALSE(r.library);
    EXPECT_EQ(r.count(DiagId::method_needs_terms), 1u) << r.dump();
    EXPECT_EQ(r.count(DiagId::mixed_output_kinds), 1u) << r.dump(); // Ramp with COGS is Tsukamoto
}

TEST(Check, UniverseEstimatedWithoutRange) {
    Builder b;
    auto doc = b.document({b.inputs({"x"}), b.outputs({"y"}), b.fuzzify("x", {b.shape("a", "TRIAN", {0, 1, 2})}),
                           b.defuzzify("y", {b.shape("g", "GAUSS", {5, 1}), b.shape("t", "TRIAN", {-2, 0, 1}),
                                             b.setting("METHOD", "COG")}),
                           b.block("b", {b.rule("1", b.when("x", "a"), {b.then("y", "g"), b.then("y", "t")})})});
    auto iec = run(doc);
    ASSERT_TRUE(iec.library) << iec.dump();
    const auto& y = iec.engine().variables[1];
    EXPECT_FALSE(y.range_given);
    EXPECT_EQ(y.range_low, -2);
    EXPECT_EQ(y.range_high, 9);
    EXPECT_EQ(iec.count(DiagId::missing_range), 1u);
    auto jfl = run(doc, model::Dialect::jfuzzylogic);
    ASSERT_TRUE(jfl.library);
    EXPECT_EQ(jfl.count(DiagId::missing_range), 0u);
}

TEST(Check, DefaultsAndLocks) {
    Builder b;
    auto lock = b.setting("LOCK", "PREVIOUS");
    lock.values.push_back(b.id("RANGE"));
    auto method = b.setting("METHOD", "COG");
    method.number = b.num(200);
    auto doc = b.document({b.inputs({"x"}), b.outputs({"y"}), b.fuzzify("x", {b.shape("a", "TRIAN", {0, 1, 2})}),
                           b.defuzzify("y", {b.range(0, 1), b.shape("t", "TRIAN", {0, 0.5, 1}), method,
                                             b.default_value(std::nullopt, true), lock}),
                           b.block("b", {b.rule("1", b.when("x", "a"), {b.then("y", "t")})})});
    auto iec = run(doc);
    ASSERT_TRUE(iec.library) << iec.dump();
    const auto& y = iec.engine().variables[1];
    EXPECT_TRUE(y.no_change);
    EXPECT_TRUE(y.lock_range);
    EXPECT_TRUE(std::isnan(y.default_value));
    EXPECT_EQ(y.resolution, 200u);

    DiagnosticBag bag;
    semantic::CheckOptions options;
    options.resolution = 1000;
    auto lib = semantic::check(doc, bag, options);
    ASSERT_TRUE(lib);
    EXPECT_EQ(lib->engines[0].variables[1].resolution, 1000u);
}

TEST(Check, JflNoChangeIsNan) {
    Builder b;
    auto doc = b.document({b.inputs({"x"}), b.outputs({"y"}), b.fuzzify("x", {b.shape("a", "TRIAN", {0, 1, 2})}),
                           b.defuzzify("y", {b.range(0, 1), b.shape("t", "TRIAN", {0, 0.5, 1}),
                                             b.setting("METHOD", "COG"), b.default_value(std::nullopt, true)}),
                           b.block("b", {b.rule("1", b.when("x", "a"), {b.then("y", "t")})})});
    auto r = run(doc, model::Dialect::jfuzzylogic);
    ASSERT_TRUE(r.library);
    EXPECT_FALSE(r.engine().variables[1].no_change);
}

TEST(Check, RuleTableExpandsToOneRulePerCell) {
    Builder b;
    syntax::RuleTable table;
    table.label = b.id("T");
    table.row_variable = b.id("q");
    table.column_variable = b.id("e");
    table.output = b.id("d");
    table.column_terms = {b.id("N"), b.id("P")};
    syntax::RuleTable::Row row1;
    row1.term = b.id("N");
    row1.cells = {b.id("L"), std::nullopt};
    row1.cell_spans = {row1.cells[0]->span, b.span()};
    row1.span = row1.term.span;
    syntax::RuleTable::Row row2;
    row2.term = b.id("P");
    row2.cells = {b.id("L"), b.id("H")};
    row2.cell_spans = {row2.cells[0]->span, row2.cells[1]->span};
    row2.span = row2.term.span;
    table.rows = {row1, row2};
    table.span = table.row_variable.span.merge(b.span());
    auto doc = b.document({b.inputs({"q", "e"}), b.outputs({"d"}),
                           b.fuzzify("q", {b.shape("N", "TRIAN", {-1, -1, 1}), b.shape("P", "TRIAN", {-1, 1, 1})}),
                           b.fuzzify("e", {b.shape("N", "TRIAN", {-1, -1, 1}), b.shape("P", "TRIAN", {-1, 1, 1})}),
                           b.defuzzify("d", {b.range(0, 1), b.shape("L", "TRIAN", {0, 0, 1}),
                                             b.shape("H", "TRIAN", {0, 1, 1}), b.setting("METHOD", "COG")}),
                           b.block("b", {table})});
    auto r = run(doc);
    ASSERT_TRUE(r.library) << r.dump();
    const auto& rules = r.engine().blocks[0].rules;
    ASSERT_EQ(rules.size(), 3u);
    EXPECT_EQ(rules[0].span, row1.cell_spans[0]);
    EXPECT_EQ(rules[2].span, row2.cell_spans[1]);
    ASSERT_TRUE(rules[2].table_span);
    EXPECT_EQ(*rules[2].table_span, table.span);
    EXPECT_EQ(rules[2].nodes.size(), 3u);
    EXPECT_EQ(rules[2].nodes[2].kind, Kind::conjunction);
    EXPECT_EQ(rules[2].consequents[0].term, model::TermId{1});
    EXPECT_EQ(r.count(DiagId::incomplete_table), 1u);
    EXPECT_EQ(r.first(DiagId::incomplete_table)->span, row1.cell_spans[1]);

    // A misspelt cell is located on the cell.
    table.rows[1].cells[1] = b.id("HH");
    table.rows[1].cell_spans[1] = table.rows[1].cells[1]->span;
    auto doc2 = doc;
    std::get<syntax::RuleBlock>(doc2.function_blocks[0].items.back()).items = {table};
    auto r2 = run(doc2);
    EXPECT_FALSE(r2.library);
    ASSERT_NE(r2.first(DiagId::unknown_term), nullptr);
    EXPECT_EQ(r2.first(DiagId::unknown_term)->span, table.rows[1].cells[1]->span);
}

TEST(Check, ChainedBlocksAreOrderedAndCyclesRejected) {
    Builder b;
    auto base = [&](std::vector<syntax::BlockItem> blocks) {
        std::vector<syntax::BlockItem> items{
            b.inputs({"x"}), b.outputs({"p", "q"}), b.fuzzify("x", {b.range(0, 1), b.shape("a", "TRIAN", {0, 0.5, 1})}),
            b.defuzzify("p", {b.range(0, 1), b.shape("t", "TRIAN", {0, 0.5, 1}), b.setting("METHOD", "COG")}),
            b.defuzzify("q", {b.range(0, 1), b.shape("t", "TRIAN", {0, 0.5, 1}), b.setting("METHOD", "COG")})};
        for (auto& x : blocks) items.push_back(std::move(x));
        return b.document(std::move(items));
    };
    // second reads p, which first... is written by the later block "first"
    auto uses_p = b.block("second", {b.rule("1", b.when("p", "t"), {b.then("q", "t")})});
    auto writes_p = b.block("first", {b.rule("1", b.when("x", "a"), {b.then("p", "t")})});
    auto r = run(base({uses_p, writes_p}));
    ASSERT_TRUE(r.library) << r.dump();
    ASSERT_EQ(r.engine().blocks.size(), 2u);
    EXPECT_EQ(r.engine().blocks[0].name, "first");
    EXPECT_EQ(r.engine().blocks[1].name, "second");

    auto back = b.block("back", {b.rule("1", b.when("q", "t"), {b.then("p", "t")})});
    auto r2 = run(base({uses_p, back}));
    EXPECT_FALSE(r2.library);
    EXPECT_EQ(r2.count(DiagId::cyclic_dependency), 1u) << r2.dump();
}

TEST(Check, WeightsAndVariableWeights) {
    Tipper t;
    syntax::Weight w;
    w.variable = t.b.id("food");
    w.span = w.variable->span;
    auto rule = t.b.rule("1", t.b.when("service", "poor"), {t.b.then("tip", "cheap", 0.5)});
    rule.weight = w;
    auto rules = t.all_rules();
    rules.push_back(rule);
    auto r = run(t.doc(rules));
    ASSERT_TRUE(r.library) << r.dump();
    const auto& last = r.engine().blocks[0].rules.back();
    EXPECT_EQ(last.consequents[0].weight, 0.5);
    EXPECT_EQ(last.weight_variable, model::VariableId{1});
}

TEST(Check, LimitsAreErrors) {
    Builder b;
    std::vector<syntax::FuzzifyItem> terms;
    for (int i = 0; i < 4; ++i) {
        std::string name = "t";
        name += std::to_string(i);
        terms.push_back(b.shape(name, "TRIAN", {0, 1, 2}));
    }
    auto doc = b.document({b.inputs({"x", "z"}), b.outputs({"y"}), b.fuzzify("x", terms),
                           b.fuzzify("z", {b.points("p", {{0, 0}, {0.5, 1}, {1, 0}})}),
                           b.defuzzify("y", {b.range(0, 1), b.shape("p", "TRIAN", {0, 0.5, 1}),
                                             b.setting("METHOD", "COG")}),
                           b.block("b", {b.rule("1", b.when("x", "t0"), {b.then("y", "p")}),
                                         b.rule("2", b.when("x", "t1"), {b.then("y", "p")}),
                                         b.rule("3", b.when("x", "t2"), {b.then("y", "p")})})});
    DiagnosticBag bag;
    semantic::CheckOptions options;
    options.max_terms_per_variable = 3;
    options.max_points_per_term = 2;
    options.max_rules = 2;
    EXPECT_FALSE(semantic::check(doc, bag, options));
    const auto n = std::count_if(bag.diagnostics().begin(), bag.diagnostics().end(),
                                 [](const Diagnostic& d) { return d.id == DiagId::too_many_items; });
    EXPECT_EQ(n, 3) << [&] {
        std::string out;
        for (const auto& d : bag.diagnostics()) out += d.message + "\n";
        return out;
    }();
}

TEST(Check, LinearNeedsOneCoefficientPerInput) {
    Builder b;
    auto doc = b.document({b.inputs({"x", "z"}), b.outputs({"y"}), b.fuzzify("x", {b.shape("a", "TRIAN", {0, 1, 2})}),
                           b.defuzzify("y", {b.shape("l", "Linear", {1, 2, 3, 4}), b.setting("METHOD", "COGS")})});
    auto r = run(doc, model::Dialect::fuzzylite);
    EXPECT_FALSE(r.library);
    ASSERT_NE(r.first(DiagId::wrong_parameter_count), nullptr);
    EXPECT_EQ(r.first(DiagId::wrong_parameter_count)->message,
              "'Linear' takes one coefficient per input variable (2) and an optional constant, got 4");
}

TEST(Check, NegatedBindingAndBadSettings) {
    Builder b;
    std::vector<syntax::Atom> params{b.atom(0.0), b.atom("w"), b.atom(2.0)};
    params[1].negated = true;
    auto method = b.setting("METHOD", "COG");
    method.number = b.num(2.5);
    auto doc = b.document({b.inputs({"x", "w"}), b.outputs({"y"}),
                           b.fuzzify("x", {b.shape_atoms("a", "TRIAN", params), b.setting("LOCK", "PREVIOUS")}),
                           b.defuzzify("y", {b.range(0, 1), b.shape("t", "TRIAN", {0, 0.5, 1}), method}),
                           b.block("b", {b.rule("1", b.when("x", "a"), {b.then("y", "t")})})});
    auto r = run(doc);
    EXPECT_FALSE(r.library);
    EXPECT_EQ(r.count(DiagId::invalid_parameter), 2u) << r.dump(); // LOCK : PREVIOUS on an input, resolution 2.5

    auto ok = b.document({b.inputs({"x", "w"}), b.outputs({"y"}), b.fuzzify("x", {b.shape_atoms("a", "TRIAN", params)}),
                          b.defuzzify("y", {b.range(0, 1), b.shape("t", "TRIAN", {0, 0.5, 1}), b.setting("METHOD", "COG")}),
                          b.block("b", {b.rule("1", b.when("x", "a"), {b.then("y", "t")})})});
    auto r2 = run(ok);
    ASSERT_TRUE(r2.library) << r2.dump();
    const auto& term = r2.engine().variables[0].terms[0];
    ASSERT_EQ(term.bindings.size(), 1u);
    EXPECT_EQ(term.bindings[0].slot, 1u);
    EXPECT_TRUE(term.bindings[0].negated);
}

TEST(Check, LocalVariablesAreInputsAndOtherTypesWarn) {
    Builder b;
    auto locals = b.vars(syntax::VarSection::local, {"k"});
    locals.declarations[0].type = b.id("INT");
    auto doc = b.document({b.inputs({"x"}), locals, b.outputs({"y"}),
                           b.fuzzify("x", {b.shape("a", "TRIAN", {0, 1, 2})}),
                           b.fuzzify("k", {b.shape("on", "TRIAN", {0, 1, 2})}),
                           b.defuzzify("y", {b.range(0, 1), b.shape("t", "TRIAN", {0, 0.5, 1}), b.setting("METHOD", "COG")}),
                           b.block("b", {b.rule("1", b.chain({b.operand(b.prop("x", "a")), b.operand(b.prop("k", "on"))}, {AND}),
                                                {b.then("y", "t")})})});
    auto r = run(doc);
    ASSERT_TRUE(r.library) << r.dump();
    EXPECT_EQ(r.engine().inputs.size(), 2u);
    EXPECT_EQ(r.count(DiagId::unsupported_type), 1u);
}

} // namespace
} // namespace fuzzy
