"""`animat/Navigate-v0`: the Gymnasium checker on every observation set, seeding, the
reward's terms, brains as policies and the argument errors."""

import math

import gymnasium
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

import animat
import animat.gym
from animat import ParameterError

ID = animat.gym.ENV_ID
SENSES = ("panorama", "depth", "range", "compass", "landmarks", "odometry", "position")


def make(**kw):
    kw.setdefault("arena", "open-field")
    return gymnasium.make(ID, **kw)


@pytest.mark.parametrize(
    "observations",
    [(s,) for s in SENSES] + [("goal_vector",), ("panorama", "range", "goal_vector", "compass")],
)
def test_check_env_passes_for_every_observation_set(observations):
    env = make(arena="two-rooms", goal="goal", observations=observations, max_episode_steps=50)
    check_env(env.unwrapped, skip_render_check=True)
    obs, _ = env.reset(seed=1)
    assert list(obs) == list(observations)
    assert obs in env.observation_space


def test_the_spaces_follow_the_arena_and_the_robot():
    env = make(observations=SENSES)
    space = env.observation_space
    assert space["panorama"].shape == (48, 360, 3) and space["panorama"].dtype == np.uint8
    assert space["depth"].shape == (360,) and space["range"].shape == (8,)
    assert space["landmarks"].shape == (12, 3) and space["position"].shape == (3,)
    assert np.allclose(space["position"].high, [7.0, 7.0, math.pi])
    np.testing.assert_allclose(env.action_space.high, [0.5, math.pi])
    np.testing.assert_allclose(env.action_space.low, [-0.5, -math.pi])


def test_reset_with_a_seed_repeats_the_episode_and_another_seed_does_not():
    def run(seed):
        env = make(observations=("position", "range"))
        obs, info = env.reset(seed=seed)
        out = [obs["position"].copy(), info["goal"].copy()]
        for k in range(40):
            obs, r, *_ = env.step(np.array([0.3, math.sin(k / 5)], dtype=np.float32))
            out.append(obs["range"].copy())
        return np.concatenate([a.ravel() for a in out])

    np.testing.assert_array_equal(run(5), run(5))
    assert not np.array_equal(run(5), run(6))


def test_unseeded_resets_continue_the_seeded_generator():
    a, b = make(observations=("position",)), make(observations=("position",))
    a.reset(seed=3)
    b.reset(seed=3)
    starts_a = [a.reset()[0]["position"] for _ in range(3)]
    starts_b = [b.reset()[0]["position"] for _ in range(3)]
    np.testing.assert_array_equal(starts_a, starts_b)
    assert not np.array_equal(starts_a[0], starts_a[1]), "each episode draws a new start"


def test_a_fixed_goal_terminates_with_its_reward_and_the_shaping_adds_up():
    env = make(
        goal=(1.0, 1.0),
        observations=("goal_vector",),
        shaping=0.5,
        goal_reward=2.0,
        time_cost=0.001,
        max_episode_steps=2000,
    )
    obs, info = env.reset(seed=0)
    d0 = info["goal_distance"]
    total, steps, terminated, truncated = 0.0, 0, False, False
    while not (terminated or truncated):
        g = obs["goal_vector"]  # steer along it (ahead, leftward)
        action = np.array([0.4, np.clip(3 * math.atan2(g[1], g[0]), -3, 3)], np.float32)
        obs, r, terminated, truncated, info = env.step(action)
        total, steps = total + r, steps + 1
    assert terminated and info["is_success"], f"not at the goal after {steps} steps"
    np.testing.assert_allclose(info["goal"], [1.0, 1.0])
    expected = 0.5 * (d0 - info["goal_distance"]) + 2.0 - 0.001 * steps
    assert total == pytest.approx(expected, abs=1e-6)


def test_a_contact_costs_its_penalty():
    env = make(observations=("range",), contact_penalty=0.25, max_episode_steps=500)
    env.reset(seed=2)
    rewards, bumps = [], []
    for _ in range(300):
        _, r, terminated, truncated, info = env.step(np.array([0.5, 0.0], dtype=np.float32))
        rewards.append(r)
        bumps.append(info["bump"])
        if terminated or truncated:
            break
    rewards, bumps = np.array(rewards), np.array(bumps)
    assert bumps.any(), "driving straight meets a wall"
    assert np.all(rewards[bumps] == -0.25) and np.all(rewards[~bumps] == 0.0)


def test_truncation_at_the_time_limit():
    env = make(max_episode_steps=7)
    env.reset(seed=0)
    flags = [env.step(np.zeros(2, dtype=np.float32))[3] for _ in range(7)]
    assert flags == [False] * 6 + [True]


def test_drawn_goals_lie_in_the_reachable_free_space_and_change_per_episode():
    env = make(arena="generated:maze:4", observations=("position",), min_goal_distance=1.5)
    free = env.unwrapped.world.free_space(resolution=0.1)
    goals = set()
    env.reset(seed=9)
    for _ in range(6):
        _, info = env.reset()
        x, y = info["goal"]
        assert free[int(y / 0.1), int(x / 0.1)]
        assert 1.5 <= info["goal_distance"] < math.inf
        goals.add((float(x), float(y)))
    assert len(goals) > 1


class Homing:
    """A Python brain that reads its true position and heads for a point."""

    needs = ("position", "range")

    def __init__(self, target):
        self.target, self.resets = target, 0

    def reset(self):
        self.resets += 1

    def step(self, senses):
        x, y, h = senses.position
        bearing = math.atan2(self.target[1] - y, self.target[0] - x) - h
        bearing = math.atan2(math.sin(bearing), math.cos(bearing))
        return 0.4, 9.0 * bearing  # clipped to the robot's limits by the policy


def test_a_brain_policy_reaches_the_goal_in_the_env_loop():
    env = make(goal=(1.0, 1.0), observations=("range",), max_episode_steps=1000)
    brain = Homing((1.0, 1.0))
    policy = animat.gym.BrainPolicy(brain, env)
    obs, _ = env.reset(seed=4)
    for _ in range(1000):
        action = policy(obs)
        assert action in env.action_space
        obs, _, terminated, truncated, _ = env.step(action)
        if terminated or truncated:
            break
    assert terminated, "not at the goal after 1000 steps"
    assert brain.resets == 1, "the first episode began with a reset"
    policy(obs)
    assert brain.resets == 1, "within an episode the brain keeps its state"
    obs, _ = env.reset()
    policy(obs)
    assert brain.resets == 2, "a new episode resets the brain"


def test_a_native_brain_acts_through_the_policy_as_in_simulate():
    env = make(observations=("range",), max_episode_steps=200)
    policy = animat.gym.BrainPolicy(animat.RandomWalk(seed=1), env)
    obs, _ = env.reset(seed=0)
    actions = []
    for _ in range(50):
        action, _ = policy.predict(obs)
        actions.append(action)
        obs, *_ = env.step(action)
    actions = np.array(actions)
    assert np.all(np.abs(actions[:, 0] - 0.2) < 1e-6), "RandomWalk's speed"
    assert np.std(actions[:, 1]) > 0.05, "and its wandering turn"


def test_bad_arguments_name_themselves():
    def field(**kw):
        with pytest.raises(ParameterError) as e:
            make(**kw)
        return e.value.field

    assert field(arena="no-such-arena") == "arena"
    assert field(arena="/nonexistent/arena.toml") == "arena"
    assert field(arena="generated:bogus:1") == "arena"
    assert field(arena=3) == "arena"
    assert field(goal="no-such-zone") == "goal"
    assert field(goal=(50.0, 50.0)) == "goal"
    assert field(goal=(1.0, math.nan)) == "goal"
    assert field(observations=("range", "smell")) == "observations[1]"
    assert field(observations=("range", "range")) == "observations[1]"
    assert field(observations=()) == "observations"
    assert field(arena="home-lab", goal="goal") == "goal"
    assert field(goal_radius=-1.0) == "goal_radius"
    assert field(shaping=math.inf) == "shaping"
    assert field(min_goal_distance=100.0) == "min_goal_distance"
    assert field(dt=0.0) == "dt"
    assert field(render_mode="ansi") == "render_mode"
    env = make()
    env.reset(seed=0)
    with pytest.raises(ParameterError) as e:
        env.step(np.array([0.1, 0.2, 0.3], dtype=np.float32))
    assert e.value.field == "action"
    with pytest.raises(ParameterError) as e:
        env.step(np.array([math.nan, 0.0], dtype=np.float32))
    assert e.value.field == "action"
    with pytest.raises(ParameterError) as e:
        animat.gym.BrainPolicy(object(), env)
    assert e.value.field == "brain"


def test_an_arena_without_a_sense_refuses_it(box):
    d = box.to_dict()
    d["robot"]["range"] = []
    with pytest.raises(ParameterError) as e:
        make(arena=animat.Arena.from_dict(d), observations=("position", "range"))
    assert e.value.field == "observations[1]"


def test_render_draws_the_arena_and_the_panorama():
    env = make(render_mode="rgb_array", render_scale=16)
    env.reset(seed=0)
    top = env.render()
    assert top.dtype == np.uint8 and top.ndim == 3 and top.shape[2] == 3
    assert len(np.unique(top.reshape(-1, 3), axis=0)) > 4
    pano = make(render_mode="rgb_array", render_view="panorama")
    pano.reset(seed=0)
    assert pano.render().shape == (48, 360, 3)


def test_actions_that_are_not_numbers_and_huge_frames_are_refused():
    # step("ab") raised numpy's ValueError, 1e39 read "got inf"; render() of a large arena
    # allocated gigabytes (24 GB and the kernel's OOM killer for a 60 m maze at 1000 px/m).
    env = make()
    env.reset(seed=0)
    for bad, words in (("ab", "must be numbers"), (1j, "must be numbers"), ([1e39, 0], r"1e\+39")):
        with pytest.raises(ParameterError, match=words) as e:
            env.step(bad)
        assert e.value.field == "action"
    maze = "generated:maze:1:rows=20,cols=20,cell=3"
    with pytest.raises(ParameterError, match="give at most 68") as e:
        make(arena=maze, render_mode="rgb_array", render_scale=1000)
    assert e.value.field == "render_scale"


def test_a_goal_smaller_than_a_grid_cell_says_so_and_bytes_are_no_senses():
    # "no place its centre can take lies there" for a free point, and "unknown sense 114".
    with pytest.raises(ParameterError, match="goal_radius of at least 0.071") as e:
        make(goal=(3.5, 3.5), goal_radius=0.06)
    assert e.value.field == "goal"
    with pytest.raises(ParameterError) as e:
        make(observations=b"range")
    assert e.value.field == "observations"


def test_a_goal_covering_the_arena_names_its_radius_and_the_layout_is_the_arenas():
    for goal in (None, (3.5, 3.5)):
        kw = {} if goal is None else {"goal": goal}
        with pytest.raises(ParameterError, match="covers every place") as e:
            make(goal_radius=1000.0, min_goal_distance=0.0, **kw)
        assert e.value.field == "goal_radius"
    # The goal distances are the arena's: an obstacle added to the env's world is refused.
    env = make(observations=("range",))
    env.reset(seed=0)
    with pytest.raises(ParameterError, match="add the wall to the arena") as e:
        env.unwrapped.world.add_obstacle((1.0, 1.0), (2.0, 1.0))
    assert e.value.field == "world"


def test_complex_actions_and_a_grid_too_coarse_for_the_goal_are_named():
    # A complex action was stepped with its imaginary part dropped (numpy's ComplexWarning);
    # resolution=5 was refused on goal_radius, which is fine on a finer grid.
    env = make()
    env.reset(seed=0)
    for bad in (np.array([0.3 + 1j, 0.0]), [0.3 + 0j, 0.0]):
        with pytest.raises(ParameterError, match="real, not complex") as e:
            env.step(bad)
        assert e.value.field == "action"
    for kw in ({"resolution": 5.0}, {"goal": (2.0, 2.0), "resolution": 0.5}):
        with pytest.raises(ParameterError, match="too coarse for this goal") as e:
            make(**kw)
        assert e.value.field == "resolution"
    # A goal that fails on every grid still names the goal's own argument.
    with pytest.raises(ParameterError, match="covers every place") as e:
        make(goal_radius=1000.0, min_goal_distance=0.0, resolution=0.5)
    assert e.value.field == "goal_radius"
