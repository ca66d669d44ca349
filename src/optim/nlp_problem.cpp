#include "optim/nlp_problem.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace gaitlab {

double max_violation(const NlpEvaluation& e) {
  double v = 0;
  bool nan = false;
  for (double h : e.equality) {
    nan |= std::isnan(h);
    v = std::max(v, std::abs(h));
  }
  for (double g : e.inequality) {
    nan |= std::isnan(g);
    v = std::max(v, g);
  }
  return nan ? std::numeric_limits<double>::infinity() : v;
}

}  // namespace gaitlab
