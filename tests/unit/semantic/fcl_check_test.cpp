// SPDX-License-Identifier: MIT
// check() on FCL text, through the parser.

#include "checked.hpp"

#include <fuzzy/semantic/check.hpp>
#include <fuzzy/syntax/parse.hpp>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>

namespace fuzzy {
namespace {

using Kind = model::ConditionNode::Kind;

struct Checked : test::Checked {
    SourceManager sources;
};

std::unique_ptr<Checked> check_text(const std::string& text, model::Dialect dialect = model::Dialect::iec) {
    auto c = std::make_unique<Checked>();
    const SourceFile& file = c->sources.add("test.fcl", text);
    auto doc = syntax::parse(file, c->bag);
    if (!doc) return c;
    test::check_into(*c, *doc, dialect);
    return c;
}

const char* const tipper = R"(
FUNCTION_BLOCK tipper
VAR_INPUT
    service : REAL;
    food : REAL;
END_VAR
VAR_OUTPUT
    tip : REAL;
END_VAR
FUZZIFY service
    TERM poor := (0, 1) (4, 0);
    TERM good := (1, 0) (4, 1) (6, 1) (9, 0);
    TERM excellent := (6, 0) (9, 1);
END_FUZZIFY
FUZZIFY food
    TERM rancid := (0, 1) (1, 1) (3, 0);
    TERM delicious := (7, 0) (9, 1);
END_FUZZIFY
DEFUZZIFY tip
    TERM cheap := (0, 0) (5, 1) (10, 0);
    TERM average := (10, 0) (15, 1) (20, 0);
    TERM generous := (20, 0) (25, 1) (30, 0);
    METHOD : COG;
    DEFAULT := 0;
END_DEFUZZIFY
RULEBLOCK No1
    OR : ASUM;
    RULE 1 : IF service IS poor OR food IS rancid AND service IS NOT good THEN tip IS cheap;
    RULE 2 : IF NOT (service IS good) THEN tip IS average WITH 0.5;
END_RULEBLOCK
END_FUNCTION_BLOCK
)";

TEST(FclCheck, IecReadsTheTipper) {
    auto c = check_text(tipper);
    ASSERT_TRUE(c->library) << c->dump();
    const auto& e = c->library->engines.at(0);
    EXPECT_EQ(e.name, "tipper");
    const auto& block = e.blocks.at(0);
    EXPECT_EQ(block.disjunction, model::SNorm::algebraic_sum);
    EXPECT_EQ(block.conjunction, model::TNorm::product); // the dual of ASUM
    EXPECT_EQ(block.accumulation, model::SNorm::maximum);
    const auto& r1 = block.rules.at(0).nodes;
    ASSERT_EQ(r1.size(), 5u);
    EXPECT_EQ(r1[4].kind, Kind::disjunction);
    EXPECT_EQ(r1[3].kind, Kind::conjunction);
    EXPECT_THAT(r1[2].hedges, ::testing::ElementsAre(model::Hedge::negation));
    const auto& r2 = block.rules.at(1);
    EXPECT_EQ(r2.nodes.back().kind, Kind::negation);
    EXPECT_EQ(r2.weight, 0.5);
    const auto& tip = e.variable(e.outputs.at(0));
    EXPECT_EQ(tip.range_low, 0);
    EXPECT_EQ(tip.range_high, 30);
    EXPECT_EQ(c->count(DiagId::ambiguous_precedence), 1u);
    EXPECT_EQ(c->count(DiagId::missing_range), 1u);
}

TEST(FclCheck, JFuzzyLogicDialectReadsItsOwnWay) {
    auto c = check_text(tipper, model::Dialect::jfuzzylogic);
    ASSERT_TRUE(c->library) << c->dump();
    const auto& e = c->library->engines.at(0);
    const auto& block = e.blocks.at(0);
    EXPECT_EQ(block.conjunction, model::TNorm::product);
    EXPECT_EQ(block.accumulation, model::SNorm::unbounded_sum);
    const auto& r1 = block.rules.at(0).nodes;
    EXPECT_EQ(r1.back().kind, Kind::conjunction); // (poor OR rancid) AND NOT good
    EXPECT_EQ(c->count(DiagId::missing_range), 0u);
}

TEST(FclCheck, FuzzyliteTermsAndHedges) {
    auto c = check_text(R"(
FUNCTION_BLOCK fl
VAR_INPUT
  Ambient: REAL;
END_VAR
VAR_OUTPUT
  Power: REAL;
END_VAR
FUZZIFY Ambient
  RANGE := (0.000 .. 1.000);
  TERM DARK := Triangle 0.000 0.250 0.500;
  TERM BRIGHT := Triangle 0.500 0.750 1.000 0.8;
END_FUZZIFY
DEFUZZIFY Power
  RANGE := (0.000 .. 2.000);
  TERM LOW := Gaussian 0.500 0.200;
  TERM HIGH := Gaussian 1.500 0.200;
  METHOD : COG;
  ACCU : MAX;
  DEFAULT := nan;
  LOCK : RANGE;
END_DEFUZZIFY
RULEBLOCK
  AND : MIN;
  ACT : MIN;
  RULE 1 : if Ambient is very DARK then Power is HIGH
  RULE 2 : if Ambient is not BRIGHT then Power is LOW with 0.5
END_RULEBLOCK
END_FUNCTION_BLOCK
)",
                        model::Dialect::fuzzylite);
    ASSERT_TRUE(c->library) << c->dump();
    const auto& e = c->library->engines.at(0);
    EXPECT_EQ(e.variables[0].terms[1].height, 0.8);
    EXPECT_TRUE(e.variables[1].lock_range);
    EXPECT_EQ(*e.variables[1].accumulation, model::SNorm::maximum);
    const auto& rules = e.blocks.at(0).rules;
    EXPECT_THAT(rules[0].nodes[0].hedges, ::testing::ElementsAre(model::Hedge::very));
    EXPECT_THAT(rules[1].nodes[0].hedges, ::testing::ElementsAre(model::Hedge::negation));
    EXPECT_EQ(rules[1].weight, 0.5);
    EXPECT_EQ(c->count(DiagId::dialect_extension), 0u);
}

TEST(FclCheck, CraneTypoIsLocatedWithAFix) {
    auto c = check_text(R"(
FUNCTION_BLOCK crane
VAR_INPUT
    angle : REAL;
END_VAR
VAR_OUTPUT
    power : REAL;
END_VAR
FUZZIFY angle
    TERM zero := (-5, 0) (0, 1) (5, 0);
END_FUZZIFY
DEFUZZIFY power
    TERM pos_high := 27;
    ACCU : MAX;
    METHOD : COGS;
    DEFAULT := 0;
END_DEFUZZIFY
RULEBLOCK No1
    AND : MIN;
    RULE 2 : IF angle IS zero THEN power IS pos_big;
END_RULEBLOCK
END_FUNCTION_BLOCK
)");
    EXPECT_FALSE(c->library);
    ASSERT_EQ(c->count(DiagId::unknown_term), 1u) << c->dump();
    const Diagnostic& d = c->bag.diagnostics().front();
    const SourceFile* file = c->sources.get(d.span.file);
    ASSERT_NE(file, nullptr);
    EXPECT_EQ(file->slice(d.span), "pos_big");
    ASSERT_TRUE(d.fix);
    EXPECT_EQ(d.fix->replacement, "pos_high");
    EXPECT_EQ(file->slice(d.notes.at(0).span), "pos_high");
}

TEST(FclCheck, RuleTableFromText) {
    auto c = check_text(R"(
FUNCTION_BLOCK pitch
VAR_INPUT
    q : REAL;
    e : REAL;
END_VAR
VAR_OUTPUT
    d : REAL;
END_VAR
FUZZIFY q
    RANGE := (-1 .. 1);
    TERM N := TRIAN -1 -1 1;
    TERM P := TRIAN -1 1 1;
END_FUZZIFY
FUZZIFY e
    RANGE := (-1 .. 1);
    TERM N := TRIAN -1 -1 1;
    TERM P := TRIAN -1 1 1;
END_FUZZIFY
DEFUZZIFY d
    RANGE := (-1 .. 1);
    TERM L := TRIAN -1 -1 1;
    TERM H := TRIAN -1 1 1;
    METHOD : COG;
END_DEFUZZIFY
RULEBLOCK r
    AND : MIN;
    RULETABLE IF q AND e THEN d
             N   P
        N :  L   L
        P :  L   H
    END_RULETABLE
END_RULEBLOCK
END_FUNCTION_BLOCK
)");
    ASSERT_TRUE(c->library) << c->dump();
    const auto& rules = c->library->engines.at(0).blocks.at(0).rules;
    ASSERT_EQ(rules.size(), 4u);
    const SourceFile* file = c->sources.get(rules[3].span.file);
    ASSERT_NE(file, nullptr);
    EXPECT_EQ(file->slice(rules[3].span), "H");
    EXPECT_TRUE(rules[3].table_span.has_value());
}

} // namespace
} // namespace fuzzy
