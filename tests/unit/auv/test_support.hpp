// SPDX-License-Identifier: MIT
#pragma once

#include <auv/vehicle.hpp>

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

namespace auv::test {

inline VehicleParams load_remus() {
    std::string error;
    const std::filesystem::path file = std::filesystem::path(FUZZY_SOURCE_DIR) / "libauv" / "data" / "remus100.json";
    std::optional<VehicleParams> p = load_vehicle_params(file, error);
    EXPECT_TRUE(p.has_value()) << error;
    return p.value_or(VehicleParams{});
}

} // namespace auv::test
