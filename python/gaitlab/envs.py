"""Gymnasium-style environments on gaitlab's simulators, usable without gymnasium installed
and real ``gymnasium.Env`` subclasses (registered under the same ids) when it is importable.

    gaitlab/CompassGait-v0    hip torque on the compass gait (slope or flat ground)
    gaitlab/Hopper-v0         a residual (hip torque, leg force) on Raibert's controller
    gaitlab/ToddlerStride-v0  one step per return-map crossing: the thesis learner's view
    gaitlab/Toddler-v0        ankle set-points at the control rate, the noisy estimate out

``reset(seed=None, options=None)`` → (obs, info); ``step(a)`` → (obs, reward, terminated,
truncated, info). Observations are float32 in bounded Boxes (clipped into them), actions are
clipped into theirs. Each episode's randomness comes from ``self.np_random`` (seeded by
``reset(seed=)``), so ``reset()`` after ``reset(seed=s)`` is deterministic.
``ThreadedVectorEnv`` steps copies in threads (the C++ steps release the GIL), batch first,
with next-step autoreset. ``check_env`` repeats gymnasium's checks.
"""
from __future__ import annotations

import inspect
import math
from concurrent.futures import ThreadPoolExecutor

import numpy as np

from . import _gaitlab

try:  # gymnasium is optional (not packaged in Debian)
    import gymnasium as _gym
    from gymnasium import spaces as _spaces
    HAVE_GYMNASIUM = True
except ImportError:  # pragma: no cover - depends on the machine
    _gym = None
    _spaces = None
    HAVE_GYMNASIUM = False


class Box:
    """A minimal ``gymnasium.spaces.Box`` for when gymnasium is absent: bounds, shape, dtype,
    ``seed``, ``sample`` (uniform in the bounds) and ``contains``."""

    def __init__(self, low, high, shape=None, dtype=np.float32, seed=None):
        self.dtype = np.dtype(dtype)
        shape = tuple(shape) if shape is not None else np.shape(low)
        self.shape = shape
        self.low = np.broadcast_to(np.asarray(low, dtype=self.dtype), shape).copy()
        self.high = np.broadcast_to(np.asarray(high, dtype=self.dtype), shape).copy()
        if not np.all(self.low <= self.high):
            raise ValueError("Box: low must be <= high")
        self._rng = np.random.default_rng(seed)

    def seed(self, seed=None):
        self._rng = np.random.default_rng(seed)
        return [seed]

    def sample(self):
        return self._rng.uniform(self.low, self.high).astype(self.dtype)

    def contains(self, x) -> bool:
        x = np.asarray(x)
        return (x.shape == self.shape and np.can_cast(x.dtype, self.dtype)
                and bool(np.all(x >= self.low)) and bool(np.all(x <= self.high)))

    def is_bounded(self, manner: str = "both") -> bool:
        return bool(np.all(np.isfinite(self.low)) and np.all(np.isfinite(self.high)))

    def __repr__(self):
        return f"Box({self.low.min()}, {self.high.max()}, {self.shape}, {self.dtype})"

    def __eq__(self, other):
        return (isinstance(other, Box) and self.shape == other.shape and self.dtype == other.dtype
                and np.array_equal(self.low, other.low) and np.array_equal(self.high, other.high))


def make_box(low, high, shape=None, dtype=np.float32):
    """A gymnasium Box when gymnasium is importable, else gaitlab's own."""
    if HAVE_GYMNASIUM:
        return _spaces.Box(low=np.asarray(low, dtype=dtype), high=np.asarray(high, dtype=dtype),
                           shape=shape, dtype=dtype)
    return Box(low, high, shape, dtype)


_EnvBase = _gym.Env if HAVE_GYMNASIUM else object


class GaitlabEnv(_EnvBase):
    """Base of gaitlab's environments: the seeding of gymnasium.Env (``np_random`` from
    ``reset(seed=)``), clipping of actions and observations into their Boxes, and the episode
    step limit (``max_episode_steps`` → truncated)."""

    metadata = {"render_modes": []}
    render_mode = None
    spec = None

    def __init__(self, max_episode_steps: int):
        self._np_random = None
        self._max_episode_steps = int(max_episode_steps)
        self._elapsed = 0

    @property
    def np_random(self) -> np.random.Generator:
        if self._np_random is None:
            self._np_random = np.random.default_rng()
        return self._np_random

    @np_random.setter
    def np_random(self, value):
        self._np_random = value

    def _seed(self, seed):
        if HAVE_GYMNASIUM:
            _gym.Env.reset(self, seed=seed)
        elif seed is not None:
            self._np_random = np.random.default_rng(seed)
        self._elapsed = 0

    def _episode_seed(self) -> int:
        """A 63-bit seed for the C++ environment's stream, drawn from np_random."""
        return int(self.np_random.integers(0, 2**63 - 1))

    def _observe(self, x) -> np.ndarray:
        space = self.observation_space
        return np.clip(np.asarray(x, dtype=np.float64), space.low, space.high).astype(np.float32)

    def _act(self, a) -> np.ndarray:
        space = self.action_space
        a = np.asarray(a, dtype=np.float64)
        if a.size != int(np.prod(space.shape)):
            raise ValueError(f"action: expected shape {space.shape}, got {a.shape}")
        a = a.reshape(space.shape)
        if not np.all(np.isfinite(a)):
            raise ValueError("action: must be finite")
        return np.clip(a, space.low, space.high)

    def _tick(self) -> bool:
        """Counts a step; True when the episode's step limit is reached (truncation)."""
        self._elapsed += 1
        return self._elapsed >= self._max_episode_steps

    def render(self):
        return None

    def close(self):
        pass


# The passive compass gait's post-impact fixed point, per parameter set (computed once).
_compass_fixed_points: dict = {}


def _compass_fixed_point(gait) -> np.ndarray:
    key = tuple(sorted(gait.params.items()))
    if key not in _compass_fixed_points:
        fp = gait.step_map().find_fixed_point([-0.22, 1.09, 0.38])
        if not fp["converged"]:  # e.g. flat ground: no passive gait; start from the 3° one's
            fp = _gaitlab.CompassGait().step_map().find_fixed_point([-0.22, 1.09, 0.38])
        _compass_fixed_points[key] = fp["x"]
    return _compass_fixed_points[key].copy()


class CompassGaitEnv(GaitlabEnv):
    """gaitlab/CompassGait-v0: the compass gait (thesis 4.2) with a hip torque τ held over each
    control interval ``dt``.

    Action: τ [N m] in [−max_torque, max_torque]. Observation: (θst, θsw, θ̇st, θ̇sw).
    Reward: the hip's progress along the slope in the interval [m] − torque_cost·τ²·dt; a fall
    ends the episode (terminated) with −1. Reset: the passive gait's post-impact fixed point
    (of this slope, or of 3° when there is none) perturbed uniformly by ±reset_noise.
    Keyword arguments: the CompassGait parameters (slope=0 for flat ground), dt, max_torque,
    torque_cost, reset_noise, max_episode_steps.
    """

    def __init__(self, *, dt: float = 0.05, max_torque: float = 5.0, torque_cost: float = 1e-3,
                 reset_noise: float = 0.02, max_episode_steps: int = 400, **params):
        super().__init__(max_episode_steps)
        self.gait = _gaitlab.CompassGait(**params)
        self.dt, self.torque_cost, self.reset_noise = dt, torque_cost, reset_noise
        self._core = _gaitlab.CompassGaitEnvCore(self.gait, dt)
        self.action_space = make_box(-max_torque, max_torque, (1,))
        bound = np.array([math.pi, math.pi, 30.0, 30.0])
        self.observation_space = make_box(-bound, bound, (4,))
        self._x = None

    def _hip(self, x) -> float:
        p = self.gait.params
        return x[4] + p["leg_length"] * math.sin(x[0] - p["slope"])

    def reset(self, *, seed=None, options=None):
        self._seed(seed)
        c = _compass_fixed_point(self.gait)
        c = c + self.np_random.uniform(-self.reset_noise, self.reset_noise, size=3)
        if options and "section" in options:
            c = np.asarray(options["section"], dtype=float)
        self._x = self.gait.section_lift(c)
        self._core.reset(self._x)
        return self._observe(self._x[:4]), {"section": c, "time": 0.0}

    def step(self, action):
        tau = float(self._act(action)[0])
        hip0 = self._hip(self._x)
        x, strikes, fell = self._core.step(tau)
        self._x = x
        reward = self._hip(x) - hip0 - self.torque_cost * tau * tau * self.dt
        if fell:
            reward -= 1.0
        truncated = self._tick() and not fell
        info = {"heel_strikes": strikes, "time": self._core.time, "state": x}
        return self._observe(x[:4]), float(reward), bool(fell), bool(truncated), info


class HopperEnv(GaitlabEnv):
    """gaitlab/Hopper-v0: the planar one-leg hopper (thesis 6) under Raibert's controller plus a
    residual held over each ``dt`` — exactly the task's u = π_raibert + π_w with π_w's output
    replaced by the action, so a = 0 is Raibert's controller.

    Action: (hip torque, leg force) in network output units, [−1, 1]² (× 50 N m, × 200 N).
    Observation: the plant's 11 states (Hopper.state_names), clipped to broad bounds.
    Reward: −(α g − 1)·dt, the negative of thesis 6.3's cost increment (positive while hopping
    near the target). A fall terminates (info['status'] 'fell'), as does the rare end of the
    simulation by its step budget (info['status'] names it); the task's horizon (5 s)
    truncates. Reset: a drop of
    thesis 6.4's distribution drawn from np_random (``drops='thesis'``), or upright with small
    angles (``drops='upright'``), or options={'drop': (body_angle, leg_angle, height)}.
    """

    def __init__(self, *, dt: float = 0.02, drops: str = "thesis", **task_options):
        self._core = _gaitlab.HopperEnvCore(dt, **task_options)
        self._task = _gaitlab.HopperTask(**task_options)
        super().__init__(int(round(self._core.horizon / dt)))
        if drops not in ("thesis", "upright"):
            raise ValueError("drops: expected 'thesis' or 'upright'")
        self.dt, self.drops = dt, drops
        self.action_space = make_box(-1.0, 1.0, (2,))
        bound = np.array([100.0, 100.0, 4 * math.pi, 4 * math.pi, 3.0,
                          100.0, 100.0, 200.0, 200.0, 100.0, 100.0])
        self.observation_space = make_box(-bound, bound, (11,))

    def reset(self, *, seed=None, options=None):
        self._seed(seed)
        if options and "drop" in options:
            drop = np.asarray(options["drop"], dtype=float)
        elif self.drops == "thesis":
            drop = self._task.sample_drops(1, self._episode_seed())[0]
        else:
            phi = self.np_random.uniform(-0.2, 0.2)
            drop = np.array([phi, phi - self.np_random.uniform(-0.2, 0.2), 1.8])
        x = self._core.reset(drop)
        return self._observe(x), {"drop": drop, "time": 0.0}

    def step(self, action):
        a = self._act(action)
        x, cost, status = self._core.step(float(a[0]), float(a[1]))
        terminated = status != "ok"  # a fall, or (rarely) a step budget under contact chatter
        truncated = self._tick() and not terminated
        return (self._observe(x), float(-cost), terminated, bool(truncated),
                {"time": self._core.time, "state": x, "status": status})


class ToddlerEnv(GaitlabEnv):
    """gaitlab/Toddler-v0: the calibrated Toddler in MuJoCo (thesis 5) at the control rate:
    each step holds the four ankle set-points (left roll, right roll, left pitch, right pitch)
    [rad] to the next control tick (intervals uniform in 0.01 ± 0.004 s), then returns the
    noisy state estimate (Toddler-v0's 18 observation_names), as a controller on the robot
    sees it (models::walker3d::Environment::control_step).

    Reward: at each return-map crossing (θ_roll = 0, θ̇_roll > 0) in the tick,
    −½(θ̇_roll − desired_rate)² (the thesis's cost 5.6); a fall terminates with −fall_cost.
    Reset: upright, rolling at a rate uniform in [0.2, 1.2] rad/s (or options={'roll': ...,
    'roll_rate': ...}). Keyword arguments: slope, sole_friction, timestep, control_interval,
    control_interval_spread, angle_noise, rate_noise, disturbance_torque, fall_roll,
    fall_pitch (the C++ defaults), desired_rate (1.0 rad/s: the thesis's x_d, and the
    calibrated Toddler's passive gait's, fig5-4), fall_cost, max_episode_steps.
    """

    def __init__(self, *, desired_rate: float = 1.0, fall_cost: float = 2.0,
                 max_episode_steps: int = 1000, **settings):
        super().__init__(max_episode_steps)
        self._core = _gaitlab.ToddlerEnvCore(**settings)
        self.settings = self._core.settings
        self.desired_rate, self.fall_cost = desired_rate, fall_cost
        r = self.settings["ankle_range"]
        self.action_space = make_box(-r, r, (4,))
        bound = np.array([math.pi] * 2 + [math.pi, 50.0] * 4 + [math.pi] * 4 + [50.0] * 4)
        bound[1] = 50.0  # roll rate
        self.observation_space = make_box(-bound, bound, (18,))
        self.observation_names = self._core.observation_names

    def reset(self, *, seed=None, options=None):
        self._seed(seed)
        options = options or {}
        rate = options.get("roll_rate", self.np_random.uniform(0.2, 1.2))
        roll = options.get("roll", 0.0)
        obs = self._core.reset(self._episode_seed(), roll, rate)
        return self._observe(obs), {"time": 0.0}

    def step(self, action):
        a = self._act(action)
        obs, crossings, fell = self._core.step(a)
        reward = float(np.sum(-0.5 * (crossings[:, 6] - self.desired_rate) ** 2))
        if fell:
            reward -= self.fall_cost
        truncated = self._tick() and not fell
        info = {"time": self._core.time, "crossings": crossings}
        return self._observe(obs), reward, bool(fell), bool(truncated), info


class ToddlerStrideEnv(GaitlabEnv):
    """gaitlab/ToddlerStride-v0: Toddler one stride at a time, as the thesis's learner sees it
    (5.4–5.6). A step is the run from one return-map crossing to the next (detected from the
    noisy estimate), under the learner's policy u_ra = π_w(θ̂, θ̂̇), u_la = π_w(−θ̂, −θ̂̇) on
    5 × 7 overlapping tiles (models/toddler/actor_critic.h) with the action as its weights w.

    Action: w (35,), in ±2·max_command. Observation: (x̂,), the estimated roll rate at the
    crossing [rad/s]. Reward: −½(x̂ − desired_rate)² (eq. 5.6). A fall terminates with
    −fall_cost; standing still (a halt) terminates with the cost of x̂ = 0. max_episode_steps
    strides truncate (10: about the thesis's 10 s trials). info['active'] marks the tiles the
    policy used in the stride (the learner's b_n, eq. 5.11). Reset: θ = 0 rolling at a rate
    uniform in [min_reset_rate, value_rate_max] (or options={'roll_rate': ...}).
    Keyword arguments: those of Toddler-v0, and max_command, mirror_sign, still_time,
    max_step_time (the C++ learner's defaults; learner_defaults()).
    """

    def __init__(self, *, desired_rate: float = 1.0, max_episode_steps: int = 10, **settings):
        super().__init__(max_episode_steps)
        d = _gaitlab.ToddlerStrideCore.learner_defaults()
        self.fall_cost = settings.pop("fall_cost", d["fall_cost"])
        self._core = _gaitlab.ToddlerStrideCore(desired_rate=desired_rate, **settings)
        self.desired_rate = desired_rate
        self.learner_defaults = d
        w = 2 * settings.get("max_command", d["max_command"])
        self.action_space = make_box(-w, w, (self._core.weights,))
        self.observation_space = make_box(-5.0, 5.0, (1,))

    def cost(self, rate: float) -> float:
        """g(x) = ½(x − x_d)² (eq. 5.6)."""
        return 0.5 * (rate - self.desired_rate) ** 2

    def reset(self, *, seed=None, options=None):
        self._seed(seed)
        d = self.learner_defaults
        rate = (options or {}).get("roll_rate",
                                   self.np_random.uniform(d["min_reset_rate"], d["value_rate_max"]))
        x = self._core.reset(self._episode_seed(), rate)
        return self._observe([x]), {"time": 0.0, "reset_rate": rate}

    def step(self, action):
        w = self._act(action)
        r = self._core.step(w)
        outcome = r["outcome"]
        if outcome == "crossing":
            x, reward, terminated = r["rate"], -self.cost(r["rate"]), False
        elif outcome == "halted":
            x, reward, terminated = 0.0, -self.cost(0.0), True
        else:
            x, reward, terminated = 0.0, -self.fall_cost, True
        truncated = self._tick() and not terminated
        info = {"outcome": outcome, "time": r["time"], "ticks": r["ticks"],
                "section": r["section"], "active": r["active"]}
        return self._observe([x]), float(reward), bool(terminated), bool(truncated), info


ENVIRONMENTS = {
    "gaitlab/CompassGait-v0": CompassGaitEnv,
    "gaitlab/Hopper-v0": HopperEnv,
    "gaitlab/ToddlerStride-v0": ToddlerStrideEnv,
    "gaitlab/Toddler-v0": ToddlerEnv,
}


def make(env_id: str, **kwargs) -> GaitlabEnv:
    """The environment registered as ``env_id`` (one of ENVIRONMENTS), with its keyword
    arguments. With gymnasium installed, ``gymnasium.make(env_id)`` works too."""
    if env_id not in ENVIRONMENTS:
        raise ValueError(f"env_id: unknown {env_id!r}; known: {', '.join(ENVIRONMENTS)}")
    return ENVIRONMENTS[env_id](**kwargs)


if HAVE_GYMNASIUM:  # pragma: no cover - depends on the machine
    for _id, _cls in ENVIRONMENTS.items():
        if _id not in _gym.registry:
            _gym.register(id=_id, entry_point=f"gaitlab.envs:{_cls.__name__}")


class ThreadedVectorEnv:
    """``num_envs`` copies of an environment stepped in ``threads`` threads (the C++ steps
    release the GIL, so they overlap). Batch first: observations (num_envs, *obs_shape),
    rewards, terminated, truncated (num_envs,). Next-step autoreset (gymnasium 1.x): the step
    after an episode ends resets that copy (its action ignored, reward 0). ``infos`` is a dict
    of per-key object arrays with a boolean mask under '_key', as gymnasium's vector envs.
    Results do not depend on the number of threads (each copy has its own generator)."""

    def __init__(self, env_fns, threads: int | None = None):
        self.envs = [fn() for fn in env_fns]
        self.num_envs = len(self.envs)
        if self.num_envs < 1:
            raise ValueError("env_fns: need at least one environment")
        self.single_observation_space = self.envs[0].observation_space
        self.single_action_space = self.envs[0].action_space
        o, a = self.single_observation_space, self.single_action_space
        self.observation_space = make_box(np.broadcast_to(o.low, (self.num_envs,) + o.shape),
                                          np.broadcast_to(o.high, (self.num_envs,) + o.shape),
                                          (self.num_envs,) + o.shape, o.dtype)
        self.action_space = make_box(np.broadcast_to(a.low, (self.num_envs,) + a.shape),
                                     np.broadcast_to(a.high, (self.num_envs,) + a.shape),
                                     (self.num_envs,) + a.shape, a.dtype)
        self._pool = ThreadPoolExecutor(max_workers=threads or self.num_envs)
        self._autoreset = np.zeros(self.num_envs, dtype=bool)

    @staticmethod
    def _merge(infos):
        out = {}
        for i, info in enumerate(infos):
            for k, v in info.items():
                if k not in out:
                    out[k] = np.empty(len(infos), dtype=object)
                    out["_" + k] = np.zeros(len(infos), dtype=bool)
                out[k][i] = v
                out["_" + k][i] = True
        return out

    def reset(self, *, seed=None, options=None):
        if seed is None:
            seeds = [None] * self.num_envs
        elif isinstance(seed, int):
            seeds = [seed + i for i in range(self.num_envs)]
        else:
            seeds = list(seed)
        results = list(self._pool.map(lambda i: self.envs[i].reset(seed=seeds[i], options=options),
                                      range(self.num_envs)))
        self._autoreset[:] = False
        return np.stack([r[0] for r in results]), self._merge([r[1] for r in results])

    def step(self, actions):
        actions = np.asarray(actions)
        if actions.shape[0] != self.num_envs:
            raise ValueError(f"actions: expected a batch of {self.num_envs}, got {actions.shape}")

        def one(i):
            if self._autoreset[i]:
                obs, info = self.envs[i].reset()
                return obs, 0.0, False, False, info
            return self.envs[i].step(actions[i])

        results = list(self._pool.map(one, range(self.num_envs)))
        obs = np.stack([r[0] for r in results])
        rewards = np.array([r[1] for r in results], dtype=np.float64)
        terminated = np.array([r[2] for r in results], dtype=bool)
        truncated = np.array([r[3] for r in results], dtype=bool)
        self._autoreset = terminated | truncated
        return obs, rewards, terminated, truncated, self._merge([r[4] for r in results])

    def close(self):
        self._pool.shutdown()
        for e in self.envs:
            e.close()


def _in_box(space, x) -> bool:
    return space.contains(x)


def check_env(env, *, steps: int = 20, seed: int = 123) -> None:
    """Gymnasium's check_env checks, repeated without gymnasium (AssertionError on a failure):
    reset/step signatures and return types, bounded Box spaces and their dtypes, observations
    inside the observation space, determinism of reset(seed=) and of the episode after it,
    and of reset() after reset(seed=)."""
    for name in ("action_space", "observation_space"):
        space = getattr(env, name)
        assert hasattr(space, "low") and hasattr(space, "high"), f"{name} is not a Box"
        assert np.all(np.isfinite(space.low)) and np.all(np.isfinite(space.high)), \
            f"{name} is not bounded"
        assert space.low.shape == space.shape and space.high.shape == space.shape
    assert env.observation_space.dtype == np.float32, "observations are not float32"
    params = inspect.signature(env.reset).parameters
    assert "seed" in params and "options" in params, "reset must take seed= and options="

    def episode(e, first_seed):
        out = []
        obs, info = e.reset(seed=first_seed)
        assert isinstance(info, dict), "reset must return (obs, info dict)"
        out.append(obs)
        e.action_space.seed(seed)
        for _ in range(steps):
            result = e.step(e.action_space.sample())
            assert isinstance(result, tuple) and len(result) == 5, \
                "step must return (obs, reward, terminated, truncated, info)"
            obs, reward, terminated, truncated, info = result
            assert isinstance(obs, np.ndarray) and obs.dtype == np.float32, "obs dtype"
            assert _in_box(e.observation_space, obs), f"obs {obs} outside the observation space"
            assert isinstance(reward, (float, np.floating)) and math.isfinite(reward), "reward"
            assert isinstance(terminated, (bool, np.bool_)), "terminated must be a bool"
            assert isinstance(truncated, (bool, np.bool_)), "truncated must be a bool"
            assert isinstance(info, dict), "info must be a dict"
            out.append((obs, reward, terminated, truncated))
            if terminated or truncated:
                obs, _ = e.reset()
                out.append(obs)
        return out

    obs, info = env.reset(seed=seed)
    assert isinstance(obs, np.ndarray) and obs.dtype == np.float32, "reset obs dtype"
    assert _in_box(env.observation_space, obs), "reset obs outside the observation space"
    sample = env.action_space.sample()
    assert _in_box(env.action_space, sample), "action_space.sample() outside the space"
    a, b = episode(env, seed), episode(env, seed)
    for x, y in zip(a, b):
        if isinstance(x, tuple):
            assert np.array_equal(x[0], y[0]) and x[1:] == y[1:], "the episode is not deterministic"
        else:
            assert np.array_equal(x, y), "reset(seed=) is not deterministic"
    env.reset(seed=seed + 1)
    after_1, _ = env.reset()
    env.reset(seed=seed + 1)
    after_2, _ = env.reset()
    assert np.array_equal(after_1, after_2), "reset() after reset(seed=) is not deterministic"
