// SPDX-License-Identifier: MIT
// The FCL formatter: re-lays a syntax::Document out in the IEC style. Values (numbers, shape
// keywords, expressions, OPTION blocks) are copied from the source text, never re-printed, so a
// formatted file computes exactly what the original did.
#include <fuzzy/io/format.hpp>

#include <algorithm>
#include <cctype>
#include <cstddef>
#include <string>
#include <string_view>
#include <type_traits>
#include <variant>
#include <vector>

namespace fuzzy::io {
namespace {

using namespace fuzzy::syntax;

std::string upper(std::string_view s) {
    std::string out(s);
    for (auto& c : out) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    return out;
}

std::string lower(std::string_view s) {
    std::string out(s);
    for (auto& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return out;
}

std::string pad(std::string_view s, std::size_t width) {
    std::string out(s);
    if (out.size() < width) out.append(width - out.size(), ' ');
    return out;
}

class Formatter {
public:
    Formatter(const Document& document, const SourceFile& file) : document_(document), file_(file) {
        comments_ = document.comments;
        std::stable_sort(comments_.begin(), comments_.end(),
                         [](const Comment& a, const Comment& b) { return a.span.begin < b.span.begin; });
    }

    std::string run() {
        bool first = true;
        for (const auto& block : document_.function_blocks) {
            if (!first) blank();
            first = false;
            function_block(block);
        }
        flush_comments(0xffffffffu, true);
        // no trailing blank lines, exactly one final newline
        while (out_.size() >= 2 && out_[out_.size() - 1] == '\n' && out_[out_.size() - 2] == '\n') out_.pop_back();
        if (!out_.empty() && out_.back() != '\n') out_ += '\n';
        return align_trailing(out_);
    }

private:
    /// Put between a statement and its trailing comment; align_trailing replaces it by blanks.
    static constexpr char marker = '\x01';

    /// Aligns the trailing comments of consecutive lines one blank after the longest statement.
    static std::string align_trailing(const std::string& text) {
        std::vector<std::string> lines;
        std::size_t start = 0;
        while (start < text.size()) {
            const auto nl = text.find('\n', start);
            lines.push_back(text.substr(start, nl - start));
            start = nl + 1;
            // CRLF inside copied comments: the output uses LF only
            while (!lines.back().empty() && (lines.back().back() == '\r' || lines.back().back() == ' '))
                lines.back().pop_back();
        }
        for (std::size_t i = 0; i < lines.size();) {
            if (lines[i].find(marker) == std::string::npos) {
                ++i;
                continue;
            }
            std::size_t j = i, column = 0;
            while (j < lines.size() && lines[j].find(marker) != std::string::npos) column = std::max(column, lines[j++].find(marker));
            for (; i < j; ++i) {
                const auto at = lines[i].find(marker);
                lines[i].replace(at, 1, std::string(column - at + 1, ' '));
            }
        }
        std::string out;
        for (const auto& l : lines) out += l + '\n';
        return out;
    }

    const Document& document_;
    const SourceFile& file_;
    std::vector<Comment> comments_;
    std::size_t next_comment_ = 0;
    std::string out_;
    int depth_ = 0;

    [[nodiscard]] std::string_view slice(const SourceSpan& span) const { return file_.slice(span); }
    [[nodiscard]] std::uint32_t line_of(std::uint32_t offset) const { return file_.line_column(offset).line; }

    void blank() {
        if (out_.empty()) return;
        if (out_.size() >= 2 && out_[out_.size() - 1] == '\n' && out_[out_.size() - 2] == '\n') return;
        out_ += '\n';
    }

    [[nodiscard]] std::string indent() const { return std::string(static_cast<std::size_t>(depth_) * 4, ' '); }

    /// Emits, each on its own line, every comment that starts before `offset`. At the top level a
    /// blank line that followed the last comment in the source is kept.
    void flush_comments(std::uint32_t offset, bool top_level = false) {
        bool any = false;
        std::uint32_t last_end = 0;
        while (next_comment_ < comments_.size() && comments_[next_comment_].span.begin < offset) {
            const auto& c = comments_[next_comment_++];
            out_ += indent() + c.text + '\n';
            any = true;
            last_end = c.span.end;
        }
        if (any && top_level && offset != 0xffffffffu) {
            const auto text = file_.text();
            std::uint32_t newlines = 0;
            for (std::uint32_t i = last_end; i < offset && i < text.size(); ++i)
                if (text[i] == '\n') ++newlines;
            if (newlines >= 2) blank();
        }
    }

    /// Emits one statement line that began at `begin` in the source; a comment that starts after
    /// `end` on the line where the statement ended is kept after it.
    /// Comments inside the statement (between a term's points, in a rule's condition) stay on
    /// its line, right after it, in their order.
    void line(const std::string& text, std::uint32_t begin, std::uint32_t end, bool top_level = false) {
        flush_comments(begin, top_level);
        out_ += indent() + text;
        bool first = true;
        while (next_comment_ < comments_.size() && comments_[next_comment_].span.begin < end) {
            const auto& c = comments_[next_comment_++];
            if (text.find(c.text) != std::string::npos) continue; // copied with the text (an expression)
            out_ += (first ? std::string(1, marker) : std::string(" ")) + c.text;
            first = false;
        }
        trailing(end, first);
        out_ += '\n';
    }

    void trailing(std::uint32_t end, bool first) {
        if (end == 0) return;
        const auto end_line = line_of(end - 1);
        std::uint32_t from = end;
        while (next_comment_ < comments_.size()) {
            const auto& c = comments_[next_comment_];
            if (c.span.begin < from || line_of(c.span.begin) != end_line) break;
            // only when nothing but blanks (or a `;`) lies between the statement (or the comment
            // before) and the comment
            const auto between = file_.text().substr(from, c.span.begin - from);
            if (between.find_first_not_of(" \t;") != std::string::npos) break;
            out_ += (first ? std::string(1, marker) : std::string(" ")) + c.text;
            first = false;
            from = c.span.end;
            ++next_comment_;
            if (c.text.rfind("//", 0) == 0 || c.text.rfind('#', 0) == 0) break;
        }
    }

    /// Closes the block opened one level deeper with its END_ keyword.
    void end_line(const std::string& keyword, const SourceSpan& block) {
        // the END_ keyword is the last word starting with END_ outside comments (a block's span
        // may run past comments that follow it)
        const auto text = upper(slice(block));
        const auto is_word = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; };
        std::uint32_t begin = block.end, end = block.end;
        for (std::size_t p = text.size(); p-- > 0;) {
            if (text.compare(p, 4, "END_") != 0 || (p > 0 && is_word(text[p - 1]))) continue;
            const auto at = block.begin + static_cast<std::uint32_t>(p);
            const bool in_comment = std::any_of(comments_.begin(), comments_.end(), [&](const Comment& c) {
                return c.span.begin <= at && at < c.span.end;
            });
            if (in_comment) continue;
            std::size_t q = p;
            while (q < text.size() && is_word(text[q])) ++q;
            begin = at;
            end = block.begin + static_cast<std::uint32_t>(q);
            break;
        }
        flush_comments(begin); // comments before the END_ keyword stay inside the block
        --depth_;
        line(keyword, begin, end);
    }

    // --- values --------------------------------------------------------------------------------

    [[nodiscard]] std::string number(const Number& n) const { return std::string(slice(n.span)); }

    [[nodiscard]] std::string atom(const Atom& a) const {
        if (a.number) return number(*a.number);
        if (a.name) return (a.negated ? "-" : "") + a.name->text;
        return std::string(slice(a.span));
    }

    [[nodiscard]] std::string point(const Point& p) const {
        std::string out = "(";
        out.append(atom(p.x)).append(", ").append(atom(p.y)).append(")");
        return out;
    }

    [[nodiscard]] std::string points(const std::vector<Point>& ps) const {
        std::string out;
        for (const auto& p : ps) {
            if (!out.empty()) out += ' ';
            out += point(p);
        }
        return out;
    }

    [[nodiscard]] std::string body(const TermBody& b) const {
        return std::visit(
            [&](const auto& v) -> std::string {
                using T = std::decay_t<decltype(v)>;
                if constexpr (std::is_same_v<T, PointsBody>) {
                    return points(v.points);
                } else if constexpr (std::is_same_v<T, SingletonBody>) {
                    return atom(v.value);
                } else if constexpr (std::is_same_v<T, ShapeBody>) {
                    std::string out = v.kind.text;
                    for (const auto& p : v.params) out += ' ' + atom(p);
                    if (!v.points.empty()) out += ' ' + points(v.points);
                    return out;
                } else if constexpr (std::is_same_v<T, FunctionBody>) {
                    return v.keyword.text + " " + v.text;
                } else {
                    return std::string(slice(v.expr.span));
                }
            },
            b);
    }

    [[nodiscard]] std::string weight(const Weight& w) const {
        if (w.number) return number(*w.number);
        if (w.variable) return w.variable->text;
        return std::string(slice(w.span));
    }

    [[nodiscard]] std::string setting(const Setting& s) const {
        std::string out = upper(s.keyword.text) + " : ";
        // IEC values (`cog`, `min`) are keywords: upper case; CamelCase fuzzylite names stay as written
        for (std::size_t i = 0; i < s.values.size(); ++i) {
            const auto& v = s.values[i].text;
            out += (i ? " | " : "") + (v == lower(v) || v == upper(v) ? upper(v) : v);
        }
        if (s.number) out += ' ' + number(*s.number);
        return out + ";";
    }

    [[nodiscard]] std::string range(const RangeDecl& r) const {
        return "RANGE := (" + number(r.low) + " .. " + number(r.high) + ");";
    }

    [[nodiscard]] std::string proposition(const Proposition& p) const {
        std::string out = p.variable.text;
        if (!p.term) return out;
        out += " IS";
        if (p.is_not) out += " NOT";
        for (const auto& h : p.hedges) out += ' ' + lower(h.text);
        return out + ' ' + p.term->text;
    }

    [[nodiscard]] std::string condition(const Condition& c) const {
        std::string out;
        for (std::size_t i = 0; i < c.operands.size(); ++i) {
            if (i > 0) out += c.connectives[i - 1] == Connective::conjunction ? " AND " : " OR ";
            const auto& o = c.operands[i];
            for (std::uint32_t n = 0; n < o.negations; ++n) out += "NOT ";
            if (o.proposition) out += proposition(*o.proposition);
            else if (!o.group.empty()) out.append("(").append(condition(o.group.front())).append(")");
        }
        return out;
    }

    [[nodiscard]] std::string conclusion(const Conclusion& c) const {
        std::string out = c.variable.text;
        if (c.term) {
            out += " IS";
            for (const auto& h : c.hedges) out += ' ' + lower(h.text);
            out += ' ' + c.term->text;
        }
        if (c.weight) out += " WITH " + weight(*c.weight);
        return out;
    }

    // --- statements ----------------------------------------------------------------------------

    void function_block(const FunctionBlock& fb) {
        const auto header_end = fb.name ? fb.name->span.end : fb.span.begin + 14;
        line(fb.name ? "FUNCTION_BLOCK " + fb.name->text : "FUNCTION_BLOCK", fb.span.begin, header_end, true);
        blank();
        // the blocks of a FUNCTION_BLOCK are not indented (the IEC examples, rules/*.fcl)
        for (const auto& item : fb.items) {
            std::visit([&](const auto& v) { block_item(v); }, item);
            blank();
        }
        ++depth_; // end_line closes one level
        end_line("END_FUNCTION_BLOCK", fb.span);
    }

    void block_item(const VarBlock& vb) {
        const char* keyword = vb.section == VarSection::input ? "VAR_INPUT"
                              : vb.section == VarSection::output ? "VAR_OUTPUT"
                                                                 : "VAR";
        line(keyword, vb.span.begin, vb.keyword.span.end);
        ++depth_;
        std::size_t width = 0;
        for (const auto& d : vb.declarations) {
            std::string names;
            for (const auto& n : d.names) names += (names.empty() ? "" : ", ") + n.text;
            width = std::max(width, names.size());
        }
        for (const auto& d : vb.declarations) {
            std::string names;
            for (const auto& n : d.names) names += (names.empty() ? "" : ", ") + n.text;
            std::string text = pad(names, width) + " : " + upper(d.type.text);
            if (d.initial) text += " := " + number(*d.initial);
            text += ';';
            const auto decl_end = d.range ? d.range->span.begin : d.span.end;
            line(text, d.span.begin, decl_end);
            if (d.range) line(range(*d.range), d.range->span.begin, d.range->span.end);
        }
        end_line("END_VAR", vb.span);
    }

    template <typename Items>
    std::size_t term_width(const Items& items) const {
        std::size_t width = 0;
        for (const auto& item : items)
            if (const auto* t = std::get_if<TermDecl>(&item)) width = std::max(width, t->name.text.size());
        return width;
    }

    void item(const TermDecl& t, std::size_t width) {
        line("TERM " + pad(t.name.text, width) + " := " + body(t.body) + ";", t.span.begin, t.span.end);
    }
    void item(const RangeDecl& r, std::size_t) { line(range(r), r.span.begin, r.span.end); }
    void item(const Setting& s, std::size_t) { line(setting(s), s.span.begin, s.span.end); }
    void item(const DefaultDecl& d, std::size_t) {
        std::string text = "DEFAULT := ";
        if (d.value) text += number(*d.value) + (d.no_change ? " | NC" : "");
        else text += "NC";
        line(text + ";", d.span.begin, d.span.end);
    }

    void block_item(const FuzzifyBlock& b) { variable_block(b, "FUZZIFY"); }
    void block_item(const DefuzzifyBlock& b) { variable_block(b, "DEFUZZIFY"); }

    /// FUZZIFY or DEFUZZIFY: the keyword and variable, the items, the end keyword.
    template <class Block>
    void variable_block(const Block& b, const std::string& keyword) {
        line(keyword + " " + b.variable.text, b.span.begin, b.variable.span.end);
        ++depth_;
        const auto width = term_width(b.items);
        for (const auto& i : b.items) std::visit([&](const auto& v) { item(v, width); }, i);
        end_line("END_" + keyword, b.span);
    }

    void rule_item(const Setting& s) { line(setting(s), s.span.begin, s.span.end); }

    void rule_item(const Rule& r) {
        std::string text = "RULE ";
        if (r.label) text += r.label->text + " ";
        text += ": IF " + condition(r.condition) + " THEN ";
        for (std::size_t i = 0; i < r.conclusions.size(); ++i) text += (i ? ", " : "") + conclusion(r.conclusions[i]);
        if (r.weight) text += " WITH " + weight(*r.weight);
        line(text + ";", r.span.begin, r.span.end);
    }

    void rule_item(const RuleTable& t) {
        std::string head = "RULETABLE ";
        if (t.label) head += t.label->text + " : ";
        head += "IF " + t.row_variable.text + (t.connective == Connective::conjunction ? " AND " : " OR ")
                + t.column_variable.text + " THEN " + t.output.text;
        if (t.weight) head += " WITH " + weight(*t.weight);
        const auto head_end = t.weight ? t.weight->span.end : t.output.span.end;
        line(head, t.span.begin, head_end);
        // columns: the row labels ("N  :") then one column per term, each as wide as its widest cell
        std::size_t label_width = 0;
        for (const auto& row : t.rows) label_width = std::max(label_width, row.term.text.size());
        std::size_t columns = t.column_terms.size();
        for (const auto& row : t.rows) columns = std::max(columns, row.cells.size());
        std::vector<std::size_t> widths(columns, 1);
        for (std::size_t c = 0; c < t.column_terms.size(); ++c) widths[c] = std::max(widths[c], t.column_terms[c].text.size());
        for (const auto& row : t.rows)
            for (std::size_t c = 0; c < row.cells.size(); ++c)
                widths[c] = std::max(widths[c], row.cells[c] ? row.cells[c]->text.size() : std::size_t{1});
        const auto join = [&](const std::vector<std::string>& cells) {
            std::string out;
            for (std::size_t c = 0; c < cells.size(); ++c) {
                if (c + 1 < cells.size()) out += pad(cells[c], widths[c] + 2);
                else out += cells[c];
            }
            return out;
        };
        ++depth_;
        std::vector<std::string> header;
        for (const auto& term : t.column_terms) header.push_back(term.text);
        const auto header_begin = t.column_terms.empty() ? head_end : t.column_terms.front().span.begin;
        const auto header_end = t.column_terms.empty() ? head_end : t.column_terms.back().span.end;
        line(std::string(label_width + 4, ' ') + join(header), header_begin, header_end);
        for (const auto& row : t.rows) {
            std::vector<std::string> cells;
            for (const auto& cell : row.cells) cells.push_back(cell ? cell->text : "-");
            std::string text = pad(row.term.text, label_width) + " :";
            if (!cells.empty()) text += "  " + join(cells);
            line(text, row.span.begin, row.span.end);
        }
        end_line("END_RULETABLE", t.span);
    }

    void block_item(const RuleBlock& b) {
        line(b.name ? "RULEBLOCK " + b.name->text : "RULEBLOCK", b.span.begin,
             b.name ? b.name->span.end : b.span.begin + 9);
        ++depth_;
        for (const auto& i : b.items) std::visit([&](const auto& v) { rule_item(v); }, i);
        end_line("END_RULEBLOCK", b.span);
    }

    void block_item(const OptionBlock& o) {
        // opaque: copied as written (its comments are part of it)
        flush_comments(o.span.begin);
        std::string text(slice(o.span));
        while (!text.empty() && std::isspace(static_cast<unsigned char>(text.back()))) text.pop_back();
        out_ += indent() + text + '\n';
        while (next_comment_ < comments_.size() && comments_[next_comment_].span.begin < o.span.end) ++next_comment_;
    }
};

} // namespace

std::string format_fcl(const syntax::Document& document, const SourceFile& file) {
    return Formatter(document, file).run();
}

} // namespace fuzzy::io
