"""Clean-up that a Ctrl-C or SIGTERM must not cut short: the signal waits until the block ends.

A SIGTERM that lands while a finished run joins its workers would otherwise skip the removal of
their temporary folder; held back, it is handed to the handler it was meant for right after the
block (`KeyboardInterrupt`, the CLI's `Terminated`, or the default action), so the command still
ends as interrupted.
"""
from __future__ import annotations

import signal
import threading
from contextlib import contextmanager
from types import FrameType
from typing import Iterator

HELD_SIGNALS = (signal.SIGINT, signal.SIGTERM)


@contextmanager
def signals_deferred() -> Iterator[None]:
    """Hold SIGINT and SIGTERM for the block (main thread only; bounded clean-up: joins with
    timeouts, file removal), then deliver each one that came, once, to its previous handler."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    came: list[int] = []

    def hold(signum: int, frame: FrameType | None) -> None:
        came.append(signum)

    previous = {sig: signal.signal(sig, hold) for sig in HELD_SIGNALS}
    try:
        yield
    finally:
        for sig, handler in previous.items():
            signal.signal(sig, handler)
        for signum in dict.fromkeys(came):
            handler = previous[signum]
            if callable(handler):
                handler(signum, None)
            elif handler == signal.SIG_DFL:
                signal.raise_signal(signum)
