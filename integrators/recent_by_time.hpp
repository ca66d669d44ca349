// What something that depends on the time alone answered for its last N
// times. An explicit Runge-Kutta step asks for some times twice: Fehlberg
// 7(8) has stages at c = 0, 1/6 and 1 twice each, up to 11 calls apart, and
// the next step starts where this one ended (how often that repeats:
// docs/performance.md). The plan's torques and the feedback loop's plan
// terms keep their answers here.
#pragma once

#include <array>
#include <cstring>

namespace gaitlab {

template <class Value, int N>
class RecentByTime {
 public:
  // The value kept for t, matched by its bytes (-0 is not +0), or null.
  Value* find(double t) {
    for (int i = 0; i < filled_; ++i) {
      if (std::memcmp(&times_[i], &t, sizeof t) == 0) return &values_[i];
    }
    return nullptr;
  }
  // The slot for t, the oldest one once N are kept; the caller fills it.
  Value& add(double t) {
    const int i = next_;
    next_ = (next_ + 1) % N;
    if (filled_ < N) ++filled_;
    times_[i] = t;
    return values_[i];
  }
  void clear() { filled_ = next_ = 0; }

 private:
  std::array<double, N> times_{};
  std::array<Value, N> values_{};
  int filled_ = 0, next_ = 0;
};

}  // namespace gaitlab
