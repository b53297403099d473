"""Gymnasium environments backed by the Rust simulation.

:class:`HerdingEnv` is one dog herding N sheep of a scenario; :class:`HerdingVectorEnv` runs B
of them in Rust across cores with one Python call per step (Gymnasium's vector API, autoreset
mode ``NEXT_STEP``).

Observation (``float32``, shape ``(16,)``; lengths divided by ``L``, the field's larger side)::

    0, 1    GCM - goal centre
    2, 3    dog - GCM
    4, 5    dog - goal centre
    6       flock spread (largest sheep distance from the GCM)
    7, 8    furthest sheep - GCM
    9       fraction of sheep inside the goal
    10      goal radius
    11, 12  centre of the obstacle nearest the dog (by surface distance) - dog (0, 0 if none)
    13      distance from the dog to that obstacle's surface (1 if none)
    14      steps / step cap
    15      1 if the stop rule held the dog at the last step, else 0

With ``raw_positions=True`` every sheep's position relative to the goal centre (divided by
``L``) follows: shape ``(16 + 2N,)``. Every number is clipped to ``[-10, 10]``
(``shepherd.OBS_BOUND``), the observation space's bounds.

Actions (``action_type``):

- ``"heading"`` (default): ``Box(-1, 1, (2,))``, the direction the dog walks (one dog step
  ``delta_s``, plus the model's noise, obstacle repulsion and stop rule); the zero vector
  means stay.
- ``"target"``: ``Box(-1, 1, (2,))``, a point of the field (``-1`` is ``field_min``, ``1``
  ``field_max``) the dog heads for.
- ``"discrete"``: ``Discrete(9)``: 0-7 walk towards angle ``k * 45`` degrees (0 = +x,
  counter-clockwise), 8 stays.

Reward: ``reward_fn(prev, now)`` of two dicts of the step's before/after state (keys
``goal_distance``, ``sheep_in_goal``, ``success``, ``steps``, ``n``, ``scale``; in the vector
environment each value is an array over the B environments, so write it with numpy
operations). The default, :class:`DefaultReward`, is ``progress * (prev goal_distance - now
goal_distance) + success_bonus * success - time_penalty`` with ``progress = 1`` (field units of
GCM progress towards the goal), ``success_bonus = 100`` and ``time_penalty = 0.1``.

``terminated``: the scenario's success criterion holds. ``truncated``: the step cap
(``max_steps``, default the scenario's) was reached, or the state went non-finite, without
success. ``render()`` (``render_mode="rgb_array"``) draws the field as an ``(S, S, 3)``
``uint8`` array.
"""

from __future__ import annotations

import os
from typing import Any, Callable, Dict, Optional, Union

import gymnasium as gym
import numpy as np
from gymnasium import spaces
from gymnasium.utils import seeding
from gymnasium.vector import AutoresetMode, VectorEnv
from gymnasium.vector.utils import batch_space

from . import N_FEATURES, OBS_BOUND, Scenario, Simulation, VecSimulation

__all__ = ["ENV_ID", "DefaultReward", "HerdingEnv", "HerdingVectorEnv", "make_scenario"]

_SEED_HIGH = 2**63 - 1


class DefaultReward:
    """``progress * (prev goal distance - now goal distance) + success_bonus * success -
    time_penalty`` (elementwise over arrays in the vector environment)."""

    def __init__(self, progress: float = 1.0, success_bonus: float = 100.0, time_penalty: float = 0.1):
        self.progress = float(progress)
        self.success_bonus = float(success_bonus)
        self.time_penalty = float(time_penalty)

    def __call__(self, prev: Dict[str, Any], now: Dict[str, Any]) -> Any:
        gain = prev["goal_distance"] - now["goal_distance"]  # floats, or arrays over B
        success = now["success"]
        bonus = float(success) if isinstance(success, bool) else np.asarray(success, dtype=np.float64)
        return self.progress * gain + self.success_bonus * bonus - self.time_penalty


def make_scenario(
    scenario: Union[None, str, Scenario] = None,
    overrides: Optional[Dict[str, Any]] = None,
    max_steps: Optional[int] = None,
) -> Scenario:
    """A scenario from a :class:`~shepherd.Scenario`, the path of an existing ``.toml`` file,
    or a built-in name (default ``"table1"``, N = 20), with ``overrides`` and ``goal.max_steps =
    max_steps`` applied."""
    o = dict(overrides or {})
    if max_steps is not None:
        if int(max_steps) < 1:
            raise ValueError(f"max_steps: must be at least 1, got {max_steps}")
        o["goal.max_steps"] = int(max_steps)
    if scenario is None:
        return Scenario.builtin("table1", overrides={"flock.n": 20, **o})
    if isinstance(scenario, Scenario):
        return scenario.with_overrides(o) if o else scenario
    if isinstance(scenario, str):
        if os.path.exists(scenario):
            return Scenario.from_file(scenario, overrides=o or None)
        return Scenario.builtin(scenario, overrides=o or None)
    raise TypeError(f"scenario: expected a shepherd.Scenario, a .toml path or a built-in name, got {type(scenario).__name__}")


class _Actions:
    """The action space of `action_type`; the mapping to dog targets is in Rust
    (`Simulation.step_action`, `VecSimulation.step_actions`), shared by both environments."""

    def __init__(self, scenario: Scenario, action_type: str):
        if action_type not in ("heading", "target", "discrete"):
            raise ValueError(f'action_type: "heading", "target" or "discrete", got {action_type!r}')
        self.kind = action_type
        if action_type == "discrete":
            self.space: spaces.Space = spaces.Discrete(9)
        else:
            self.space = spaces.Box(-1.0, 1.0, shape=(2,), dtype=np.float32)


def _configure(
    env: Any,
    scenario: Union[None, str, Scenario],
    action_type: str,
    raw_positions: bool,
    reward_fn: Optional[Callable[..., Any]],
    max_steps: Optional[int],
    overrides: Optional[Dict[str, Any]],
    render_mode: Optional[str],
    render_size: int,
) -> None:
    """The constructor arguments every environment of this package shares (the single env and
    :class:`shepherd.pettingzoo.HerdingParallelEnv`), checked and set on ``env``: ``scenario``,
    ``raw_positions``, ``reward_fn``, ``render_mode``, ``render_size``, ``_actions`` and
    ``_scale`` (the field's larger side)."""
    if render_mode is not None and render_mode not in env.metadata["render_modes"]:
        raise ValueError(f"render_mode: None or 'rgb_array', got {render_mode!r}")
    env.scenario = make_scenario(scenario, overrides, max_steps)
    env.raw_positions = bool(raw_positions)
    env.reward_fn = reward_fn if reward_fn is not None else DefaultReward()
    env.render_mode = render_mode
    env.render_size = int(render_size)
    env._actions = _Actions(env.scenario, action_type)
    env._scale = float(np.max(np.subtract(env.scenario.field_max, env.scenario.field_min)))


def _render(scenario: Scenario, sheep: np.ndarray, dogs: np.ndarray, size: int) -> np.ndarray:
    lo = np.array(scenario.field_min)
    hi = np.array(scenario.field_max)
    span = float(np.max(hi - lo)) or 1.0
    img = np.full((size, size, 3), 255, dtype=np.uint8)
    yy, xx = np.mgrid[0:size, 0:size]
    # Pixel centres in field coordinates (y up).
    px = lo[0] + (xx + 0.5) / size * span
    py = lo[1] + (size - yy - 0.5) / size * span

    def disc(c, r, colour):
        img[(px - c[0]) ** 2 + (py - c[1]) ** 2 <= r * r] = colour

    gc, gr = scenario.goal_center, scenario.goal_radius
    disc(gc, gr, (200, 240, 200))
    for x, y, r in scenario.obstacles:
        disc((x, y), r, (120, 120, 120))
    dot = span / size
    for s in sheep:
        disc(s, 1.5 * dot, (30, 30, 30))
    for d in dogs:
        disc(d, 3.0 * dot, (220, 30, 30))
    return img


class HerdingEnv(gym.Env):
    """One dog herding the flock of ``scenario`` (see the module's docstring for the
    observation, actions, reward and episode ends).

    ``scenario``: a :class:`~shepherd.Scenario`, a ``.toml`` path or a built-in name (default:
    ``"table1"`` with N = 20); ``overrides``: dotted keys applied to it; ``max_steps``: the
    step cap (default the scenario's). ``reset(seed=s)`` starts the run ``Simulation(scenario,
    seed=s)``; ``reset()`` without a seed draws the run's seed from the environment's RNG.
    """

    metadata = {"render_modes": ["rgb_array"], "render_fps": 30}

    def __init__(
        self,
        scenario: Union[None, str, Scenario] = None,
        *,
        action_type: str = "heading",
        raw_positions: bool = False,
        reward_fn: Optional[Callable[[Dict[str, Any], Dict[str, Any]], float]] = None,
        max_steps: Optional[int] = None,
        overrides: Optional[Dict[str, Any]] = None,
        render_mode: Optional[str] = None,
        render_size: int = 256,
    ):
        _configure(
            self, scenario, action_type, raw_positions, reward_fn, max_steps, overrides, render_mode, render_size
        )
        self.action_space = self._actions.space
        width = N_FEATURES + (2 * self.scenario.n if self.raw_positions else 0)
        self.observation_space = spaces.Box(-OBS_BOUND, OBS_BOUND, shape=(width,), dtype=np.float32)
        self.sim: Optional[Simulation] = None
        self._over = False
        self._last: Dict[str, Any] = {}

    def _state(self) -> Dict[str, Any]:
        s = self.sim
        return {
            "goal_distance": s.goal_distance,
            "sheep_in_goal": s.sheep_in_goal,
            "success": s.success,
            "steps": s.steps,
            "n": s.n,
            "scale": self._scale,
        }

    def reset(self, *, seed: Optional[int] = None, options: Optional[dict] = None):
        """Starts an episode: the run ``Simulation(scenario, seed=seed)``, or with a seed drawn
        from the env's RNG. Returns ``(observation, info)``; ``info`` has the state
        (``goal_distance``, ``sheep_in_goal``, ``success``, ``steps``, ``n``, ``scale``) and
        the run's ``seed``."""
        super().reset(seed=seed)
        run_seed = int(seed) if seed is not None else int(self.np_random.integers(0, _SEED_HIGH))
        self.sim = Simulation(self.scenario, seed=run_seed)
        self._over = False
        self._last = self._state()
        info = dict(self._last)
        info["seed"] = run_seed
        return self.sim.features(raw=self.raw_positions), info

    def step(self, action):
        """One simulation step with the dog moved by ``action``. Returns ``(observation,
        reward, terminated, truncated, info)``; ``info`` is the state after the step."""
        if self.sim is None:
            raise RuntimeError("call reset() before step()")
        if self._over:
            raise RuntimeError("the episode is over: call reset()")
        if self._actions.kind == "discrete":
            action = np.asarray(action)
            if action.shape != () or not np.issubdtype(action.dtype, np.integer):
                raise ValueError(f"action: an integer in 0..8, got {action!r}")
        # A continuous action's shape and finiteness are checked in Rust (ValueError).
        prev = self._last
        self.sim.step_action(action, self._actions.kind)
        now = self._last = self._state()
        reward = float(self.reward_fn(prev, now))
        terminated = bool(self.sim.success)
        truncated = bool(self.sim.done and not terminated)
        self._over = terminated or truncated
        return self.sim.features(raw=self.raw_positions), reward, terminated, truncated, dict(now)

    def render(self):
        """With ``render_mode="rgb_array"``: the field as a ``(render_size, render_size, 3)``
        uint8 array (goal green, obstacles grey, sheep black, dog red); else ``None``."""
        if self.render_mode != "rgb_array":
            return None
        if self.sim is None:
            return np.full((self.render_size, self.render_size, 3), 255, dtype=np.uint8)
        return _render(self.scenario, self.sim.sheep, self.sim.dogs, self.render_size)


class HerdingVectorEnv(VectorEnv):
    """``num_envs`` copies of :class:`HerdingEnv` (same arguments) stepped in Rust across
    cores, one Python call per step for all of them (Gymnasium's ``VectorEnv``; autoreset mode
    ``NEXT_STEP``: the step after an episode ends resets that environment and returns its first
    observation, reward 0, ``terminated = truncated = False``).

    ``reset(seed=s)`` seeds environment ``i`` with ``s + i``: its runs are those of a
    ``HerdingEnv`` reset with ``s + i`` and then reset without a seed after each episode, bit
    for bit.
    """

    metadata = {"render_modes": ["rgb_array"], "autoreset_mode": AutoresetMode.NEXT_STEP}

    def __init__(
        self,
        num_envs: int,
        scenario: Union[None, str, Scenario] = None,
        *,
        action_type: str = "heading",
        raw_positions: bool = False,
        reward_fn: Optional[Callable[[Dict[str, Any], Dict[str, Any]], Any]] = None,
        max_steps: Optional[int] = None,
        overrides: Optional[Dict[str, Any]] = None,
        render_mode: Optional[str] = None,
        render_size: int = 256,
    ):
        if int(num_envs) < 1:
            raise ValueError(f"num_envs: must be at least 1, got {num_envs}")
        if render_mode is not None and render_mode not in self.metadata["render_modes"]:
            raise ValueError(f"render_mode: None or 'rgb_array', got {render_mode!r}")
        self.render_mode = render_mode
        self.render_size = int(render_size)
        self.num_envs = int(num_envs)
        self.scenario = make_scenario(scenario, overrides, max_steps)
        self.raw_positions = bool(raw_positions)
        self.reward_fn = reward_fn if reward_fn is not None else DefaultReward()
        self._actions = _Actions(self.scenario, action_type)
        width = N_FEATURES + (2 * self.scenario.n if self.raw_positions else 0)
        self.single_observation_space = spaces.Box(-OBS_BOUND, OBS_BOUND, shape=(width,), dtype=np.float32)
        self.single_action_space = self._actions.space
        self.observation_space = batch_space(self.single_observation_space, self.num_envs)
        self.action_space = batch_space(self.single_action_space, self.num_envs)
        self._scale = float(np.max(np.subtract(self.scenario.field_max, self.scenario.field_min)))
        self._rngs = [seeding.np_random()[0] for _ in range(self.num_envs)]
        self.sims: Optional[VecSimulation] = None
        self._autoreset = np.zeros(self.num_envs, dtype=bool)
        self._last: Dict[str, Any] = {}

    def _state(self) -> Dict[str, Any]:
        v = self.sims
        return {
            "goal_distance": v.goal_distance,
            "sheep_in_goal": v.sheep_in_goal,
            "success": v.success,
            "steps": v.steps,
            "n": self.scenario.n,
            "scale": self._scale,
        }

    def _draw(self, i: int) -> int:
        return int(self._rngs[i].integers(0, _SEED_HIGH))

    def render(self):
        """With ``render_mode="rgb_array"``: a tuple of ``num_envs`` frames, each what
        :meth:`HerdingEnv.render` draws for that environment; else ``None``."""
        if self.render_mode != "rgb_array":
            return None
        if self.sims is None:
            blank = np.full((self.render_size, self.render_size, 3), 255, dtype=np.uint8)
            return tuple(blank.copy() for _ in range(self.num_envs))
        sheep, dogs = self.sims.sheep, self.sims.dogs
        return tuple(_render(self.scenario, sheep[i], dogs[i], self.render_size) for i in range(self.num_envs))

    def reset(self, *, seed: Union[None, int, list] = None, options: Optional[dict] = None):
        """Starts every environment: ``seed`` an int (env ``i`` gets ``seed + i``), a list of
        ``num_envs`` seeds, or ``None`` (drawn). Returns ``(observations (B, F), info)``."""
        if seed is None:
            seeds = [self._draw(i) for i in range(self.num_envs)]
        else:
            if isinstance(seed, int):
                seed = [seed + i for i in range(self.num_envs)]
            if len(seed) != self.num_envs:
                raise ValueError(f"seed: an int or {self.num_envs} seeds, got {len(seed)}")
            self._rngs = [seeding.np_random(int(s))[0] for s in seed]
            seeds = [int(s) for s in seed]
        self.sims = VecSimulation(self.scenario, seeds, raw=self.raw_positions)
        self._autoreset[:] = False
        self._last = self._state()
        info = dict(self._last)
        info["seed"] = np.array(seeds, dtype=np.int64)
        return self.sims.features(), info

    def step(self, actions):
        """One step of every environment (``actions``: ``(B, 2)``, or ``(B,)`` discrete), in
        parallel in Rust. Returns ``(observations, rewards, terminated, truncated, info)``,
        arrays over B; an environment that ended is reset at the next step (``NEXT_STEP``)."""
        if self.sims is None:
            raise RuntimeError("call reset() before step()")
        if self._actions.kind == "discrete":
            actions = np.asarray(actions)
            if actions.shape != (self.num_envs,):
                raise ValueError(f"actions: shape ({self.num_envs},), got {actions.shape}")
        else:
            actions = np.asarray(actions, dtype=np.float64)
            if actions.shape != (self.num_envs, 2) or not np.all(np.isfinite(actions)):
                raise ValueError(f"actions: finite, shape ({self.num_envs}, 2), got {actions.shape}")
        reset_now = np.flatnonzero(self._autoreset)
        for i in reset_now:
            self.sims.reset(int(i), self._draw(int(i)))
        # The state before the step: the last step's (an environment reset now gets reward 0
        # whatever its `prev`).
        prev = self._last
        # A reset environment is not stepped: it returns its first observation.
        mask = (~self._autoreset).tolist() if reset_now.size else None
        done = self.sims.step_actions(actions, self._actions.kind, mask)
        now = self._last = self._state()
        rewards = np.asarray(self.reward_fn(prev, now), dtype=np.float64) * np.ones(self.num_envs)
        terminated = np.asarray(now["success"], dtype=bool).copy()
        truncated = done & ~terminated
        if reset_now.size:
            rewards[reset_now] = 0.0
            terminated[reset_now] = False
            truncated[reset_now] = False
        self._autoreset = terminated | truncated
        return self.sims.features(), rewards, terminated, truncated, dict(now)


#: The id under which :class:`HerdingEnv` is registered with Gymnasium when this module is
#: imported: ``gymnasium.make(ENV_ID, overrides={"flock.n": 20})`` passes its keyword arguments
#: to :class:`HerdingEnv`. No step limit of Gymnasium's own: the scenario's cap truncates.
ENV_ID = "shepherd/Herding-v0"

if ENV_ID not in gym.registry:
    gym.register(id=ENV_ID, entry_point="shepherd.env:HerdingEnv")
