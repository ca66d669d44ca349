#include "integrators/sundials_handles.hpp"

#include <arkode/arkode.h>
#include <cvodes/cvodes.h>
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

namespace gaitlab::sundials_handles {
namespace {

// Each package names its own flags: the values differ between CVODE and
// ARKODE beyond the shared success, stop-time and root returns.
TEST(SundialsHandles, EachPackageNamesItsFlags) {
  EXPECT_EQ(flag_name(kCvode, CV_TOO_MUCH_WORK), "CV_TOO_MUCH_WORK");
  EXPECT_EQ(flag_name(kErkStep, ARK_TOO_MUCH_WORK), "ARK_TOO_MUCH_WORK");
  EXPECT_EQ(flag_name(kCvode, CV_ROOT_RETURN), "CV_ROOT_RETURN");
  EXPECT_EQ(flag_name(kErkStep, ARK_ROOT_RETURN), "ARK_ROOT_RETURN");
}

TEST(SundialsHandles, CheckThrowsOnANegativeFlagWithItsNameAndTheMessage) {
  EXPECT_NO_THROW(check(kCvode, CV_SUCCESS, "CVode", ""));
  EXPECT_NO_THROW(check(kErkStep, ARK_ROOT_RETURN, "ERKStepEvolve", ""));
  try {
    check(kCvode, CV_ILL_INPUT, "CVodeSetMaxStep", "CVodeSetMaxStep: hmax < 0 illegal.");
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()),
              "CVodeSetMaxStep failed: CV_ILL_INPUT (CVodeSetMaxStep: hmax < 0 illegal.)");
  }
  try {
    check(kErkStep, ARK_ILL_INPUT, "ERKStepSetMaxStep", "");
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), "ERKStepSetMaxStep failed: ARK_ILL_INPUT");
  }
}

TEST(SundialsHandles, AMissingHandleThrowsNamingIt) {
  EXPECT_THROW(owned_memory(kCvode, nullptr, "the CVODE memory"), std::runtime_error);
  EXPECT_THROW(owned<VectorDeleter>(static_cast<N_Vector>(nullptr), "a vector"),
               std::runtime_error);
}

}  // namespace
}  // namespace gaitlab::sundials_handles
