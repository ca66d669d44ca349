#include "integrators/feedback.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <random>
#include <stdexcept>
#include <vector>

#include "model/dynamics.hpp"
#include "model/joint_angles.hpp"
#include "util/named_values.hpp"

namespace gaitlab {
namespace {

constexpr Named<FeedbackLaw> kLaws[] = {{FeedbackLaw::none, "none"},
                                        {FeedbackLaw::pd, "pd"},
                                        {FeedbackLaw::computed_torque, "computed_torque"}};

// Independent N(0, sigma^2) samples per channel at `rate` over [0, end],
// cubic between them: a band-limited sensor noise.
std::unique_ptr<SampledTorques> sensor_noise(double sigma, double rate, double end,
                                             std::mt19937_64& rng) {
  const auto intervals = static_cast<std::size_t>(std::max(3.0, std::ceil(end * rate)));
  std::normal_distribution<double> normal(0.0, sigma);
  std::vector<double> t(intervals + 1);
  std::vector<Vector5> v(intervals + 1);
  for (std::size_t i = 0; i <= intervals; ++i) {
    t[i] = end * static_cast<double>(i) / static_cast<double>(intervals);
    for (Eigen::Index j = 0; j < 5; ++j) v[i][j] = normal(rng);
  }
  return std::make_unique<SampledTorques>(std::move(t), std::move(v), Interpolation::cubic);
}

}  // namespace

FeedbackLaw parse_feedback_law(const std::string& name) {
  return parse_named(kLaws, name, "feedback law");
}
std::string feedback_law_name(FeedbackLaw law) { return name_of(kLaws, law); }

void validate(const FeedbackSettings& s) {
  const auto require = [](bool ok, const char* what) {
    if (!ok) throw std::invalid_argument(what);
  };
  require(std::isfinite(s.omega) && s.omega >= 0, "feedback: omega must be finite, not negative");
  require(std::isfinite(s.zeta) && s.zeta >= 0, "feedback: zeta must be finite, not negative");
  // 1 s: ten times the longest neural delay the lab studies.
  require(std::isfinite(s.delay) && s.delay >= 0 && s.delay <= 1,
          "feedback: delay must lie in [0, 1] s");
  require(std::isfinite(s.angle_noise) && s.angle_noise >= 0,
          "feedback: sensor angle noise must be finite, not negative");
  require(std::isfinite(s.rate_noise) && s.rate_noise >= 0,
          "feedback: sensor rate noise must be finite, not negative");
  require(std::isfinite(s.sensor_rate) && s.sensor_rate > 0 && s.sensor_rate <= 1e5,
          "feedback: sensor rate must lie in (0, 100000] Hz");
  require(std::isfinite(s.torque_limit) && s.torque_limit >= 0,
          "feedback: torque limit must be finite, not negative (0: none)");
  require(std::isfinite(s.tolerance_factor) && s.tolerance_factor >= kMinToleranceFactor &&
              s.tolerance_factor <= kMaxToleranceFactor,
          "feedback: the loop's tolerance factor must lie in [1e-4, 1e4]");
  for (const std::optional<Vector5>& k : {s.kp, s.kd}) {
    require(!k || (k->allFinite() && k->minCoeff() >= 0),
            "feedback: per-joint gains must be finite, not negative");
  }
  require(!s.kd || s.kp, "feedback: kd needs kp (per-joint gains come as a pair)");
  require(!s.kp || s.law == FeedbackLaw::pd, "feedback: per-joint gains are pd's");
}

IntegratorSettings loop_integrator(const IntegratorSettings& run, const FeedbackSettings& loop) {
  return tightened(run, 1 / loop.tolerance_factor);
}

FeedbackLoop::FeedbackLoop(const FiveLinkModel& controller, const PlannedMotion& plan,
                           const TorqueInput& input, const FeedbackSettings& settings)
    : controller_(controller), plan_(plan), input_(input), settings_(settings) {
  validate(settings_);
  std::mt19937_64 rng(settings_.seed);
  const double end = std::max(plan_.duration(), input_.end_time());
  if (settings_.angle_noise > 0) {
    angle_noise_ = sensor_noise(settings_.angle_noise, settings_.sensor_rate, end, rng);
  }
  if (settings_.rate_noise > 0) {
    rate_noise_ = sensor_noise(settings_.rate_noise, settings_.sensor_rate, end, rng);
  }
}

FeedbackLoop::~FeedbackLoop() = default;

void FeedbackLoop::accept(double t, const double* y, const double* ydot, bool derivatives_jump) {
  Sample s{t, derivatives_jump, {}, {}};
  std::copy(y, y + 10, s.y.begin());
  std::copy(ydot, ydot + 10, s.ydot.begin());
  history_.push_back(s);
}

void FeedbackLoop::forget_before(double t) {
  // Two samples at or before t - delay stay: the interpolant's third node.
  while (history_.size() > 3 && history_[2].t < t - settings_.delay) history_.pop_front();
}

namespace {

using State = Eigen::Array<double, 10, 1>;
using StateMap = Eigen::Map<const State>;

// The quintic through three step ends (t, x, x') at tm (Hermite
// interpolation, Newton's divided differences on the doubled nodes t0 t0
// t1 t1 t2 t2). Error (t-t0)^2 (t-t1)^2 (t-t2)^2 / 720 |x^(6)|: at most
// 2.1e-4 h^6 |x^(6)| between equal steps h.
State hermite_quintic(const double (&t)[3], const StateMap (&y)[3], const StateMap (&d)[3],
                      double tm) {
  const double h0 = t[1] - t[0], h1 = t[2] - t[1], h = t[2] - t[0];
  const State s01 = (y[1] - y[0]) / h0, s12 = (y[2] - y[1]) / h1;
  const State e0 = (s01 - d[0]) / h0, e1 = (d[1] - s01) / h0;
  const State e2 = (s12 - d[1]) / h1, e3 = (d[2] - s12) / h1;
  const State f0 = (e1 - e0) / h0, f1 = (e2 - e1) / h, f2 = (e3 - e2) / h1;
  const State g0 = (f1 - f0) / h, g1 = (f2 - f1) / h;
  const State k0 = (g1 - g0) / h;
  const double a = tm - t[0], b = tm - t[1], c = tm - t[2];
  return y[0] + a * (d[0] + a * (e0 + b * (f0 + b * (g0 + c * k0))));
}

}  // namespace

void FeedbackLoop::measured_state(double t, const double* y, Vector5& q, Vector5& qd) const {
  Eigen::Matrix<double, 10, 1> x = Eigen::Map<const Eigen::Matrix<double, 10, 1>>(y);
  const double tm = t - settings_.delay;
  if (settings_.delay > 0 && !history_.empty()) {
    if (tm <= history_.front().t) {
      x = Eigen::Map<const Eigen::Matrix<double, 10, 1>>(history_.front().y.data());
    } else {
      // Between the step ends around tm (the simulation keeps steps no
      // longer than the delay, so tm is never past the last), with the one
      // before them as the third node (or after, where the derivatives jump
      // or at the start); cubic Hermite while only two are known on this
      // side of a jump.
      auto hi = std::lower_bound(history_.begin(), history_.end(), tm,
                                 [](const Sample& s, double v) { return s.t < v; });
      if (hi == history_.end()) hi = std::prev(history_.end());
      const auto lo = hi == history_.begin() ? hi : std::prev(hi);
      const double h = hi->t - lo->t;
      if (h <= 0) {
        x = StateMap(hi->y.data()).matrix();
      } else if (const bool back = lo != history_.begin() && !lo->derivatives_jump;
                 back || (std::next(hi) != history_.end() && !hi->derivatives_jump)) {
        const Sample& a = back ? *std::prev(lo) : *lo;
        const Sample& b = back ? *lo : *hi;
        const Sample& c = back ? *hi : *std::next(hi);
        x = hermite_quintic(
                {a.t, b.t, c.t}, {StateMap(a.y.data()), StateMap(b.y.data()), StateMap(c.y.data())},
                {StateMap(a.ydot.data()), StateMap(b.ydot.data()), StateMap(c.ydot.data())}, tm)
                .matrix();
      } else {
        const double s = std::clamp((tm - lo->t) / h, 0.0, 1.0);
        const double h00 = (1 + 2 * s) * (1 - s) * (1 - s), h10 = s * (1 - s) * (1 - s);
        const double h01 = s * s * (3 - 2 * s), h11 = s * s * (s - 1);
        x = (h00 * StateMap(lo->y.data()) + h10 * h * StateMap(lo->ydot.data()) +
             h01 * StateMap(hi->y.data()) + h11 * h * StateMap(hi->ydot.data()))
                .matrix();
      }
    }
  }
  q = x.head<5>();
  qd = x.tail<5>();
  const double at = std::max(tm, 0.0);
  if (angle_noise_) q += angle_noise_->torque(std::min(at, angle_noise_->end_time()));
  if (rate_noise_) qd += rate_noise_->torque(std::min(at, rate_noise_->end_time()));
}

FeedbackLoop::PlanEntry& FeedbackLoop::plan_entry(double t) const {
  if (PlanEntry* kept = plan_memo_.find(t)) return *kept;
  const KinematicSample sample = plan_.at(t);  // before add(), as in PlanTorques
  PlanEntry& e = plan_memo_.add(t);
  e.sample = sample;
  e.have_terms = false;
  return e;
}

const KinematicSample& FeedbackLoop::plan_at(double t) const { return plan_entry(t).sample; }

const FeedbackLoop::PlanTerms& FeedbackLoop::plan_terms(double t) const {
  PlanEntry& e = plan_entry(t);
  if (!e.have_terms) {
    const KinematicSample& p = e.sample;
    if (settings_.law == FeedbackLaw::pd) e.terms.mass = mass_matrix(controller_, p.q);
    if (settings_.law == FeedbackLaw::computed_torque) {
      e.terms.plan_torque = inverse_dynamics(controller_, p.q, p.qd, p.qdd);
    }
    e.have_terms = true;
  }
  return e.terms;
}

AppliedTorque FeedbackLoop::torque(double t, const double* y, const LinkTrig* trig) const {
  AppliedTorque out;
  const Vector5 input = input_.torque(t);
  if (settings_.law != FeedbackLaw::none) {
    Vector5 q, qd;
    measured_state(t, y, q, qd);
    const double tp = std::clamp(t - settings_.delay, 0.0, plan_.duration());
    const KinematicSample p = plan_at(tp);
    const Vector5 e = p.q - q, ed = p.qd - qd;
    const double w = settings_.omega, z = settings_.zeta;
    if (settings_.law == FeedbackLaw::pd && settings_.kp) {
      const Vector5 kd = settings_.kd ? *settings_.kd : Vector5::Zero();
      out.feedback = torques_from_chain(chain_torques(*settings_.kp).cwiseProduct(joint_rates(e)) +
                                        chain_torques(kd).cwiseProduct(joint_rates(ed)));
    } else if (settings_.law == FeedbackLaw::pd) {
      // The plan's whole mass matrix scales the gains, so that every mode of
      // the loop's linear part has the frequency w; its diagonal alone would
      // leave modes up to sqrt(39) w (docs/feedback.md).
      const Matrix5& M = plan_terms(tp).mass;
      const Vector5 v = w * w * e + 2 * z * w * ed;
      out.feedback =
          joint_torques(settings_.pd_diagonal ? Vector5(M.diagonal().cwiseProduct(v)) : M * v);
    } else {
      const bool measured_is_y = trig && std::memcmp(q.data(), y, sizeof(double) * 5) == 0;
      out.feedback = inverse_dynamics(controller_, measured_is_y ? *trig : link_trig(q), qd,
                                      p.qdd + 2 * z * w * ed + w * w * e) -
                     plan_terms(tp).plan_torque;
    }
  }
  out.total = input + out.feedback;
  if (settings_.torque_limit > 0) {
    for (Eigen::Index j = 0; j < 5; ++j) {
      const double limited =
          std::clamp(out.total[j], -settings_.torque_limit, settings_.torque_limit);
      out.saturated[static_cast<std::size_t>(j)] = limited != out.total[j];
      out.total[j] = limited;
    }
  }
  return out;
}

}  // namespace gaitlab
