// Files of a direct-dynamics run: the events table, the replay's deviation
// from its plan, and the JSON record of a simulation.
#pragma once

#include <filesystem>

#include "integrators/replay.hpp"
#include "io/json_file.hpp"

namespace gaitlab {

// event,t,th1..th6,thd1..thd6: one row per event, in the order they happened.
void write_events_csv(const std::filesystem::path& path, const std::vector<Event>& events);

// t, dth1..dth6 (deg), hip_dx, hip_dy, ankle_dx, ankle_dy (m), max_dth (deg).
void write_deviation_csv(const std::filesystem::path& path, const ReplayDeviation& deviation);

Json integrator_settings_json(const IntegratorSettings& s);
Json event_settings_json(const EventSettings& s);
Json simulation_json(const SimulationResult& r);  // status, message, stats, events
// The floor's two exact-input replays: {"factor", "at_settings": {rtol, atol,
// final_deg, max_deg}, "tightened": {...}}.
Json numerical_floor_json(const NumericalFloor& floor, const IntegratorSettings& settings);
Json replay_json(const ReplayResult& r, const ReplaySettings& s);

}  // namespace gaitlab
