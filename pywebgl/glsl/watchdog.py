"""The per-draw time budget for shader execution (the software GPU's watchdog).

A browser's GPU process stops a draw that runs too long and loses the WebGL context.  Here a
renderer gives each draw a budget (``budget``) and charges it with the time of every shading
call (``shading``: one per vertex batch and per fragment chunk, which also refuses to start
once the budget is spent); inside a shading call the generated loops
(``codegen_numpy._loop``) call ``check`` every ``CHECK_EVERY`` iterations, which raises
``ShaderTimeout`` once the draw's shading time exceeds its budget.  The renderer turns that
into a lost context (``pywebgl/webgl/context_loss.py``).

``PYWEBGL_DRAW_TIMEOUT`` (seconds, a positive float, default 30; ``inf`` disables it) is read
at each draw.  Deadlines are per thread, so concurrent renderers in worker threads (the viewer)
do not interfere.  A kernel run outside a ``shading`` block of a ``budget`` (a direct
``Executable.run_*`` call) has no time limit.
"""

from __future__ import annotations

import math
import os
import threading
import warnings
from time import monotonic
from typing import Any

DEFAULT_DRAW_TIMEOUT = 30.0
ENV_VAR = "PYWEBGL_DRAW_TIMEOUT"
CHECK_EVERY = 16  # loop iterations between two clock reads (one vectorised step each)

_local = threading.local()
_warned: set[str] = set()


class ShaderTimeout(Exception):  # noqa: N818 - the name says what happened
    """Shading exceeded the draw's time budget.  ``owner`` is what the renderer armed the
    budget for (its DrawCall), ``budget`` the allowance in seconds."""

    def __init__(self, budget: float, owner: Any) -> None:
        super().__init__(f"shader execution exceeded the draw time budget of {budget:g} s")
        self.budget = budget
        self.owner = owner


def draw_timeout() -> float:
    """The per-draw budget in seconds from ``PYWEBGL_DRAW_TIMEOUT`` (default 30)."""
    raw = os.environ.get(ENV_VAR)
    if raw is None or raw.strip() == "":
        return DEFAULT_DRAW_TIMEOUT
    try:
        value = float(raw)
    except ValueError:
        value = math.nan
    if not value > 0:  # NaN, zero, negative
        if raw not in _warned:
            _warned.add(raw)
            warnings.warn(f"{ENV_VAR}={raw!r} is not a positive number of seconds; "
                          f"using {DEFAULT_DRAW_TIMEOUT:g}", stacklevel=2)
        return DEFAULT_DRAW_TIMEOUT
    return value


class _Ledger:
    __slots__ = ("allowance", "spent", "owner")

    def __init__(self, allowance: float, owner: Any) -> None:
        self.allowance = allowance
        self.spent = 0.0
        self.owner = owner


class budget:  # noqa: N801 - used as a function: ``with watchdog.budget(owner=call):``
    """Give the draw done inside the block ``seconds`` of shading (default:
    ``draw_timeout()``).  Only time inside ``shading()`` blocks is charged -- not
    rasterization, nor Numba compiling a kernel on first use.  A nested budget (a draw that
    flushes earlier deferred draws) is the inner draw's own; the outer is not charged.

    A class rather than a generator context manager: it is entered once per draw call and
    twice per shading call, where ``contextlib``'s generator machinery cost several us."""

    __slots__ = ("_ledger", "_outer")

    def __init__(self, seconds: float | None = None, owner: Any = None) -> None:
        allowance = draw_timeout() if seconds is None else float(seconds)
        self._ledger = _Ledger(allowance, owner)
        self._outer = None

    def __enter__(self) -> None:
        self._outer = getattr(_local, "ledger", None)
        _local.ledger = self._ledger

    def __exit__(self, *exc: object) -> None:
        _local.ledger = self._outer


class shading:  # noqa: N801 - used as a function: ``with watchdog.shading():``
    """Charge the block (one vertex or fragment shading call) to the armed budget; raises
    ``ShaderTimeout`` at once if the budget is already spent (a check between chunks)."""

    __slots__ = ("_ledger", "_saved", "_start")

    def __enter__(self) -> None:
        ledger = self._ledger = getattr(_local, "ledger", None)
        if ledger is None:
            return
        remaining = ledger.allowance - ledger.spent
        if remaining <= 0:
            raise ShaderTimeout(ledger.allowance, ledger.owner)
        self._saved = getattr(_local, "deadline", None)
        self._start = start = monotonic()
        _local.deadline = start + remaining

    def __exit__(self, *exc: object) -> None:
        ledger = self._ledger
        if ledger is None:
            return
        ledger.spent += monotonic() - self._start
        _local.deadline = self._saved


def deadline() -> float | None:
    """The deadline (``time.monotonic()`` seconds) of the shading running now, or None."""
    return getattr(_local, "deadline", None)


def check() -> None:
    """Raise ``ShaderTimeout`` if the shading running now has used up its draw's budget."""
    d = getattr(_local, "deadline", None)
    if d is not None and monotonic() > d:
        ledger = _local.ledger
        raise ShaderTimeout(ledger.allowance, ledger.owner)


class uncharged:  # noqa: N801 - used as a function: ``with watchdog.uncharged():``
    """Inside a ``shading()`` block: time spent in this block is not charged to the draw's
    budget and the deadline moves back by as much (a shader back end compiling its kernels
    on first use, like the pipeline's Numba kernels, is not shader execution)."""

    __slots__ = ("_deadline", "_start")

    def __enter__(self) -> None:
        self._start = monotonic()
        self._deadline = getattr(_local, "deadline", None)
        _local.deadline = None

    def __exit__(self, *exc: object) -> None:
        elapsed = monotonic() - self._start
        ledger = getattr(_local, "ledger", None)
        if ledger is not None and self._deadline is not None:
            ledger.spent -= elapsed  # the enclosing shading() charges the whole block
        _local.deadline = None if self._deadline is None else self._deadline + elapsed
