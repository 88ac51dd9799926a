// SPDX-License-Identifier: MIT
#pragma once

#include <fuzzy/source.hpp>

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace fuzzy {

enum class Severity : std::uint8_t { note, warning, error };

/// Every diagnostic the library can emit; the catalogue is diagnostic_kinds.def.
enum class DiagId : std::uint16_t {
#define FUZZY_DIAG(id, severity, name) id,
#include <fuzzy/diagnostic_kinds.def>
#undef FUZZY_DIAG
    count_
};

/// The stable name shown in brackets, e.g. "unknown-term".
[[nodiscard]] std::string_view diag_name(DiagId id) noexcept;
[[nodiscard]] Severity diag_default_severity(DiagId id) noexcept;
/// Looks a diagnostic up by its stable name; nullopt when there is none.
[[nodiscard]] std::optional<DiagId> diag_from_name(std::string_view name) noexcept;

struct Note {
    SourceSpan span;
    std::string message;
};

struct FixIt {
    SourceSpan span;
    std::string replacement;
};

struct Diagnostic {
    DiagId id = DiagId::syntax_error;
    Severity severity = Severity::error;
    SourceSpan span;
    std::string message;
    std::vector<Note> notes;
    std::optional<FixIt> fix;
    /// A consequence of an earlier error; the renderer hides it when a primary error exists.
    bool follow_on = false;
};

/// Builds a diagnostic with the catalogue's default severity.
[[nodiscard]] Diagnostic make_diagnostic(DiagId id, SourceSpan span, std::string message);

/// Where every stage reports user mistakes. Stages keep going after reporting.
class DiagnosticSink {
public:
    virtual ~DiagnosticSink() = default;
    virtual void report(Diagnostic diagnostic) = 0;
};

/// A sink that keeps every diagnostic in order.
class DiagnosticBag final : public DiagnosticSink {
public:
    void report(Diagnostic diagnostic) override;
    [[nodiscard]] const std::vector<Diagnostic>& diagnostics() const noexcept { return items_; }
    [[nodiscard]] std::size_t error_count() const noexcept { return errors_; }
    [[nodiscard]] std::size_t warning_count() const noexcept;
    [[nodiscard]] bool has_errors() const noexcept { return errors_ > 0; }
    [[nodiscard]] bool empty() const noexcept { return items_.empty(); }
    void clear() noexcept {
        items_.clear();
        errors_ = 0;
    }

private:
    std::vector<Diagnostic> items_;
    std::size_t errors_ = 0;
};

/// Edit distance (optimal string alignment) for "did you mean" suggestions.
[[nodiscard]] std::size_t edit_distance(std::string_view a, std::string_view b);
/// The closest candidate within max(2, size/3) edits, or nullopt. Case-insensitive ties win.
[[nodiscard]] std::optional<std::string> closest_match(std::string_view word,
                                                       const std::vector<std::string>& candidates);

} // namespace fuzzy
