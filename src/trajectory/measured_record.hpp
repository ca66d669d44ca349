// A recording of a planned step as motion capture would take it: joint
// angles sampled at t = i / fs on a clock that runs from before the step
// starts to after it ends, so that a filter's ends fall outside the step.
// Before t = 0 the model stands at rest in the plan's first pose (exact for
// the first step, which starts at rest). After touchdown the record follows
// the periodic continuation when the plan has one, relabelled to the first
// step's segments (at touchdown the legs swap roles: model/leg_swap.hpp).
// A plan without one ends its record at touchdown: its own quintic + Fourier
// functions evaluated past tf leave any motion a body makes within 0.1 s
// (the default plan's angles pass 7 rad by tf + 0.2 s), and a made-up next
// step would be an instrument of its own (docs/studies.md, "The measured
// record"). Likewise a plan that does not start at rest gets no margin
// before.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "model/types.hpp"
#include "trajectory/planned_motion.hpp"

namespace gaitlab {

struct RecordMargins {
  double before = 0.3;  // s recorded before t = 0
  double after = 0.3;   // s recorded after touchdown
};

struct MeasuredRecord {
  double rate = 0;             // Hz
  std::vector<double> t;       // s, i / rate
  std::vector<Vector5> q;      // rad, in the first step's coordinates
  std::size_t step_begin = 0;  // the samples with 0 <= t <= tf:
  std::size_t step_end = 0;    //   [step_begin, step_end)
  std::string before_source;   // "rest" or "none"
  std::string after_source;    // "continuation" or "none"
};

// `continuation` (may be null): the steady step that follows touchdown, in
// its own (leg-swapped) coordinates, repeated as often as the margin needs.
// Throws std::invalid_argument for a rate that is not positive and finite,
// negative margins, or more than `max_samples` samples.
MeasuredRecord measured_record(const PlannedMotion& plan, const PlannedMotion* continuation,
                               double rate, const RecordMargins& margins,
                               std::size_t max_samples = 10'000'000);

}  // namespace gaitlab
