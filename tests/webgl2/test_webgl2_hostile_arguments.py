"""Every operation WebGL 2 adds, called with hostile arguments one position at a time (the
others zero): the only exception that may escape is TypeError (WebIDL's conversions), every
getError code afterwards is a GL error code, and the context still clears and reads."""

from __future__ import annotations

import math

import numpy as np
import pytest

from pywebgl import Canvas
from pywebgl.webgl import idl

GL_ERRORS = {0, 0x0500, 0x0501, 0x0502, 0x0505, 0x0506}
T1, T2 = idl.load("webgl1"), idl.load("webgl2")
NEW = [n for n in T2.method_names if n not in T1.method_names]
HOSTILE = [None, "x", [], -1, 2**40, math.nan, math.inf, -0.5, True,
           np.zeros(3, np.float32), np.zeros((2, 2), np.uint8), object()]


def _arity(name: str) -> int:
    return max(len(op.args) for op in T2.overloads(name))


@pytest.mark.parametrize("name", NEW)
def test_only_type_errors_escape(name):
    gl = Canvas(4, 4).getContext("webgl2")
    n = _arity(name)
    for i in range(n):
        for value in HOSTILE:
            args = [0] * n
            args[i] = value
            try:
                getattr(gl, name)(*args)
            except TypeError:
                pass
            for _ in range(8):
                code = gl.getError()
                assert code in GL_ERRORS, f"{name}{tuple(args)!r}: getError gave {code:#x}"
                if code == 0:
                    break
    gl.bindFramebuffer(gl.FRAMEBUFFER, None)  # undo what the zero arguments may have set
    gl.readBuffer(gl.BACK)
    gl.drawBuffers([gl.BACK])
    gl.disable(gl.RASTERIZER_DISCARD)
    gl.clearColor(0, 1, 0, 1)
    gl.clear(gl.COLOR_BUFFER_BIT)
    assert gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE).ravel().tolist() == [0, 255, 0, 255]
