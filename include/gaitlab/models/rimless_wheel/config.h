#pragma once
/// The rimless wheel's config reader (fig4-3, fig4-4).
#include "gaitlab/io/config.h"
#include "gaitlab/models/rimless_wheel/rimless_wheel.h"

namespace gaitlab::models {

/// Reads the table [model] (mass, leg_length, gravity, half_angle, slope) of `config` over
/// RimlessWheel::Params' defaults; throws io::ConfigError naming a key out of range. The model's
/// own validation runs when the wheel is built.
RimlessWheel::Params read_rimless_wheel(io::Config& config);

}  // namespace gaitlab::models
