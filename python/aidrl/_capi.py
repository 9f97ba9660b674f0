"""ctypes prototypes of aidrl.h (C API 1.2) and the status check.

Every function the package calls is declared here with its argtypes and
restype, so a wrong argument fails in ctypes instead of corrupting memory.
"""

import ctypes
import threading

from ._library import load_library
from .errors import LibraryNotFoundError, error_for

C_API_MAJOR = 1
C_API_MINOR = 2  # the env functions came with 1.2

OK = 0
INCOMPLETE = 1
E_INVALID_ARG = -2
E_BAD_STATE = -3
DONE = 100
STOPPED = 101
EMPTY = 102

SIGNAL_STATE = 0
SIGNAL_OUTPUT = 1
SIGNAL_INPUT = 2

i32, u32, u64, dbl, char_p = ctypes.c_int32, ctypes.c_uint32, ctypes.c_uint64, ctypes.c_double, ctypes.c_char_p
P = ctypes.POINTER
pi32, pu32, pu64, pdbl = P(i32), P(u32), P(u64), P(dbl)

# name: argtypes; every function returns int32_t but aidrl_status_text.
_PROTOTYPES = {
    "aidrl_version": [pu32, pu32, pu32],
    "aidrl_api_version": [pu32, pu32, pu32, pu32],
    "aidrl_open_file": [char_p, pu64],
    "aidrl_open_text": [char_p, char_p, pu64],
    "aidrl_close": [u64],
    "aidrl_sizes": [u64, pu32, pu32, pu32],
    "aidrl_sample_time": [u64, pdbl],
    "aidrl_input_bounds": [u64, u32, pdbl, pdbl],
    "aidrl_signal_name": [u64, i32, u32, char_p, u32, pu32],
    "aidrl_signal_unit": [u64, i32, u32, char_p, u32, pu32],
    "aidrl_signal_range": [u64, i32, u32, pdbl, pdbl],
    "aidrl_train": [u64, u64, pu64],
    "aidrl_request_stop": [u64],
    "aidrl_progress": [u64, pu64, pu64, pu64, pi32, pdbl, pdbl],
    "aidrl_evaluate": [u64, pdbl, pdbl, pdbl, pdbl],
    "aidrl_evaluation_episodes": [u64, pdbl, pdbl, u32, pu32],
    "aidrl_evaluation_outputs": [u64, pdbl, pdbl, u32, pu32],
    "aidrl_reset": [u64],
    "aidrl_control_step": [u64, pdbl, u32, pdbl, u32, pdbl, u32, pdbl, u32],
    "aidrl_save": [u64, char_p],
    "aidrl_load": [u64, char_p],
    "aidrl_errmsg": [u64, char_p, u32, pu32],
    "aidrl_errcode": [u64, pi32],
    "aidrl_log_pop": [u64, pi32, char_p, u32, pu32],
    "aidrl_set_log_level": [u64, i32],
    "aidrl_env_sizes": [u64, pu32, pu32, pu32],
    "aidrl_env_reset": [u64, u64, pdbl, u32],
    "aidrl_env_step": [u64, pdbl, u32, pdbl, u32, pdbl, pi32, pi32],
    "aidrl_env_signals": [u64, pdbl, u32, pdbl, u32, pdbl, u32, pdbl, u32, pu32],
}

_lock = threading.Lock()
_lib = None


def _declare(lib):
    for name, argtypes in _PROTOTYPES.items():
        try:
            fn = getattr(lib, name)
        except AttributeError:
            raise LibraryNotFoundError(
                f"the loaded libaidrl has no {name}: it implements an older C API than the "
                f"{C_API_MAJOR}.{C_API_MINOR} this package needs; point AIDRL_LIBRARY to a newer libaidrl.so"
            ) from None
        fn.argtypes = argtypes
        fn.restype = i32
    lib.aidrl_status_text.argtypes = [i32]
    lib.aidrl_status_text.restype = char_p


def _check_version(lib):
    major, minor = u32(), u32()
    lib.aidrl_api_version(ctypes.byref(major), ctypes.byref(minor), None, None)
    if major.value != C_API_MAJOR or minor.value < C_API_MINOR:
        raise LibraryNotFoundError(
            f"the loaded libaidrl implements C API {major.value}.{minor.value}; this package needs "
            f"{C_API_MAJOR}.{C_API_MINOR} or a later {C_API_MAJOR}.x: point AIDRL_LIBRARY to a matching libaidrl.so"
        )


def lib():
    """The loaded, declared and version-checked libaidrl (loaded once)."""
    global _lib
    with _lock:
        if _lib is None:
            loaded = load_library()
            _check_version(loaded)
            _declare(loaded)
            _lib = loaded
        return _lib


def status_name(status):
    """"AIDRL_E_INVALID_ARG" for -2 (the first word of aidrl_status_text)."""
    text = lib().aidrl_status_text(status)
    return text.decode("utf-8", "replace").split(" ")[0] if text else f"status {status}"


def read_text(fill):
    """Text from a (buf, cap, needed) function: fill(buf, cap, needed) -> status."""
    cap = 256
    while True:
        buf = ctypes.create_string_buffer(cap)
        needed = u32()
        status = fill(buf, cap, ctypes.byref(needed))
        if status != INCOMPLETE or needed.value < cap:
            return status, buf.value.decode("utf-8", "replace")
        cap = needed.value + 1


def last_error(handle):
    """The status and message of the last call on handle (0: this thread's)."""
    code = i32()
    lib().aidrl_errcode(handle, ctypes.byref(code))
    _, message = read_text(lambda b, c, n: lib().aidrl_errmsg(handle, b, c, n))
    return code.value, message


def check(status, handle=0):
    """Returns status when it is not an error, else raises its AidrlError."""
    if status >= 0:
        return status
    _, message = last_error(handle)
    return _raise(status, message)


def _raise(status, message):
    raise error_for(status, status_name(status), message)
