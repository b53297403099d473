"""A PettingZoo environment backed by the Rust simulation: one agent per dog (issue 13).

:class:`HerdingParallelEnv` is a ``pettingzoo.ParallelEnv`` over a scenario with M dogs
(``[[dogs]]``, or ``[dog]`` with ``[team] size``; a one-dog scenario gives one agent). The
agents are ``"dog_0"`` ... ``"dog_{M-1}"``, agent ``dog_k`` moving dog ``k``; every agent acts
at every step (a parallel environment).

Observation of ``dog_k`` (``float32``, shape ``(16 + 2(M - 1),)``; lengths divided by ``L``,
the field's larger side; each number clipped to ``[-10, 10]``)::

    0 .. 15   the 16 features of shepherd.env's observation seen from dog k: GCM - goal,
              dog k - GCM, dog k - goal, spread, furthest sheep - GCM, fraction in the goal,
              goal radius, nearest obstacle to dog k (centre - dog k, surface distance),
              steps / step cap, whether the stop rule held dog k at the last step
    16 ..     every other dog's position - dog k's, in dog order (dog k skipped): two numbers
              per other dog

With ``raw_positions=True`` every sheep's position relative to the goal centre follows (2N
more). With one dog the observation is :class:`shepherd.env.HerdingEnv`'s.

Actions: each agent's is one of the single environment's (``action_type`` ``"heading"``,
``"target"`` or ``"discrete"``; see :mod:`shepherd.env`), for its own dog. Each dog walks at
its own speed (a ``[[dogs]]`` entry's ``speed``, else the model's ``delta_s``); the model
applies noise, obstacles and the stop rule to each.

Reward: shared by the team. ``reward_fn(prev, now)`` receives the state dicts of
:mod:`shepherd.env` (``goal_distance``, ``sheep_in_goal``, ``success``, ``steps``, ``n``,
``scale``) plus ``dogs``, the dogs' positions ``(M, 2)``; it returns one number (every agent
gets it) or M numbers (agent ``dog_k`` gets the ``k``-th: per-agent shaping, written by the
caller). The default is :class:`shepherd.env.DefaultReward`, one number for the team: GCM
progress towards the goal + 100 on success - 0.1 per step.

``terminations``: every agent at once when the scenario's success criterion holds;
``truncations``: every agent at once at the step cap (``max_steps``, default the scenario's) or
on a non-finite state. The episode then ends for the whole team (``agents`` becomes empty).
Roles and strategy: the agents move the dogs, so the scenario's ``[team] strategy`` and a
dog's pinned ``role`` do not steer anything; the pinned role is reported in the agent's
``info`` (``"pinned_role"``: ``"collect"``, ``"drive"`` or ``None``) for a learner that wants
to use it. A dog's ``sensing_radius`` is not applied to the observation (every agent sees
the whole flock's features).
"""

from __future__ import annotations

import copy
from typing import Any, Callable, Dict, List, Optional, Union

import numpy as np

try:
    from pettingzoo import ParallelEnv
except ImportError as e:  # pragma: no cover - exercised only without pettingzoo
    raise ImportError(
        "shepherd.pettingzoo needs pettingzoo: pip install 'pettingzoo>=1.24' "
        "(or the package's extra: pip install './crates/shepherd-py[pettingzoo]')"
    ) from e
from gymnasium import spaces
from gymnasium.utils import seeding

from . import N_FEATURES, OBS_BOUND, Scenario, Simulation
from .env import _configure, _render

__all__ = ["HerdingParallelEnv", "parallel_env"]

_SEED_HIGH = 2**63 - 1


class HerdingParallelEnv(ParallelEnv):
    """M dogs herding the flock of ``scenario``, one PettingZoo agent per dog (see the
    module's docstring for the observation, actions, reward and episode ends).

    ``scenario``: a :class:`~shepherd.Scenario`, a ``.toml`` path or a built-in name (default
    ``"table1"`` with N = 20, one dog); ``overrides``: dotted keys applied to it (e.g.
    ``{"team.size": 4}`` for a row of four dogs); ``max_steps``: the step cap.
    ``reset(seed=s)`` starts the run ``Simulation(scenario, seed=s)``; ``reset()`` without a
    seed draws the run's seed from the environment's RNG (seeded by the last seeded reset), as
    :class:`shepherd.env.HerdingEnv` does.
    """

    metadata = {"render_modes": ["rgb_array"], "name": "shepherd_herding_v0"}

    def __init__(
        self,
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
        _configure(
            self, scenario, action_type, raw_positions, reward_fn, max_steps, overrides, render_mode, render_size
        )
        m = self.scenario.dog_count
        self.possible_agents: List[str] = [f"dog_{k}" for k in range(m)]
        self.agents: List[str] = []
        self._index = {a: k for k, a in enumerate(self.possible_agents)}
        width = N_FEATURES + 2 * (m - 1) + (2 * self.scenario.n if self.raw_positions else 0)
        self._observation_spaces = {
            a: spaces.Box(-OBS_BOUND, OBS_BOUND, shape=(width,), dtype=np.float32) for a in self.possible_agents
        }
        # One copy of the single env's space per agent (seeding one agent's space must not
        # seed another's).
        self._action_spaces: Dict[str, spaces.Space] = {
            a: copy.deepcopy(self._actions.space) for a in self.possible_agents
        }
        self._roles = [p.get("role") for p in self.scenario.dog_profiles]
        self._np_random: Optional[np.random.Generator] = None
        self.sim: Optional[Simulation] = None
        self._last: Dict[str, Any] = {}

    # The same object for an agent every time (PettingZoo's rule: seeding a space sticks).
    def observation_space(self, agent: str) -> spaces.Space:
        """The observation space of ``agent`` (``Box(-10, 10, (16 + 2(M - 1),), float32)``, or
        ``+ 2N`` with ``raw_positions``), the same object at every call."""
        return self._observation_spaces[self._agent(agent)]

    def action_space(self, agent: str) -> spaces.Space:
        """The action space of ``agent`` (the single environment's for ``action_type``), the
        same object at every call."""
        return self._action_spaces[self._agent(agent)]

    def _agent(self, agent: str) -> str:
        if agent not in self._index:
            raise KeyError(f"agent: one of {self.possible_agents}, got {agent!r}")
        return agent

    @property
    def np_random(self) -> np.random.Generator:
        """The environment's RNG (draws the run seed of an unseeded ``reset()``)."""
        if self._np_random is None:
            self._np_random, _ = seeding.np_random()
        return self._np_random

    def _state(self) -> Dict[str, Any]:
        s = self.sim
        return {
            "goal_distance": s.goal_distance,
            "sheep_in_goal": s.sheep_in_goal,
            "success": s.success,
            "steps": s.steps,
            "n": s.n,
            "scale": self._scale,
            "dogs": s.dogs,
        }

    def _infos(self, state: Dict[str, Any], agents: List[str]) -> Dict[str, Dict[str, Any]]:
        out = {}
        for a in agents:
            info = {k: v for k, v in state.items() if k != "dogs"}
            info["pinned_role"] = self._roles[self._index[a]]
            out[a] = info
        return out

    def _observations(self, agents: List[str]) -> Dict[str, np.ndarray]:
        rows = self.sim.agent_features(raw=self.raw_positions)
        return {a: rows[self._index[a]] for a in agents}

    def reset(self, seed: Optional[int] = None, options: Optional[dict] = None):
        """Starts an episode: the run ``Simulation(scenario, seed=seed)``, or with a seed drawn
        from the environment's RNG; every agent is live again. ``options`` is accepted and
        not read (there are none yet). Returns ``(observations, infos)``, dicts keyed by
        agent; each info has the state (``goal_distance``, ``sheep_in_goal``, ``success``,
        ``steps``, ``n``, ``scale``), ``pinned_role`` and the run's ``seed``."""
        if seed is not None:
            self._np_random, _ = seeding.np_random(int(seed))
            run_seed = int(seed)
        else:
            run_seed = int(self.np_random.integers(0, _SEED_HIGH))
        self.sim = Simulation(self.scenario, seed=run_seed)
        self.agents = list(self.possible_agents)
        self._last = self._state()
        infos = self._infos(self._last, self.agents)
        for info in infos.values():
            info["seed"] = run_seed
        return self._observations(self.agents), infos

    def _action_array(self, actions: Dict[str, Any]) -> np.ndarray:
        if not isinstance(actions, dict):
            raise TypeError(f"actions: a dict from agent to action, got {type(actions).__name__}")
        unknown = [a for a in actions if a not in self._index]
        if unknown:
            raise ValueError(f"actions: unknown agent(s) {unknown}; the agents are {self.possible_agents}")
        missing = [a for a in self.agents if a not in actions]
        if missing:
            raise ValueError(f"actions: no action for live agent(s) {missing}")
        m = len(self.possible_agents)
        if self._actions.kind == "discrete":
            out = np.zeros(m, dtype=np.float64)
            for a, act in actions.items():
                act = np.asarray(act)
                if act.shape != () or not np.issubdtype(act.dtype, np.integer):
                    raise ValueError(f"actions[{a!r}]: an integer in 0..8, got {act!r}")
                out[self._index[a]] = float(act)
        else:
            out = np.zeros((m, 2), dtype=np.float64)
            for a, act in actions.items():
                try:
                    act = np.asarray(act, dtype=np.float64)
                except (TypeError, ValueError) as e:
                    raise ValueError(f"actions[{a!r}]: two numbers, got {act!r} ({e})") from None
                if act.shape != (2,) or not np.all(np.isfinite(act)):
                    raise ValueError(f"actions[{a!r}]: two finite numbers, shape (2,), got {act!r}")
                out[self._index[a]] = act
        return out

    def step(self, actions: Dict[str, Any]):
        """One simulation step, every dog moved by its agent's action (a dict with one action
        per live agent). Returns ``(observations, rewards, terminations, truncations,
        infos)``, dicts keyed by the agents live before the step; when the episode ends every
        agent is terminated (success) or truncated (step cap, non-finite state) and
        ``agents`` becomes empty."""
        if self.sim is None:
            raise RuntimeError("call reset() before step()")
        if not self.agents:
            raise RuntimeError("the episode is over: call reset()")
        a = self._action_array(actions)
        prev = self._last
        self.sim.step_actions(a, self._actions.kind)
        now = self._last = self._state()
        live = list(self.agents)
        raw = self.reward_fn(prev, now)
        r = np.asarray(raw, dtype=np.float64)
        m = len(self.possible_agents)
        if r.shape == ():
            rewards = {ag: float(r) for ag in live}
        elif r.shape == (m,):
            rewards = {ag: float(r[self._index[ag]]) for ag in live}
        else:
            raise ValueError(f"reward_fn: one number or {m} (one per agent), got shape {r.shape}")
        success = bool(self.sim.success)
        over = bool(self.sim.done)
        terminations = {ag: success for ag in live}
        truncations = {ag: over and not success for ag in live}
        obs = self._observations(live)
        infos = self._infos(now, live)
        if over:
            self.agents = []
        return obs, rewards, terminations, truncations, infos

    def render(self):
        """With ``render_mode="rgb_array"``: the field as a ``(render_size, render_size, 3)``
        uint8 array (goal green, obstacles grey, sheep black, dogs red); else ``None``."""
        if self.render_mode != "rgb_array":
            return None
        if self.sim is None:
            return np.full((self.render_size, self.render_size, 3), 255, dtype=np.uint8)
        return _render(self.scenario, self.sim.sheep, self.sim.dogs, self.render_size)

    def close(self) -> None:
        """Nothing to release (the simulation is freed with the environment)."""


def parallel_env(*args: Any, **kwargs: Any) -> HerdingParallelEnv:
    """PettingZoo's constructor convention: ``parallel_env(...)`` is
    ``HerdingParallelEnv(...)``."""
    return HerdingParallelEnv(*args, **kwargs)
