// gaitlab_bench hopper-work-precision: the work–precision table of issue 15 for hopper rollouts
// (bench/README.md, "Work–precision"), gaitlab's integrators against MuJoCo 2.2.2. Over the
// first 200 drops of HopperTask::sample_initial_conditions(·, 1) with π_w = 0 (plain Raibert,
// autonomous form; the drops of bench/hopper_bench.cc's accuracy counters), each method's
// error is the mean over the drops of |duration − reference duration| [s], the duration being
// the fall time or the 5 s horizon; also reported are the max and the fraction of drops whose
// fall / no-fall outcome differs from the reference's. The reference is DOP853 at rtol = atol =
// event tolerance = 1e-13 (issue 15's), checked against DP5 at 1e-13 (the distance is in the
// heading). Until the simulator stepped across a guard at the event tolerance (simulate.h),
// 1e-12 ended 11 of the 200 rollouts in step-size underflow and 1e-13 167, and the reference was
// 3e-12 (--reference-tolerance sets it). The methods:
//   gaitlab DP5, gaitlab DOP853  tolerance 1e-3 … 1e-12, event tolerance min(tolerance, 1e-9)
//                                (the task's default 1e-9 caps it; --event-tolerance-equal:
//                                event tolerance = tolerance)
//   gaitlab RK4                  fixed steps 1e-3, 3e-4, 1e-4 s (events located on its dense
//                                output, at 1e-9 s)
//   MuJoCo RK4                   dt = 0.125, 0.25, 0.5, 1, 2 ms (peers/hopper_mujoco.cc: the
//                                same forces in mjcb_passive; contacts and the fall seen at the
//                                steps, no event location)
// Time is the thread CPU time per rollout, the minimum over 3 passes over the 200 drops (1 with
// --quick); evaluations are derivative evaluations per rollout (MuJoCo: 4 per RK4 step).
//
//   gaitlab_bench hopper-work-precision [--quick] [--csv FILE] [--event-tolerance-equal]
//                                       [--reference-tolerance TOL] [--reference-only]
//
// prints a Markdown table (--reference-only: only the reference's heading); --csv writes the rows
// in bench/work_precision/plot.py's columns
// (problem,method,setting,tolerance,error,cpu_seconds,evaluations), problem "hopper rollouts".
// Not a timed test: nothing here passes or fails.
#include "hopper_work_precision.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "gaitlab/models/hopper/task.h"
#include "gaitlab/sim/simulate.h"
#include "gaitlab/version.h"
#include "peers/hopper_mujoco.h"
#include "work_precision/measure.h"

namespace gaitlab::bench {
namespace {

using experiments::HopperInitialCondition;
using experiments::HopperTask;
using experiments::HopperTaskOptions;

constexpr std::size_t kDrops = 200;

/// What a rollout ended with, as the error needs it.
struct Outcome {
  double duration = 0;  // [s]
  bool fell = false;
  bool failed = false;  // step budget or integrator failure (gaitlab only)
  sim::Status status = sim::Status::kReachedFinalTime;
  double evaluations = 0;
};

using RolloutFn = std::function<Outcome(const HopperInitialCondition&)>;

/// A gaitlab rollout as HopperTask::rollout runs it (the same loop, state and options), with
/// the derivative evaluations that HopperRollout does not report.
RolloutFn gaitlab_rollout(const HopperTaskOptions& o) {
  auto task = std::make_shared<const HopperTask>(o);
  return [task](const HopperInitialCondition& ic) {
    const auto loop = task->loop({});
    const auto r =
        sim::simulate(loop, loop.initial(task->initial_state(ic)), 0.0, task->simulation_options());
    Outcome out;
    out.duration = r.t;
    out.fell = r.status == sim::Status::kTerminatedByModel;
    out.failed = !out.fell && r.status != sim::Status::kReachedFinalTime;
    out.status = r.status;
    out.evaluations = static_cast<double>(r.derivative_evaluations);
    return out;
  };
}

HopperTaskOptions adaptive(sim::Method m, double tol, double event_tol) {
  HopperTaskOptions o;
  o.method = m;
  o.tolerance = tol;
  o.event_tolerance = event_tol;
  o.max_steps = 10'000'000;
  return o;
}

struct Row {
  std::string method;
  std::string setting;  // "1.0e-06" or "h = 0.0001 s" or "dt = 0.5 ms"
  double tol = 0;       // 0 for fixed steps
  double error = 0;     // mean over the drops of |duration − reference| [s]
  double max_error = 0;
  double differs = 0;  // fraction of drops whose fall / no-fall outcome differs
  int failed = 0;      // rollouts ended by the step budget or a failure
  double seconds = 0;  // CPU time per rollout
  double evaluations = 0;
};

std::vector<Outcome> run_all(const RolloutFn& f, const std::vector<HopperInitialCondition>& ics) {
  std::vector<Outcome> out;
  out.reserve(ics.size());
  for (const auto& ic : ics) out.push_back(f(ic));
  return out;
}

void compare(const std::vector<Outcome>& got, const std::vector<Outcome>& ref, Row& row) {
  row.error = row.max_error = row.differs = 0;
  row.failed = 0;
  for (std::size_t k = 0; k < got.size(); ++k) {
    const double e = std::abs(got[k].duration - ref[k].duration);
    row.error += e;
    row.max_error = std::max(row.max_error, e);
    row.differs += got[k].fell != ref[k].fell;
    row.failed += got[k].failed;
  }
  row.error /= static_cast<double>(got.size());
  row.differs /= static_cast<double>(got.size());
}

Row measure(const std::string& method, const std::string& setting, double tol, const RolloutFn& f,
            const std::vector<HopperInitialCondition>& ics, const std::vector<Outcome>& ref,
            int passes) {
  Row row{method, setting, tol};
  double best = std::numeric_limits<double>::infinity();
  std::vector<Outcome> got;
  for (int p = 0; p < passes; ++p) {
    const double t0 = thread_cpu_seconds();
    got = run_all(f, ics);
    best = std::min(best, (thread_cpu_seconds() - t0) / static_cast<double>(ics.size()));
  }
  compare(got, ref, row);
  for (const Outcome& o : got) row.evaluations += o.evaluations;
  row.evaluations /= static_cast<double>(got.size());
  row.seconds = best;
  std::fprintf(stderr, "  %-15s %-14s error %.2e s, %.1f µs/rollout\n", method.c_str(),
               setting.c_str(), row.error, 1e6 * row.seconds);
  return row;
}

}  // namespace

int hopper_work_precision_main(int argc, char** argv) {
  bool quick = false, event_equal = false, reference_only = false;
  double reference_tolerance = 1e-13;
  std::string csv_path;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--quick") == 0) {
      quick = true;
    } else if (std::strcmp(argv[i], "--reference-tolerance") == 0 && i + 1 < argc) {
      reference_tolerance = std::atof(argv[++i]);
    } else if (std::strcmp(argv[i], "--reference-only") == 0) {
      reference_only = true;
    } else if (std::strcmp(argv[i], "--event-tolerance-equal") == 0) {
      event_equal = true;
    } else if (std::strcmp(argv[i], "--csv") == 0 && i + 1 < argc) {
      csv_path = argv[++i];
    } else {
      std::fprintf(stderr,
                   "usage: gaitlab_bench hopper-work-precision [--quick] [--csv FILE] "
                   "[--event-tolerance-equal] [--reference-tolerance TOL] [--reference-only]\n");
      return 2;
    }
  }
  const int passes = quick ? 1 : 3;
  const HopperTask task;
  const auto ics = task.sample_initial_conditions(kDrops, 1);

  const double t_ref0 = thread_cpu_seconds();
  const auto reference =
      run_all(gaitlab_rollout(adaptive(sim::Method::kDormandPrince853, reference_tolerance,
                                       reference_tolerance)),
              ics);
  const double t_ref = thread_cpu_seconds() - t_ref0;
  const auto check = run_all(gaitlab_rollout(adaptive(sim::Method::kDormandPrince45,
                                                      reference_tolerance, reference_tolerance)),
                             ics);
  Row floor;
  compare(check, reference, floor);
  int ref_fell = 0;
  std::string ref_failures;
  for (std::size_t k = 0; k < reference.size(); ++k) {
    ref_fell += reference[k].fell;
    if (reference[k].failed || check[k].failed) {
      char buf[64];
      std::snprintf(
          buf, sizeof buf, " %zu:%s", k,
          std::string(sim::to_string(reference[k].failed ? reference[k].status : check[k].status))
              .c_str());
      ref_failures += buf;
    }
  }

  std::vector<Row> rows;
  for (int k = reference_only ? 13 : 3; k <= 12; ++k) {
    const double tol = std::pow(10.0, -k);
    const double event_tol = event_equal ? tol : std::min(tol, 1e-9);
    for (const auto& [name, m] : {std::pair{"gaitlab DP5", sim::Method::kDormandPrince45},
                                  std::pair{"gaitlab DOP853", sim::Method::kDormandPrince853}}) {
      rows.push_back(measure(name, sci(tol), tol, gaitlab_rollout(adaptive(m, tol, event_tol)), ics,
                             reference, passes));
    }
  }
  for (double h : {1e-3, 3e-4, 1e-4}) {
    if (reference_only) break;
    HopperTaskOptions o = adaptive(sim::Method::kRungeKutta4, 1e-4, 1e-9);
    o.fixed_step = h;
    char s[32];
    std::snprintf(s, sizeof s, "h = %g s", h);
    rows.push_back(measure("gaitlab RK4", s, 0, gaitlab_rollout(o), ics, reference, passes));
  }
  for (double ms : {2.0, 1.0, 0.5, 0.25, 0.125}) {
    if (reference_only) break;
    MujocoHopper mj(task, 1e-3 * ms);
    const RolloutFn f = [&mj](const HopperInitialCondition& ic) {
      const MujocoHopperRollout r = mj.rollout(ic);
      Outcome out;
      out.duration = r.duration;
      out.fell = r.fell;
      out.evaluations = 4.0 * static_cast<double>(r.steps);
      return out;
    };
    char s[32];
    std::snprintf(s, sizeof s, "dt = %g ms", ms);
    rows.push_back(measure("MuJoCo RK4", s, 0, f, ics, reference, passes));
  }

  if (!csv_path.empty()) {
    std::FILE* csv = std::fopen(csv_path.c_str(), "w");
    if (csv == nullptr) {
      std::fprintf(stderr, "hopper-work-precision: cannot write --csv %s\n", csv_path.c_str());
      return 1;
    }
    std::fprintf(csv, "problem,method,setting,tolerance,error,cpu_seconds,evaluations\n");
    for (const Row& r : rows) {
      std::fprintf(csv, "hopper rollouts,%s,%s,%.3e,%.6e,%.6e,%.1f\n", r.method.c_str(),
                   r.setting.c_str(), r.tol, r.error, r.seconds, r.evaluations);
    }
    std::fclose(csv);
  }

  std::printf("gaitlab_bench hopper-work-precision: %s, %s, %s\n", kGitDescribe, kCompiler,
              kBuildType);
  std::printf(
      "\n### hopper rollouts (%zu drops, π_w = 0, %d fell in the reference; reference DOP853 at "
      "%.0e, %.1e s mean / %.1e s max from DP5 at %.0e, outcome differs %.1f%%; reference "
      "%.1f ms / rollout; event tolerance %s)\n\n",
      kDrops, ref_fell, reference_tolerance, floor.error, floor.max_error, reference_tolerance,
      100 * floor.differs, 1e3 * t_ref / kDrops,
      event_equal ? "= tolerance" : "min(tolerance, 1e-9)");
  if (!ref_failures.empty()) {
    std::printf("**reference (DOP853) or check (DP5) rollouts that failed (drop:status):%s**\n\n",
                ref_failures.c_str());
  }
  std::printf(
      "| setting | method | mean fall-time error [s] | max [s] | outcome differs | CPU µs / "
      "rollout | derivative evals / rollout |\n");
  std::printf("|---|---|---|---|---|---|---|\n");
  for (const Row& r : rows) {
    std::printf("| %s | %s | %.2e | %.2e | %.1f%% | %.1f | %.0f |%s\n", r.setting.c_str(),
                r.method.c_str(), r.error, r.max_error, 100 * r.differs, 1e6 * r.seconds,
                r.evaluations, r.failed > 0 ? " budget hit" : "");
  }
  return 0;
}

}  // namespace gaitlab::bench
