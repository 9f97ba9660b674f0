"""Box spaces for the environment, without requiring gymnasium.

With gymnasium importable, make_box returns gymnasium.spaces.Box (so
gymnasium.make and its checkers accept the environment); without it, this
module's Box, which has the same low, high, shape, dtype, contains() and
sample().
"""

import numpy as np


class Box:
    """A box in R^n: low <= x <= high entry by entry (the bounds may be infinite)."""

    def __init__(self, low, high, shape, dtype=np.float64, seed=None):
        self.shape = tuple(shape)
        self.dtype = np.dtype(dtype)
        self.low = np.broadcast_to(np.asarray(low, dtype=self.dtype), self.shape).copy()
        self.high = np.broadcast_to(np.asarray(high, dtype=self.dtype), self.shape).copy()
        self._rng = np.random.default_rng(seed)

    def seed(self, seed=None):
        """Reseeds sample()."""
        self._rng = np.random.default_rng(seed)
        return [seed]

    def sample(self):
        """A point of the box: uniform where both bounds are finite, else normal
        (shifted/mirrored exponential where only one is), as gymnasium's Box."""
        low, high = self.low, self.high
        out = self._rng.normal(size=self.shape)
        lo_only = np.isfinite(low) & ~np.isfinite(high)
        hi_only = ~np.isfinite(low) & np.isfinite(high)
        both = np.isfinite(low) & np.isfinite(high)
        out[lo_only] = low[lo_only] + self._rng.exponential(size=self.shape)[lo_only]
        out[hi_only] = high[hi_only] - self._rng.exponential(size=self.shape)[hi_only]
        out[both] = self._rng.uniform(low[both], high[both])
        return out.astype(self.dtype)

    def contains(self, x):
        """Whether x is an array of this shape and dtype inside the bounds."""
        if not isinstance(x, np.ndarray) or x.shape != self.shape or x.dtype != self.dtype:
            return False
        return bool(np.all(x >= self.low) and np.all(x <= self.high))

    def __contains__(self, x):
        return self.contains(x)

    def __repr__(self):
        return f"Box({self.low.min()}, {self.high.max()}, {self.shape}, {self.dtype})"


def make_box(low, high, shape, dtype=np.float64):
    """gymnasium.spaces.Box when gymnasium is importable, else Box."""
    try:
        from gymnasium.spaces import Box as GymBox
    except ImportError:
        return Box(low, high, shape, dtype)
    return GymBox(low=np.full(shape, low, dtype=dtype), high=np.full(shape, high, dtype=dtype), dtype=dtype)
