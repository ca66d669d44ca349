#include "trajectory/measured_record.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "model/leg_swap.hpp"

namespace gaitlab {

MeasuredRecord measured_record(const PlannedMotion& plan, const PlannedMotion* continuation,
                               double rate, const RecordMargins& margins, std::size_t max_samples) {
  if (!(rate > 0) || !std::isfinite(rate)) {
    throw std::invalid_argument("record: the sampling rate must be positive and finite");
  }
  if (!(margins.before >= 0) || !(margins.after >= 0) || !std::isfinite(margins.before) ||
      !std::isfinite(margins.after)) {
    throw std::invalid_argument("record: margins must be finite and not negative");
  }
  const double tf = plan.duration();
  const KinematicSample start = plan.at(0.0);
  const bool at_rest = start.qd.isZero(0.0);
  // Sample indices -first .. last; 1e-9 absorbs roundoff in tf * rate.
  const double first = at_rest ? std::floor(margins.before * rate + 1e-9) : 0;
  const double touchdown = std::floor(tf * rate + 1e-9);  // the step's last sample
  const double last = continuation ? std::floor((tf + margins.after) * rate + 1e-9) : touchdown;
  if (first + last + 1 > static_cast<double>(max_samples)) {
    throw std::invalid_argument("record: " + std::to_string(first + last + 1) +
                                " samples, more than the limit of " + std::to_string(max_samples));
  }
  MeasuredRecord r;
  r.rate = rate;
  r.before_source = first == 0 ? "none" : "rest";
  r.after_source = last == touchdown ? "none" : "continuation";
  const long n_first = static_cast<long>(first), n_last = static_cast<long>(last),
             n_touchdown = static_cast<long>(touchdown);
  r.step_begin = static_cast<std::size_t>(n_first);
  r.step_end = static_cast<std::size_t>(n_first + n_touchdown + 1);
  r.t.reserve(n_first + n_last + 1);
  r.q.reserve(n_first + n_last + 1);
  for (long i = -n_first; i <= n_last; ++i) {
    const double t = static_cast<double>(i) / rate;
    if (i < 0) {
      r.q.push_back(start.q);
    } else if (i > n_touchdown) {
      // The k-th steady step after touchdown (k = 0, 1, ...) runs in
      // coordinates swapped k + 1 times relative to the first step's.
      const double T = continuation->duration(), u = std::max(t - tf, 0.0);
      const double k = std::floor(u / T);
      const Vector5 q = continuation->at(u - k * T).q;
      r.q.push_back(static_cast<long>(k) % 2 == 0 ? swap_legs(q) : q);
    } else {
      r.q.push_back(plan.at(t).q);
    }
    r.t.push_back(t);
  }
  return r;
}

}  // namespace gaitlab
