// gaitlab sample: the analytic test motion as a kinematics file.
#include <cstdio>
#include <string>

#include "cli/command.hpp"
#include "io/trajectory_csv.hpp"
#include "trajectory/sample_motion.hpp"

namespace gaitlab::cli {
namespace {

po::options_description options() {
  const SampleMotion d;
  po::options_description o(
      "gaitlab sample: a smooth analytic motion with exact derivatives\n"
      "  th_j(t) = 90 deg + A_j [sin(2 pi t / period + phi_j) - sin(phi_j)],\n"
      "  A = (15, 20, 25, 30, 5) deg, phi = (0, 45, 90, 135, 180) deg for th1, th2, th3, th4, th6");
  o.add_options()("out", po::value<std::string>()->required()->value_name("KIN.csv"),
                  "output kinematics file (t, th*, thd*, thdd*)")(
      "duration", number_with_default(d.duration), "time span, s")(
      "rate", number_with_default(d.rate), "samples per second, Hz")(
      "period", number_with_default(d.period), "period of the sinusoids, s");
  return o;
}

int run(const po::variables_map& vm, const Context& context) {
  const std::string out = vm["out"].as<std::string>();
  require_replaceable_file(out, context.reads({}));
  SampleMotion motion;
  motion.duration = vm["duration"].as<double>();
  motion.rate = vm["rate"].as<double>();
  motion.period = vm["period"].as<double>();
  const Kinematics kinematics = sample_motion(motion);
  write_kinematics_csv(out, kinematics);
  std::printf("sample: %zu samples over %g s; wrote %s\n", kinematics.size(), motion.duration,
              out.c_str());
  return kExitOk;
}

}  // namespace

Command sample_command() {
  return {"sample", "write the analytic test motion (exact derivatives) as kinematics", options,
          run};
}

}  // namespace gaitlab::cli
