// SPDX-License-Identifier: MIT
#pragma once

// The rule files the corpus tests walk: one listing for every suite, so that they all see the same
// files in the same order. FUZZY_SHARED_DIR is a compile definition of every test (tests/CMakeLists.txt).

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

namespace fuzzy::test {

/// `FUZZY_SHARED_DIR/corpus`, or one of its subtrees (`"fuzzylite"`, `"jfuzzylogic"`).
inline std::filesystem::path corpus_dir(const std::string& subtree = {}) {
    const std::filesystem::path root = std::filesystem::path(FUZZY_SHARED_DIR) / "corpus";
    return subtree.empty() ? root : root / subtree;
}

/// Every regular file under `dir` (recursively unless told otherwise) whose extension is
/// `extension`, sorted; empty when `dir` does not exist.
inline std::vector<std::filesystem::path> files_under(const std::filesystem::path& dir, bool recursive = true,
                                                      const std::string& extension = ".fcl") {
    namespace fs = std::filesystem;
    std::vector<fs::path> files;
    if (!fs::is_directory(dir)) return files;
    auto take = [&](const fs::directory_entry& entry) {
        if (entry.is_regular_file() && entry.path().extension() == extension) files.push_back(entry.path());
    };
    if (recursive)
        for (const auto& entry : fs::recursive_directory_iterator(dir)) take(entry);
    else
        for (const auto& entry : fs::directory_iterator(dir)) take(entry);
    std::sort(files.begin(), files.end());
    return files;
}

/// Every `.fcl` of the corpus (both subtrees when `subtree` is empty), sorted.
inline std::vector<std::filesystem::path> corpus_files(const std::string& subtree = {}) {
    return files_under(corpus_dir(subtree));
}

/// The dialect a corpus file is written in: `jfuzzylogic` under jfuzzylogic/, else `fuzzylite`.
inline std::string corpus_dialect(const std::filesystem::path& file) {
    return file.string().find("/jfuzzylogic/") != std::string::npos ? "jfuzzylogic" : "fuzzylite";
}

} // namespace fuzzy::test
