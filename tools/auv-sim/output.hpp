// SPDX-License-Identifier: MIT
#pragma once

#include "mission.hpp"

#include <filesystem>
#include <string>

namespace auv_sim {

/// DIR/log.csv: one row per control period, units in the header names.
[[nodiscard]] bool write_log_csv(const std::filesystem::path& file, const auv::SimulationResult& result, std::string& error);
/// The metrics as a JSON object (summary.json and the sweep table share it).
[[nodiscard]] std::string metrics_json(const Mission& mission, const RunOutcome& outcome, int indent = 2);
/// DIR/trajectory.svg (paper Fig. 9), DIR/pitch_fin.svg and DIR/arbiter.svg.
[[nodiscard]] bool write_plots(const std::filesystem::path& dir, const Mission& mission, const RunOutcome& outcome,
                               std::string& error);
[[nodiscard]] bool write_text(const std::filesystem::path& file, const std::string& text, std::string& error);

} // namespace auv_sim
