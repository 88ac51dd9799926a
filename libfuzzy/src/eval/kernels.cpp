// SPDX-License-Identifier: MIT
#include "eval/kernels.hpp"

namespace fuzzy::eval {

std::size_t kernel_scratch_size(const std::vector<model::Term>& terms, std::size_t activated, std::uint32_t resolution) {
    (void)activated;
    (void)resolution;
    return scratch_size(std::span<const model::Term>(terms.data(), terms.size()));
}

} // namespace fuzzy::eval
