// SPDX-License-Identifier: MIT
#pragma once

// Small builders for syntax::Document values, so the checker can be tested without the parser.
// Every node gets its own span (increasing offsets), so tests can tell where a diagnostic points.

#include <fuzzy/syntax/ast.hpp>

#include <string>
#include <utility>
#include <vector>

namespace fuzzy::test {

class Builder {
public:
    SourceSpan span(std::size_t length = 1) {
        SourceSpan s{FileId{0}, pos_, pos_ + static_cast<std::uint32_t>(length)};
        pos_ += static_cast<std::uint32_t>(length) + 1;
        return s;
    }
    syntax::Identifier id(const std::string& text) { return {text, span(text.size())}; }
    syntax::Number num(double v) { return {v, span()}; }
    syntax::Atom atom(double v) {
        syntax::Atom a;
        a.number = num(v);
        a.span = a.number->span;
        return a;
    }
    syntax::Atom atom(const std::string& name) {
        syntax::Atom a;
        a.name = id(name);
        a.span = a.name->span;
        return a;
    }

    /// A TERM named `name` with the body `make_body()` builds after the name (so the spans keep
    /// increasing in source order).
    template <class MakeBody>
    syntax::TermDecl term(const std::string& name, MakeBody&& make_body) {
        syntax::TermDecl t;
        t.name = id(name);
        t.body = make_body();
        t.span = t.name.span.merge(span());
        return t;
    }
    syntax::TermDecl shape(const std::string& name, const std::string& kind, const std::vector<double>& params) {
        return term(name, [&] {
            syntax::ShapeBody body;
            body.kind = id(kind);
            for (double p : params) body.params.push_back(atom(p));
            return body;
        });
    }
    syntax::TermDecl shape_atoms(const std::string& name, const std::string& kind, std::vector<syntax::Atom> params) {
        return term(name, [&] {
            syntax::ShapeBody body;
            body.kind = id(kind);
            body.params = std::move(params);
            return body;
        });
    }
    syntax::TermDecl singletons(const std::string& name, const std::vector<std::pair<double, double>>& pts) {
        return term(name, [&] {
            syntax::ShapeBody body;
            body.kind = id("SINGLETONS");
            for (auto [x, y] : pts) body.points.push_back(point(x, y));
            return body;
        });
    }
    syntax::Point point(double x, double y) {
        syntax::Point p;
        p.x = atom(x);
        p.y = atom(y);
        p.span = p.x.span.merge(p.y.span);
        return p;
    }
    syntax::TermDecl points(const std::string& name, const std::vector<std::pair<double, double>>& pts) {
        return term(name, [&] {
            syntax::PointsBody body;
            for (auto [x, y] : pts) body.points.push_back(point(x, y));
            return body;
        });
    }
    syntax::TermDecl singleton(const std::string& name, double x) {
        return term(name, [&] { return syntax::SingletonBody{atom(x)}; });
    }
    syntax::TermDecl expression(const std::string& name, syntax::Expr e) {
        return term(name, [&] { return syntax::ExpressionBody{std::move(e)}; });
    }
    syntax::Expr enumber(double v) {
        syntax::Expr e;
        e.kind = syntax::Expr::Kind::number;
        e.value = v;
        e.span = span();
        return e;
    }
    syntax::Expr ename(const std::string& n) {
        syntax::Expr e;
        e.kind = syntax::Expr::Kind::name;
        e.name = n;
        e.name_span = e.span = span(n.size());
        return e;
    }
    syntax::Expr ebinary(syntax::Expr::Kind k, syntax::Expr a, syntax::Expr b) {
        syntax::Expr e;
        e.kind = k;
        e.span = a.span.merge(b.span);
        e.args.push_back(std::move(a));
        e.args.push_back(std::move(b));
        return e;
    }
    syntax::Expr ecall(const std::string& n, std::vector<syntax::Expr> args) {
        syntax::Expr e;
        e.kind = syntax::Expr::Kind::call;
        e.name = n;
        e.name_span = span(n.size());
        e.span = e.name_span;
        for (auto& a : args) e.span = e.span.merge(a.span);
        e.args = std::move(args);
        return e;
    }

    syntax::RangeDecl range(double lo, double hi) {
        syntax::RangeDecl r;
        r.low = num(lo);
        r.high = num(hi);
        r.span = r.low.span.merge(r.high.span);
        return r;
    }
    syntax::Setting setting(const std::string& keyword, const std::string& value) {
        syntax::Setting s;
        s.keyword = id(keyword);
        s.values.push_back(id(value));
        s.span = s.keyword.span.merge(s.values.back().span);
        return s;
    }
    syntax::DefaultDecl default_value(std::optional<double> v, bool nc = false) {
        syntax::DefaultDecl d;
        if (v) d.value = num(*v);
        d.no_change = nc;
        d.span = span(7);
        return d;
    }

    syntax::VarBlock vars(syntax::VarSection section, const std::vector<std::string>& names) {
        syntax::VarBlock b;
        b.section = section;
        b.keyword = id(section == syntax::VarSection::output ? "VAR_OUTPUT" : "VAR_INPUT");
        for (const auto& n : names) {
            syntax::VarDecl d;
            d.names.push_back(id(n));
            d.type = id("REAL");
            d.span = d.names.front().span.merge(d.type.span);
            b.declarations.push_back(std::move(d));
        }
        b.span = b.keyword.span.merge(span());
        return b;
    }
    syntax::VarBlock inputs(const std::vector<std::string>& names) { return vars(syntax::VarSection::input, names); }
    syntax::VarBlock outputs(const std::vector<std::string>& names) { return vars(syntax::VarSection::output, names); }

    syntax::FuzzifyBlock fuzzify(const std::string& var, std::vector<syntax::FuzzifyItem> items) {
        return variable_block<syntax::FuzzifyBlock>(var, std::move(items));
    }
    syntax::DefuzzifyBlock defuzzify(const std::string& var, std::vector<syntax::DefuzzifyItem> items) {
        return variable_block<syntax::DefuzzifyBlock>(var, std::move(items));
    }
    /// A FUZZIFY or DEFUZZIFY block (its name's span comes after its items').
    template <class Block, class Items>
    Block variable_block(const std::string& var, Items items) {
        Block b;
        b.variable = id(var);
        b.items = std::move(items);
        b.span = b.variable.span.merge(span());
        return b;
    }

    syntax::Proposition prop(const std::string& var, const std::string& term, bool is_not = false,
                             std::vector<std::string> hedges = {}) {
        syntax::Proposition p;
        p.variable = id(var);
        p.is_not = is_not;
        for (const auto& h : hedges) p.hedges.push_back(id(h));
        p.term = id(term);
        p.span = p.variable.span.merge(p.term->span);
        return p;
    }
    syntax::Operand operand(syntax::Proposition p, std::uint32_t negations = 0) {
        syntax::Operand o;
        o.negations = negations;
        o.span = p.span;
        o.proposition = std::move(p);
        return o;
    }
    syntax::Operand group(syntax::Condition c) {
        syntax::Operand o;
        o.span = c.span;
        o.group.push_back(std::move(c));
        return o;
    }
    /// A chain o0 c0 o1 c1 o2 ...
    syntax::Condition chain(std::vector<syntax::Operand> ops, std::vector<syntax::Connective> cs = {}) {
        syntax::Condition c;
        c.span = ops.front().span.merge(ops.back().span);
        c.operands = std::move(ops);
        for (auto k : cs) {
            c.connectives.push_back(k);
            c.connective_spans.push_back(span(k == syntax::Connective::conjunction ? 3 : 2));
        }
        return c;
    }
    syntax::Condition when(const std::string& var, const std::string& term) { return chain({operand(prop(var, term))}); }
    syntax::Conclusion then(const std::string& var, const std::string& term, std::optional<double> weight = {}) {
        syntax::Conclusion c;
        c.variable = id(var);
        c.term = id(term);
        c.span = c.variable.span.merge(c.term->span);
        if (weight) c.weight = this->weight(*weight);
        return c;
    }
    syntax::Weight weight(double w) {
        syntax::Weight x;
        x.number = num(w);
        x.span = x.number->span;
        return x;
    }
    syntax::Rule rule(const std::string& label, syntax::Condition c, std::vector<syntax::Conclusion> then,
                      std::optional<double> weight = {}) {
        syntax::Rule r;
        r.label = id(label);
        r.condition = std::move(c);
        r.conclusions = std::move(then);
        if (weight) r.weight = this->weight(*weight);
        r.span = r.label->span.merge(span());
        return r;
    }
    syntax::RuleBlock block(const std::string& name, std::vector<syntax::RuleBlockItem> items) {
        syntax::RuleBlock b;
        b.name = id(name);
        b.items = std::move(items);
        b.span = b.name->span.merge(span());
        return b;
    }
    syntax::Document document(std::vector<syntax::BlockItem> items, const std::string& name = "fb") {
        syntax::FunctionBlock fb;
        fb.name = id(name);
        fb.items = std::move(items);
        fb.span = fb.name->span.merge(span());
        syntax::Document d;
        d.file = FileId{0};
        d.function_blocks.push_back(std::move(fb));
        return d;
    }

private:
    std::uint32_t pos_ = 0;
};

constexpr auto AND = syntax::Connective::conjunction;
constexpr auto OR = syntax::Connective::disjunction;

} // namespace fuzzy::test
