// SPDX-License-Identifier: MIT
#pragma once

// What check() made of a document, and what it reported, with the look-ups the tests use.

#include <fuzzy/diagnostic.hpp>
#include <fuzzy/semantic/check.hpp>
#include <fuzzy/syntax/ast.hpp>

#include <algorithm>
#include <optional>
#include <string>
#include <vector>

namespace fuzzy::test {

struct Checked {
    DiagnosticBag bag;
    std::optional<model::Library> library;

    [[nodiscard]] std::size_t count(DiagId id) const {
        return static_cast<std::size_t>(std::count_if(bag.diagnostics().begin(), bag.diagnostics().end(),
                                                      [id](const Diagnostic& d) { return d.id == id; }));
    }
    [[nodiscard]] const Diagnostic* first(DiagId id) const {
        for (const auto& d : bag.diagnostics())
            if (d.id == id) return &d;
        return nullptr;
    }
    [[nodiscard]] std::vector<const Diagnostic*> all(DiagId id) const {
        std::vector<const Diagnostic*> out;
        for (const auto& d : bag.diagnostics())
            if (d.id == id) out.push_back(&d);
        return out;
    }
    [[nodiscard]] const model::Engine& engine() const { return library->engines.at(0); }
    /// One line per diagnostic, `name: message`, for failure messages.
    [[nodiscard]] std::string dump() const {
        std::string out;
        for (const auto& d : bag.diagnostics()) out += std::string(diag_name(d.id)) + ": " + d.message + "\n";
        return out;
    }
};

/// check() on `doc` in `dialect`, into `checked` (its bag keeps what came before).
inline void check_into(Checked& checked, const syntax::Document& doc, model::Dialect dialect, bool lint = true) {
    semantic::CheckOptions options;
    options.dialect = dialect;
    options.lint = lint;
    checked.library = semantic::check(doc, checked.bag, options);
}

} // namespace fuzzy::test
