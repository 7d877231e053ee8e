#pragma once
/// The outputs the 3D walker experiments share (fig4-10, fig5-2, fig5-3, table5-7): the fitted
/// return-map eigenvalues of a set of trials, a recorded trajectory with its filtered roll and
/// animation, the steady cycle's summary, and the sensed section's spread against the true one.
/// Each writes CSV/JSON through ctx.writer and its numbers into ctx.metrics.
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "gaitlab/analysis/fit_return_map.h"
#include "gaitlab/experiments/experiment.h"
#include "gaitlab/models/toddler/recording.h"
#include "gaitlab/models/toddler/stability_trials.h"

namespace gaitlab::experiments {

/// Each section component's spread about its trial's mean (the first `skip` crossings left
/// out; the deviations the thesis's fit regresses on), as sensed and in truth. The excess of
/// `sensed` over `truth` is the sensor noise, which least squares takes for signal: on a
/// component with ratio r it keeps about 1/r² of the slope (errors in variables).
struct SectionSpread {
  Eigen::VectorXd sensed, truth;  // per component, in its units
  Eigen::VectorXd ratio;          // sensed / truth, NaN where truth does not vary
  int worst = -1;                 // the component of the largest ratio (-1: none)
  double ratio_max = std::numeric_limits<double>::quiet_NaN();
};

/// The SectionSpread of the same trials `sensed` and in `truth` (empty if their dimensions
/// differ).
SectionSpread section_spread(const std::vector<analysis::Trial>& sensed,
                             const std::vector<analysis::Trial>& truth, int skip);

/// The largest eigenvalue modulus of the return map fitted to `trials` with `options` (no
/// bootstrap); NaN when there are too few crossings to fit.
double largest_eigenvalue_modulus(const std::vector<analysis::Trial>& trials,
                                  const analysis::ReturnMapFitOptions& options);

/// A set of trials in brief, without bootstrap: how many fell, their true-state section
/// crossings, and the largest eigenvalue modulus through the thesis's pipeline
/// (thesis_fit_options) and of the true state (true_state_fit_options), each NaN when there
/// are too few crossings to fit.
struct TrialsSummary {
  int fell = 0;
  int crossings = 0;
  double largest_eigenvalue = std::numeric_limits<double>::quiet_NaN();
  double true_state_largest_eigenvalue = std::numeric_limits<double>::quiet_NaN();
};

/// The TrialsSummary of `results`, the first `skip` crossings of each left out of the fits.
TrialsSummary summarize_trials(const std::vector<models::walker3d::TrialResult>& results, int skip);

/// The thesis's pipeline fit of a set of trials (thesis_fit_options, on all trials) and each
/// section component's spread over them, the units its modes are read in.
struct PipelineFit {
  analysis::ReturnMapFit fit;
  Eigen::VectorXd scale;  // analysis::component_spread of the fitted trials
};

/// Fits the return map of `results` with bootstrap intervals (thesis 4.5); writes
/// eigenvalues_<key>.csv and the metrics <key>_*. `thesis` are the thesis's eigenvalue moduli
/// (largest first); `stream` seeds the bootstrap. Returns the pipeline's fit, or nothing when
/// there are too few crossings to fit.
std::optional<PipelineFit> report_eigenvalues(
    RunContext& ctx, const std::string& key, const std::string& what,
    const std::vector<models::walker3d::TrialResult>& results, const models::walker3d::TrialSpec& s,
    const std::vector<double>& thesis, std::uint64_t stream);

/// What moves in the modes of `pipeline`, report_eigenvalues's fit (thesis 5.7 found the
/// eigenvectors "difficult to interpret since they are sensitive to the units and scale of our
/// data": each component is taken in units of its spread, analysis::mode_shares). Metrics:
/// <key>_largest_mode_{yaw,leg_pitch,roll_rate,body_pitch}_share, the share of each group of
/// section components in the largest mode's eigenvector (the four sum to 1; body pitch is 0 on
/// the 7-D passive walker's section); <key>_largest_mode_angle, |arg λ| of the largest
/// eigenvalue [rad] (0: a real, non-oscillating mode; `thesis_angle`, NaN for none, is the
/// thesis's); and <key>_roll_rate_mode_eigenvalue and, on the 9-D section,
/// <key>_body_pitch_mode_eigenvalue: the modulus of the mode with the largest share of the
/// roll rate (the gait's energy, which the ankle-roll controllers act on) and of the computer's
/// pitch (which it swings in freely from the hip, 5.1). Nothing when there is no fit.
void report_modes(RunContext& ctx, const std::string& key,
                  const std::optional<PipelineFit>& pipeline, double thesis_angle);

/// Writes <prefix>trajectory.csv, <prefix>roll_filtered.csv (4th-order Butterworth, 8 Hz, zero
/// phase, as in 4.5) and <prefix>animation.json of the recording.
void write_recording(RunContext& ctx, const models::walker3d::Params& p,
                     const models::walker3d::Recording& rec, const std::string& title,
                     const std::string& prefix);

/// The metrics <key>_fell, _roll_amplitude, _step_frequency, _section_roll_rate and _footfalls
/// of the recording's last `window` seconds [s].
void report_cycle(RunContext& ctx, const std::string& key, const models::walker3d::Recording& rec,
                  double window);

/// The setting of Fig. 5-2 and 5-3: Toddler on flat ground ([walker] over
/// toddler_on_flat_ground()), its [environment], and the start and length of the recording
/// ([trajectory]: initial_roll, initial_roll_rate, duration).
struct LimitCycleSetup {
  models::walker3d::Params walker;
  models::walker3d::EnvironmentOptions environment;
  models::walker3d::RecordingSpec run;
};

/// Reads [walker], [environment] and [trajectory] into a LimitCycleSetup.
LimitCycleSetup read_limit_cycle_setup(io::Config& config);

/// Records the setup's trajectory under `controller`, written with write_recording and
/// summarised by report_cycle (the metrics cycle_*).
void record_limit_cycle(RunContext& ctx, const LimitCycleSetup& setup,
                        models::walker3d::Controller& controller, const std::string& title);

/// Fig. 5-2's whole run: call after reading the controller's table; this reads the setup,
/// calls ctx.parameters_read() and records it.
void record_limit_cycle(io::Config& config, RunContext& ctx,
                        models::walker3d::Controller& controller, const std::string& title);

}  // namespace gaitlab::experiments
