// SPDX-License-Identifier: MIT
#include <fuzzy/diagnostic.hpp>

#include <algorithm>
#include <array>
#include <cctype>

namespace fuzzy {
namespace {

struct Entry {
    std::string_view name;
    Severity severity;
};

constexpr std::array catalogue = {
#define FUZZY_DIAG(id, severity, name) Entry{name, Severity::severity},
#include <fuzzy/diagnostic_kinds.def>
#undef FUZZY_DIAG
};
static_assert(catalogue.size() == static_cast<std::size_t>(DiagId::count_));

char lower(char c) noexcept { return static_cast<char>(std::tolower(static_cast<unsigned char>(c))); }

} // namespace

std::string_view diag_name(DiagId id) noexcept { return catalogue[static_cast<std::size_t>(id)].name; }

Severity diag_default_severity(DiagId id) noexcept {
    return catalogue[static_cast<std::size_t>(id)].severity;
}

std::optional<DiagId> diag_from_name(std::string_view name) noexcept {
    for (std::size_t i = 0; i < catalogue.size(); ++i) {
        if (catalogue[i].name == name) return static_cast<DiagId>(i);
    }
    return std::nullopt;
}

Diagnostic make_diagnostic(DiagId id, SourceSpan span, std::string message) {
    Diagnostic d;
    d.id = id;
    d.severity = diag_default_severity(id);
    d.span = span;
    d.message = std::move(message);
    return d;
}

void DiagnosticBag::report(Diagnostic diagnostic) {
    if (diagnostic.severity == Severity::error) ++errors_;
    items_.push_back(std::move(diagnostic));
}

std::size_t DiagnosticBag::warning_count() const noexcept {
    return static_cast<std::size_t>(std::count_if(items_.begin(), items_.end(), [](const Diagnostic& d) {
        return d.severity == Severity::warning;
    }));
}

std::size_t edit_distance(std::string_view a, std::string_view b) {
    // Optimal string alignment distance: insertions, deletions, substitutions, adjacent swaps.
    const std::size_t n = a.size(), m = b.size();
    std::vector<std::size_t> prev2(m + 1), prev(m + 1), cur(m + 1);
    for (std::size_t j = 0; j <= m; ++j) prev[j] = j;
    for (std::size_t i = 1; i <= n; ++i) {
        cur[0] = i;
        for (std::size_t j = 1; j <= m; ++j) {
            const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
            cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + cost});
            if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
                cur[j] = std::min(cur[j], prev2[j - 2] + 1);
        }
        std::swap(prev2, prev);
        std::swap(prev, cur);
    }
    return prev[m];
}

std::optional<std::string> closest_match(std::string_view word, const std::vector<std::string>& candidates) {
    std::string folded_word(word);
    std::transform(folded_word.begin(), folded_word.end(), folded_word.begin(), lower);
    const std::size_t limit = std::max<std::size_t>(2, word.size() / 3);
    std::optional<std::string> best;
    std::size_t best_distance = limit + 1;
    for (const auto& candidate : candidates) {
        std::string folded(candidate);
        std::transform(folded.begin(), folded.end(), folded.begin(), lower);
        // A case-only difference is the best possible suggestion.
        const std::size_t d = folded == folded_word ? 0 : edit_distance(word, candidate);
        if (d < best_distance && candidate != word) {
            best_distance = d;
            best = candidate;
        }
    }
    return best;
}

} // namespace fuzzy
