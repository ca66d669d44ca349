#include "experiments/study_run.hpp"

#include <chrono>

namespace gaitlab {
namespace {

// Each arm's predicted rows (StudyOutcome::summary) from the predictions.
std::vector<SummaryRow> linear_rows(const StudyDefinition& study,
                                    const std::vector<ArmPrediction>& predictions) {
  std::vector<SummaryRow> rows;
  const auto draws = static_cast<std::size_t>(study.linear_settings.draws);
  for (const ArmPrediction& p : predictions) {
    for (const DeviationPrediction& d : p.levels) {
      SummaryRow exceeds{
          p.arm, StudySide::direct, d.level, "linear_exceeds_1deg", draws, {}, {}, {}, {}, {}, {}};
      exceeds.median = d.median_time_to_1deg;
      exceeds.rate = d.rate_exceeds_1deg;
      rows.push_back(exceeds);
      for (int percent : kFixedPercents) {
        const std::size_t i = percent_index(percent, study.replay.output_points);
        SummaryRow row{p.arm,   StudySide::direct,
                       d.level, "linear_" + at_percent(percent),
                       draws,   {},
                       {},      {},
                       {},      {},
                       {}};
        if (i < d.t.size()) {
          row.median = d.median[i];
          row.p95 = d.p95[i];
        }
        rows.push_back(row);
      }
    }
  }
  return rows;
}

// The outcome's parts after the trials: the prediction and the floors.
StudyOutcome finish(const StudyContext& context, SummaryBuilder& summary, std::size_t trials,
                    double seconds) {
  const StudyDefinition& study = context.study();
  StudyOutcome outcome{trials, seconds, summary.finish(), {}, {}};
  if (study.linear) {
    outcome.predictions = predict_direct_arms(context, study.linear_settings);
    const std::vector<SummaryRow> linear = linear_rows(study, outcome.predictions);
    outcome.summary.insert(outcome.summary.end(), linear.begin(), linear.end());
  }
  outcome.floors = study_floors(context);
  return outcome;
}

}  // namespace

StudyOutcome run_study(const StudyContext& context, const RunSettings& run,
                       const StudyRecordSink& sink) {
  const StudyDefinition& study = context.study();
  SummaryBuilder summary(study.linear ? &study : nullptr);
  const auto began = std::chrono::steady_clock::now();
  const std::size_t trials = stream_trials(context, run, [&](TrialRecord&& r) {
    sink(r);
    summary.add(r);
  });
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
  return finish(context, summary, trials, seconds);
}

StudyOutcome study_outcome(const StudyContext& context, const std::vector<TrialRecord>& records,
                           double seconds, const StudyRecordSink& sink) {
  const StudyDefinition& study = context.study();
  SummaryBuilder summary(study.linear ? &study : nullptr);
  for (const TrialRecord& r : records) {
    sink(r);
    summary.add(r);
  }
  return finish(context, summary, records.size(), seconds);
}

}  // namespace gaitlab
