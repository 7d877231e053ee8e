#pragma once
/// What the hopper's experiments (fig6-2, fig6-3, fig6-4) write and read beside a HopperTask:
/// the sampled trajectory as a CSV table, the robot as the viewer's scene, and the weights of
/// π_w from a hopper-search weights.json.
#include <array>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "gaitlab/io/animation.h"
#include "gaitlab/io/results.h"
#include "gaitlab/models/hopper/task.h"

namespace gaitlab::experiments {

/// The sampled trajectory of a trace: time, plant state, the hip and body points, the
/// controller's phase and the running cost, one row per sample.
io::CsvTable hopper_trajectory_table(const HopperTask& task, const HopperTrace& trace);

/// The robot as the viewer's scene: the leg's lower part (from the foot), its upper part (into
/// the hip) and the body coloured `body_rgba`, posed at every sample of the trace (both sides of
/// an event share a time: one is kept). Traces: body angle, leg angle, foot height, leg length.
io::Animation hopper_animation(const HopperTask& task, const HopperTrace& trace,
                               const std::string& title, std::array<double, 4> body_rgba);

/// The weights of π_w and the network they are for.
struct HopperWeights {
  std::vector<double> weights;
  models::HopperNetwork network;
};

/// The hopper plant a weights file was trained on, recorded in weights.json as "plant": bumped
/// whenever the plant's dynamics change, so that weights of another plant are refused.
/// "hopper-setpoint-stop-1": the leg stop moves with the actuated set-point (Raibert's leg).
inline constexpr const char* kHopperPlantVersion = "hopper-setpoint-stop-1";

/// Reads a hopper-search weights.json ({"plant": kHopperPlantVersion, "weights": [...],
/// "hidden": H, optional "torque_scale", "force_scale"}) over `base`'s other settings. Throws
/// io::ConfigError naming `source`, the key 'weights' and the file when it cannot be read, is
/// not JSON, lacks a field, was trained on another plant, has the wrong number of weights for
/// its network, or holds a non-finite weight.
HopperWeights read_hopper_weights(const std::string& source, const std::filesystem::path& path,
                                  const models::HopperNetwork& base);

/// The same from the file's text; `where` names the file in messages (read_hopper_weights gives
/// "SOURCE: key 'weights': PATH"). Throws io::ConfigError as read_hopper_weights does.
HopperWeights parse_hopper_weights(std::string_view text, const std::string& where,
                                   const models::HopperNetwork& base);

}  // namespace gaitlab::experiments
