"""Training in slices, with Ctrl-C turned into aidrl_request_stop.

Each aidrl_train slice runs in a worker thread while the calling thread
waits, so a KeyboardInterrupt (Ctrl-C) is seen at once: the loop asks the
library to stop, waits for the slice to return at its next update boundary
(the session stays consistent and can train on), and re-raises.
"""

import ctypes
import threading

from . import _capi


def run_slice(handle, max_steps):
    """One aidrl_train call: (status, steps done); interruptible by Ctrl-C.

    On KeyboardInterrupt the stop request is made, the slice is waited for,
    its error (if any) raised, and then the KeyboardInterrupt re-raised.
    """
    lib = _capi.lib()
    result = {}
    finished = threading.Event()

    def work():
        done = ctypes.c_uint64()
        try:
            result["status"] = lib.aidrl_train(handle, max_steps, ctypes.byref(done))
            result["done"] = done.value
        finally:
            finished.set()

    worker = threading.Thread(target=work, name="aidrl_train", daemon=True)
    worker.start()
    interrupted = None
    # An Event, not Thread.join: a join interrupted by Ctrl-C can leave
    # is_alive() False while the thread still runs (CPython gh-90882).
    while not finished.is_set():
        try:
            finished.wait(0.05)
        except KeyboardInterrupt as e:
            # Also a second Ctrl-C: the handle must not be left to a running call.
            interrupted = interrupted or e
            lib.aidrl_request_stop(handle)
    worker.join()
    status = _capi.check(result["status"], handle)
    if interrupted is not None:
        raise interrupted
    return status, result["done"]
