#include "gaitlab/models/hopper/task.h"

#include <numbers>
#include <stdexcept>
#include <string>

#include "gaitlab/models/require_parameter.h"
#include "gaitlab/util/random.h"

namespace gaitlab::experiments {
namespace {

HopperRollout summarize(const sim::SimulationResult<models::HopperLoop::State>& r, double t0) {
  HopperRollout out;
  out.cost = r.x.cost();
  out.duration = r.t - t0;
  out.fell = r.status == sim::Status::kTerminatedByModel;
  out.budget_hit = !out.fell && r.status != sim::Status::kReachedFinalTime;
  out.steps = static_cast<std::size_t>(r.steps);
  return out;
}

}  // namespace

HopperTask::HopperTask(HopperTaskOptions options) : options_(options), hopper_(options.hopper) {
  options_.gains.validate();
  options_.network.validate();
  constexpr std::string_view kName = "HopperTask";
  models::require_finite_parameter(options_.horizon > 0, kName, "horizon", options_.horizon,
                                   "(0, inf)");
  models::require_finite_parameter(options_.tolerance >= 1e-13 && options_.tolerance <= 1e-2, kName,
                                   "tolerance", options_.tolerance, "[1e-13, 1e-2]");
  models::require_finite_parameter(
      options_.event_tolerance >= 1e-13 && options_.event_tolerance <= 1e-3, kName,
      "event_tolerance", options_.event_tolerance, "[1e-13, 1e-3]");
  const bool known_method = options_.method == sim::Method::kDormandPrince45 ||
                            options_.method == sim::Method::kDormandPrince853 ||
                            options_.method == sim::Method::kRungeKutta4;
  models::require_parameter(known_method, kName, "method", static_cast<double>(options_.method),
                            "{0 (DP5), 1 (RK4), 2 (DOP853)}");
  models::require_finite_parameter(
      options_.fixed_step >= 0 && options_.fixed_step <= options_.horizon, kName, "fixed_step",
      options_.fixed_step, "[0, horizon]");
  models::require_parameter(options_.method != sim::Method::kRungeKutta4 || options_.fixed_step > 0,
                            kName, "fixed_step (kRungeKutta4 needs a fixed step)",
                            options_.fixed_step, "(0, horizon]");
  models::require_parameter(options_.max_steps >= 1, kName, "max_steps",
                            static_cast<double>(options_.max_steps), "[1, inf)");
  models::require_finite_parameter(options_.drop_height > 0, kName, "drop_height",
                                   options_.drop_height, "(0, inf)");
  models::require_finite_parameter(options_.cost.alpha > 0, kName, "cost.alpha",
                                   options_.cost.alpha, "(0, inf)");
}

models::Hopper::State HopperTask::initial_state(const HopperInitialCondition& ic) const {
  return hopper_.at_rest_with_com(ic.body_angle, ic.leg_angle, hopper_.parameters().leg_rest_length,
                                  0.0, ic.height);
}

models::HopperLoop HopperTask::loop(std::span<const double> w) const {
  return models::HopperLoop(hopper_, options_.gains, options_.form, options_.cost, options_.network,
                            w);
}

sim::SimulationOptions HopperTask::simulation_options() const {
  sim::SimulationOptions o;
  o.t_final = options_.horizon;
  o.integrator.method = options_.method;
  o.integrator.rtol = o.integrator.atol = options_.tolerance;
  if (options_.fixed_step > 0) {
    o.integrator.adaptive = false;
    o.integrator.fixed_step = options_.fixed_step;
  }
  o.events.time_tolerance = options_.event_tolerance;
  o.max_steps = options_.max_steps;
  o.sampling = sim::Sampling::kNone;
  o.record_events = false;
  return o;
}

HopperRollout HopperTask::rollout(std::span<const double> w,
                                  const HopperInitialCondition& ic) const {
  const models::HopperLoop l = loop(w);
  const auto r = sim::simulate(l, l.initial(initial_state(ic)), 0.0, simulation_options());
  return summarize(r, 0.0);
}

HopperTrace HopperTask::trace(std::span<const double> w, const HopperInitialCondition& ic,
                              double sample_interval, double duration) const {
  if (!(sample_interval > 0) || !std::isfinite(sample_interval)) {
    throw std::invalid_argument(
        "HopperTask::trace: sample_interval = " + std::to_string(sample_interval) +
        " is out of range; allowed (0, inf)");
  }
  const models::HopperLoop l = loop(w);
  sim::SimulationOptions o = simulation_options();
  if (duration > 0) o.t_final = duration;
  o.sampling = sim::Sampling::kInterval;
  o.sample_interval = sample_interval;
  o.record_events = true;
  HopperTrace t;
  t.result = sim::simulate(l, l.initial(initial_state(ic)), 0.0, o);
  t.rollout = summarize(t.result, 0.0);
  return t;
}

std::vector<HopperInitialCondition> HopperTask::sample_initial_conditions(
    std::size_t n, std::uint64_t seed) const {
  std::vector<HopperInitialCondition> out;
  out.reserve(n);
  constexpr double kPi = std::numbers::pi;
  for (std::size_t k = 0; k < n; ++k) {
    Rng rng(seed, k);
    HopperInitialCondition ic;
    ic.body_angle = rng.uniform(-kPi, kPi);
    const double internal = rng.uniform(-kPi / 2 + 0.25, kPi / 2 - 0.25);  // φ − θ
    ic.leg_angle = ic.body_angle - internal;
    ic.height = options_.drop_height;
    out.push_back(ic);
  }
  return out;
}

}  // namespace gaitlab::experiments
