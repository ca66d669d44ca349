// What the instruments alone do in a study, its floors (study.json's
// "floors"): each arm unperturbed; with a direct arm, the exact-input
// replay of the plan against 100x tighter tolerances, and each direct
// arm's trial 0 at the first level above 0 against the same trial at 1/100
// of its tolerances (the floor of a perturbed trial, open or closed loop,
// at the tolerance the arm integrates at).
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "experiments/trial.hpp"
#include "integrators/replay.hpp"

namespace gaitlab {

struct StudyFloors {
  std::vector<TrialRecord> unperturbed;       // per arm, in the study's order
  std::optional<NumericalFloor> integration;  // with a direct arm
  struct Trials {
    double level = 0;                                                    // the first level above 0
    std::vector<std::pair<std::string, StudyContext::TrialFloor>> arms;  // direct arms, by name
  };
  std::optional<Trials> trials;  // with a direct arm and a level above 0
};

StudyFloors study_floors(const StudyContext& context);

}  // namespace gaitlab
