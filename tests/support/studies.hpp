// Studies the tests build: one level (1 %) of `trials` trials on 100 Hz
// cubic torque samples, the arms added by each test.
#pragma once

#include <cstdint>

#include "experiments/study.hpp"

namespace gaitlab::test {

inline StudyDefinition sampled_study(int trials, std::uint64_t seed) {
  StudyDefinition s;
  s.levels = {0.01};
  s.trials = trials;
  s.seed = seed;
  s.replay.input = ReplayInput::sampled;
  return s;
}

}  // namespace gaitlab::test
