"""`VectorNavigate`: the same episodes as N single envs, Gymnasium's autoreset modes, the
thread count not mattering, its buffers and its argument errors."""

import math

import gymnasium
import numpy as np
import pytest
from gymnasium.vector import AutoresetMode, SyncVectorEnv

import animat.gym
from animat import ParameterError
from animat.gym import VectorNavigate

# A large goal close by, so that steering at it ends episodes by termination as well as by
# the short time limit.
TASK = dict(
    arena="open-field",
    observations=("range", "goal_vector", "position", "odometry", "landmarks"),
    goal_radius=1.0,
    min_goal_distance=1.2,
    shaping=0.1,
    contact_penalty=0.05,
)
LIMIT = 40


def steer(obs, rng, n):
    """Heads for the goal with some noise (the same actions for equal observations)."""
    g = obs["goal_vector"]
    turn = np.clip(3 * np.arctan2(g[:, 1], g[:, 0]) + rng.normal(0, 1, n), -3, 3)
    return np.stack([np.full(n, 0.4), turn], axis=1).astype(np.float32)


def test_the_vector_env_runs_the_same_episodes_as_single_envs_with_the_same_seeds():
    n = 4
    vec = VectorNavigate(n, max_episode_steps=LIMIT, **TASK)
    sync = SyncVectorEnv(
        [lambda: gymnasium.make(animat.gym.ENV_ID, max_episode_steps=LIMIT, **TASK)] * n
    )
    ov, _ = vec.reset(seed=11)
    os_, _ = sync.reset(seed=11)
    rng = np.random.default_rng(0)
    ends = {"terminated": 0, "truncated": 0}
    for _ in range(150):
        for k in ov:
            np.testing.assert_array_equal(ov[k], os_[k], err_msg=k)
        a = steer(ov, rng, n)
        ov, rv, tv, uv, _ = vec.step(a)
        os_, rs, ts, us, _ = sync.step(a)
        np.testing.assert_array_equal(rv, rs)
        np.testing.assert_array_equal(tv, ts)
        np.testing.assert_array_equal(uv, us)
        ends["terminated"] += int(tv.sum())
        ends["truncated"] += int(uv.sum())
    assert ends["terminated"] > 0 and ends["truncated"] > 0, ends


def test_next_step_autoreset_begins_the_next_episode_one_step_later():
    vec = VectorNavigate(2, max_episode_steps=5, **TASK)
    assert vec.metadata["autoreset_mode"] is AutoresetMode.NEXT_STEP
    vec.reset(seed=0)
    hold = np.zeros((2, 2), dtype=np.float32)
    for _ in range(4):
        _, _, _, truncated, _ = vec.step(hold)
        assert not truncated.any()
    _, _, _, truncated, _ = vec.step(hold)
    assert truncated.all()
    # The reset step: ignores the action, returns reward 0, flags False, step 0.
    obs, rewards, terminated, truncated, info = vec.step(np.full((2, 2), 0.5, np.float32))
    assert not (terminated.any() or truncated.any()) and not rewards.any()
    assert not info["episode_steps"].any()
    # The new episode is the one a single env continues with after its seeded first.
    single = gymnasium.make(animat.gym.ENV_ID, **TASK)
    single.reset(seed=1)
    first, _ = single.reset()
    for k in obs:
        np.testing.assert_array_equal(obs[k][1], first[k], err_msg=k)


def test_same_step_autoreset_returns_the_final_observation_in_info():
    vec = VectorNavigate(3, max_episode_steps=3, autoreset_mode="SameStep", **TASK)
    ref = VectorNavigate(3, max_episode_steps=3, **TASK)
    vec.reset(seed=4)
    ref.reset(seed=4)
    hold = np.zeros((3, 2), dtype=np.float32)
    for _ in range(2):
        vec.step(hold)
        ref.step(hold)
    obs, rewards, _, truncated, info = vec.step(hold)
    last, ref_rewards, *_ = ref.step(hold)
    assert truncated.all() and np.array_equal(rewards, ref_rewards)
    assert info["_final_obs"].all() and info["final_info"]["_episode_steps"].all()
    for i in range(3):
        for k in last:
            np.testing.assert_array_equal(info["final_obs"][i][k], last[k][i])
    np.testing.assert_array_equal(info["final_info"]["episode_steps"], [3, 3, 3])
    new, *_ = ref.step(hold)  # the reference's reset step
    for k in new:
        np.testing.assert_array_equal(obs[k], new[k], err_msg=k)
    _, _, _, truncated, info = vec.step(hold)
    assert not truncated.any() and "final_obs" not in info


def test_disabled_autoreset_leaves_the_resets_to_the_caller():
    vec = VectorNavigate(2, max_episode_steps=2, autoreset_mode=AutoresetMode.DISABLED, **TASK)
    vec.reset(seed=0)
    hold = np.zeros((2, 2), dtype=np.float32)
    vec.step(hold)
    vec.step(hold)
    with pytest.raises(ParameterError) as e:
        vec.step(hold)
    assert e.value.field == "options.reset_mask"
    before = vec.worlds[1].pose
    vec.reset(options={"reset_mask": np.array([True, False])})
    assert vec.worlds[1].pose == before, "an unmasked world is left as it is"
    with pytest.raises(ParameterError):
        vec.step(hold)  # world 1 still ended
    vec.reset(options={"reset_mask": np.array([False, True])})
    _, _, _, truncated, info = vec.step(hold)
    np.testing.assert_array_equal(info["episode_steps"], [1, 1])


def test_results_do_not_depend_on_the_thread_count():
    def run(threads):
        vec = VectorNavigate(5, max_episode_steps=LIMIT, threads=threads, **TASK)
        obs, _ = vec.reset(seed=21)
        rng, out = np.random.default_rng(1), []
        for _ in range(120):
            obs, r, *_ = vec.step(steer(obs, rng, 5))
            out.append(np.concatenate([obs["position"].ravel(), r]))
        return vec.threads, np.array(out)

    (t1, a), (t2, b) = run(1), run(2)
    assert (t1, t2) == (1, 2)
    np.testing.assert_array_equal(a, b)


def test_observations_are_written_into_the_same_arrays_unless_copied():
    vec = VectorNavigate(2, observations=("range",))
    obs0, _ = vec.reset(seed=0)
    obs1, r1, *_ = vec.step(np.zeros((2, 2), np.float32))
    assert obs1["range"] is obs0["range"]
    copied = VectorNavigate(2, observations=("range",), copy=True)
    c0, _ = copied.reset(seed=0)
    c1, *_ = copied.step(np.zeros((2, 2), np.float32))
    assert c1["range"] is not c0["range"]


def test_the_spaces_batch_the_single_env():
    vec = VectorNavigate(3, observations=("panorama", "compass"))
    assert vec.observation_space["panorama"].shape == (3, 48, 360, 3)
    assert vec.single_action_space.shape == (2,) and vec.action_space.shape == (3, 2)
    obs, _ = vec.reset(seed=0)
    assert obs in vec.observation_space
    assert obs["panorama"].dtype == np.uint8 and obs["panorama"].any()


def test_make_vec_builds_the_native_vector_env():
    envs = gymnasium.make_vec(animat.gym.ENV_ID, num_envs=3, observations=("range",))
    assert isinstance(envs, VectorNavigate) and envs.num_envs == 3
    obs, _ = envs.reset(seed=0)
    assert obs["range"].shape == (3, 8)


def test_bad_arguments_name_themselves():
    def field(*args, **kw):
        with pytest.raises(ParameterError) as e:
            VectorNavigate(*args, **kw)
        return e.value.field

    assert field(0) == "num_envs"
    assert field(2.5) == "num_envs"
    assert field(2, threads=-1) == "threads"
    assert field(2, autoreset_mode="sometimes") == "autoreset_mode"
    assert field(2, max_episode_steps=0) == "max_episode_steps"
    assert field(2, goal=(math.nan, 1.0)) == "goal"
    vec = VectorNavigate(2)
    with pytest.raises(ParameterError) as e:
        vec.step(np.zeros((2, 2), np.float32))
    assert e.value.field == "reset"
    vec.reset(seed=0)
    for bad in (np.zeros((3, 2)), np.array([[0.1, math.nan], [0.0, 0.0]])):
        with pytest.raises(ParameterError) as e:
            vec.step(bad)
        assert e.value.field.startswith("actions")
    with pytest.raises(ParameterError) as e:
        vec.reset(seed=[1, 2, 3])
    assert e.value.field == "seed"
    with pytest.raises(ParameterError) as e:
        vec.reset(seed=-1)
    assert e.value.field == "seed[0]"
    with pytest.raises(ParameterError) as e:
        vec.reset(options={"reset_mask": np.array([1, 0])})
    assert e.value.field == "options.reset_mask"


def test_the_native_goal_zone_index_is_checked():
    # A negative index raised OverflowError.
    from animat._animat import NavigateVector

    nav = NavigateVector(animat.Arena.preset("open-field"), 1, threads=1)
    for bad in (-1, 2**70, 1):
        with pytest.raises(animat.ParameterError) as e:
            nav.goal_zone(bad)
        assert e.value.field == "index"


def test_complex_actions_and_a_grid_too_coarse_for_the_goal_are_named():
    with pytest.raises(ParameterError) as e:
        VectorNavigate(num_envs=2, resolution=5.0)
    assert e.value.field == "resolution"
    envs = VectorNavigate(num_envs=2)
    envs.reset(seed=0)
    with pytest.raises(ParameterError, match="real, not complex") as e:
        envs.step(np.array([[0.3 + 1j, 0.0], [0.0, 0.0]]))
    assert e.value.field == "actions"
