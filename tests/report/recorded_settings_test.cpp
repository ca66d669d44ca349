#include "report/recorded_settings.hpp"

#include <gtest/gtest.h>

#include "integrators/ode_integrator.hpp"
#include "results/simulation_files.hpp"

namespace gaitlab {
namespace {

// The report's label of a recorded integrator is the library's label of the
// settings that were recorded: written once (util/integrator_label.hpp),
// read back from what results writes, for every method.
TEST(RecordedSettings, AnIntegratorsLabelReadsBackAsTheSettingsLabel) {
  std::vector<IntegratorSettings> all;
  for (ErkTable t :
       {ErkTable::fehlberg_13_7_8, ErkTable::dormand_prince_7_4_5, ErkTable::verner_8_5_6}) {
    IntegratorSettings s;
    s.method = OdeMethod::erk;
    s.table = t;
    all.push_back(s);
  }
  for (OdeMethod m : {OdeMethod::adams, OdeMethod::bdf}) {
    for (NonlinearIteration i : {NonlinearIteration::newton, NonlinearIteration::fixed_point}) {
      for (JacobianSource j : {JacobianSource::analytic, JacobianSource::difference_quotient}) {
        IntegratorSettings s;
        s.method = m;
        s.iteration = i;
        s.jacobian = j;
        all.push_back(s);
      }
    }
  }
  for (const IntegratorSettings& s : all) {
    EXPECT_EQ(recorded_integrator_label(integrator_settings_json(s)), integrator_label(s));
  }
  IntegratorSettings bdf;
  bdf.method = OdeMethod::bdf;
  bdf.iteration = NonlinearIteration::newton;
  bdf.jacobian = JacobianSource::analytic;
  EXPECT_EQ(integrator_label(bdf), "bdf/newton (analytic)");
}

}  // namespace
}  // namespace gaitlab
