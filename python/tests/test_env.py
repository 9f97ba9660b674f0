"""AidrlEnv: the Gymnasium API checker, the toolkit's law, reward and
trajectory, the faults, and the registration with gymnasium."""

import sys
import types

import numpy as np
import pytest

import aidrl
from conftest import EXAMPLES, PRIOR_TASK
from gym_checker import check_env, rollout


def test_the_env_passes_the_gymnasium_api_checker(prior_env):
    assert check_env(prior_env) == 20  # [task] episode_steps
    assert prior_env.observation_space.dtype == np.float64 and prior_env.observation_space.shape == (3,)
    assert prior_env.action_space.dtype == np.float64 and prior_env.action_space.shape == (1,)
    assert np.all(np.isinf(prior_env.observation_space.low)) and np.all(np.isinf(prior_env.action_space.high))
    assert prior_env.render() is None


def test_the_checker_passes_for_residual_ppo_and_the_quadruple_tank():
    for name in ("residual_ppo.toml", "quadruple_tank_residual_ppo_minimum_phase.toml"):
        with aidrl.AidrlEnv(EXAMPLES / name) as env:
            assert check_env(env, max_steps=2000) == env.session.episode_steps


def test_truncation_then_step_raises_until_reset(prior_env):
    prior_env.reset(seed=1)
    for t in range(20):
        _, _, terminated, truncated, info = prior_env.step(np.zeros(1))
        assert not terminated and truncated == (t == 19) and info["step"] == t + 1
    with pytest.raises(aidrl.BadStateError) as e:
        prior_env.step(np.zeros(1))
    assert e.value.status == -3 and "call aidrl_env_reset" in e.value.message
    prior_env.reset()
    prior_env.step(np.zeros(1))


def test_the_law_and_the_reward_are_the_toolkits(prior_env):
    _, info = prior_env.reset(seed=9)
    rng = np.random.default_rng(0)
    total = 0.0
    for _ in range(20):
        a = rng.normal(size=1)
        before = info
        _, reward, _, truncated, info = prior_env.step(a)
        u = 2.0 * (before["r"][0] - before["y"][0]) + 5.0 + 1.5 * a[0]  # kp, u0, action_scale
        assert info["u"][0] == pytest.approx(min(max(u, 0.0), 10.0), abs=1e-12)
        assert reward == pytest.approx(-abs(info["r"][0] - info["y"][0]), abs=1e-12)
        total += reward
    assert truncated and total < 0


def test_zero_actions_give_the_toolkits_evaluation_of_the_same_episode(prior_env, tmp_path):
    obs, info = prior_env.reset(seed=77)
    rewards = [prior_env.step(np.zeros(1))[1] for _ in range(20)]
    csv = tmp_path / "one_episode.csv"
    r, x = info["r"], info["x"]
    csv.write_text(f"episode,setpoint_x2,x1_0,x2_0\n0,{r[0]!r},{x[0]!r},{x[1]!r}\n")
    text = PRIOR_TASK + '\n[evaluation]\nepisodes = "one_episode.csv"\n'
    with aidrl.Session.from_text(text, base_dir=str(tmp_path)) as s:
        figures = s.evaluate()
    assert figures["episodes"] == 1
    assert figures["mean_return"] == pytest.approx(sum(rewards), abs=1e-9)


def test_two_envs_with_the_same_seed_and_actions_give_the_same_trajectory():
    actions = [np.array([np.sin(t)]) for t in range(20)]
    with aidrl.AidrlEnv(text=PRIOR_TASK, base_dir=str(EXAMPLES)) as a, aidrl.AidrlEnv(
        text=PRIOR_TASK, base_dir=str(EXAMPLES)
    ) as b:
        obs_a, rew_a = rollout(a, 2024, actions)
        obs_b, rew_b = rollout(b, 2024, actions)
    assert np.array_equal(obs_a, obs_b) and np.array_equal(rew_a, rew_b)
    assert len(rew_a) == 20


def test_episode_seed_option_names_the_toolkits_episode(prior_env):
    obs, info = prior_env.reset(options={"episode_seed": 1})
    assert info["episode_seed"] == 1
    assert np.array_equal(prior_env.reset(seed=3, options={"episode_seed": 1})[0], obs)
    with pytest.raises(ValueError, match=r"unknown reset option\(s\) \['bogus'\]"):
        prior_env.reset(options={"bogus": 1})
    with pytest.raises(ValueError, match="episode_seed'\\] must be an int"):
        prior_env.reset(options={"episode_seed": -1})
    with pytest.raises(ValueError, match="seed must be an int >= 0"):
        prior_env.reset(seed=-2)


def test_actions_of_the_wrong_shape_dtype_or_value_are_refused(prior_env):
    prior_env.reset(seed=1)
    with pytest.raises(ValueError, match=r"action has shape \(2,\); it must have shape \(1,\)"):
        prior_env.step(np.zeros(2))
    with pytest.raises(TypeError, match="action has dtype float32; aidrl takes float64"):
        prior_env.step(np.zeros(1, dtype=np.float32))
    with pytest.raises(TypeError, match="action has dtype int64"):
        prior_env.step(np.zeros(1, dtype=np.int64))
    with pytest.raises(aidrl.InvalidArgumentError, match=r"aidrl_env_step: action\[0\] is not finite"):
        prior_env.step(np.array([np.inf]))
    assert prior_env.step([0.25])[4]["step"] == 1  # a list of floats is taken; the refusals stepped nothing


def test_an_env_over_an_open_session_leaves_it_open_and_training_ends_the_episode():
    text = (EXAMPLES / "residual_ppo.toml").read_text()
    with aidrl.Session.from_text(text, base_dir=str(EXAMPLES)) as s:
        env = aidrl.AidrlEnv(session=s)
        env.reset(seed=1)
        s.train(1000)
        with pytest.raises(aidrl.BadStateError):
            env.step(np.zeros(1))
        env.reset(seed=1)
        env.step(np.zeros(1))
        env.close()
        assert s.progress()["steps"] == 1000  # still open
    with pytest.raises(ValueError, match="exactly one of"):
        aidrl.AidrlEnv()
    with pytest.raises(ValueError, match="render_mode 'human' is not supported"):
        aidrl.AidrlEnv(text=PRIOR_TASK, render_mode="human")


def test_registers_with_gymnasium_when_it_is_importable(monkeypatch):
    registered = {}
    def register(id, entry_point):
        registered[id] = entry_point

    fake = types.SimpleNamespace(registry=registered, register=register)
    monkeypatch.setitem(sys.modules, "gymnasium", fake)
    assert aidrl.register_with_gymnasium()
    assert registered == {"aidrl/Manifest-v0": "aidrl.env:AidrlEnv"}
    monkeypatch.setitem(sys.modules, "gymnasium", None)  # import fails
    assert not aidrl.register_with_gymnasium()
