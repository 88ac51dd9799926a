// SPDX-License-Identifier: MIT
#include <fuzzy/model/engine.hpp>

namespace fuzzy::model {

std::optional<VariableId> Engine::find_variable(std::string_view name) const noexcept {
    for (std::size_t i = 0; i < variables.size(); ++i)
        if (variables[i].name == name) return static_cast<VariableId>(i);
    return std::nullopt;
}

const Engine* Library::find(std::string_view name) const noexcept {
    for (const auto& e : engines)
        if (e.name == name) return &e;
    return nullptr;
}

} // namespace fuzzy::model
