#pragma once
/// Reading the curved-foot walker's mass properties from a configuration table (shared by
/// fig4-8, frontal-plane and `gaitlab design-feet`).
#include "gaitlab/io/config.h"
#include "gaitlab/models/curved_foot/foot_design.h"

namespace gaitlab::experiments {

/// Reads the keys of a `[walker]` table (leg_mass, leg_inertia, hip_mass, leg_length,
/// com_below_hip, roll_inertia, inner_edge_angle, gravity) with their ranges; absent keys
/// keep the defaults of WalkerProperties (a Toddler-sized walker: 44 cm tall, 2.9 kg).
WalkerProperties read_walker(io::Config& walker);

}  // namespace gaitlab::experiments
