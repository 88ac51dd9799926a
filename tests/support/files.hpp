// SPDX-License-Identifier: MIT
#pragma once

// Reading a whole file in a test.

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace fuzzy::test {

/// The bytes of the file at `path` ("" when it cannot be read).
inline std::string read_file(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

} // namespace fuzzy::test
