#pragma once
/// A saved physics state of an mjData (time, qpos, qvel, act, controls, warm start), restored
/// exactly: stepping from a restored state reproduces the original trajectory bit for bit.
#include <algorithm>
#include <vector>

#include <mujoco/mujoco.h>

namespace gaitlab::mujoco {

/// Snapshot of the integration state of an mjData.
struct State {
  double time = 0;  // s
  std::vector<mjtNum> qpos, qvel, act, ctrl, qacc_warmstart;

  /// Copies the state out of `d` (for model `m`).
  static State save(const mjModel* m, const mjData* d) {
    State s;
    s.time = d->time;
    s.qpos.assign(d->qpos, d->qpos + m->nq);
    s.qvel.assign(d->qvel, d->qvel + m->nv);
    s.act.assign(d->act, d->act + m->na);
    s.ctrl.assign(d->ctrl, d->ctrl + m->nu);
    s.qacc_warmstart.assign(d->qacc_warmstart, d->qacc_warmstart + m->nv);
    return s;
  }

  /// Writes the state into `d` and recomputes the derived quantities (mj_forward). The sizes
  /// must be those of `m` (a state saved from the same model).
  void restore(const mjModel* m, mjData* d) const {
    d->time = time;
    std::copy(qpos.begin(), qpos.end(), d->qpos);
    std::copy(qvel.begin(), qvel.end(), d->qvel);
    std::copy(act.begin(), act.end(), d->act);
    std::copy(ctrl.begin(), ctrl.end(), d->ctrl);
    std::copy(qacc_warmstart.begin(), qacc_warmstart.end(), d->qacc_warmstart);
    mj_forward(m, d);
  }
};

}  // namespace gaitlab::mujoco
