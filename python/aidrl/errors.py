"""The exceptions of the package: a failed libaidrl call as AidrlError.

Every failed call raises an AidrlError (or the subclass for its status) that
carries the status code, its name and libaidrl's message, which names the
function and says how to fix the problem.
"""


class AidrlError(Exception):
    """A libaidrl call failed.

    Attributes:
        status: the int32 status code (aidrl.h), e.g. -2.
        name: its name, e.g. "AIDRL_E_INVALID_ARG".
        message: libaidrl's message, e.g. "aidrl_env_step: action[0] is not finite".
    """

    def __init__(self, status, name, message):
        super().__init__(f"{message} [{name}]" if message else name)
        self.status = status
        self.name = name
        self.message = message


class DiscardError(AidrlError):
    """AIDRL_E_DISCARD: the call was rejected and nothing changed."""


class InvalidArgumentError(AidrlError, ValueError):
    """AIDRL_E_INVALID_ARG: an argument or the manifest is invalid."""


class BadStateError(AidrlError):
    """AIDRL_E_BAD_STATE: the call is not allowed in the session's state."""


class UnsupportedError(AidrlError):
    """AIDRL_E_UNSUPPORTED: the session cannot do this (e.g. train without a learner)."""


class VersionError(AidrlError):
    """AIDRL_E_VERSION: a plugin ABI or checkpoint format does not match."""


class AidrlIOError(AidrlError, OSError):
    """AIDRL_E_IO: a file, device or plugin could not be read or written."""


class AidrlTimeoutError(AidrlError, TimeoutError):
    """AIDRL_E_TIMEOUT: a device did not answer in time."""


class FormatError(AidrlError):
    """AIDRL_E_FORMAT: a checkpoint or evaluation file is malformed."""


class InternalError(AidrlError):
    """AIDRL_E_NOMEM, AIDRL_E_INTERNAL or AIDRL_E_FATAL: close the session."""


class InvalidHandleError(AidrlError):
    """AIDRL_E_INVALID_HANDLE: the session is closed."""


class LibraryNotFoundError(ImportError):
    """libaidrl could not be found or loaded; the message says how to point to it."""


_BY_STATUS = {
    -1: DiscardError,
    -2: InvalidArgumentError,
    -3: BadStateError,
    -4: UnsupportedError,
    -5: VersionError,
    -6: AidrlIOError,
    -7: AidrlTimeoutError,
    -8: InternalError,
    -9: FormatError,
    -10: InternalError,
    -11: InternalError,
    -100: InvalidHandleError,
}


def error_for(status, name, message):
    """The exception for a failed call's status (AidrlError for an unknown one)."""
    return _BY_STATUS.get(status, AidrlError)(status, name, message)
