#include "gaitlab/models/toddler/recording.h"

namespace gaitlab::models::walker3d {

Recording record(const Params& p, const EnvironmentOptions& o, Controller* controller, double roll,
                 double roll_rate, double duration, std::uint64_t seed, std::uint64_t stream) {
  Environment env(p, o, seed, stream);
  env.reset(roll, roll_rate);
  Recording rec;
  const double sample = 0.01, frame = 0.04;  // 100 Hz (the thesis's rate); 25 frames/s
  double next_sample = 0, next_frame = 0;
  const mjModel* m = env.walker().model().get();
  const mjData* d = env.walker().data().get();
  rec.fell = !env.run(duration, controller, [&](const Coordinates& c) {
    if (c.time + 1e-9 >= next_sample) {
      rec.table.add_row({c.time, c.roll, c.roll_rate, c.yaw, c.left_pitch, c.right_pitch,
                         c.body_pitch, c.ankle[0], c.ankle[1], c.forward});
      next_sample += sample;
    }
    if (c.time + 1e-9 >= next_frame) {
      rec.frame_times.push_back(c.time);
      rec.frames.emplace_back(d->qpos, d->qpos + m->nq);
      next_frame += frame;
    }
  });
  rec.footfalls = env.footfalls();
  rec.crossings = env.crossings();
  return rec;
}

}  // namespace gaitlab::models::walker3d
