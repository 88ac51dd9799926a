// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace fuzzy {

/// Identifies one SourceFile inside a SourceManager.
enum class FileId : std::uint32_t { none = 0xffffffffu };

/// A half-open byte range [begin, end) of one source file. Line and column are computed only
/// when a diagnostic is rendered.
struct SourceSpan {
    FileId file = FileId::none;
    std::uint32_t begin = 0;
    std::uint32_t end = 0;

    [[nodiscard]] static SourceSpan file_only(FileId id) noexcept { return {id, 0, 0}; }
    [[nodiscard]] bool is_valid() const noexcept { return file != FileId::none; }
    [[nodiscard]] std::uint32_t size() const noexcept { return end - begin; }
    /// The smallest span covering both (same file assumed).
    [[nodiscard]] SourceSpan merge(const SourceSpan& other) const noexcept;
    friend bool operator==(const SourceSpan&, const SourceSpan&) = default;
};

/// 1-based line and column (columns count bytes).
struct LineColumn {
    std::uint32_t line = 0;
    std::uint32_t column = 0;
};

/// The text of one rule file, with the offsets of its line starts.
class SourceFile {
public:
    SourceFile(FileId id, std::string path, std::string text);

    [[nodiscard]] FileId id() const noexcept { return id_; }
    [[nodiscard]] const std::string& path() const noexcept { return path_; }
    [[nodiscard]] const std::string& text() const noexcept { return text_; }
    [[nodiscard]] LineColumn line_column(std::uint32_t offset) const noexcept;
    /// The text of 1-based line `line`, without its line terminator.
    [[nodiscard]] std::string_view line_text(std::uint32_t line) const noexcept;
    [[nodiscard]] std::uint32_t line_count() const noexcept {
        return static_cast<std::uint32_t>(line_starts_.size());
    }
    [[nodiscard]] std::string_view slice(const SourceSpan& span) const noexcept;

private:
    FileId id_;
    std::string path_;
    std::string text_;
    std::vector<std::uint32_t> line_starts_;
};

/// Owns every SourceFile of a session; ids stay valid for the manager's lifetime.
class SourceManager {
public:
    /// Adds a file from memory. `path` is only used to name it in diagnostics.
    const SourceFile& add(std::string path, std::string text);
    /// Reads a file from disk; returns nullptr when it cannot be read.
    const SourceFile* load(const std::string& path);
    [[nodiscard]] const SourceFile* get(FileId id) const noexcept;

private:
    std::vector<std::unique_ptr<SourceFile>> files_;
};

} // namespace fuzzy
