"""numpy vectors in and out of libaidrl: float64, contiguous, the right length.

Arrays of another dtype are refused rather than converted, so a float32
policy output or an integer array never changes value silently on its way
to the plant; Python numbers and lists of them are taken as float64.
"""

import ctypes
import numbers

import numpy as np

_PDBL = ctypes.POINTER(ctypes.c_double)


def as_vector(name, value, n):
    """value as a C-contiguous float64 vector of length n; TypeError or ValueError otherwise."""
    if isinstance(value, np.ndarray):
        if value.dtype != np.float64:
            raise TypeError(
                f"{name} has dtype {value.dtype}; aidrl takes float64 (convert with "
                f"np.asarray({name}, dtype=np.float64))"
            )
        array = value
    elif isinstance(value, numbers.Real) and not isinstance(value, bool):
        array = np.array([value], dtype=np.float64)
    else:
        try:
            items = list(value)
        except TypeError:
            raise TypeError(f"{name} must be a float64 array of shape ({n},), not {type(value).__name__}") from None
        if not all(isinstance(v, numbers.Real) and not isinstance(v, bool) for v in items):
            raise TypeError(f"{name} must hold {n} real numbers, got {items!r}")
        array = np.array(items, dtype=np.float64)
    if array.shape != (n,):
        raise ValueError(f"{name} has shape {array.shape}; it must have shape ({n},)")
    return np.ascontiguousarray(array)


def pointer(array):
    """A double* into a float64 array (which must stay alive for the call)."""
    return array.ctypes.data_as(_PDBL)


def empty(n):
    """A fresh float64 vector for the library to fill."""
    return np.zeros(n, dtype=np.float64)
