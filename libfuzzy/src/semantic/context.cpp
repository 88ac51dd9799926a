// SPDX-License-Identifier: MIT
#include "semantic/context.hpp"

#include <fmt/format.h>

#include <cctype>
#include <cmath>

namespace fuzzy::semantic::detail {

bool iequals(std::string_view a, std::string_view b) noexcept {
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i) {
        if (std::tolower(static_cast<unsigned char>(a[i])) != std::tolower(static_cast<unsigned char>(b[i])))
            return false;
    }
    return true;
}

std::string to_lower(std::string_view s) {
    std::string out(s);
    for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return out;
}

std::string number_text(double value) {
    if (std::isnan(value)) return "nan";
    if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
    return fmt::format("{}", value);
}

void Context::report(Diagnostic diagnostic) {
    if (diagnostic.severity == Severity::error) ++errors_;
    sink_.report(std::move(diagnostic));
}

void Context::lint(Diagnostic diagnostic) {
    if (options_.lint) report(std::move(diagnostic));
}

void Context::error(DiagId id, SourceSpan span, std::string message) {
    report(make_diagnostic(id, span, std::move(message)));
}

void Context::warning(DiagId id, SourceSpan span, std::string message) {
    report(make_diagnostic(id, span, std::move(message)));
}

const model::Variable* EngineState::find(std::string_view name) const {
    auto it = by_name.find(std::string(name));
    return it == by_name.end() ? nullptr : &engine.variables[it->second];
}

model::VariableId EngineState::find_id(std::string_view name) const {
    auto it = by_name.find(std::string(name));
    return it == by_name.end() ? model::VariableId::none : static_cast<model::VariableId>(it->second);
}

std::vector<std::string> EngineState::variable_names() const {
    std::vector<std::string> out;
    out.reserve(engine.variables.size());
    for (const auto& v : engine.variables) out.push_back(v.name);
    return out;
}

SourceSpan EngineState::declaration_of(std::string_view name) const {
    const model::Variable* v = find(name);
    return v ? v->name_span : SourceSpan{};
}

std::optional<model::TermId> find_term(const model::Variable& v, std::string_view name) {
    for (std::size_t i = 0; i < v.terms.size(); ++i) {
        if (v.terms[i].name == name) return static_cast<model::TermId>(i);
    }
    return std::nullopt;
}

std::vector<std::string> term_names(const model::Variable& v) {
    std::vector<std::string> out;
    out.reserve(v.terms.size());
    for (const auto& t : v.terms) out.push_back(t.name);
    return out;
}

} // namespace fuzzy::semantic::detail
