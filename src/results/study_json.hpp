// A study's study.json: the record with the study as resolved, the plan's
// duration, the scales the levels multiply, the measured record, the
// floors and the run; and the parts of it other result files share.
#pragma once

#include "experiments/study.hpp"
#include "experiments/study_floors.hpp"
#include "experiments/study_run.hpp"
#include "io/json_file.hpp"
#include "io/result_record.hpp"

namespace gaitlab {

// The study definition as JSON (the record's settings; `gaitlab merge`
// compares the parts' for equality).
Json study_json(const StudyDefinition& study);
// The part of a definition the merge needs back (levels, trials, the arms'
// names and sides: what sorting and summarizing need).
StudyDefinition study_definition_from_json(const Json& study);

// study.json's "floors": "integration" (with a direct arm), "unperturbed"
// (per arm) and "trials" (per direct arm, with the level).
Json study_floors_json(const StudyFloors& floors, const StudyDefinition& study);
// One trial's floor for a result file: trial 0, its rtol and atol, both
// runs' steps and floor_deg.
Json trial_floor_json(const StudyContext::TrialFloor& floor);

// The whole of study.json; the record's settings become the study's and
// the run's (threads, shard).
Json study_result_json(ResultRecord record, const StudyContext& context, const RunSettings& run,
                       const StudyOutcome& outcome);

}  // namespace gaitlab
