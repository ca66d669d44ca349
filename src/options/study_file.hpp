// A study file (docs/studies.md) as a library type: its [study] section (the
// plan, the levels, trials and seed, the measured record's margins, the
// direct side's replay settings: the options of `gaitlab replay`) and one
// [arm.NAME] section per arm, loaded into a StudyDefinition and validated
// once. Every error names the file, the section and, for a bad value, the
// key (FileError: exit status 1 at the command line).
#pragma once

#include <filesystem>
#include <optional>

#include "experiments/gain_scan.hpp"
#include "experiments/study.hpp"
#include "options/ini_sections.hpp"
#include "options/option_values.hpp"

namespace gaitlab {

// Where a study's plan comes from: a `gaitlab optimize` directory, or the
// optimizer's default problem solved at a speed first.
struct PlanSource {
  std::optional<std::filesystem::path> directory;
  std::optional<double> speed;  // m/s
};

struct StudyFile {
  StudyDefinition study;
  PlanSource plan;
};

// What the command line may override: the trials per arm and level, and the
// plan (which replaces the file's plan or speed).
struct StudyOverrides {
  std::optional<int> trials;
  std::optional<std::filesystem::path> plan;
};

StudyFile load_study_file(const std::filesystem::path& file, const StudyOverrides& overrides = {});
// The same from sections read elsewhere (the Python module's dict): every
// error begins with ini.source(); a [study] without a name takes
// `default_name`.
StudyFile load_study(const IniSections& ini, const std::string& default_name,
                     const StudyOverrides& overrides = {});

// The sections' keys, for help texts and tests.
po::options_description study_section_options();
po::options_description study_arm_options();

// A gain scan's file (docs/feedback.md): a study file whose direct arms are
// the perturbations, plus a [scan] section (the law and its settings, the
// omegas and delays, the target rate, the bisection steps).
struct GainScanFile {
  StudyFile study;
  GainScanSettings scan;
};
GainScanFile load_gain_scan_file(const std::filesystem::path& file,
                                 const StudyOverrides& overrides = {});
po::options_description gain_scan_section_options();

}  // namespace gaitlab
