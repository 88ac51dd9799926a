// SPDX-License-Identifier: MIT
#include "builders.hpp"
#include "checked.hpp"

#include <fuzzy/semantic/check.hpp>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>

namespace fuzzy {
namespace {

using test::AND;
using test::Builder;
using test::OR;

using Lints = test::Checked;

Lints lint(const syntax::Document& doc, model::Dialect dialect = model::Dialect::iec) {
    Lints l;
    test::check_into(l, doc, dialect);
    return l;
}

/// service (0..10) with a hole between good and excellent; food; tip.
struct Fixture {
    Builder b;
    std::vector<syntax::BlockItem> items;
    Fixture() {
        items.push_back(b.inputs({"service", "food", "spare"}));
        items.push_back(b.outputs({"tip", "unused_out"}));
        items.push_back(b.fuzzify("service", {b.range(0, 10), b.shape("poor", "TRIAN", {0, 0, 4}),
                                              b.shape("good", "TRIAN", {2, 4, 6.2}),
                                              b.shape("excellent", "TRAPE", {7.5, 9, 10, 10}),
                                              b.shape("Poor", "TRIAN", {0, 0, 1}),
                                              b.shape("nowhere", "TRIAN", {20, 30, 40})}));
        items.push_back(b.fuzzify("food", {b.range(0, 10), b.shape("rancid", "TRAPE", {0, 0, 4, 6}),
                                           b.shape("delicious", "TRAPE", {4, 6, 10, 10})}));
        items.push_back(b.fuzzify("spare", {b.range(0, 1), b.shape("x", "TRIAN", {0, 0.5, 1})}));
        items.push_back(b.defuzzify("tip", {b.range(0, 30), b.shape("cheap", "TRIAN", {0, 5, 10}),
                                            b.shape("average", "TRIAN", {10, 15, 20}),
                                            b.shape("generous", "TRIAN", {20, 25, 30}), b.setting("METHOD", "COG")}));
        items.push_back(b.defuzzify("unused_out", {b.range(0, 1), b.shape("z", "TRIAN", {0, 0.5, 1}),
                                                   b.setting("METHOD", "COG")}));
    }
    syntax::Document doc(std::vector<syntax::RuleBlockItem> rules) {
        auto all = items;
        all.push_back(b.block("No1", std::move(rules)));
        return b.document(std::move(all));
    }
};

TEST(Lint, UsageAndNames) {
    Fixture f;
    auto l = lint(f.doc({f.b.rule("1", f.b.when("service", "poor"), {f.b.then("tip", "cheap")}),
                         f.b.rule("2", f.b.when("food", "rancid"), {f.b.then("tip", "average")})}));
    ASSERT_TRUE(l.library) << l.dump();
    auto unused_var = l.all(DiagId::unused_variable);
    ASSERT_EQ(unused_var.size(), 1u) << l.dump();
    EXPECT_EQ(unused_var[0]->message, "input 'spare' is not used by any rule");
    auto unassigned = l.all(DiagId::unassigned_output);
    ASSERT_EQ(unassigned.size(), 1u);
    EXPECT_EQ(unassigned[0]->message, "no rule assigns output 'unused_out'");
    std::vector<std::string> unused_terms;
    for (const auto* d : l.all(DiagId::unused_term)) unused_terms.push_back(d->message);
    EXPECT_THAT(unused_terms, ::testing::Contains("term 'good' of 'service' is not used by any rule"));
    EXPECT_THAT(unused_terms, ::testing::Contains("term 'generous' of 'tip' is not used by any rule"));
    EXPECT_THAT(unused_terms, ::testing::Not(::testing::Contains("term 'x' of 'spare' is not used by any rule")));
    auto case_only = l.all(DiagId::case_only_difference);
    ASSERT_EQ(case_only.size(), 1u);
    EXPECT_EQ(case_only[0]->message, "terms 'Poor' and 'poor' of 'service' differ only in case");
    auto outside = l.all(DiagId::term_outside_range);
    ASSERT_EQ(outside.size(), 1u);
    EXPECT_EQ(outside[0]->message, "term 'nowhere' lies outside the range [0, 10] of 'service'");
}

TEST(Lint, CoverageGapIsNamed) {
    Fixture f;
    auto l = lint(f.doc({f.b.rule("1", f.b.when("service", "poor"), {f.b.then("tip", "cheap")})}));
    auto gaps = l.all(DiagId::coverage_gap);
    ASSERT_EQ(gaps.size(), 1u) << l.dump();
    EXPECT_EQ(gaps[0]->message, "'service' in [6.2, 7.5] has membership 0 in every term");
}

TEST(Lint, NoRuleFiresFindsABox) {
    Fixture f;
    // Only "service is poor AND food is rancid" and "service is excellent": for service in (4, 6.2)
    // (good is not used) nothing fires.
    auto l = lint(f.doc({f.b.rule("1", f.b.chain({f.b.operand(f.b.prop("service", "poor")),
                                                  f.b.operand(f.b.prop("food", "rancid"))},
                                                 {AND}),
                                  {f.b.then("tip", "cheap")}),
                         f.b.rule("2", f.b.when("service", "excellent"), {f.b.then("tip", "generous")})}));
    auto none = l.all(DiagId::no_rule_fires);
    ASSERT_EQ(none.size(), 1u) << l.dump();
    EXPECT_THAT(none[0]->message, ::testing::StartsWith("no rule of rule block 'No1' fires when "));
    EXPECT_EQ(none[0]->message,
              "no rule of rule block 'No1' fires when service in [0, 4] and food in [6, 10], and elsewhere too");
}

TEST(Lint, DeadRuleByItsSupport) {
    Fixture f;
    auto l = lint(f.doc({f.b.rule("1",
                                  f.b.chain({f.b.operand(f.b.prop("service", "poor")),
                                             f.b.operand(f.b.prop("service", "excellent"))},
                                            {AND}),
                                  {f.b.then("tip", "cheap")}),
                         f.b.rule("2", f.b.when("service", "nowhere"), {f.b.then("tip", "cheap")}),
                         f.b.rule("3", f.b.when("service", "good"), {f.b.then("tip", "cheap")})}));
    auto dead = l.all(DiagId::dead_rule);
    ASSERT_EQ(dead.size(), 2u) << l.dump();
    EXPECT_EQ(dead[0]->message, "rule '1' never fires: its condition is 0 everywhere in the ranges of its variables");
}

TEST(Lint, DuplicateAndConflictingRules) {
    Fixture f;
    auto l = lint(f.doc({f.b.rule("1", f.b.when("service", "poor"), {f.b.then("tip", "cheap")}),
                         f.b.rule("2", f.b.when("service", "poor"), {f.b.then("tip", "cheap")}),
                         f.b.rule("3", f.b.when("service", "poor"), {f.b.then("tip", "generous")})}));
    auto dup = l.all(DiagId::duplicate_rule);
    ASSERT_EQ(dup.size(), 1u) << l.dump();
    EXPECT_EQ(dup[0]->message, "rule '2' repeats rule '1'");
    auto conflict = l.all(DiagId::conflicting_rules);
    ASSERT_EQ(conflict.size(), 1u);
    EXPECT_EQ(conflict[0]->message,
              "rule '3' has the same condition as rule '1', but 'tip' is 'generous' here but 'cheap' there");
}

TEST(Lint, ConflictingAccumulation) {
    Builder b;
    auto doc = b.document({b.inputs({"x"}), b.outputs({"y"}), b.fuzzify("x", {b.range(0, 2), b.shape("a", "TRIAN", {0, 1, 2})}),
                           b.defuzzify("y", {b.range(0, 1), b.shape("t", "TRIAN", {0, 0.5, 1}), b.setting("METHOD", "COG"),
                                             b.setting("ACCU", "MAX")}),
                           b.block("b", {b.setting("ACCU", "BSUM"), b.rule("1", b.when("x", "a"), {b.then("y", "t")})})});
    auto l = lint(doc);
    ASSERT_TRUE(l.library);
    auto c = l.all(DiagId::conflicting_accumulation);
    ASSERT_EQ(c.size(), 1u) << l.dump();
    EXPECT_EQ(c[0]->message, "ACCU : MAX of 'y' overrides the rule block's ACCU : BSUM");
    EXPECT_EQ(*l.library->engines[0].variables[1].accumulation, model::SNorm::maximum);
}

TEST(Lint, OffMeansNoWarnings) {
    Fixture f;
    DiagnosticBag bag;
    semantic::CheckOptions options;
    options.lint = false;
    auto lib = semantic::check(f.doc({f.b.rule("1", f.b.when("service", "poor"), {f.b.then("tip", "cheap")})}), bag,
                               options);
    ASSERT_TRUE(lib);
    EXPECT_TRUE(bag.empty());
}

TEST(Lint, DeadRuleThroughNegatedGroups) {
    Builder b;
    // `all` is 1 on the whole range, so NOT (x IS all OR y IS all) and NOT (x IS all AND y IS all)
    // are 0 everywhere (jFuzzyLogic's testDeMorgan files); NOT (x IS all AND y IS half) is not.
    auto doc = b.document(
        {b.inputs({"x", "y"}), b.outputs({"z"}),
         b.fuzzify("x", {b.range(0, 10), b.points("all", {{0, 1}, {10, 1}})}),
         b.fuzzify("y", {b.range(0, 10), b.points("all", {{0, 1}, {10, 1}}), b.points("half", {{0, 1}, {5, 1}, {6, 0}})}),
         b.defuzzify("z", {b.range(0, 1), b.shape("t", "TRIAN", {0, 0.5, 1}), b.setting("METHOD", "COG")}),
         b.block("b", {b.setting("AND", "MIN"),
                       b.rule("1", b.chain({b.group(b.chain({b.operand(b.prop("x", "all")), b.operand(b.prop("y", "all"))}, {OR}))}),
                              {b.then("z", "t")}),
                       b.rule("2", b.chain({b.group(b.chain({b.operand(b.prop("x", "all")), b.operand(b.prop("y", "all"))}, {AND}))}),
                              {b.then("z", "t")}),
                       b.rule("3", b.chain({b.group(b.chain({b.operand(b.prop("x", "all")), b.operand(b.prop("y", "half"))}, {AND}))}),
                              {b.then("z", "t")}),
                       b.rule("4", b.when("x", "all"), {b.then("z", "t")})})});
    // the builder's group() holds the condition; negate the operand that wraps it
    auto& rules = std::get<syntax::RuleBlock>(doc.function_blocks[0].items.back()).items;
    for (std::size_t i = 1; i <= 3; ++i) std::get<syntax::Rule>(rules[i]).condition.operands[0].negations = 1;
    auto l = lint(doc);
    ASSERT_TRUE(l.library) << l.dump();
    std::vector<std::string> dead;
    for (const auto* d : l.all(DiagId::dead_rule)) dead.push_back(d->message.substr(0, 8));
    EXPECT_THAT(dead, ::testing::ElementsAre("rule '1'", "rule '2'")) << l.dump();
}

} // namespace
} // namespace fuzzy
