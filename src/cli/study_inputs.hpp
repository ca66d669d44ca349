// What `gaitlab study` and `gaitlab gain-scan` share: a study file, where its
// result goes, the command line's overrides of its trials and plan, and the
// plan resolved and recorded as an input.
#pragma once

#include <filesystem>
#include <string>

#include "io/plan_file.hpp"
#include "io/result_directory.hpp"
#include "io/result_record.hpp"
#include "options/option_values.hpp"
#include "options/study_file.hpp"

namespace gaitlab::cli {

// A command's options under `caption`: file, out, plan, trials
// (`trials_help`), threads; the command may add its own after them.
po::options_description study_file_options(const std::string& caption, const std::string& file_help,
                                           const std::string& trials_help);

struct StudyRun {
  std::filesystem::path file;
  std::filesystem::path out;  // --out, else results/ and the file's stem
  StudyOverrides overrides;
};
StudyRun study_run_from(const po::variables_map& vm);

// The study's plan (its directory's, or solved first into the set), added
// to record.inputs with its content hash and final path.
PlanFile resolve_study_plan(const PlanSource& source, const ResultDirectory& set,
                            ResultRecord& record);

}  // namespace gaitlab::cli
