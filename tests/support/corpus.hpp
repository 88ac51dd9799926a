// SPDX-License-Identifier: MIT
#pragma once

// The rule files the corpus tests walk: one listing for every suite, so that they all see the same
// files in the same order. FUZZY_SHARED_DIR is a compile definition of every test (tests/CMakeLists.txt).

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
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

/// A fuzzylite `.fld` dataset: a header of variable names, then one row of numbers per line
/// (rows whose field count differs from the header's are skipped).
struct Dataset {
    std::vector<std::string> columns;
    std::vector<std::vector<double>> rows;
};

inline Dataset read_fld(const std::filesystem::path& path) {
    Dataset data;
    std::ifstream in(path);
    std::string line;
    std::getline(in, line);
    std::istringstream header(line);
    for (std::string name; header >> name;) data.columns.push_back(name);
    while (std::getline(in, line)) {
        std::istringstream fields(line);
        std::vector<double> row;
        for (std::string f; fields >> f;) row.push_back(std::strtod(f.c_str(), nullptr));
        if (row.size() == data.columns.size()) data.rows.push_back(std::move(row));
    }
    return data;
}

} // namespace fuzzy::test
