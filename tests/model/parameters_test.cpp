#include "model/parameters.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "model/five_link_model.hpp"

namespace gaitlab {
namespace {

std::string rejection(const ModelParameters& p) {
  try {
    validate(p);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "accepted";
}

TEST(Parameters, PaperAppendixIsTheDefaultAndValid) {
  const ModelParameters p;
  EXPECT_NO_THROW(validate(p));
  EXPECT_DOUBLE_EQ(p.M6, 54.2);
  EXPECT_DOUBLE_EQ(p.D3, 0.173);
  // The spec's total mass, and the first-step precondition L1 + L2 = L3 + L4.
  EXPECT_NEAR(FiveLinkModel(p).total_mass(), 79.94, 1e-12);
  EXPECT_DOUBLE_EQ(p.L1 + p.L2, p.L3 + p.L4);
}

TEST(Parameters, EveryFieldIsAddressableByItsKey) {
  ModelParameters p;
  int count = 0;
  for (const ParameterField& f : parameter_fields()) {
    p.*f.member = 1.0 + count++;
  }
  EXPECT_EQ(count, 22);
  EXPECT_EQ(p.L0, 1.0);
  EXPECT_EQ(p.g, 22.0);
}

TEST(Parameters, NegativeMassNamesTheKey) {
  ModelParameters p;
  p.M3 = -1.0;
  EXPECT_EQ(rejection(p), "model.M3 = -1: must be positive");
}

TEST(Parameters, ZeroLengthNamesTheKey) {
  ModelParameters p;
  p.L5 = 0.0;
  EXPECT_EQ(rejection(p), "model.L5 = 0: must be positive");
}

TEST(Parameters, ComBeyondItsLinkNamesBothKeys) {
  ModelParameters p;
  p.D2 = 0.5;
  EXPECT_EQ(rejection(p), "model.D2 = 0.5: COM distance beyond its link (L2 = 0.4)");
}

TEST(Parameters, NonFiniteNamesTheKey) {
  ModelParameters p;
  p.I6 = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(rejection(p), "model.I6 is not a finite number");
  p = {};
  p.L1 = std::numeric_limits<double>::infinity();
  EXPECT_EQ(rejection(p), "model.L1 is not a finite number");
}

TEST(Parameters, GravityMayBeZeroButNotNegative) {
  ModelParameters p;
  p.g = 0.0;
  EXPECT_EQ(rejection(p), "accepted");
  p.g = -9.81;
  EXPECT_EQ(rejection(p), "model.g = -9.81: must not be negative");
}

TEST(Parameters, ModelConstructorValidates) {
  ModelParameters p;
  p.M1 = -2.0;
  EXPECT_THROW(FiveLinkModel{p}, std::invalid_argument);
}

}  // namespace
}  // namespace gaitlab
