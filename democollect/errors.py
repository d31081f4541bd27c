"""The base class of democollect's errors for users, and which errors are meant for users."""

from __future__ import annotations

import errno


class DemocollectError(Exception):
    """Every error meant for a user derives from this class.

    Its message is one line that says what is wrong and what to do about it (a recipe's
    validation errors may add one indented line per field). The `democollect` command
    prints it as `error: <message>` and exits with status 1, without a traceback;
    anything else that escapes is a bug and keeps its traceback.

    Subclasses keep the built-in base they had (ValueError, RuntimeError, OSError ...)
    beside this one, so code that catches those still does.
    """


# OSErrors that come from what the user typed or the machine they run on, not from a bug.
_USER_OS_ERRORS = (FileNotFoundError, FileExistsError, NotADirectoryError, IsADirectoryError, PermissionError)
_USER_ERRNOS = frozenset({errno.EROFS, errno.ENOSPC, errno.EADDRINUSE, errno.EADDRNOTAVAIL})


def user_message(err: BaseException) -> str | None:
    """The message to show for an error meant for the user, or None for a bug (keep its traceback).

    DemocollectError: its message. An OSError about a path the user gave (missing, a file
    where a folder is wanted, permission ...) or a port in use: its reason and the path,
    without errno.
    """
    if isinstance(err, DemocollectError):
        return str(err)
    if not isinstance(err, OSError) or not (isinstance(err, _USER_OS_ERRORS) or err.errno in _USER_ERRNOS):
        return None
    if err.strerror and err.filename is not None:
        target = f"{err.filename} -> {err.filename2}" if err.filename2 is not None else str(err.filename)
        return f"{target}: {err.strerror}"
    return err.strerror or str(err) or type(err).__name__
