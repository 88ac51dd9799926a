// SPDX-License-Identifier: MIT
#pragma once

// The syntax tree of a rule file, as written: every node has a byte-offset span, names are not
// resolved, dialect differences are kept (e.g. AND/OR chains are flat, precedence is applied by
// the checker). One tree serves IEC 61131-7 FCL, the jFuzzyLogic and fuzzylite dialects and our
// extensions (rule tables, linear-expression terms).

#include <fuzzy/source.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace fuzzy::syntax {

struct Identifier {
    std::string text;
    SourceSpan span;
};

/// A numeric literal; `nan`, `inf`, `-inf` are accepted (fuzzylite writes them).
struct Number {
    double value = 0.0;
    SourceSpan span;
};

/// A term parameter or point coordinate: a number, or the name of a variable (IEC "on-line
/// adaptation", jFuzzyLogic's `(low, 1)`). A leading minus before a name is kept in `negated`.
struct Atom {
    std::optional<Number> number;
    std::optional<Identifier> name;
    bool negated = false;
    SourceSpan span;
};

/// An arithmetic expression (FUNCTION terms, linear Takagi-Sugeno terms).
struct Expr {
    enum class Kind : std::uint8_t {
        number,   ///< value
        name,     ///< name (a variable)
        negate,   ///< args[0]
        add, subtract, multiply, divide, power, modulo, ///< args[0] op args[1]
        call,     ///< name(args...)
    };
    Kind kind = Kind::number;
    double value = 0.0;
    std::string name;
    SourceSpan name_span;
    std::vector<Expr> args;
    SourceSpan span;
};

struct Point {
    Atom x;
    Atom y;
    SourceSpan span;
};

/// `(x, y) (x, y) ...`
struct PointsBody {
    std::vector<Point> points;
};

/// A bare number or name: an IEC singleton (`TERM closed := 0;`).
struct SingletonBody {
    Atom value;
};

/// A shape given by keyword and parameters: `TRIAN 0 5 10`, `Triangle 0 5 10`, `Gaussian 3 0.2 0.5`
/// (fuzzylite's optional trailing height is simply one parameter more), `Linear 1 2 3`,
/// `SINGLETONS (1, 0.5) (2, 1)` (points kept in `points`).
struct ShapeBody {
    Identifier kind;
    std::vector<Atom> params;
    std::vector<Point> points;
};

/// `FUNCTION expr` (jFuzzyLogic) or `Function expr` (fuzzylite); `text` is the source text.
struct FunctionBody {
    Identifier keyword;
    Expr expr;
    std::string text;
};

/// Our extension: an expression over input names, `TERM keep := 1.0 * theta_depth;`.
struct ExpressionBody {
    Expr expr;
};

using TermBody = std::variant<PointsBody, SingletonBody, ShapeBody, FunctionBody, ExpressionBody>;

struct TermDecl {
    Identifier name;
    TermBody body;
    SourceSpan span;
};

struct RangeDecl {
    Number low;
    Number high;
    SourceSpan span;
};

/// `AND : MIN;`, `OR : MAX;`, `ACT : PROD;`, `ACCU : MAX;`, `METHOD : COG;`, `LOCK : RANGE;`,
/// `ENABLED : TRUE;` — `keyword` is the setting's keyword as written, `values` its value(s)
/// (LOCK allows `PREVIOUS | RANGE`). A METHOD may carry a resolution (`METHOD : COG 200;`).
struct Setting {
    Identifier keyword;
    std::vector<Identifier> values;
    std::optional<Number> number;
    SourceSpan span;
};

/// `DEFAULT := 0;`, `DEFAULT := NC;`, `DEFAULT := nan | NC;`
struct DefaultDecl {
    std::optional<Number> value;
    bool no_change = false;
    SourceSpan span;
};

using FuzzifyItem = std::variant<TermDecl, RangeDecl, Setting>;
using DefuzzifyItem = std::variant<TermDecl, RangeDecl, Setting, DefaultDecl>;

struct FuzzifyBlock {
    Identifier variable;
    std::vector<FuzzifyItem> items;
    SourceSpan span;
};

struct DefuzzifyBlock {
    Identifier variable;
    std::vector<DefuzzifyItem> items;
    SourceSpan span;
};

/// `x IS [NOT] {hedge} term`, or a bare variable name (an IEC imported degree) when `term` is
/// absent. fuzzylite's hedge `not` is reported as `is_not`.
struct Proposition {
    Identifier variable;
    bool is_not = false;
    std::vector<Identifier> hedges;
    std::optional<Identifier> term;
    SourceSpan span;
};

enum class Connective : std::uint8_t { conjunction, disjunction };

struct Condition;

/// One operand of a condition: prefix NOTs applied to a proposition or a parenthesised group.
struct Operand {
    std::uint32_t negations = 0;
    std::optional<Proposition> proposition;
    std::vector<Condition> group; ///< exactly one element when the operand is `( ... )`
    SourceSpan span;
};

/// A flat chain `o0 c0 o1 c1 o2 ...` at one parenthesis level, exactly as written; the checker
/// applies the dialect's precedence (IEC/fuzzylite: AND before OR; jFuzzyLogic: left to right).
struct Condition {
    std::vector<Operand> operands;
    std::vector<Connective> connectives;       ///< operands.size() - 1 entries
    std::vector<SourceSpan> connective_spans;  ///< where each AND/OR keyword is
    SourceSpan span;
};

/// A rule weight: `WITH 0.5` or `WITH w_rule1` (a variable, IEC).
struct Weight {
    std::optional<Number> number;
    std::optional<Identifier> variable;
    SourceSpan span;
};

/// `v IS {hedge} t [WITH w]`, or a bare variable.
struct Conclusion {
    Identifier variable;
    std::vector<Identifier> hedges;
    std::optional<Identifier> term;
    std::optional<Weight> weight;
    SourceSpan span;
};

struct Rule {
    std::optional<Identifier> label; ///< "1" in `RULE 1 :`; absent when written `RULE :`
    Condition condition;
    std::vector<Conclusion> conclusions;
    std::optional<Weight> weight; ///< a trailing WITH for the whole rule
    SourceSpan span;
};

/// Our extension: a two-input matrix of consequent terms.
///
///     RULETABLE IF q AND theta_e THEN delta
///               NL  NM  NS  ZE  PS  PM  PL
///         N  :  NL  NL  NM  NS  PS  PS  PM
///         ZE :  NM  NM  NS  ZE  PS  PM  PM
///         P  :  NM  NS  NS  PS  PM  PL  PL
///     END_RULETABLE
///
/// Rows are terms of `row_variable`, columns terms of `column_variable`; a cell `-` is no rule.
struct RuleTable {
    std::optional<Identifier> label;
    Identifier row_variable;
    Identifier column_variable;
    Connective connective = Connective::conjunction;
    Identifier output;
    std::vector<Identifier> column_terms;
    struct Row {
        Identifier term;
        std::vector<std::optional<Identifier>> cells; ///< nullopt for `-`
        std::vector<SourceSpan> cell_spans;
        SourceSpan span;
    };
    std::vector<Row> rows;
    std::optional<Weight> weight;
    SourceSpan span;
};

using RuleBlockItem = std::variant<Setting, Rule, RuleTable>;

struct RuleBlock {
    std::optional<Identifier> name;
    std::vector<RuleBlockItem> items;
    SourceSpan span;
};

enum class VarSection : std::uint8_t { input, output, local };

/// `a, b : REAL := 0.5;` followed optionally by `RANGE := (lo .. hi);` (jFuzzyLogic).
struct VarDecl {
    std::vector<Identifier> names;
    Identifier type;
    std::optional<Number> initial;
    std::optional<RangeDecl> range;
    SourceSpan span;
};

struct VarBlock {
    VarSection section = VarSection::input;
    Identifier keyword;
    std::vector<VarDecl> declarations;
    SourceSpan span;
};

/// `OPTION ... END_OPTION` (or OPTIONS): kept opaque.
struct OptionBlock {
    std::string text;
    SourceSpan span;
};

using BlockItem = std::variant<VarBlock, FuzzifyBlock, DefuzzifyBlock, RuleBlock, OptionBlock>;

struct FunctionBlock {
    std::optional<Identifier> name;
    std::vector<BlockItem> items;
    SourceSpan span;
};

struct Comment {
    std::string text; ///< including its delimiters
    SourceSpan span;
};

struct Document {
    FileId file = FileId::none;
    std::vector<FunctionBlock> function_blocks;
    std::vector<Comment> comments; ///< every comment, in source order (for fmt)
};

} // namespace fuzzy::syntax
