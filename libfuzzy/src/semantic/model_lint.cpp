// SPDX-License-Identifier: MIT
// The lint checks for a model that was read without a syntax tree (JSON, FLL, FIS): the usage
// facts the checker gathers from the AST are recomputed from the model, then the same analysis runs.

#include "semantic/lint.hpp"
#include "semantic/names.hpp"
#include "semantic/terms.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace fuzzy::semantic {
namespace {

using detail::EngineState;
using model::ConditionNode;

bool is_singleton(const model::Membership& m) {
    return std::holds_alternative<model::Singleton>(m) || std::holds_alternative<model::Singletons>(m);
}

/// The model's own account of which variables and terms the rules and terms use.
EngineState state_of(const model::Engine& engine) {
    EngineState st;
    st.engine = engine;
    st.from_model = true;
    const auto& e = st.engine;
    st.info.resize(e.variables.size());
    for (std::size_t i = 0; i < e.variables.size(); ++i) {
        const auto& v = e.variables[i];
        auto& info = st.info[i];
        info.term_used.assign(v.terms.size(), false);
        // Readers record the name's place (a line of the file); fall back on the declaration.
        info.header_span = v.name_span.is_valid() ? v.name_span : v.span;
        st.by_name.emplace(v.name, static_cast<std::uint32_t>(i));
    }
    auto read = [&](model::VariableId id) {
        if (id != model::VariableId::none && index(id) < st.info.size()) st.info[index(id)].used_in_rules = true;
    };
    auto mark = [&](model::VariableId id, model::TermId t) {
        if (id == model::VariableId::none || t == model::TermId::none || index(id) >= st.info.size()) return;
        auto& used = st.info[index(id)].term_used;
        if (index(t) < used.size()) used[index(t)] = true;
    };
    for (const auto& v : e.variables) {
        for (const auto& t : v.terms) {
            for (const auto& b : t.bindings) read(b.variable);
            if (const auto* lin = std::get_if<model::Linear>(&t.shape))
                for (const auto id : lin->inputs) read(id);
            if (const auto* f = std::get_if<model::Function>(&t.shape))
                for (const auto& n : f->expr.tape)
                    if (n.op == model::Expression::Op::variable) read(n.variable);
        }
    }
    // Rules are named by number where the format gives them no label (JSON may not).
    for (auto& block : st.engine.blocks)
        for (std::size_t r = 0; r < block.rules.size(); ++r)
            if (block.rules[r].label.empty()) block.rules[r].label = std::to_string(r + 1);
    for (const auto& block : e.blocks) {
        EngineState::BlockSettings given;
        for (const auto& r : block.rules) {
            for (const auto& n : r.nodes) {
                read(n.variable);
                if (n.kind == ConditionNode::Kind::proposition) mark(n.variable, n.term);
                given.and_given = given.and_given || n.kind == ConditionNode::Kind::conjunction;
                given.or_given = given.or_given || n.kind == ConditionNode::Kind::disjunction;
            }
            read(r.weight_variable);
            for (const auto& c : r.consequents) {
                if (c.variable != model::VariableId::none && index(c.variable) < st.info.size())
                    st.info[index(c.variable)].assigned = true;
                mark(c.variable, c.term);
                read(c.weight_variable);
            }
        }
        // A model always holds both operators; the pair matters where the rules use both.
        given.and_span = given.or_span = block.span;
        st.block_settings.push_back(given);
        st.rule_blocks.push_back(nullptr);
    }
    return st;
}

} // namespace

void lint(const model::Engine& engine, DiagnosticSink& sink, const CheckOptions& options) {
    if (!options.lint) return;
    CheckOptions own = options;
    own.dialect = engine.dialect;
    detail::Context cx(sink, own);
    const EngineState st = state_of(engine);
    detail::lint_engine(cx, st);
    // The output checks the FCL checker makes while it reads DEFUZZIFY blocks.
    for (std::size_t i = 0; i < engine.variables.size(); ++i) {
        const auto& v = engine.variables[i];
        if (v.kind != model::VariableKind::output || v.terms.empty() || !model::is_integral(v.defuzzifier)) continue;
        const SourceSpan at = st.info[i].header_span;
        if (std::all_of(v.terms.begin(), v.terms.end(), [](const model::Term& t) { return is_singleton(t.shape); })) {
            cx.lint(make_diagnostic(DiagId::singleton_with_cog, at,
                                    fmt::format("'{}' has only singleton terms; {} is not applicable to singletons, "
                                                "use a weighted average",
                                                v.name, detail::name_of(v.defuzzifier))));
        } else if (!v.range_given && engine.dialect != model::Dialect::jfuzzylogic) {
            cx.lint(make_diagnostic(DiagId::missing_range, at,
                                    fmt::format("output '{}' has no range; using [{}, {}] from its terms", v.name,
                                                detail::number_text(v.range_low), detail::number_text(v.range_high))));
        }
    }
}

} // namespace fuzzy::semantic
