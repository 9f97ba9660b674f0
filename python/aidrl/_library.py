"""Finding and loading libaidrl.so.

Where the library comes from is never guessed from a source checkout: the
environment variable AIDRL_LIBRARY names the file, and without it the
dynamic loader's own search finds the installed library (ld.so.cache,
LD_LIBRARY_PATH, the install prefix's libdir).
"""

import ctypes
import ctypes.util
import os

from .errors import LibraryNotFoundError

ENV_VAR = "AIDRL_LIBRARY"
# The SONAME of C API major 1 (what `cmake --install` puts in <libdir>).
SONAME = "libaidrl.so.0"

_HOW_TO_FIX = (
    "set AIDRL_LIBRARY to the path of libaidrl.so (in a build tree: <build>/capi/src/libaidrl.so), "
    "or install aidrl (cmake --install <build>, or the Debian package) so that the dynamic "
    "loader finds " + SONAME
)


def library_path():
    """The file or name to load: AIDRL_LIBRARY, else what the loader finds."""
    path = os.environ.get(ENV_VAR, "")
    if path:
        if not os.path.isfile(path):
            raise LibraryNotFoundError(
                f"{ENV_VAR}={path!r} is not a file; set it to the path of libaidrl.so "
                "(in a build tree: <build>/capi/src/libaidrl.so) or unset it to use the installed library"
            )
        return os.path.abspath(path)
    return ctypes.util.find_library("aidrl") or SONAME


def load_library():
    """The loaded libaidrl (a ctypes.CDLL); raises LibraryNotFoundError."""
    path = library_path()
    try:
        return ctypes.CDLL(path)
    except OSError as e:
        source = f"{ENV_VAR}={path!r}" if os.environ.get(ENV_VAR) else f"{path!r} (no {ENV_VAR} set)"
        raise LibraryNotFoundError(f"cannot load libaidrl from {source}: {e}; {_HOW_TO_FIX}") from None
