"""A Gymnasium-style environment over any manifest's plant (and prior).

AidrlEnv follows the Gymnasium API (reset/step/spaces/seeding) without
requiring gymnasium; when gymnasium is installed it is a gymnasium.Env with
gymnasium Box spaces and is registered as "aidrl/Manifest-v0". The
observation, reward, action law and episode length are the toolkit's own
(aidrl_env_* of the C API): u = u_prior + action_scale * action (with no
prior, action_offset + action_scale * action), the task's reward, truncated
after [task] episode_steps samples, never terminated.

Spaces: both are float64 boxes with infinite bounds. The observation maps
each nominal range onto [-1, 1] linearly without clipping, so it can leave
that interval; the action is unbounded like the Gaussian policies of the
toolkit's learners, and the plant saturates the resulting input to its
bounds (Session.input_bounds()).
"""

import ctypes
import numbers

import numpy as np

from . import _arrays, _capi
from .session import Session
from .spaces import make_box

ENV_ID = "aidrl/Manifest-v0"

try:  # a gymnasium.Env when gymnasium is there, so gymnasium.make accepts it
    from gymnasium import Env as _Base
except ImportError:
    _Base = object

_OPTIONS = ("episode_seed",)


class AidrlEnv(_Base):
    """The plant of a manifest as an environment.

    Give one of: manifest (a path), text (manifest text, with base_dir for
    its relative paths) or session (an open Session, which close() then
    leaves open).
    """

    metadata = {"render_modes": []}

    def __init__(self, manifest=None, *, text=None, base_dir=None, session=None, render_mode=None):
        if sum(v is not None for v in (manifest, text, session)) != 1:
            raise ValueError("give exactly one of manifest (a path), text (manifest text) or session")
        if render_mode is not None:
            raise ValueError(f"render_mode {render_mode!r} is not supported; AidrlEnv renders nothing (use None)")
        self.render_mode = None
        self.spec = None
        self._owns = session is None
        if session is not None:
            self.session = session
        elif manifest is not None:
            self.session = Session.from_file(manifest)
        else:
            self.session = Session.from_text(text, base_dir)
        s = self.session
        self.observation_space = make_box(-np.inf, np.inf, (s.n_obs,), np.float64)
        self.action_space = make_box(-np.inf, np.inf, (s.n_input,), np.float64)
        self._np_random = None
        self._episode_seed = None

    @property
    def np_random(self):
        """The generator episode seeds are drawn from (seeded by reset(seed=...))."""
        if self._np_random is None:
            self._np_random = np.random.default_rng()
        return self._np_random

    @np_random.setter
    def np_random(self, value):
        self._np_random = value

    @property
    def unwrapped(self):
        return self

    def reset(self, *, seed=None, options=None):
        """Starts an episode: returns (observation, info).

        seed (an int >= 0) reseeds the environment's generator, so the same
        seed gives the same episode and the resets after it the same
        sequence. options={"episode_seed": n} starts the toolkit's episode n
        directly (n = [training] seed is training's first episode).
        """
        episode_seed = self._episode_seed_of(seed, options)
        obs = _arrays.empty(self.session.n_obs)
        lib, s = _capi.lib(), self.session
        s._check(lib.aidrl_env_reset(s.handle, episode_seed, _arrays.pointer(obs), obs.size))
        self._episode_seed = episode_seed
        return obs, self._info()

    def _episode_seed_of(self, seed, options):
        if seed is not None:
            if not isinstance(seed, numbers.Integral) or isinstance(seed, bool) or seed < 0:
                raise ValueError(f"seed must be an int >= 0 or None, not {seed!r}")
            self._np_random = np.random.default_rng(int(seed))
        options = {} if options is None else dict(options)
        unknown = sorted(set(options) - set(_OPTIONS))
        if unknown:
            raise ValueError(f"unknown reset option(s) {unknown}; AidrlEnv takes {list(_OPTIONS)}")
        if "episode_seed" in options:
            n = options["episode_seed"]
            if not isinstance(n, numbers.Integral) or isinstance(n, bool) or not 0 <= n < 2**64:
                raise ValueError(f"options['episode_seed'] must be an int in [0, 2**64), not {n!r}")
            return int(n)
        return int(self.np_random.integers(0, 2**64, dtype=np.uint64))

    def step(self, action):
        """One sample: returns (observation, reward, terminated, truncated, info).

        action is a float64 array of shape action_space.shape (finite).
        After the last sample (truncated) call reset() again.
        """
        a = _arrays.as_vector("action", action, self.session.n_input)
        obs = _arrays.empty(self.session.n_obs)
        reward, terminated, truncated = ctypes.c_double(), ctypes.c_int32(), ctypes.c_int32()
        self.session._check(
            _capi.lib().aidrl_env_step(
                self.session.handle,
                _arrays.pointer(a),
                a.size,
                _arrays.pointer(obs),
                obs.size,
                ctypes.byref(reward),
                ctypes.byref(terminated),
                ctypes.byref(truncated),
            )
        )
        return obs, float(reward.value), bool(terminated.value), bool(truncated.value), self._info()

    def _info(self):
        s = self.session
        x, y, r, u = (_arrays.empty(n) for n in (s.n_state, s.n_output, s.n_output, s.n_input))
        step = ctypes.c_uint32()
        args = []
        for v in (x, y, r, u):
            args += [_arrays.pointer(v), v.size]
        s._check(_capi.lib().aidrl_env_signals(s.handle, *args, ctypes.byref(step)))
        return {"x": x, "y": y, "r": r, "u": u, "step": step.value, "episode_seed": self._episode_seed}

    def render(self):
        """Nothing to render (render_mode is None)."""
        return None

    def close(self):
        """Closes the session if this environment opened it."""
        if self._owns and self.session is not None:
            self.session.close()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    def __repr__(self):
        return f"AidrlEnv(n_obs={self.session.n_obs}, n_action={self.session.n_input})"


def register_with_gymnasium():
    """Registers ENV_ID with gymnasium when it is importable; returns whether it did."""
    try:
        import gymnasium
    except ImportError:
        return False
    if ENV_ID not in gymnasium.registry:
        gymnasium.register(id=ENV_ID, entry_point="aidrl.env:AidrlEnv")
    return True
