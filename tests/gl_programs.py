"""Building a WebGL program from a vertex and a fragment shader, the way the tests need it,
and the viewport-covering quad most of their draws use.

One call order for every caller: createProgram, then per shader create / source / compile /
attach, then bindAttribLocation, linkProgram, useProgram.  Scenes replayed in Chromium keep
that order because the recorded call stream is digested into the stored oracle.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np

Attributes = Mapping[str, int] | Sequence[str] | None


def build_program(gl: Any, vs: str, fs: str, *, attributes: Attributes = None,
                  use: bool = True, check: bool = True) -> Any:
    """A linked program of ``vs`` and ``fs``, in use unless ``use=False``.

    ``attributes`` binds locations before the link: a mapping name -> location, or a sequence
    of names bound to 0, 1, ...  With ``check`` (the default) a failed compile or link fails
    the test with the info log.  Scenes recorded for Chromium pass ``check=False``: the status
    queries would become part of the recorded calls (and of the stored oracle's digest).
    """
    prog = gl.createProgram()
    for kind, src in ((gl.VERTEX_SHADER, vs), (gl.FRAGMENT_SHADER, fs)):
        shader = gl.createShader(kind)
        gl.shaderSource(shader, src)
        gl.compileShader(shader)
        if check:
            assert gl.getShaderParameter(shader, gl.COMPILE_STATUS), gl.getShaderInfoLog(shader)
        gl.attachShader(prog, shader)
    if isinstance(attributes, Mapping):
        bindings = list(attributes.items())
    else:
        bindings = [(name, loc) for loc, name in enumerate(attributes or ())]
    for name, loc in bindings:
        gl.bindAttribLocation(prog, loc, name)
    gl.linkProgram(prog)
    if check:
        assert gl.getProgramParameter(prog, gl.LINK_STATUS), gl.getProgramInfoLog(prog)
    if use:
        gl.useProgram(prog)
    return prog


def bind_quad(gl: Any, location: int = 0) -> Any:
    """A new ARRAY_BUFFER holding the clip-space square (-1,-1)..(1,1) as a 4-vertex
    TRIANGLE_STRIP, read by the vec2 attribute at ``location``; the buffer."""
    buf = gl.createBuffer()
    gl.bindBuffer(gl.ARRAY_BUFFER, buf)
    gl.bufferData(gl.ARRAY_BUFFER, np.array([-1, -1, 1, -1, -1, 1, 1, 1], np.float32),
                  gl.STATIC_DRAW)
    gl.enableVertexAttribArray(location)
    gl.vertexAttribPointer(location, 2, gl.FLOAT, False, 0, 0)
    return buf
