"""The names, units and ranges a plant declares for its signals."""

import ctypes
from collections import namedtuple

from . import _capi

Signal = namedtuple("Signal", "name unit min max")
Signal.__doc__ = "One entry of a signal vector: its name, unit (\"\" if none) and nominal range."

_KINDS = {"state": _capi.SIGNAL_STATE, "output": _capi.SIGNAL_OUTPUT, "input": _capi.SIGNAL_INPUT}


def _text(fn, handle, kind, index):
    status, text = _capi.read_text(lambda b, c, n: fn(handle, kind, index, b, c, n))
    _capi.check(status, handle)
    return text


def read_signals(handle, sizes):
    """{"state": [Signal...], "output": [...], "input": [...]} for an open handle."""
    lib = _capi.lib()
    out = {}
    for name, kind in _KINDS.items():
        entries = []
        for i in range(sizes[name]):
            lo, hi = ctypes.c_double(), ctypes.c_double()
            _capi.check(lib.aidrl_signal_range(handle, kind, i, ctypes.byref(lo), ctypes.byref(hi)), handle)
            entries.append(
                Signal(
                    _text(lib.aidrl_signal_name, handle, kind, i),
                    _text(lib.aidrl_signal_unit, handle, kind, i),
                    lo.value,
                    hi.value,
                )
            )
        out[name] = entries
    return out


def common_unit(units):
    """The unit of a sum over outputs, as the CLI names it ("mixed" when they differ)."""
    if not units:
        return ""
    return units[0] if all(u == units[0] for u in units) else "mixed"
