"""aidrl from Python: sessions over libaidrl and a Gymnasium-style environment.

    import aidrl
    with aidrl.Session.from_file("examples/residual_ppo.toml") as s:
        s.train(5000)
        print(s.evaluate()["mean_return"])

libaidrl is found through AIDRL_LIBRARY (the path of libaidrl.so) or the
installed library; see docs/python.md.
"""

from .env import ENV_ID, AidrlEnv, register_with_gymnasium
from .errors import (
    AidrlError,
    AidrlIOError,
    AidrlTimeoutError,
    BadStateError,
    DiscardError,
    FormatError,
    InternalError,
    InvalidArgumentError,
    InvalidHandleError,
    LibraryNotFoundError,
    UnsupportedError,
    VersionError,
)
from .session import Session
from .signals import Signal
from .spaces import Box

__version__ = "0.5.0"

__all__ = [
    "AidrlEnv",
    "AidrlError",
    "AidrlIOError",
    "AidrlTimeoutError",
    "BadStateError",
    "Box",
    "DiscardError",
    "ENV_ID",
    "FormatError",
    "InternalError",
    "InvalidArgumentError",
    "InvalidHandleError",
    "LibraryNotFoundError",
    "Session",
    "Signal",
    "UnsupportedError",
    "VersionError",
    "library_version",
    "register_with_gymnasium",
]


def library_version():
    """(major, minor, patch) of the loaded libaidrl package."""
    import ctypes

    from . import _capi

    v = [ctypes.c_uint32() for _ in range(3)]
    _capi.lib().aidrl_version(*(ctypes.byref(x) for x in v))
    return tuple(x.value for x in v)


register_with_gymnasium()
