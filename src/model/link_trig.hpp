// Sines and cosines of the five link angles. Every dynamics and kinematics
// quantity is built from them; computing them once per state and passing
// them on saves the dominant cost where several quantities are needed at one
// state (the optimizer's nodes).
#pragma once

#include <vector>

#include "model/types.hpp"

namespace gaitlab {

struct LinkTrig {
  Vector5 cos_q;
  Vector5 sin_q;
};

LinkTrig link_trig(const Vector5& q);

// link_trig of every row of Q (a row per state, q order), into out. Where an
// angle has the same bits as in the row before, its sine and cosine are
// copied from there rather than recomputed: a coordinate held fixed (the
// trunk's th6 in the paper's problem) repeats along the optimizer's nodes.
// The result is link_trig's, bit for bit.
void link_trig_rows(const Eigen::Ref<const Eigen::Matrix<double, Eigen::Dynamic, 5>>& Q,
                    std::vector<LinkTrig>& out);

// link_trig of the last angles asked, for a caller that asks for one state
// several times in a row (the walker's right-hand side, Jacobian and event
// check at one state). A workspace the caller owns, as Pinocchio's Data: the
// model's functions take the LinkTrig it returns and keep nothing. A hit
// compares the bytes (so -0 is not +0) and returns sincos's own bits.
class LinkTrigMemo {
 public:
  // link_trig(q); the reference holds until the next call.
  const LinkTrig& operator()(const Vector5& q);

 private:
  Vector5 q_;
  LinkTrig trig_;
  bool filled_ = false;
};

}  // namespace gaitlab
