// SPDX-License-Identifier: MIT
#include <fuzzy/source.hpp>

#include <algorithm>
#include <fstream>
#include <iterator>
#include <sstream>

namespace fuzzy {

SourceSpan SourceSpan::merge(const SourceSpan& other) const noexcept {
    if (!is_valid()) return other;
    if (!other.is_valid()) return *this;
    return {file, std::min(begin, other.begin), std::max(end, other.end)};
}

SourceFile::SourceFile(FileId id, std::string path, std::string text)
    : id_(id), path_(std::move(path)), text_(std::move(text)) {
    line_starts_.push_back(0);
    for (std::uint32_t i = 0; i < text_.size(); ++i) {
        if (text_[i] == '\n') line_starts_.push_back(i + 1);
    }
}

LineColumn SourceFile::line_column(std::uint32_t offset) const noexcept {
    offset = std::min<std::uint32_t>(offset, static_cast<std::uint32_t>(text_.size()));
    const auto it = std::upper_bound(line_starts_.begin(), line_starts_.end(), offset);
    const auto line = static_cast<std::uint32_t>(it - line_starts_.begin());
    return {line, offset - line_starts_[line - 1] + 1};
}

std::string_view SourceFile::line_text(std::uint32_t line) const noexcept {
    if (line == 0 || line > line_starts_.size()) return {};
    const std::uint32_t begin = line_starts_[line - 1];
    std::uint32_t end = line < line_starts_.size() ? line_starts_[line] : static_cast<std::uint32_t>(text_.size());
    while (end > begin && (text_[end - 1] == '\n' || text_[end - 1] == '\r')) --end;
    return std::string_view(text_).substr(begin, end - begin);
}

std::string_view SourceFile::slice(const SourceSpan& span) const noexcept {
    if (span.begin >= text_.size()) return {};
    return std::string_view(text_).substr(span.begin, std::min<std::size_t>(span.size(), text_.size() - span.begin));
}

const SourceFile& SourceManager::add(std::string path, std::string text) {
    const auto id = static_cast<FileId>(files_.size());
    files_.push_back(std::make_unique<SourceFile>(id, std::move(path), std::move(text)));
    return *files_.back();
}

const SourceFile* SourceManager::load(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) return nullptr;
    std::ostringstream text;
    text << in.rdbuf();
    if (in.bad()) return nullptr;
    return &add(path, std::move(text).str());
}

const SourceFile* SourceManager::get(FileId id) const noexcept {
    const auto i = static_cast<std::size_t>(id);
    return i < files_.size() ? files_[i].get() : nullptr;
}

} // namespace fuzzy
