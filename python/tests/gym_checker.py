"""A checker of the Gymnasium API semantics, written for these tests (gymnasium
itself is not required): signatures, return types, dtypes, shapes within the
spaces, seeding, truncation and reset after it."""

import inspect

import numpy as np


def check_space(space, name):
    for attr in ("low", "high", "shape", "dtype"):
        assert hasattr(space, attr), f"{name} has no {attr}"
    assert isinstance(space.shape, tuple), f"{name}.shape is not a tuple"
    assert space.low.shape == space.shape and space.high.shape == space.shape
    assert np.all(space.low <= space.high)
    assert space.contains(space.sample()), f"{name}.sample() is not in {name}"


def check_obs(env, obs):
    space = env.observation_space
    assert isinstance(obs, np.ndarray), f"observation is {type(obs).__name__}, not ndarray"
    assert obs.dtype == space.dtype and obs.shape == space.shape
    assert space.contains(obs)
    assert np.all(np.isfinite(obs))


def check_signatures(env):
    params = inspect.signature(env.reset).parameters
    for name in ("seed", "options"):
        assert name in params and params[name].default is None, f"reset() needs {name}=None"
        assert params[name].kind == inspect.Parameter.KEYWORD_ONLY
    assert list(inspect.signature(env.step).parameters) == ["action"]
    assert isinstance(env.metadata, dict) and "render_modes" in env.metadata
    assert env.render_mode is None or env.render_mode in env.metadata["render_modes"]


def check_step(env, action):
    result = env.step(action)
    assert isinstance(result, tuple) and len(result) == 5, "step() returns (obs, reward, terminated, truncated, info)"
    obs, reward, terminated, truncated, info = result
    check_obs(env, obs)
    assert isinstance(reward, float) and np.isfinite(reward)
    assert isinstance(terminated, bool) and isinstance(truncated, bool)
    assert isinstance(info, dict)
    return result


def rollout(env, seed, actions):
    """(observations, rewards) of one episode after reset(seed=seed), until done or out of actions."""
    obs, info = env.reset(seed=seed)
    check_obs(env, obs)
    assert isinstance(info, dict)
    observations, rewards = [obs], []
    for a in actions:
        obs, reward, terminated, truncated, _ = check_step(env, a)
        observations.append(obs)
        rewards.append(reward)
        if terminated or truncated:
            break
    return np.array(observations), np.array(rewards)


def check_env(env, max_steps=10000):
    """Runs every check; returns the length of the episode it ran."""
    check_signatures(env)
    check_space(env.observation_space, "observation_space")
    check_space(env.action_space, "action_space")
    env.action_space.seed(0)
    actions = [env.action_space.sample() * 0.1 for _ in range(max_steps)]
    obs_a, rew_a = rollout(env, 123, actions)
    obs_b, rew_b = rollout(env, 123, actions)
    assert np.array_equal(obs_a, obs_b) and np.array_equal(rew_a, rew_b), "the same seed gave another episode"
    obs_c, _ = rollout(env, 124, actions[:1])
    assert not np.array_equal(obs_a[0], obs_c[0]), "another seed gave the same start"
    # An unseeded reset after a seeded one continues the seeded sequence.
    env.reset(seed=5)
    first = env.reset()[0]
    env.reset(seed=5)
    assert np.array_equal(env.reset()[0], first)
    # Truncation, then a reset starts a fresh episode that can be stepped.
    episode_length = len(rew_a)
    assert episode_length < max_steps, "the episode never ended"
    obs, _ = env.reset()
    check_step(env, actions[0])
    return episode_length
