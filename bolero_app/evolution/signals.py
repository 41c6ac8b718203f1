"""Stopping a run from outside: Ctrl-C (SIGINT) and SIGTERM.

The first of either asks the run to stop after the current generation's
checkpoint (:class:`StopFlag`); a second one aborts at once (:class:`Aborted`,
a ``KeyboardInterrupt``), leaving the last checkpoint valid. ``bolero evolve``
then exits with ``128 + signal number``: 130 for Ctrl-C, 143 for SIGTERM.

A signal that was ignored when the block was entered (a run started with
``nohup``, or as a background job of a non-interactive shell, starts with
SIGINT ignored) stays ignored, and on leaving the block every handler is
put back as it was.
"""

from __future__ import annotations

import signal
import threading
from collections.abc import Callable, Iterator
from contextlib import contextmanager

__all__ = ["Aborted", "STOP_SIGNALS", "StopFlag", "sigint_stops"]

#: The signals that stop a run.
STOP_SIGNALS = (signal.SIGINT, signal.SIGTERM)

_REASONS = {signal.SIGINT: "interrupted (Ctrl-C)", signal.SIGTERM: "terminated (SIGTERM)"}


class StopFlag:
    """Asks a run to stop after the current generation (thread- and signal-safe).

    Attributes
    ----------
    reason : str
        Why the stop was asked for ("" until it is).
    signum : int or None
        The signal that set the flag, if one did.
    """

    def __init__(self) -> None:
        self._event = threading.Event()
        self.reason = ""
        self.signum: int | None = None

    def set(self, reason: str = "stop requested", signum: int | None = None) -> None:
        """Request the stop."""
        self.reason = reason
        self.signum = signum
        self._event.set()

    @property
    def exit_status(self) -> int:
        """``128 + signal number`` when a signal set the flag (the shell's convention), else 0."""
        return 128 + int(self.signum) if self.signum is not None else 0

    def __bool__(self) -> bool:
        return self._event.is_set()


class Aborted(KeyboardInterrupt):
    """A second stop signal: the run ends at once, during its generation.

    Parameters
    ----------
    signum : int
        The signal received.
    """

    def __init__(self, signum: int) -> None:
        super().__init__(signal.Signals(signum).name)
        self.signum = int(signum)


@contextmanager
def sigint_stops(flag: StopFlag, notify: Callable[[], None] | None = None,
                 signals: tuple[int, ...] = STOP_SIGNALS) -> Iterator[StopFlag]:
    """Within the block, the first Ctrl-C or SIGTERM sets ``flag``; the second raises :class:`Aborted`.

    Parameters
    ----------
    flag : StopFlag
    notify : callable, optional
        Called (in the signal handler, after the flag is set) on the first signal,
        e.g. to print a message; ``flag.reason`` says which signal it was.
    signals : tuple of int
        The signals handled (default :data:`STOP_SIGNALS`).
    """
    if threading.current_thread() is not threading.main_thread():
        yield flag  # signals are delivered to the main thread only
        return

    def handler(signum: int, frame: object) -> None:
        if flag:
            raise Aborted(signum)
        flag.set(_REASONS.get(signum, f"stopped by {signal.Signals(signum).name}"), signum)
        if notify is not None:
            notify()

    previous = {}
    try:
        for signum in signals:
            if signal.getsignal(signum) is signal.SIG_IGN:
                continue  # ignored by whoever started us: keep ignoring it
            previous[signum] = signal.signal(signum, handler)
        yield flag
    finally:
        for signum, old in previous.items():
            # None: a handler not installed from Python, which cannot be put back
            signal.signal(signum, signal.SIG_DFL if old is None else old)
