// A study's result directory (or one shard's): trials.csv and
// deviation_curves.csv (results/trials_csv.hpp) streamed as the run hands
// on its records, then summary.csv, linear.csv (linear = on) and
// study.json from its outcome; and the plan a study solved for itself,
// written as `gaitlab optimize` writes one.
#pragma once

#include <filesystem>
#include <functional>

#include "experiments/study_plan.hpp"
#include "experiments/study_run.hpp"
#include "io/plan_file.hpp"
#include "io/result_record.hpp"

namespace gaitlab {

// `run` hands the study's records to its sink in the study's order and
// returns the outcome (experiments/study_run.hpp: run_study, or
// study_outcome for records in memory). Before it is called, a study whose
// files would not fit on out's disk is refused (std::invalid_argument:
// fewer trials, fewer output points or shards on other disks).
using StudyProducer = std::function<StudyOutcome(const StudyRecordSink&)>;
StudyOutcome write_study_directory(const std::filesystem::path& out, ResultRecord record,
                                   const StudyContext& context, const RunSettings& run,
                                   const StudyProducer& produce);

// OUT/plan with `record` (its command "study (plan)"), read back.
PlanFile write_study_plan(const std::filesystem::path& out, ResultRecord record,
                          const SolvedStudyPlan& plan);

}  // namespace gaitlab
