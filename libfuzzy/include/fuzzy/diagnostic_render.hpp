// SPDX-License-Identifier: MIT
#pragma once

#include <fuzzy/diagnostic.hpp>

#include <iosfwd>
#include <string>

namespace fuzzy {

struct RenderOptions {
    bool show_source_line = true; ///< the quoted line and the caret under the span
    bool hide_follow_on = true;   ///< drop follow-on diagnostics once a primary error exists
};

/// GCC/Clang form: `FILE:LINE:COL: error: message [name]`, then the source line and a caret.
void render_text(std::ostream& out, const std::vector<Diagnostic>& diagnostics,
                 const SourceManager& sources, const RenderOptions& options = {});
/// One JSON array of objects {file, line, column, end_line, end_column, severity, code, message, notes}.
[[nodiscard]] std::string render_json(const std::vector<Diagnostic>& diagnostics,
                                      const SourceManager& sources);

} // namespace fuzzy
