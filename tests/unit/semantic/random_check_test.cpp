// SPDX-License-Identifier: MIT
// Random syntax trees (odd names, NaN and infinite parameters, deep conditions, rule tables with
// missing cells) go through check() without crashing, and a model comes back exactly when no
// error was reported.

#include "builders.hpp"

#include <fuzzy/semantic/check.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

namespace fuzzy {
namespace {

using test::Builder;

class RandomDocument {
public:
    /// `clean` documents make only valid choices, so that the model side is exercised too.
    RandomDocument(std::uint32_t seed, bool clean) : rng_(seed), clean_(clean) {}

    syntax::Document make() {
        std::vector<syntax::BlockItem> items;
        items.push_back(b_.inputs({"a", "b", clean_ ? "c" : pick({"c", "A", "a"})}));
        items.push_back(b_.outputs({"y", clean_ ? "z" : pick({"z", "y", "b"})}));
        for (const char* v : {"a", "b", "c", "q"}) {
            if (clean_ && v[0] == 'q') continue;
            if (clean_ || chance(0.85)) items.push_back(b_.fuzzify(v, fuzzify_items()));
        }
        for (const char* v : {"y", "z"}) {
            if (clean_ || chance(0.85)) items.push_back(b_.defuzzify(v, defuzzify_items()));
        }
        const int blocks = clean_ ? 1 : 1 + static_cast<int>(uniform(0, 2));
        for (int i = 0; i < blocks; ++i) items.push_back(rule_block(i));
        return b_.document(std::move(items));
    }

private:
    std::mt19937 rng_;
    bool clean_;
    Builder b_;

    /// A valid term named `name`: a sorted triangle or ascending points with degrees in [0, 1].
    syntax::TermDecl clean_term(const std::string& name) {
        std::vector<double> v{std::round(uniform(0, 10) * 4) / 4, std::round(uniform(0, 10) * 4) / 4,
                              std::round(uniform(0, 10) * 4) / 4};
        std::sort(v.begin(), v.end());
        if (chance(0.5)) return b_.shape(name, "TRIAN", v);
        return b_.points(name, {{v[0], 0.0}, {v[1], 1.0}, {v[2], chance(0.5) ? 0.0 : 0.5}});
    }

    double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng_); }
    bool chance(double p) { return uniform(0, 1) < p; }
    std::string pick(std::initializer_list<const char*> options) {
        auto it = options.begin();
        std::advance(it, static_cast<long>(uniform(0, static_cast<double>(options.size()) - 1e-9)));
        return *it;
    }
    double value() {
        if (chance(0.03)) return std::numeric_limits<double>::quiet_NaN();
        if (chance(0.03)) return chance(0.5) ? std::numeric_limits<double>::infinity() : -std::numeric_limits<double>::infinity();
        return std::round(uniform(-2, 12) * 4) / 4;
    }
    std::vector<double> values(std::size_t n) {
        std::vector<double> v;
        for (std::size_t i = 0; i < n; ++i) v.push_back(value());
        if (chance(0.7)) std::sort(v.begin(), v.end());
        return v;
    }
    std::string term_name() {
        return clean_ ? pick({"low", "mid", "high"}) : pick({"low", "mid", "high", "Low", "x", "any"});
    }

    syntax::TermDecl term() {
        const double r = uniform(0, 1);
        if (r < 0.25) {
            std::vector<std::pair<double, double>> pts;
            const auto xs = values(1 + static_cast<std::size_t>(uniform(0, 4)));
            for (double x : xs) pts.push_back({x, chance(0.9) ? std::round(uniform(0, 1) * 2) / 2 : 1.5});
            return b_.points(term_name(), pts);
        }
        if (r < 0.35) return b_.singleton(term_name(), value());
        if (r < 0.45) return b_.singletons(term_name(), {{value(), 1.0}, {value(), 0.5}});
        const std::string kind = pick({"TRIAN", "TRAPE", "GAUSS", "GBELL", "SIGM", "DSIGM", "COSINE", "Triangle",
                                       "Ramp", "Bell", "Linear", "Constant", "Discrete", "gaussmf", "Concave",
                                       "Spike", "PiShape", "Binary", "TRAINGLE"});
        return b_.shape(term_name(), kind, values(static_cast<std::size_t>(uniform(0, 6))));
    }

    std::vector<syntax::FuzzifyItem> fuzzify_items() {
        std::vector<syntax::FuzzifyItem> items;
        if (clean_) {
            if (chance(0.7)) items.push_back(b_.range(0, 10));
            for (const char* t : {"low", "mid", "high"}) items.push_back(clean_term(t));
            return items;
        }
        if (chance(0.7)) items.push_back(b_.range(value(), value()));
        const int n = static_cast<int>(uniform(0, 4));
        for (int i = 0; i < n; ++i) items.push_back(term());
        return items;
    }

    std::vector<syntax::DefuzzifyItem> defuzzify_items() {
        std::vector<syntax::DefuzzifyItem> items;
        if (clean_) {
            if (chance(0.5)) items.push_back(b_.range(0, 10));
            for (const char* t : {"low", "mid", "high"}) items.push_back(clean_term(t));
            items.push_back(b_.setting("METHOD", pick({"COG", "COA", "MM", "LM", "RM"})));
            return items;
        }
        if (chance(0.5)) items.push_back(b_.range(value(), value()));
        const int n = static_cast<int>(uniform(0, 4));
        for (int i = 0; i < n; ++i) items.push_back(term());
        if (chance(0.8)) items.push_back(b_.setting("METHOD", pick({"COG", "COGS", "COA", "MM", "COGSS", "CGO"})));
        if (chance(0.3)) items.push_back(b_.setting("ACCU", pick({"MAX", "BSUM", "NSUM", "MIN"})));
        if (chance(0.5)) items.push_back(b_.default_value(value(), chance(0.2)));
        return items;
    }

    syntax::Condition condition(int depth) {
        std::vector<syntax::Operand> ops;
        std::vector<syntax::Connective> cs;
        const int n = 1 + static_cast<int>(uniform(0, 3));
        for (int i = 0; i < n; ++i) {
            if (depth < 4 && chance(0.2)) {
                ops.push_back(b_.group(condition(depth + 1)));
            } else {
                std::vector<std::string> hedges;
                if (chance(0.2)) hedges.push_back(clean_ ? pick({"very", "somewhat", "any"}) : pick({"very", "vry"}));
                const std::string var = clean_ ? pick({"a", "b", "c"}) : pick({"a", "b", "c", "y", "q"});
                ops.push_back(b_.operand(b_.prop(var, term_name(), chance(0.1), hedges),
                                         chance(0.15) ? 1u : 0u));
            }
            if (i + 1 < n) cs.push_back(chance(0.5) ? test::AND : test::OR);
        }
        return b_.chain(std::move(ops), std::move(cs));
    }

    syntax::RuleBlock rule_block(int index) {
        std::vector<syntax::RuleBlockItem> items;
        if (chance(0.5))
            items.push_back(b_.setting("AND", clean_ ? pick({"MIN", "PROD", "HAMACHER"}) : pick({"MIN", "MAX"})));
        if (chance(0.5))
            items.push_back(b_.setting("OR", clean_ ? pick({"MAX", "ASUM", "EINSTEIN"}) : pick({"ASUM", "PROD"})));
        const int n = static_cast<int>(uniform(0, 6));
        for (int i = 0; i < n; ++i) {
            std::optional<double> w;
            if (chance(0.2)) w = clean_ ? uniform(0, 1) : uniform(-0.5, 1.5);
            items.push_back(b_.rule(std::to_string(i), condition(0),
                                    {b_.then(clean_ ? pick({"y", "z"}) : pick({"y", "z", "a"}), term_name(), w)}));
        }
        if (chance(0.3)) {
            syntax::RuleTable t;
            t.row_variable = b_.id("a");
            t.column_variable = b_.id(clean_ ? "b" : pick({"b", "y"}));
            t.output = b_.id(pick({"y", "z"}));
            t.column_terms = {b_.id(term_name()), b_.id(term_name())};
            for (int r = 0; r < 2; ++r) {
                syntax::RuleTable::Row row;
                row.term = b_.id(term_name());
                const int cells = clean_ || chance(0.9) ? 2 : 3;
                for (int c = 0; c < cells; ++c) {
                    if (chance(0.2)) row.cells.push_back(std::nullopt);
                    else row.cells.push_back(b_.id(term_name()));
                    row.cell_spans.push_back(b_.span());
                }
                row.span = row.term.span;
                t.rows.push_back(std::move(row));
            }
            t.span = t.row_variable.span;
            items.push_back(std::move(t));
        }
        return b_.block("block" + std::to_string(index), std::move(items));
    }
};

TEST(RandomCheck, NeverCrashesAndResultMatchesErrors) {
    std::size_t with_model = 0;
    for (std::uint32_t seed = 1; seed <= 1500; ++seed) {
        const syntax::Document doc = RandomDocument(seed, seed % 2 == 0).make();
        for (model::Dialect dialect : {model::Dialect::iec, model::Dialect::jfuzzylogic, model::Dialect::fuzzylite}) {
            DiagnosticBag bag;
            semantic::CheckOptions options;
            options.dialect = dialect;
            const auto library = semantic::check(doc, bag, options);
            ASSERT_EQ(library.has_value(), !bag.has_errors()) << "seed " << seed;
            if (!library) continue;
            ++with_model;
            for (const auto& engine : library->engines) {
                for (const auto& v : engine.variables) {
                    if (v.kind == model::VariableKind::output) {
                        EXPECT_TRUE(std::isfinite(v.range_low) && std::isfinite(v.range_high)) << "seed " << seed;
                    }
                }
                for (const auto& block : engine.blocks) {
                    for (const auto& rule : block.rules) {
                        ASSERT_FALSE(rule.nodes.empty());
                        for (std::size_t i = 0; i < rule.nodes.size(); ++i) {
                            const auto& n = rule.nodes[i];
                            if (n.kind == model::ConditionNode::Kind::conjunction ||
                                n.kind == model::ConditionNode::Kind::disjunction) {
                                EXPECT_LT(n.a, i);
                                EXPECT_LT(n.b, i);
                            }
                            if (n.kind == model::ConditionNode::Kind::proposition) {
                                ASSERT_NE(n.variable, model::VariableId::none);
                                ASSERT_LT(model::index(n.term), engine.variable(n.variable).terms.size());
                            }
                        }
                        for (const auto& c : rule.consequents) {
                            ASSERT_EQ(engine.variable(c.variable).kind, model::VariableKind::output);
                            ASSERT_LT(model::index(c.term), engine.variable(c.variable).terms.size());
                        }
                    }
                }
            }
        }
    }
    EXPECT_GT(with_model, 1000u); // the clean half (750 seeds × 3 dialects) mostly checks
}

} // namespace
} // namespace fuzzy
