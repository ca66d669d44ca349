// The results of direct-dynamics runs: `gaitlab replay`'s directory
// (replay.csv, deviation.csv, events.csv, replay.json) and `gaitlab
// simulate`'s files (OUT.csv, its events, OUT.json), with the JSON of their
// settings and outcomes.
#pragma once

#include <filesystem>

#include "integrators/replay.hpp"
#include "io/json_file.hpp"
#include "io/result_record.hpp"

namespace gaitlab {

// event,t,th1..th6,thd1..thd6: one row per event, in the order they happened.
void write_events_csv(const std::filesystem::path& path, const std::vector<Event>& events);

// t, dth1..dth6 (deg), hip_dx, hip_dy, ankle_dx, ankle_dy (m), max_dth (deg).
void write_deviation_csv(const std::filesystem::path& path, const ReplayDeviation& deviation);

Json integrator_settings_json(const IntegratorSettings& s);
Json event_settings_json(const EventSettings& s);
// {"input": {kind, sample_rate_hz, interpolation}, "output_points",
//  "integrator", "events"}
Json replay_settings_json(const ReplaySettings& s);  // "feedback" only when a loop runs
Json feedback_settings_json(const FeedbackSettings& f);
Json feedback_summary_json(const FeedbackSummary& f);
Json simulation_json(const SimulationResult& r);  // status, message, stats, events
// The floor's two exact-input replays: {"factor", "at_settings": {rtol, atol,
// final_deg, max_deg}, "tightened": {...}}.
Json numerical_floor_json(const NumericalFloor& floor, const IntegratorSettings& settings);
Json replay_json(const ReplayResult& r);  // {"simulation", "deviation"}

// OUT/{replay.csv, deviation.csv, events.csv, replay.json}; the record gets
// the replay's settings, and replay.json the floor and `integration_error`
// (rad: this run against the same at rtol/100).
void write_replay_result(const std::filesystem::path& out, ResultRecord record,
                         const FiveLinkModel& model, const ReplayResult& result,
                         const ReplaySettings& settings, double plan_tf,
                         const NumericalFloor& floor, double integration_error);

// The trajectory at `out`, the events at `events`, and the record (with
// `settings`) and the outcome at `record_file` (each may be a temporary of
// a ResultFiles set: `out_name` is the trajectory's final name, and
// `events_name` the events file's as the record names it). The record
// lists both files with their hashes (OutputFile, io/result_record.hpp).
void write_simulation_result(const std::filesystem::path& out, const std::filesystem::path& events,
                             const std::filesystem::path& record_file,
                             const std::filesystem::path& out_name, const std::string& events_name,
                             ResultRecord record, const FiveLinkModel& model,
                             const SimulationResult& result, Json settings);

}  // namespace gaitlab
