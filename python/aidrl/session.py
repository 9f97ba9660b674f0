"""A session of libaidrl: a manifest's plant, prior and learner.

Open one from a manifest file or text, train it in slices, evaluate it,
compute control inputs for a loop the caller owns, save and load
checkpoints, and read its log. Every failed call raises an AidrlError
carrying the library's status and message.
"""

import ctypes
import os

import numpy as np

from . import _arrays, _capi, _training
from .signals import common_unit, read_signals

LOG_LEVELS = {0: "debug", 1: "info", 2: "warning", 3: "error"}


class Session:
    """An open libaidrl session (a context manager: leaving it closes the handle)."""

    def __init__(self, handle):
        """Takes an open handle; use Session.from_file or Session.from_text."""
        self._handle = handle
        lib = _capi.lib()
        nx, ny, nu = ctypes.c_uint32(), ctypes.c_uint32(), ctypes.c_uint32()
        self._check(lib.aidrl_sizes(handle, ctypes.byref(nx), ctypes.byref(ny), ctypes.byref(nu)))
        self.n_state, self.n_output, self.n_input = nx.value, ny.value, nu.value
        n_obs, n_action, steps = ctypes.c_uint32(), ctypes.c_uint32(), ctypes.c_uint32()
        self._check(lib.aidrl_env_sizes(handle, ctypes.byref(n_obs), ctypes.byref(n_action), ctypes.byref(steps)))
        self.n_obs, self.episode_steps = n_obs.value, steps.value
        ts = ctypes.c_double()
        self._check(lib.aidrl_sample_time(handle, ctypes.byref(ts)))
        self.sample_time = ts.value
        sizes = {"state": self.n_state, "output": self.n_output, "input": self.n_input}
        self.signals = read_signals(handle, sizes)

    @classmethod
    def from_file(cls, path):
        """Opens the manifest file at path."""
        handle = ctypes.c_uint64()
        status = _capi.lib().aidrl_open_file(os.fsencode(path), ctypes.byref(handle))
        _capi.check(status, 0)
        return cls._adopt(handle.value)

    @classmethod
    def from_text(cls, text, base_dir=None):
        """Opens manifest text as if it were a file in base_dir (default: the current directory)."""
        handle = ctypes.c_uint64()
        base = os.fsencode(base_dir) if base_dir is not None else None
        status = _capi.lib().aidrl_open_text(text.encode("utf-8"), base, ctypes.byref(handle))
        _capi.check(status, 0)
        return cls._adopt(handle.value)

    @classmethod
    def _adopt(cls, handle):
        try:
            return cls(handle)
        except BaseException:
            _capi.lib().aidrl_close(handle)
            raise

    # --- lifetime -----------------------------------------------------------
    @property
    def handle(self):
        """The uint64 handle (0 once closed)."""
        return self._handle

    def close(self):
        """Closes the session (a real device is left at its safe input). Idempotent."""
        handle, self._handle = self._handle, 0
        if handle:
            _capi.lib().aidrl_close(handle)

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    def __del__(self):
        try:
            self.close()
        except Exception:
            pass

    def _check(self, status):
        return _capi.check(status, self._handle)

    # --- training -----------------------------------------------------------
    def train(self, steps=None, callback=None, slice_steps=1000):
        """Trains for `steps` more environment steps (None: up to [training] total_steps).

        Runs aidrl_train slices of slice_steps (rounded up to whole updates)
        and calls callback(progress_dict) after each; a callback returning
        False ends training early. Ctrl-C asks the library to stop, waits for
        the running slice to end at its update boundary and re-raises
        KeyboardInterrupt: the session stays usable and train() continues.
        request_stop() from another thread ends it the same way, without
        the exception. Returns progress() with "done" (total_steps reached) added.
        """
        if slice_steps < 1:
            raise ValueError(f"slice_steps is {slice_steps}; it must be at least 1")
        if steps is not None and steps < 0:
            raise ValueError(f"steps is {steps}; it must be >= 0 (or None for total_steps)")
        trained, finished = 0, False
        while not finished and (steps is None or trained < steps):
            chunk = slice_steps if steps is None else min(slice_steps, steps - trained)
            status, done = _training.run_slice(self._handle, chunk)
            trained += done
            finished = status == _capi.DONE
            if status == _capi.STOPPED:  # request_stop() from another thread
                break
            if callback is not None and callback(self.progress()) is False:
                break
        result = self.progress()
        result["done"] = result["steps"] >= result["total_steps"] > 0
        return result

    def request_stop(self):
        """Asks a running train() (e.g. on another thread) to return at its next update."""
        self._check(_capi.lib().aidrl_request_stop(self._handle))

    def progress(self):
        """Where training stands: steps, total_steps, updates, has_evaluation, last figures."""
        steps, total, updates = ctypes.c_uint64(), ctypes.c_uint64(), ctypes.c_uint64()
        has_eval, ret, err = ctypes.c_int32(), ctypes.c_double(), ctypes.c_double()
        self._check(
            _capi.lib().aidrl_progress(
                self._handle, *(ctypes.byref(v) for v in (steps, total, updates, has_eval, ret, err))
            )
        )
        return {
            "steps": steps.value,
            "total_steps": total.value,
            "updates": updates.value,
            "has_evaluation": bool(has_eval.value),
            "last_mean_return": ret.value,
            "last_mean_abs_error": err.value,
        }

    # --- evaluation ---------------------------------------------------------
    def evaluate(self):
        """The fixed evaluation set with the deterministic policy, as `aidrl evaluate --json` keys."""
        vals = [ctypes.c_double() for _ in range(4)]
        self._check(_capi.lib().aidrl_evaluate(self._handle, *(ctypes.byref(v) for v in vals)))
        returns, _ = self.evaluation_episodes()
        outputs = self.signals["output"]
        result = {
            "episodes": int(returns.size),
            "steps_per_episode": self.episode_steps,
            "mean_return": vals[0].value,
            "std_return": vals[1].value,
            "mean_abs_error": vals[2].value,
            "std_abs_error": vals[3].value,
            "output_unit": common_unit([s.unit for s in outputs]),
            "input_unit": common_unit([s.unit for s in self.signals["input"]]),
        }
        if len(outputs) > 1:
            mean, std = self._output_figures()
            result["outputs"] = [
                {"name": s.name, "unit": s.unit, "mean_abs_error": m, "std_abs_error": d}
                for s, m, d in zip(outputs, mean, std)
            ]
        return result

    def evaluation_episodes(self):
        """(returns, mean_abs_errors) per episode of the latest evaluation, as float64 arrays."""
        n = ctypes.c_uint32()
        lib = _capi.lib()
        self._check(lib.aidrl_evaluation_episodes(self._handle, None, None, 0, ctypes.byref(n)))
        returns, errors = _arrays.empty(n.value), _arrays.empty(n.value)
        self._check(
            lib.aidrl_evaluation_episodes(
                self._handle, _arrays.pointer(returns), _arrays.pointer(errors), n.value, ctypes.byref(n)
            )
        )
        return returns, errors

    def _output_figures(self):
        mean, std = _arrays.empty(self.n_output), _arrays.empty(self.n_output)
        n = ctypes.c_uint32()
        self._check(
            _capi.lib().aidrl_evaluation_outputs(
                self._handle, _arrays.pointer(mean), _arrays.pointer(std), self.n_output, ctypes.byref(n)
            )
        )
        return mean.tolist(), std.tolist()

    # --- a control loop owned by the caller ---------------------------------
    def reset(self):
        """Starts a new caller-owned run (clears the prior's memory and the integrated error)."""
        self._check(_capi.lib().aidrl_reset(self._handle))

    def control_step(self, x, y, r):
        """The input u (float64 array) for state x, output y and set point r, by the toolkit's law."""
        x = _arrays.as_vector("x", x, self.n_state)
        y = _arrays.as_vector("y", y, self.n_output)
        r = _arrays.as_vector("r", r, self.n_output)
        u = _arrays.empty(self.n_input)
        self._check(
            _capi.lib().aidrl_control_step(
                self._handle,
                _arrays.pointer(x),
                x.size,
                _arrays.pointer(y),
                y.size,
                _arrays.pointer(r),
                r.size,
                _arrays.pointer(u),
                u.size,
            )
        )
        return u

    def input_bounds(self):
        """(low, high) float64 arrays: the bounds the plant saturates each input to."""
        return (
            np.array([s.min for s in self.signals["input"]], dtype=np.float64),
            np.array([s.max for s in self.signals["input"]], dtype=np.float64),
        )

    # --- checkpoints and log ------------------------------------------------
    def save(self, path):
        """Writes a checkpoint of the training state to path."""
        self._check(_capi.lib().aidrl_save(self._handle, os.fsencode(path)))

    def load(self, path):
        """Replaces the training state with the checkpoint at path."""
        self._check(_capi.lib().aidrl_load(self._handle, os.fsencode(path)))

    def logs(self):
        """Drains the log queue: a list of (level, text), level "debug".."error"."""
        lib, out = _capi.lib(), []
        buf = ctypes.create_string_buffer(8192)  # a popped message is gone: no retry with a larger buffer
        level = ctypes.c_int32()
        while self._check(lib.aidrl_log_pop(self._handle, ctypes.byref(level), buf, len(buf), None)) != _capi.EMPTY:
            out.append((LOG_LEVELS.get(level.value, str(level.value)), buf.value.decode("utf-8", "replace")))
        return out

    def set_log_level(self, level):
        """Queues only messages at level and above ("debug", "info", "warning", "error" or 0..4)."""
        names = {v: k for k, v in LOG_LEVELS.items()}
        value = names.get(level, level)
        if not isinstance(value, int):
            raise ValueError(f"log level {level!r} is not one of {list(names)} or 0..4")
        self._check(_capi.lib().aidrl_set_log_level(self._handle, value))
