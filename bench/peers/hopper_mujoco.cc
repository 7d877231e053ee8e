#include "peers/hopper_mujoco.h"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>

namespace gaitlab::bench {
namespace {

using models::Hopper;

// The callback's context (MuJoCo's callbacks are global functions).
struct Context {
  const experiments::HopperTask* task = nullptr;
  bool in_contact = false;
  double anchor = 0;          // x_td [m]
  double touchdown_time = 0;  // [s]
  double stance_time = 0;     // T_s [s]: the last stance's duration (6.2)
};
Context g_context;

Hopper::State hopper_state(const mjData* d, double rest_length, double anchor) {
  Hopper::State s;
  s << d->qpos[0], d->qpos[1], d->qpos[2], d->qpos[2] + d->qpos[4], rest_length + d->qpos[3],
      d->qvel[0], d->qvel[1], d->qvel[2], d->qvel[2] + d->qvel[4], d->qvel[3], anchor;
  return s;
}

// Generalized forces in MuJoCo's coordinates (x, z, θ, r − r_s0, ψ = φ − θ): with φ = θ + ψ the
// hip torque's pair (+τ on θ, −τ on φ) becomes (0 on θ, −τ on ψ).
void passive(const mjModel*, mjData* d) {
  Context& c = g_context;
  const Hopper& h = c.task->hopper();
  if (d->qpos[1] < 0 && !c.in_contact) {
    c.in_contact = true;
    c.anchor = d->qpos[0];
    c.touchdown_time = d->time;
  } else if (d->qpos[1] >= 0 && c.in_contact) {
    c.in_contact = false;
    c.stance_time = d->time - c.touchdown_time;
  }
  const Hopper::State s = hopper_state(d, h.parameters().leg_rest_length, c.anchor);
  const auto& o = c.task->options();
  const double ts = o.gains.constant_stance_time ? o.gains.stance_time : c.stance_time;
  const Hopper::Input u =
      models::raibert_control(o.gains, h, models::autonomous_phase(h.parameters(), s), ts, s);
  const Eigen::Vector2d f = h.ground_force(s);
  d->qfrc_passive[0] = f.x();
  d->qfrc_passive[1] = f.y();
  d->qfrc_passive[2] = 0;
  d->qfrc_passive[3] = h.leg_force(s, u[1]) + u[2];
  d->qfrc_passive[4] = -u[0];
}

std::string mjcf(const models::HopperParameters& p, double dt) {
  auto n = [](double v) { return std::to_string(v); };
  std::string x = "<mujoco model=\"hopper\">\n";
  x += "  <option timestep=\"" + n(dt) + "\" gravity=\"0 0 " + n(-p.gravity) +
       "\" integrator=\"RK4\"/>\n";
  x += "  <worldbody>\n    <body name=\"leg\">\n";
  x += "      <joint name=\"x\" type=\"slide\" axis=\"1 0 0\"/>\n";
  x += "      <joint name=\"z\" type=\"slide\" axis=\"0 0 1\"/>\n";
  x += "      <joint name=\"theta\" type=\"hinge\" axis=\"0 1 0\"/>\n";
  x += "      <inertial pos=\"0 0 " + n(p.foot_to_leg_com) + "\" mass=\"" + n(p.leg_mass) +
       "\" diaginertia=\"" + n(p.leg_inertia) + " " + n(p.leg_inertia) + " " + n(p.leg_inertia) +
       "\"/>\n";
  x += "      <body name=\"torso\" pos=\"0 0 " + n(p.leg_rest_length) + "\">\n";
  x += "        <joint name=\"r\" type=\"slide\" axis=\"0 0 1\"/>\n";
  x += "        <joint name=\"psi\" type=\"hinge\" axis=\"0 1 0\"/>\n";
  x += "        <inertial pos=\"0 0 " + n(p.hip_to_body_com) + "\" mass=\"" + n(p.body_mass) +
       "\" diaginertia=\"" + n(p.body_inertia) + " " + n(p.body_inertia) + " " + n(p.body_inertia) +
       "\"/>\n";
  x += "      </body>\n    </body>\n  </worldbody>\n</mujoco>\n";
  return x;
}

}  // namespace

struct MujocoHopper::Impl {
  const experiments::HopperTask* task;
  mjModel* m = nullptr;
  mjData* d = nullptr;
};

MujocoHopper::MujocoHopper(const experiments::HopperTask& task, double dt)
    : impl_(new Impl{&task, nullptr, nullptr}) {
  const std::string xml = mjcf(task.hopper().parameters(), dt);
  // MuJoCo 2.2.2 loads models from files or a virtual file system: use the latter.
  // (mjVFS holds megabytes of name buffers: on the heap, not the stack.)
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  mj_makeEmptyFileVFS(vfs.get(), "hopper.xml", static_cast<int>(xml.size()));
  const int i = mj_findFileVFS(vfs.get(), "hopper.xml");
  std::copy(xml.begin(), xml.end(), static_cast<char*>(vfs->filedata[i]));
  char error[1000] = "";
  impl_->m = mj_loadXML("hopper.xml", vfs.get(), error, sizeof(error));
  mj_deleteVFS(vfs.get());
  if (!impl_->m) {
    delete impl_;
    throw std::runtime_error(std::string("MuJoCo hopper: ") + error);
  }
  impl_->d = mj_makeData(impl_->m);
}

MujocoHopper::~MujocoHopper() {
  mj_deleteData(impl_->d);
  mj_deleteModel(impl_->m);
  delete impl_;
}

MujocoHopperRollout MujocoHopper::rollout(const experiments::HopperInitialCondition& ic) {
  const experiments::HopperTask& task = *impl_->task;
  mjModel* m = impl_->m;
  mjData* d = impl_->d;
  mj_resetData(m, d);
  const Hopper::State s = task.initial_state(ic);
  d->qpos[0] = s.foot_x();
  d->qpos[1] = s.foot_z();
  d->qpos[2] = s.leg_angle();
  d->qpos[3] = s.leg_length() - task.hopper().parameters().leg_rest_length;
  d->qpos[4] = s.body_angle() - s.leg_angle();
  g_context = Context{&task, false, 0, 0, task.options().gains.stance_time};
  mjcb_passive = passive;
  const auto& p = task.hopper().parameters();
  MujocoHopperRollout r;
  const double horizon = task.options().horizon;
  while (d->time < horizon - 1e-12) {
    mj_step(m, d);
    ++r.steps;
    const double hip = d->qpos[1] + (1.0 + d->qpos[3]) * std::cos(d->qpos[2]);
    const double body = hip + p.hip_to_body_com * std::cos(d->qpos[2] + d->qpos[4]);
    if (std::min(hip, body) - p.body_radius <= 0) {
      r.fell = true;
      break;
    }
  }
  mjcb_passive = nullptr;
  r.duration = d->time;
  return r;
}

}  // namespace gaitlab::bench
