// SPDX-License-Identifier: MIT
#pragma once

// The grammar of rule files: the union of IEC 61131-7 FCL, the jFuzzyLogic and fuzzylite
// dialects and our extensions (rule tables, expression terms). docs/language.md is the same
// grammar as EBNF. The tree is built by semantic actions straight into the public AST; spans
// come from `spanned[...]` and from the tokens. Statements recover from their own errors
// (statement_class::on_error), so one file reports many.

#include "syntax/grammar.hpp"
#include "syntax/primitives.hpp"

#include <boost/fusion/include/at_c.hpp>

#include <array>
#include <utility>

namespace fuzzy::syntax::parser {

using x3::_attr;
using x3::_val;
using x3::lit;

// ---------------------------------------------------------------------------------------------
// Rule ids and rules

struct atom_class;
struct point_class;
struct committed_point_class;
struct expr_class;
struct product_class;
struct unary_class;
struct power_class;
struct primary_class;
struct call_class;
struct points_body_class;
struct shape_body_class;
struct generic_shape_class;
struct function_body_class;
struct term_body_class;
struct term_decl_class : statement_class {};
struct range_decl_class : statement_class {};
struct default_decl_class : statement_class {};
struct fuzzify_setting_class : statement_class {};
struct defuzzify_setting_class : statement_class {};
struct ruleblock_setting_class : statement_class {};
struct weight_class;
struct proposition_class;
struct operand_class;
struct condition_class;
struct conclusion_class;
struct rule_class : statement_class {};
struct table_row_class;
struct rule_table_class : table_class {};
struct var_decl_class : statement_class {};
struct var_block_class : block_class {};
struct fuzzify_block_class : block_class {};
struct defuzzify_block_class : block_class {};
struct rule_block_class : block_class {};
struct option_block_class : block_class {};
struct function_block_class : block_class {};
struct document_class : block_class {};

const x3::rule<atom_class, Atom> atom = "value";
const x3::rule<point_class, Point> point = "point";
const x3::rule<committed_point_class, Point> committed_point = "point";
const x3::rule<expr_class, Expr> expr = "expression";
const x3::rule<product_class, Expr> product = "expression";
const x3::rule<unary_class, Expr> unary = "expression";
const x3::rule<power_class, Expr> power = "expression";
const x3::rule<primary_class, Expr> primary = "expression";
const x3::rule<call_class, Expr> call = "call";
const x3::rule<points_body_class, PointsBody> points_body = "points";
const x3::rule<shape_body_class, ShapeBody> shape_body = "shape";
const x3::rule<generic_shape_class, ShapeBody> generic_shape = "shape";
const x3::rule<function_body_class, FunctionBody> function_body = "function";
const x3::rule<term_body_class, TermBody> term_body = "membership function";
const x3::rule<term_decl_class, TermDecl> term_decl = "TERM";
const x3::rule<range_decl_class, RangeDecl> range_decl = "RANGE";
const x3::rule<default_decl_class, DefaultDecl> default_decl = "DEFAULT";
const x3::rule<fuzzify_setting_class, Setting> fuzzify_setting = "setting";
const x3::rule<defuzzify_setting_class, Setting> defuzzify_setting = "setting";
const x3::rule<ruleblock_setting_class, Setting> ruleblock_setting = "setting";
const x3::rule<weight_class, Weight> weight = "weight";
const x3::rule<proposition_class, Proposition> proposition = "proposition";
const x3::rule<operand_class, Operand> operand = "condition";
const x3::rule<condition_class, Condition> condition = "condition";
const x3::rule<conclusion_class, Conclusion> conclusion = "conclusion";
const x3::rule<rule_class, Rule> rule = "RULE";
const x3::rule<table_row_class, RuleTable::Row> table_row = "row";
const x3::rule<rule_table_class, RuleTable> rule_table = "RULETABLE";
const x3::rule<var_decl_class, VarDecl> var_decl = "declaration";
const x3::rule<var_block_class, VarBlock> var_block = "VAR block";
const x3::rule<fuzzify_block_class, FuzzifyBlock> fuzzify_block = "FUZZIFY";
const x3::rule<defuzzify_block_class, DefuzzifyBlock> defuzzify_block = "DEFUZZIFY";
const x3::rule<rule_block_class, RuleBlock> rule_block = "RULEBLOCK";
const x3::rule<option_block_class, OptionBlock> option_block = "OPTION";
const x3::rule<function_block_class, FunctionBlock> function_block = "FUNCTION_BLOCK";
const document_type document = "file";

// ---------------------------------------------------------------------------------------------
// Tokens

constexpr name_parser name{};
constexpr word_parser word{};
constexpr label_parser label{};
constexpr number_parser number{true};
constexpr number_parser unsigned_number{false};
constexpr rule_keyword_parser rule_keyword{};
constexpr assign_parser assign{};
constexpr dash_parser dash{};
constexpr boundary_parser boundary{};
constexpr opaque_parser opaque{};

/// A statement ends with `;` or, leniently, where the next statement or block begins.
const auto end_of_statement = lit(';') | boundary;

/// A term in a proposition or a table: a name not followed by a single `:` (which would make it
/// the label of the next rule or row).
const auto term_name = name >> !(lit(':') >> !lit('='));

// ---------------------------------------------------------------------------------------------
// Semantic actions

template <auto Member>
constexpr auto set = [](auto& ctx) { _val(ctx).*Member = std::move(_attr(ctx)); };

template <auto Member>
constexpr auto push = [](auto& ctx) { (_val(ctx).*Member).push_back(std::move(_attr(ctx))); };

constexpr auto assign_val = [](auto& ctx) { _val(ctx) = std::move(_attr(ctx)); };

// ---------------------------------------------------------------------------------------------
// Values and points

const auto atom_def = spanned(number[set<&Atom::number>]
                              | x3::lexeme[lit('-') >> name[set<&Atom::name>]][([](auto& ctx) {
                                    _val(ctx).negated = true;
                                })]
                              | name[set<&Atom::name>]);

const auto point_def =
    spanned(lit('(') >> atom[set<&Point::x>] >> -lit(',') >> atom[set<&Point::y>] >> lit(')'));

const auto committed_point_def = spanned(
    lit('(') >> expect(atom[set<&Point::x>], "a number or name", "") >> -lit(',')
    >> expect(atom[set<&Point::y>], "a number or name", "") >> expect(lit(')'), "')'", ""));

// ---------------------------------------------------------------------------------------------
// Expressions (FUNCTION terms and expression terms)

inline Expr binary(Expr::Kind kind, Expr lhs, Expr rhs) {
    Expr node;
    node.kind = kind;
    node.span = lhs.span.merge(rhs.span);
    node.args.push_back(std::move(lhs));
    node.args.push_back(std::move(rhs));
    return node;
}

constexpr auto fold_binary = [](auto& ctx) {
    ParserState& state = state_of(ctx);
    if (++state.chain_operators > ParserState::max_chain_operators) {
        throw x3::expectation_failure<iterator_type>(state.begin() + boost::fusion::at_c<1>(_attr(ctx)).span.begin,
                                                     chain_marker);
    }
    const char op = boost::fusion::at_c<0>(_attr(ctx));
    Expr::Kind kind = Expr::Kind::add;
    switch (op) {
    case '+': kind = Expr::Kind::add; break;
    case '-': kind = Expr::Kind::subtract; break;
    case '*': kind = Expr::Kind::multiply; break;
    case '/': kind = Expr::Kind::divide; break;
    case '%': kind = Expr::Kind::modulo; break;
    default: break;
    }
    _val(ctx) = binary(kind, std::move(_val(ctx)), std::move(boost::fusion::at_c<1>(_attr(ctx))));
};

const auto expr_def = chain(product[assign_val]
                            >> *(x3::char_("+-") >> expect(product, "an operand", ""))[fold_binary]);

const auto product_def = chain(unary[assign_val]
                               >> *(x3::char_("*/%") >> expect(unary, "an operand", ""))[fold_binary]);

constexpr auto negate = [](auto& ctx) {
    Expr operand = std::move(_attr(ctx));
    if (operand.kind == Expr::Kind::number) {
        operand.value = -operand.value;
        _val(ctx) = std::move(operand);
        return;
    }
    Expr node;
    node.kind = Expr::Kind::negate;
    node.args.push_back(std::move(operand));
    _val(ctx) = std::move(node);
};

const auto unary_def = spanned((lit('-') >> guarded(expect(unary, "an operand", "")))[negate]
                               | (lit('+') >> guarded(expect(unary, "an operand", "")))[assign_val]
                               | power[assign_val]);

const auto power_def =
    spanned(primary[assign_val]
            >> -(lit('^') >> guarded(expect(unary, "an operand", "")))[([](auto& ctx) {
                   _val(ctx) = binary(Expr::Kind::power, std::move(_val(ctx)), std::move(_attr(ctx)));
               })]);

const auto primary_def = spanned(
    unsigned_number[([](auto& ctx) {
        _val(ctx).kind = Expr::Kind::number;
        _val(ctx).value = _attr(ctx).value;
    })]
    | call[assign_val]
    | name[([](auto& ctx) {
          _val(ctx).kind = Expr::Kind::name;
          _val(ctx).name = std::move(_attr(ctx).text);
          _val(ctx).name_span = _attr(ctx).span;
      })]
    | (lit('(') >> guarded(expect(expr[assign_val], "an expression", "") >> expect(lit(')'), "')'", ""))));

const auto call_def = spanned(name[([](auto& ctx) {
                                  _val(ctx).kind = Expr::Kind::call;
                                  _val(ctx).name = std::move(_attr(ctx).text);
                                  _val(ctx).name_span = _attr(ctx).span;
                              })]
                              >> lit('(') >> -(expr[push<&Expr::args>] % ',')
                              >> expect(lit(')'), "')'", ""));

// ---------------------------------------------------------------------------------------------
// Terms

/// The shapes the grammar knows by name (jFuzzyLogic keywords and fuzzylite class names, any
/// case); any other name followed by parameters is still a ShapeBody, for the checker to flag.
inline bool is_known_shape(std::string_view word) noexcept {
    static constexpr std::array<std::string_view, 32> shapes = {
        "TRIAN",    "TRAPE",    "GAUSS",   "GAUSS2",          "GBELL",     "SIGM",
        "DSIGM",    "COSINE",   "SINGLETONS", "Triangle",     "Trapezoid", "Rectangle",
        "Discrete", "Bell",     "Cosine",  "Gaussian",        "GaussianProduct", "PiShape",
        "SShape",   "ZShape",   "Sigmoid", "SigmoidDifference", "SigmoidProduct", "Spike",
        "Ramp",     "Binary",   "Concave", "Constant",        "Linear",    "Arc",
        "SemiEllipse", "Trian"};
    for (std::string_view s : shapes) {
        if (iequals(s, word)) return true;
    }
    return false;
}

const auto shape_name = word[([](auto& ctx) {
    if (!is_known_shape(_attr(ctx).text)) {
        x3::_pass(ctx) = false;
        return;
    }
    _val(ctx).kind = std::move(_attr(ctx));
})];

const auto points_body_def = point[push<&PointsBody::points>]
                             >> *(-lit(',') >> committed_point[push<&PointsBody::points>]);

const auto shape_body_def =
    shape_name
    >> ((point[push<&ShapeBody::points>] >> *(-lit(',') >> committed_point[push<&ShapeBody::points>]))
        | *atom[push<&ShapeBody::params>]);

const auto generic_shape_def = name[set<&ShapeBody::kind>] >> +atom[push<&ShapeBody::params>] >> &end_of_statement;

const auto function_body_def =
    kw("FUNCTION")[set<&FunctionBody::keyword>]
    >> expect(expr[([](auto& ctx) {
                  ParserState& state = state_of(ctx);
                  _val(ctx).text = std::string(state.original(_attr(ctx).span));
                  _val(ctx).expr = std::move(_attr(ctx));
              })],
              "an expression", "");

/// An expression without an operator (`- 5`, `(x)`) is a singleton after all.
inline TermBody expression_term(Expr e) {
    if (e.kind == Expr::Kind::number || e.kind == Expr::Kind::name
        || (e.kind == Expr::Kind::negate && e.args.front().kind == Expr::Kind::name)) {
        Atom atom;
        atom.span = e.span;
        if (e.kind == Expr::Kind::number) {
            atom.number = Number{e.value, e.span};
        } else {
            const Expr& named = e.kind == Expr::Kind::negate ? e.args.front() : e;
            atom.name = Identifier{named.name, named.name_span};
            atom.negated = e.kind == Expr::Kind::negate;
        }
        return TermBody(std::in_place_type<SingletonBody>, SingletonBody{std::move(atom)});
    }
    return TermBody(std::in_place_type<ExpressionBody>, ExpressionBody{std::move(e)});
}

template <typename Body>
constexpr auto assign_body = [](auto& ctx) { _val(ctx) = TermBody(std::in_place_type<Body>, std::move(_attr(ctx))); };

const auto term_body_def =
    function_body[assign_body<FunctionBody>]
    | shape_body[assign_body<ShapeBody>]
    | points_body[assign_body<PointsBody>]
    | (atom >> &end_of_statement)[([](auto& ctx) {
          _val(ctx) = TermBody(std::in_place_type<SingletonBody>, SingletonBody{std::move(_attr(ctx))});
      })]
    | (expr >> &end_of_statement)[([](auto& ctx) { _val(ctx) = expression_term(std::move(_attr(ctx))); })]
    | generic_shape[assign_body<ShapeBody>];

const auto term_decl_def = spanned(
    kw("TERM") >> expect(name[set<&TermDecl::name>], "a term name", "")
    >> expect(assign, "':='", "term name")
    >> expect(term_body[set<&TermDecl::body>], "a membership function", "")
    >> expect(end_of_statement, "';'", ""));

// ---------------------------------------------------------------------------------------------
// Settings, RANGE, DEFAULT

const auto setting_tail = expect(lit(':'), "':'", "")
                          >> expect(word[push<&Setting::values>] % '|', "a value", "")
                          >> -number[set<&Setting::number>] >> expect(end_of_statement, "';'", "");

const auto fuzzify_setting_def = spanned(kw("ENABLED")[set<&Setting::keyword>] >> setting_tail);

const auto defuzzify_setting_def =
    spanned(kw("METHOD", "ACCU", "LOCK", "ENABLED")[set<&Setting::keyword>]
            >> setting_tail);

const auto ruleblock_setting_def =
    spanned(kw("AND", "OR", "ACT", "ACCU", "ENABLED")[set<&Setting::keyword>]
            >> setting_tail);

const auto range_decl_def =
    spanned(kw("RANGE") >> expect(assign, "':='", "") >> expect(lit('('), "'('", "")
            >> expect(number[set<&RangeDecl::low>], "a number", "") >> expect(lit(".."), "'..'", "")
            >> expect(number[set<&RangeDecl::high>], "a number", "") >> expect(lit(')'), "')'", "")
            >> -lit(';'));

constexpr auto set_no_change = [](auto& ctx) { _val(ctx).no_change = true; };

const auto default_decl_def = spanned(
    kw("DEFAULT") >> expect(assign, "':='", "")
    >> expect(kw("NC")[set_no_change]
                  | (number[set<&DefaultDecl::value>] >> -(lit('|') >> expect(kw("NC")[set_no_change], "'NC'", ""))),
              "a number or 'NC'", "")
    >> expect(end_of_statement, "';'", ""));

// ---------------------------------------------------------------------------------------------
// Rules

const auto weight_def = spanned(number[set<&Weight::number>] | name[set<&Weight::variable>]);

/// `{hedge} term`: every name but the last is a hedge.
template <typename Node>
constexpr auto push_hedge_or_term = [](auto& ctx) {
    Node& node = _val(ctx);
    if (node.term) node.hedges.push_back(std::move(*node.term));
    node.term = std::move(_attr(ctx));
};

const auto proposition_def = spanned(
    name[set<&Proposition::variable>]
    >> -(kw("IS") >> expect(-kw("NOT")[([](auto& ctx) { _val(ctx).is_not = true; })]
                                >> +term_name[push_hedge_or_term<Proposition>],
                            "a term name", "@rule_after")));

const auto operand_def = spanned(
    *kw("NOT")[([](auto& ctx) { ++_val(ctx).negations; })]
    >> ((lit('(') >> guarded(expect(condition[push<&Operand::group>], "a condition", "@rule_after")
                             >> expect(lit(')'), "')'", "@rule_after")))
        | proposition[set<&Operand::proposition>]));

template <Connective C>
constexpr auto push_connective = [](auto& ctx) {
    _val(ctx).connectives.push_back(C);
    _val(ctx).connective_spans.push_back(_attr(ctx).span);
};

const auto connective = kw("AND")[push_connective<Connective::conjunction>]
                        | kw("OR")[push_connective<Connective::disjunction>];

const auto condition_def =
    spanned(operand[push<&Condition::operands>]
            >> *(connective >> expect(operand[push<&Condition::operands>], "a condition", "@rule_after")));

const auto conclusion_def = spanned(
    name[set<&Conclusion::variable>]
    >> -(kw("IS") >> expect(+term_name[push_hedge_or_term<Conclusion>], "a term name", "@rule_after"))
    >> -(kw("WITH") >> expect(weight[set<&Conclusion::weight>], "a weight", "@rule_after")));

const auto conclusion_item = (lit('(') >> conclusion[push<&Rule::conclusions>] >> expect(lit(')'), "')'", "@rule_after"))
                             | conclusion[push<&Rule::conclusions>];

const auto conclusion_separator = lit(',') | (kw("AND") >> !lit(':'));

constexpr auto start_rule = [](auto& ctx) {
    ParserState& state = state_of(ctx);
    state.rule_label.clear();
    if (!_attr(ctx).text.empty()) {
        state.rule_label = _attr(ctx).text;
        _val(ctx).label = std::move(_attr(ctx));
    }
};

constexpr auto set_rule_label = [](auto& ctx) {
    state_of(ctx).rule_label = _attr(ctx).text;
    _val(ctx).label = std::move(_attr(ctx));
};

/// A WITH after the last conclusion weighs the whole rule (jFuzzyLogic, fuzzylite, the IEC
/// grammar), unless an earlier conclusion has its own WITH: then every WITH stays with its
/// conclusion (the IEC text, `THEN v1 IS a WITH 0.5, v2 IS b WITH 0.3`).
constexpr auto finish_rule = [](auto& ctx) {
    Rule& r = _val(ctx);
    bool earlier_weights = false;
    for (std::size_t i = 0; i + 1 < r.conclusions.size(); ++i) earlier_weights |= r.conclusions[i].weight.has_value();
    if (!r.weight && !earlier_weights && !r.conclusions.empty() && r.conclusions.back().weight) {
        r.weight = std::move(r.conclusions.back().weight);
        r.conclusions.back().weight.reset();
    }
};

const auto rule_def = spanned(
    rule_keyword[start_rule] >> -label[set_rule_label] >> expect(lit(':'), "':'", "")
    >> expect(kw("IF"), "'IF'", "@rule") >> expect(condition[set<&Rule::condition>], "a condition", "@rule_after")
    >> expect(kw("THEN"), "'THEN'", "@rule")
    >> expect(conclusion_item % conclusion_separator, "a conclusion", "@rule_after")
    >> -(kw("WITH") >> expect(weight[set<&Rule::weight>], "a weight", "@rule_after"))
    >> x3::eps[finish_rule] >> expect(end_of_statement, "';'", "@rule_after"));

// ---------------------------------------------------------------------------------------------
// Rule tables

const auto table_cell = dash[([](auto& ctx) {
                            _val(ctx).cells.emplace_back(std::nullopt);
                            _val(ctx).cell_spans.push_back(_attr(ctx));
                        })]
                        | term_name[([](auto& ctx) {
                              _val(ctx).cell_spans.push_back(_attr(ctx).span);
                              _val(ctx).cells.emplace_back(std::move(_attr(ctx)));
                          })];

const auto table_row_def = spanned(name[set<&RuleTable::Row::term>] >> lit(':') >> *table_cell) >> -lit(';');

constexpr auto push_row = [](auto& ctx) {
    RuleTable& table = _val(ctx);
    RuleTable::Row& row = _attr(ctx);
    if (row.cells.size() != table.column_terms.size()) {
        ParserState& state = state_of(ctx);
        state.report(DiagId::malformed_rule_table, row.span,
                     "row '" + row.term.text + "' has " + std::to_string(row.cells.size())
                         + (row.cells.size() == 1 ? " cell" : " cells") + " but the table has "
                         + std::to_string(table.column_terms.size())
                         + (table.column_terms.size() == 1 ? " column" : " columns"));
    }
    table.rows.push_back(std::move(row));
};

template <Connective C>
constexpr auto set_table_connective = [](auto& ctx) { _val(ctx).connective = C; };

const auto rule_table_def = spanned(
    kw("RULETABLE")[([](auto& ctx) { state_of(ctx).rule_label.clear(); })]
    >> -(label >> lit(':'))[set_rule_label]
    >> expect(kw("IF"), "'IF'", "@table") >> expect(name[set<&RuleTable::row_variable>], "a variable name", "@table_after")
    >> expect(kw("AND")[set_table_connective<Connective::conjunction>]
                  | kw("OR")[set_table_connective<Connective::disjunction>],
              "'AND' or 'OR'", "@table_after")
    >> expect(name[set<&RuleTable::column_variable>], "a variable name", "@table_after")
    >> expect(kw("THEN"), "'THEN'", "@table") >> expect(name[set<&RuleTable::output>], "an output variable", "@table_after")
    >> -(kw("WITH") >> expect(weight[set<&RuleTable::weight>], "a weight", "@table_after")) >> -lit(';')
    >> expect(+term_name[push<&RuleTable::column_terms>], "the column terms", "@table_after")
    >> *table_row[push_row]
    >> expect(kw("END_RULETABLE"), "'END_RULETABLE'", "@table_after") >> -lit(';'));

// ---------------------------------------------------------------------------------------------
// Blocks

template <auto Member>
constexpr auto push_item = [](auto& ctx) { (_val(ctx).*Member).emplace_back(std::move(_attr(ctx))); };

const auto var_decl_def = spanned(
    (name[push<&VarDecl::names>] % ',') >> expect(lit(':'), "':'", "variable name")
    >> expect(word[set<&VarDecl::type>], "a type name", "")
    >> -(lit(":=") >> expect(number[set<&VarDecl::initial>], "a number", "")) >> -lit(';')
    >> -range_decl[set<&VarDecl::range>]);

template <VarSection S>
constexpr auto set_section = [](auto& ctx) {
    _val(ctx).section = S;
    _val(ctx).keyword = std::move(_attr(ctx));
};

const auto var_block_def = spanned(
    (kw("VAR_INPUT")[set_section<VarSection::input>] | kw("VAR_OUTPUT")[set_section<VarSection::output>]
     | kw("VAR")[set_section<VarSection::local>])
    >> -lit(';')
    >> *(var_decl[push<&VarBlock::declarations>] | junk_parser(JunkLevel::statement, "in a VAR block"))
    >> (kw("END_VAR") | missing("expected 'END_VAR' to close the VAR block")) >> -lit(';'));

constexpr auto wrong_end = [](auto& ctx) {
    ParserState& state = state_of(ctx);
    const Identifier& end = _attr(ctx);
    const bool defuzzify = iequals(end.text, "END_FUZZIFY");
    state.report(DiagId::wrong_end_keyword, end.span,
                 defuzzify ? "DEFUZZIFY block closed with 'END_FUZZIFY' instead of 'END_DEFUZZIFY'"
                           : "FUZZIFY block closed with 'END_DEFUZZIFY' instead of 'END_FUZZIFY'");
};

const auto fuzzify_block_def = spanned(
    kw("FUZZIFY") >> soft(name[set<&FuzzifyBlock::variable>], "a variable name", "") >> -lit(';')
    >> *(term_decl[push_item<&FuzzifyBlock::items>] | range_decl[push_item<&FuzzifyBlock::items>]
         | fuzzify_setting[push_item<&FuzzifyBlock::items>]
         | junk_parser(JunkLevel::statement, "in a FUZZIFY block"))
    >> (kw("END_FUZZIFY") | kw("END_DEFUZZIFY")[wrong_end]
        | missing("expected 'END_FUZZIFY' to close the FUZZIFY block"))
    >> -lit(';'));

const auto defuzzify_block_def = spanned(
    kw("DEFUZZIFY") >> soft(name[set<&DefuzzifyBlock::variable>], "a variable name", "") >> -lit(';')
    >> *(term_decl[push_item<&DefuzzifyBlock::items>] | range_decl[push_item<&DefuzzifyBlock::items>]
         | default_decl[push_item<&DefuzzifyBlock::items>]
         | defuzzify_setting[push_item<&DefuzzifyBlock::items>]
         | junk_parser(JunkLevel::statement, "in a DEFUZZIFY block"))
    >> (kw("END_DEFUZZIFY") | kw("END_FUZZIFY")[wrong_end]
        | missing("expected 'END_DEFUZZIFY' to close the DEFUZZIFY block"))
    >> -lit(';'));

const auto rule_block_def = spanned(
    kw("RULEBLOCK") >> -name[set<&RuleBlock::name>] >> -lit(';')
    >> *(ruleblock_setting[push_item<&RuleBlock::items>] | rule[push_item<&RuleBlock::items>]
         | rule_table[push_item<&RuleBlock::items>]
         | junk_parser(JunkLevel::statement, "in a RULEBLOCK"))
    >> (kw("END_RULEBLOCK") | missing("expected 'END_RULEBLOCK' to close the RULEBLOCK")) >> -lit(';'));

const auto option_block_def = spanned(kw("OPTION", "OPTIONS") >> opaque[set<&OptionBlock::text>] >> -lit(';'));

const auto function_block_def = spanned(
    kw("FUNCTION_BLOCK") >> -name[set<&FunctionBlock::name>] >> -lit(';')
    >> *(var_block[push_item<&FunctionBlock::items>] | fuzzify_block[push_item<&FunctionBlock::items>]
         | defuzzify_block[push_item<&FunctionBlock::items>] | rule_block[push_item<&FunctionBlock::items>]
         | option_block[push_item<&FunctionBlock::items>]
         | junk_parser(JunkLevel::block, "in a FUNCTION_BLOCK"))
    >> (kw("END_FUNCTION_BLOCK") | missing("expected 'END_FUNCTION_BLOCK' to close the FUNCTION_BLOCK"))
    >> -lit(';'));

const auto document_def =
    *(function_block[push<&Document::function_blocks>] | junk_parser(JunkLevel::file, ""));

BOOST_SPIRIT_DEFINE(atom, point, committed_point, expr, product, unary, power, primary, call,
                    points_body, shape_body, generic_shape, function_body, term_body, term_decl,
                    range_decl, default_decl, fuzzify_setting, defuzzify_setting, ruleblock_setting,
                    weight, proposition, operand, condition, conclusion, rule, table_row,
                    rule_table, var_decl, var_block, fuzzify_block, defuzzify_block, rule_block,
                    option_block, function_block, document)

} // namespace fuzzy::syntax::parser
