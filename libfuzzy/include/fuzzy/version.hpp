// SPDX-License-Identifier: MIT
#pragma once

#include <string_view>

namespace fuzzy {

inline constexpr int version_major = 0;
inline constexpr int version_minor = 1;
inline constexpr int version_patch = 0;
inline constexpr std::string_view version_string = "0.1.0";

} // namespace fuzzy
