#include "model/link_trig.hpp"

#include <math.h>  // sincos (glibc): one call for both, cheaper than sin + cos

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

const LinkTrig& LinkTrigMemo::operator()(const Vector5& q) {
  if (!filled_ || std::memcmp(q_.data(), q.data(), sizeof(double) * 5) != 0) {
    q_ = q;
    trig_ = link_trig(q);
    filled_ = true;
  }
  return trig_;
}

}  // namespace gaitlab
