#include "model/link_trig.hpp"

#include <math.h>  // sincos (glibc): one call for both, ~2/3 the cost of sin + cos

#include <cstring>

namespace gaitlab {

LinkTrig link_trig(const Vector5& q) {
  LinkTrig t;
  for (Eigen::Index j = 0; j < 5; ++j) ::sincos(q(j), &t.sin_q(j), &t.cos_q(j));
  return t;
}

LinkTrig recent_link_trig(const Vector5& q) {
  thread_local struct {
    Vector5 q[2];
    LinkTrig trig[2];
    bool filled[2] = {false, false};
    int older = 0;
  } memo;
  for (int i = 0; i < 2; ++i) {
    if (memo.filled[i] && std::memcmp(memo.q[i].data(), q.data(), sizeof(double) * 5) == 0) {
      return memo.trig[i];
    }
  }
  const LinkTrig t = link_trig(q);
  const int i = memo.older;
  memo.q[i] = q;
  memo.trig[i] = t;
  memo.filled[i] = true;
  memo.older = 1 - i;
  return t;
}

}  // namespace gaitlab
