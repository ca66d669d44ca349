#include "model/link_trig.hpp"

#include <math.h>  // sincos (glibc): one call for both, ~2/3 the cost of sin + cos

#include <cstring>

namespace gaitlab {

LinkTrig link_trig(const Vector5& q) {
  LinkTrig t;
  for (Eigen::Index j = 0; j < 5; ++j) ::sincos(q(j), &t.sin_q(j), &t.cos_q(j));
  return t;
}

void link_trig_rows(const Eigen::Ref<const Eigen::Matrix<double, Eigen::Dynamic, 5>>& Q,
                    std::vector<LinkTrig>& out) {
  const Eigen::Index n = Q.rows();
  out.resize(static_cast<std::size_t>(n));
  for (Eigen::Index i = 0; i < n; ++i) {
    LinkTrig& t = out[static_cast<std::size_t>(i)];
    for (Eigen::Index j = 0; j < 5; ++j) {
      const double a = Q(i, j);
      if (i > 0) {
        const double before = Q(i - 1, j);
        if (std::memcmp(&a, &before, sizeof a) == 0) {  // bytes: -0 is not +0, NaN is NaN
          const LinkTrig& p = out[static_cast<std::size_t>(i - 1)];
          t.sin_q(j) = p.sin_q(j);
          t.cos_q(j) = p.cos_q(j);
          continue;
        }
      }
      ::sincos(a, &t.sin_q(j), &t.cos_q(j));
    }
  }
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
