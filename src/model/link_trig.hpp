// Sines and cosines of the five link angles. Every dynamics and kinematics
// quantity is built from them; computing them once per state and passing
// them on saves the dominant cost where several quantities are needed at one
// state (the optimizer's nodes).
#pragma once

#include "model/types.hpp"

namespace gaitlab {

struct LinkTrig {
  Vector5 cos_q;
  Vector5 sin_q;
};

LinkTrig link_trig(const Vector5& q);

}  // namespace gaitlab
