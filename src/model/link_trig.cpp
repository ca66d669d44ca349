#include "model/link_trig.hpp"

#include <math.h>  // sincos (glibc): one call for both, ~2/3 the cost of sin + cos

namespace gaitlab {

LinkTrig link_trig(const Vector5& q) {
  LinkTrig t;
  for (Eigen::Index j = 0; j < 5; ++j) ::sincos(q(j), &t.sin_q(j), &t.cos_q(j));
  return t;
}

}  // namespace gaitlab
