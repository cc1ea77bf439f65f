"""WEBGL_multi_draw: many draws in one call (WebGL extension registry #40, over
ANGLE_multi_draw).

Each ``multiDraw*`` stands for the sequence of plain (or instanced) draws its lists describe,
draw i taking the lists' elements at ``offset + i``.  The lists are ``Int32Array``s (NumPy
arrays) or sequences of numbers.  Errors, in the order Chromium reports them: drawcount < 0
is INVALID_VALUE; a list offset at or past the list's end, or fewer than drawcount elements
from the offset on, is INVALID_OPERATION; drawcount 0 then does nothing; the rendering state
(program, framebuffer, stencil rule) is checked once; then every draw is validated as the draw
it stands for, and the first failing one's error is the call's, before anything is drawn.
Draw i runs with the vertex shader built-in ``gl_DrawID`` = i (GLSL ``#extension
GL_ANGLE_multi_draw``; every other draw sees 0).  Enabling this extension enables
ANGLE_instanced_arrays too, whose rules the instanced forms follow.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import numpy as np

from pywebgl.webgl import enums as E
from pywebgl.webgl import validate as V
from pywebgl.webgl.extensions import Extension, ExtensionObject


def _int_list(values: Any, what: str) -> np.ndarray:
    """``Int32Array or sequence<GLint>`` as int64 values (elements convert as WebIDL long:
    truncated, NaN/inf 0, wrapped to 32 bits).  Anything else raises TypeError."""
    if isinstance(values, (str, bytes)) or values is None:
        raise TypeError(f"{what} must be an Int32Array or a sequence of numbers")
    if isinstance(values, np.ndarray):
        if values.dtype == np.int32:
            return values.reshape(-1).astype(np.int64)
        if values.dtype.kind in "iub":
            return values.reshape(-1).astype(np.int64).astype(np.int32).astype(np.int64)
        if values.dtype.kind == "f":
            with np.errstate(invalid="ignore"):
                f = np.trunc(np.nan_to_num(values.reshape(-1).astype(np.float64),
                                           nan=0.0, posinf=0.0, neginf=0.0))
            return np.mod(f + 2.0**31, 2.0**32).astype(np.int64) - 2**31
        raise TypeError(f"{what} must be an Int32Array or a sequence of numbers")
    try:
        items = list(values)
    except TypeError:
        raise TypeError(f"{what} must be an Int32Array or a sequence of numbers") from None
    return np.array([V.to_int(v) for v in items], dtype=np.int64)


def _offset(value: Any) -> int:
    """``unsigned long long``: a negative number wraps to a huge offset (past any list)."""
    off = V.to_intptr(value)
    return off if off >= 0 else off + (1 << 64)


class WEBGL_multi_draw(ExtensionObject):  # noqa: N801 - the extension's WebGL name
    def __init__(self, gl: Any) -> None:
        super().__init__(gl)
        gl.getExtension("ANGLE_instanced_arrays")  # enabled implicitly (extension spec)

    def multiDrawArraysWEBGL(
        self, mode: int, firstsList: Any, firstsOffset: int,  # noqa: N803
        countsList: Any, countsOffset: int, drawcount: int,  # noqa: N803
    ) -> None:  # fmt: skip
        self._arrays("multiDrawArraysWEBGL", mode, (firstsList, firstsOffset),
                     (countsList, countsOffset), None, drawcount)

    def multiDrawArraysInstancedWEBGL(
        self, mode: int, firstsList: Any, firstsOffset: int,  # noqa: N803
        countsList: Any, countsOffset: int,  # noqa: N803
        instanceCountsList: Any, instanceCountsOffset: int, drawcount: int,  # noqa: N803
    ) -> None:  # fmt: skip
        self._arrays("multiDrawArraysInstancedWEBGL", mode, (firstsList, firstsOffset),
                     (countsList, countsOffset), (instanceCountsList, instanceCountsOffset),
                     drawcount)

    def multiDrawElementsWEBGL(
        self, mode: int, countsList: Any, countsOffset: int, type: int,  # noqa: A002, N803
        offsetsList: Any, offsetsOffset: int, drawcount: int,  # noqa: N803
    ) -> None:  # fmt: skip
        self._elements("multiDrawElementsWEBGL", mode, (countsList, countsOffset), type,
                       (offsetsList, offsetsOffset), None, drawcount)

    def multiDrawElementsInstancedWEBGL(
        self, mode: int, countsList: Any, countsOffset: int, type: int,  # noqa: A002, N803
        offsetsList: Any, offsetsOffset: int,  # noqa: N803
        instanceCountsList: Any, instanceCountsOffset: int, drawcount: int,  # noqa: N803
    ) -> None:  # fmt: skip
        self._elements("multiDrawElementsInstancedWEBGL", mode, (countsList, countsOffset),
                       type, (offsetsList, offsetsOffset),
                       (instanceCountsList, instanceCountsOffset), drawcount)

    # -- shared ---------------------------------------------------------------------------
    def _lists(self, fn: str, lists: list[tuple[Any, Any, str]], drawcount: Any
               ) -> tuple[Any, list[np.ndarray], tuple] | None:
        """Convert the lists (a wrong type is a TypeError), check drawcount and the offsets,
        then (for a drawcount > 0) the rendering state, once for all draws, as Chromium does.
        None when there is nothing to draw or after an error; on a lost context nothing is
        converted and nothing happens."""
        gl = self._live()
        if gl is None:
            return None
        converted = [(_int_list(values, name), _offset(off), name) for values, off, name in lists]
        n = V.to_int(drawcount)
        if n < 0:
            gl._error(E.INVALID_VALUE, f"{fn}: negative drawcount")
            return None
        out = []
        for values, off, name in converted:
            size = int(values.shape[0])
            if n > size or off >= size or n > size - off:
                gl._error(E.INVALID_OPERATION, f"{fn}: {name} offset/drawcount out of bounds")
                return None
            out.append(values[off : off + n])
        if n == 0:
            return None  # nothing drawn: not even the program is checked (Chromium)
        state = gl._draw_state(fn)
        return None if state is None else (gl, out, state)

    def _arrays(self, fn: str, mode: int, firsts: tuple, counts: tuple,
                instances: tuple | None, drawcount: int) -> None:
        def plan(gl: Any, first: int, count: int, primcount: int, state: tuple) -> Any:
            return gl._plan_arrays(fn, mode, first, count, primcount,
                                   instanced=instances is not None, state=state)

        self._draw_each(fn, [(*firsts, "firsts"), (*counts, "counts")], instances, drawcount,
                        plan)

    def _elements(self, fn: str, mode: int, counts: tuple, type: int,  # noqa: A002
                  offsets: tuple, instances: tuple | None, drawcount: int) -> None:
        def plan(gl: Any, count: int, offset: int, primcount: int, state: tuple) -> Any:
            return gl._plan_elements(fn, mode, count, type, offset, primcount,
                                     instanced=instances is not None, state=state)

        self._draw_each(fn, [(*counts, "counts"), (*offsets, "offsets")], instances, drawcount,
                        plan)

    def _draw_each(self, fn: str, lists: list, instances: tuple | None, drawcount: int,
                   plan: Callable[[Any, int, int, int, tuple], Any]) -> None:
        """Check the lists, then plan every draw (the first error stops all, nothing drawn),
        then run them in order."""
        if instances is not None:
            lists.append((*instances, "instanceCounts"))
        checked = self._lists(fn, lists, drawcount)
        if checked is None:
            return
        gl, values, state = checked
        inst = values[2] if instances is not None else np.ones_like(values[0])
        plans = []
        for a, b, primcount in zip(values[0].tolist(), values[1].tolist(), inst.tolist(),
                                   strict=True):
            one = plan(gl, a, b, primcount, state)
            if one is None:
                return
            plans.append(one)
        _run(gl, plans)


def _run(gl: Any, plans: list) -> None:
    """Execute the validated draws in order, draw i with gl_DrawID = i."""
    for draw_id, plan in enumerate(plans):
        gl._run_plan(plan, draw_id=draw_id)


EXTENSION = Extension("WEBGL_multi_draw", WEBGL_multi_draw)
