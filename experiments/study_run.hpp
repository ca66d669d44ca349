// A study run: its trials handed on in the study's order as they finish,
// and what the study reports beside them (the summary, with linear = on
// the linear theory's prediction, and the floors). The writer of its
// directory is src/results/study_directory.hpp.
#pragma once

#include <cstddef>
#include <functional>
#include <vector>

#include "experiments/linear_prediction.hpp"
#include "experiments/study_floors.hpp"
#include "experiments/study_runner.hpp"
#include "experiments/study_summary.hpp"

namespace gaitlab {

struct StudyOutcome {
  std::size_t trials = 0;
  double seconds = 0;  // running the trials, and handing them on
  // The measured rows (study_summary.hpp), then with linear = on each
  // direct arm's predicted rows: linear_exceeds_1deg (rate: the largest
  // share of draws at or above 1 deg; median: the predicted median's first
  // crossing of 1 deg) and linear_deviation_deg_at_*pct_tf (median, p95).
  std::vector<SummaryRow> summary;
  std::vector<ArmPrediction> predictions;  // linear = on
  StudyFloors floors;
};

using StudyRecordSink = std::function<void(const TrialRecord&)>;

// Runs the study's shard (stream_trials) and hands each record to `sink` as
// it finishes, in the study's order; the summary is built beside them, so
// that memory does not grow with the number of trials.
StudyOutcome run_study(const StudyContext& context, const RunSettings& run,
                       const StudyRecordSink& sink);

// The same outcome of records already run (run_trials, in the study's
// order), each handed to `sink` in turn; `seconds` is their run's.
StudyOutcome study_outcome(const StudyContext& context, const std::vector<TrialRecord>& records,
                           double seconds, const StudyRecordSink& sink);

}  // namespace gaitlab
