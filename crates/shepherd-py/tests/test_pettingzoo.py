"""shepherd.pettingzoo.HerdingParallelEnv: one PettingZoo agent per dog (issue 13 §4)."""

import inspect
import warnings

import numpy as np
import pytest

pytest.importorskip("gymnasium")
pettingzoo = pytest.importorskip("pettingzoo")
from pettingzoo.test import parallel_api_test  # noqa: E402

import shepherd  # noqa: E402
from conftest import REPO  # noqa: E402
from shepherd.env import HerdingEnv  # noqa: E402
from shepherd.pettingzoo import HerdingParallelEnv, parallel_env  # noqa: E402

TEAM = str(REPO / "configs" / "teams" / "matching-arc.toml")


def _team(**kw):
    """The four-dog team scenario (configs/teams/matching-arc.toml), N = 20."""
    kw.setdefault("overrides", {"flock.n": 20})
    return HerdingParallelEnv(TEAM, **kw)


def _strict_api_test(env, num_cycles):
    # parallel_api_test only warns about some faults (an agent missing from a dict, an
    # agent given an entry after it finished): make them failures.
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        parallel_api_test(env, num_cycles=num_cycles)


@pytest.mark.parametrize("action_type", ["heading", "target", "discrete"])
def test_parallel_api_test_passes_with_four_dogs(action_type):
    env = _team(action_type=action_type, max_steps=300)
    assert env.possible_agents == ["dog_0", "dog_1", "dog_2", "dog_3"]
    _strict_api_test(env, num_cycles=400)  # more cycles than the cap: the episode ends


def test_parallel_api_test_passes_with_one_dog_and_raw_positions():
    _strict_api_test(HerdingParallelEnv(raw_positions=True, max_steps=50), num_cycles=60)


def test_parallel_api_test_passes_on_a_row_team_with_obstacles():
    env = HerdingParallelEnv(
        "table2-13-large", overrides={"flock.n": 20, "team.size": 3, "policy": "unswdst"}
    )
    assert env.possible_agents == ["dog_0", "dog_1", "dog_2"]
    _strict_api_test(env, num_cycles=100)


def test_spaces_are_cached_per_agent_and_contain_the_observations():
    env = _team(raw_positions=True)
    m, n = 4, 20
    for a in env.possible_agents:
        assert env.observation_space(a) is env.observation_space(a)
        assert env.action_space(a) is env.action_space(a)
        assert env.observation_space(a).shape == (16 + 2 * (m - 1) + 2 * n,)
    assert env.observation_space("dog_0") is not env.observation_space("dog_1")
    obs, infos = env.reset(seed=5)
    rng = np.random.default_rng(0)
    for _ in range(50):
        for a, o in obs.items():
            assert o.dtype == np.float32 and np.all(np.isfinite(o))
            assert env.observation_space(a).contains(o), (a, o)
        actions = {a: rng.uniform(-1, 1, 2).astype(np.float32) for a in env.agents}
        obs, rewards, term, trunc, infos = env.step(actions)
    with pytest.raises(KeyError, match="dog_9"):
        env.observation_space("dog_9")
    with pytest.raises(KeyError):
        env.action_space("cat")


def test_observation_layout_seen_from_each_dog():
    env = _team(overrides={"flock.n": 10})
    obs, _ = env.reset(seed=2)
    sim = shepherd.Simulation(env.scenario, seed=2)
    dogs, gcm = sim.dogs, sim.gcm
    goal = np.array(env.scenario.goal_center)
    L = 200.0
    assert dogs.shape == (4, 2)
    for k in range(4):
        o = obs[f"dog_{k}"]
        np.testing.assert_allclose(o[0:2], (gcm - goal) / L, rtol=1e-6)
        np.testing.assert_allclose(o[2:4], (dogs[k] - gcm) / L, rtol=1e-6)
        np.testing.assert_allclose(o[4:6], (dogs[k] - goal) / L, rtol=1e-6)
        others = [j for j in range(4) if j != k]
        np.testing.assert_allclose(o[16:].reshape(3, 2), (dogs[others] - dogs[k]) / L, rtol=1e-6, atol=1e-7)
    # Dog 0's first 16 numbers are the single environment's features.
    assert obs["dog_0"][:16].tobytes() == sim.features().tobytes()


def test_each_dog_follows_its_own_action_at_its_own_speed():
    env = _team(overrides={"flock.n": 5})
    env.reset(seed=1)
    before = env.sim.dogs
    speeds = env.sim.dog_speeds
    assert speeds == [1.5, 1.5, 2.0, 1.5]  # dog 2's [[dogs]] speed; the others delta_s
    # Dog k heads along +x, -x, +y, -y: each moves mostly that way.
    dirs = {"dog_0": [1, 0], "dog_1": [-1, 0], "dog_2": [0, 1], "dog_3": [0, -1]}
    env.step({a: np.array(d, dtype=np.float32) for a, d in dirs.items()})
    assert not any(env.sim.dogs_stopped)  # no sheep near enough for the stop rule
    moved = env.sim.dogs - before
    for k, (a, d) in enumerate(dirs.items()):
        along = moved[k] @ np.array(d, dtype=float)
        assert along > 0.5 * speeds[k], (a, moved[k])
    # The faster dog went further along its heading (the dog's noise turns, never lengthens,
    # its step: cos 17 deg * 2.0 > 1.5).
    assert moved[2] @ [0, 1] > max(moved[0] @ [1, 0], moved[1] @ [-1, 0])


def test_same_seed_gives_bit_identical_trajectories():
    def trajectory(seed):
        env = _team(action_type="discrete", max_steps=120)
        obs, _ = env.reset(seed=seed)
        rng = np.random.default_rng(7)
        frames, rewards = [env.sim.sheep.tobytes()], []
        while env.agents:
            actions = {a: np.int64(rng.integers(0, 9)) for a in env.agents}
            obs, r, term, trunc, _ = env.step(actions)
            frames.append(env.sim.sheep.tobytes() + env.sim.dogs.tobytes())
            frames.append(b"".join(o.tobytes() for o in obs.values()))
            rewards.append(tuple(r.values()))
        return frames, rewards

    a, b = trajectory(11), trajectory(11)
    assert a == b
    assert trajectory(12)[0] != a[0]


def test_unseeded_resets_follow_the_first_seed():
    env = _team()
    env.reset(seed=4)
    s1 = env.reset()[1]["dog_0"]["seed"]
    env.reset(seed=4)
    s2 = env.reset()[1]["dog_0"]["seed"]
    assert s1 == s2 and s1 != 4


@pytest.mark.parametrize("action_type", ["heading", "target", "discrete"])
def test_one_dog_equals_the_single_env_bit_for_bit(action_type):
    kw = dict(overrides={"flock.n": 15, "policy": "unswdst"}, max_steps=150, action_type=action_type)
    single = HerdingEnv(**kw)
    multi = HerdingParallelEnv(**kw)
    assert multi.possible_agents == ["dog_0"]
    assert multi.observation_space("dog_0") == single.observation_space
    assert multi.action_space("dog_0") == single.action_space
    space = single.action_space
    space.seed(3)
    for episode, seed in enumerate([21, None, None]):
        o1, i1 = single.reset(seed=seed)
        o2, i2 = multi.reset(seed=seed)
        assert o1.tobytes() == o2["dog_0"].tobytes()
        assert i1["seed"] == i2["dog_0"]["seed"]
        steps = 0
        while True:
            act = space.sample()
            o1, r1, t1, u1, i1 = single.step(act)
            o2, r2, t2, u2, i2 = multi.step({"dog_0": act})
            steps += 1
            assert o1.tobytes() == o2["dog_0"].tobytes(), steps
            assert np.float64(r1).tobytes() == np.float64(r2["dog_0"]).tobytes()
            assert (t1, u1) == (t2["dog_0"], u2["dog_0"])
            assert single.sim.sheep.tobytes() == multi.sim.sheep.tobytes()
            assert single.sim.dogs.tobytes() == multi.sim.dogs.tobytes()
            assert {k: i2["dog_0"][k] for k in i1} == i1
            if t1 or u1:
                break
        assert multi.agents == []
        assert steps > 1


def test_terminations_and_truncations_end_the_team_together():
    env = _team(max_steps=7)
    env.reset(seed=0)
    for k in range(7):
        assert env.agents == env.possible_agents
        _, r, term, trunc, infos = env.step({a: env.action_space(a).sample() for a in env.agents})
        assert set(term) == set(trunc) == set(r) == set(infos) == set(env.possible_agents)
        assert not any(term.values())
        assert all(trunc.values()) == (k == 6)
        assert len(set(r.values())) == 1  # the shared default reward
    assert env.agents == []
    with pytest.raises(RuntimeError, match="reset"):
        env.step({})
    env.reset(seed=1)
    assert env.agents == env.possible_agents


def test_success_terminates_every_agent():
    # The goal covers the whole field: success at the first step.
    env = _team(overrides={"flock.n": 5, "goal.radius": 400.0})
    env.reset(seed=0)
    _, r, term, trunc, _ = env.step({a: np.zeros(2, dtype=np.float32) for a in env.agents})
    assert all(term.values()) and not any(trunc.values())
    assert env.agents == []
    assert all(v > 99.0 for v in r.values())  # the success bonus, shared


def test_reward_fn_shared_or_per_agent():
    seen = {}

    def per_agent(prev, now):
        seen["keys"] = set(now)
        # Shaping: each dog's distance to the goal, negated.
        return -np.linalg.norm(now["dogs"] - np.array([10.0, 10.0]), axis=1)

    env = _team(reward_fn=per_agent)
    env.reset(seed=3)
    _, r, *_ = env.step({a: np.zeros(2, dtype=np.float32) for a in env.agents})
    want = -np.linalg.norm(env.sim.dogs - np.array([10.0, 10.0]), axis=1)
    assert [r[f"dog_{k}"] for k in range(4)] == want.tolist()
    assert {"goal_distance", "sheep_in_goal", "success", "steps", "n", "scale", "dogs"} <= seen["keys"]

    env = _team(reward_fn=lambda prev, now: 2.5)
    env.reset(seed=3)
    _, r, *_ = env.step({a: np.zeros(2, dtype=np.float32) for a in env.agents})
    assert r == {f"dog_{k}": 2.5 for k in range(4)}

    env = _team(reward_fn=lambda prev, now: [1.0, 2.0])
    env.reset(seed=3)
    with pytest.raises(ValueError, match="reward_fn: one number or 4"):
        env.step({a: np.zeros(2, dtype=np.float32) for a in env.agents})


def test_pinned_roles_are_reported_not_enforced():
    env = _team()
    _, infos = env.reset(seed=0)
    assert [infos[f"dog_{k}"]["pinned_role"] for k in range(4)] == [None, None, None, "drive"]
    assert env.scenario.team_strategy == "matching_arc"
    # Dog 3 (pinned to drive) goes where its agent sends it: straight at the goal corner.
    before = env.sim.dogs[3].copy()
    for _ in range(5):
        env.step({a: np.array([-1.0, -1.0], dtype=np.float32) for a in env.agents})
        assert not env.sim.dogs_stopped[3]
    assert np.all(env.sim.dogs[3] < before - 3.0)


def test_bad_actions_are_clear_exceptions():
    env = _team()
    with pytest.raises(RuntimeError, match="reset"):
        env.step({})
    env.reset(seed=0)
    ok = {a: np.zeros(2, dtype=np.float32) for a in env.agents}
    with pytest.raises(ValueError, match=r"no action for live agent\(s\) \['dog_3'\]"):
        env.step({k: v for k, v in ok.items() if k != "dog_3"})
    with pytest.raises(ValueError, match="unknown agent"):
        env.step({**ok, "dog_7": np.zeros(2)})
    with pytest.raises(ValueError, match="dog_1"):
        env.step({**ok, "dog_1": np.array([np.nan, 0.0])})
    with pytest.raises(ValueError, match="dog_2"):
        env.step({**ok, "dog_2": np.zeros(3)})
    with pytest.raises(ValueError, match="dog_2"):
        env.step({**ok, "dog_2": "left"})
    with pytest.raises(TypeError, match="dict"):
        env.step([np.zeros(2)] * 4)
    assert env.sim.steps == 0  # nothing stepped
    d = _team(action_type="discrete")
    d.reset(seed=0)
    with pytest.raises(ValueError, match="integer in 0..8"):
        d.step({a: 1.5 for a in d.agents})
    with pytest.raises(ValueError, match="integer in 0..=8"):
        d.step({a: np.int64(9) for a in d.agents})
    with pytest.raises(ValueError, match="action_type"):
        _team(action_type="teleport")
    with pytest.raises(ValueError, match="render_mode"):
        _team(render_mode="human")


def test_simulation_step_actions_checks_its_input():
    sim = shepherd.Simulation(shepherd.Scenario.from_file(TEAM), seed=0)
    with pytest.raises(ValueError, match=r"expected shape \(4, 2\)"):
        sim.step_actions(np.zeros((3, 2)))
    with pytest.raises(ValueError, match=r"expected shape \(4,\)"):
        sim.step_actions(np.zeros((4, 2)), "discrete")
    with pytest.raises(ValueError, match="finite"):
        sim.step_actions(np.full((4, 2), np.inf))
    with pytest.raises(ValueError, match="action_type"):
        sim.step_actions(np.zeros((4, 2)), "jump")
    with pytest.raises(ValueError, match=r"actions\[2\]"):
        sim.step_actions(np.array([0, 1, 9, 8]), "discrete")
    assert sim.steps == 0
    sim.step_actions(np.array([8, 8, 8, 8]), "discrete")  # everyone stays
    assert sim.steps == 1 and sim.agent_features().shape == (4, 22)
    assert sim.agent_features(raw=True).shape == (4, 22 + 2 * sim.n)


def test_team_size_override_gives_a_row_of_dogs():
    s = shepherd.Scenario.builtin("table1", overrides={"flock.n": 10, "team.size": 6})
    assert s.dog_count == 6 and s.dog_profiles == [{}] * 6
    env = HerdingParallelEnv(s)
    assert env.num_agents == 0 and env.max_num_agents == 6
    obs, _ = env.reset(seed=0)
    assert env.num_agents == 6 and all(o.shape == (16 + 10,) for o in obs.values())
    one = shepherd.Scenario.builtin("table1")
    assert one.dog_count == 1 and one.dog_profiles == [{}] and one.team_strategy is None


def test_render():
    env = _team(render_mode="rgb_array", render_size=64)
    blank = env.render()
    assert blank.shape == (64, 64, 3) and blank.dtype == np.uint8 and np.all(blank == 255)
    env.reset(seed=0)
    frame = env.render()
    assert frame.shape == (64, 64, 3)
    red = (frame[..., 0] == 220) & (frame[..., 1] == 30)
    assert red.sum() > 4  # the dogs are drawn
    assert _team().render() is None


def test_parallel_env_constructor_and_docstrings():
    env = parallel_env(TEAM, overrides={"flock.n": 8})
    assert isinstance(env, HerdingParallelEnv) and isinstance(env, pettingzoo.ParallelEnv)
    import shepherd.pettingzoo as mod

    missing = []
    for name in mod.__all__:
        obj = getattr(mod, name)
        if not (obj.__doc__ or "").strip():
            missing.append(name)
        if inspect.isclass(obj):
            for m, member in vars(obj).items():
                if m.startswith("_") or not (callable(member) or isinstance(member, property)):
                    continue
                if not (getattr(member, "__doc__", None) or "").strip():
                    missing.append(f"{name}.{m}")
    assert not missing, missing


def test_caller_targets_move_each_dog_at_its_own_speed():
    # Simulation.step(targets), the path every caller target takes: dog 2's [[dogs]] speed
    # is 2.0, the others walk delta_s = 1.5 (the dog's noise turns its step, not lengthens it).
    sim = shepherd.Simulation(shepherd.Scenario.from_file(TEAM, overrides={"flock.n": 5}), seed=3)
    before = sim.dogs
    sim.step(before + np.array([-100.0, -100.0]))
    assert not any(sim.dogs_stopped)
    np.testing.assert_allclose(np.linalg.norm(sim.dogs - before, axis=1), [1.5, 1.5, 2.0, 1.5], rtol=1e-9)
    # A one-dog scenario: delta_s, as before.
    one = shepherd.Simulation(shepherd.Scenario.builtin("table1", overrides={"flock.n": 5}), seed=3)
    delta_s = shepherd.Scenario.builtin("table1").dog_step
    assert one.dog_speeds == [delta_s]
    b = one.dogs
    one.step(b + np.array([100.0, 0.0]))
    np.testing.assert_allclose(np.linalg.norm(one.dogs - b), delta_s, rtol=1e-9)


def test_pettingzoo_seed_test_and_the_aec_api_test_pass():
    from pettingzoo.test import api_test, parallel_seed_test
    from pettingzoo.utils.conversions import parallel_to_aec

    with warnings.catch_warnings():
        warnings.simplefilter("error")
        # Two envs reset with the same seed and driven by equally seeded action spaces agree
        # at every step (observations, rewards, ends, infos).
        parallel_seed_test(lambda: _team(max_steps=150), num_cycles=200)
        # PettingZoo's own conversion to its turn-based API passes its (stricter) AEC test.
        api_test(parallel_to_aec(_team(action_type="discrete", max_steps=150)), num_cycles=200)
