"""Transform feedback (ES 3.0.6 section 2.15; WebGL 2.0 sections 3.6, 5.x): the objects,
transformFeedbackVaryings (applied at the next link, which fails for a name the vertex
shader does not output), begin / pause / resume / end, and the capture itself.

While transform feedback is active and not paused, every drawArrays* records the vertex
shader's outputs of the primitives it draws: the renderer shades the draw's vertices
(``SoftwareRenderer.transform_feedback_vertices``) and the whole points, lines or triangles
are written in draw order, instance after instance, interleaved into buffer binding 0 or one
varying per binding (SEPARATE_ATTRIBS).  ES 3.0.6 section 2.15.2 (as Chromium checks it):
the draw's mode must be the one begun (no strips, loops or fans), drawElements* is
INVALID_OPERATION, and so is a draw whose primitives would not fit the bound ranges, or
changing the program or the binding meanwhile.  TRANSFORM_FEEDBACK_PRIMITIVES_WRITTEN
counts the primitives written; RASTERIZER_DISCARD still captures.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from pywebgl import limits
from pywebgl.glsl.interface import BASIC_TYPES
from pywebgl.webgl import enums as E
from pywebgl.webgl import enums_webgl2 as E2
from pywebgl.webgl import validate as V
from pywebgl.webgl.objects import WebGLActiveInfo, WebGLProgram
from pywebgl.webgl.objects_webgl2 import WebGLTransformFeedback
from pywebgl.webgl.state_webgl2 import IndexedBinding

_BEGIN_MODES = {E.POINTS: 1, E.LINES: 2, E.TRIANGLES: 3}
_BUILTINS = {"gl_Position": (4, E.FLOAT_VEC4), "gl_PointSize": (1, E.FLOAT)}


def primitive_vertices(mode: int, count: int) -> np.ndarray:
    """The vertices (of one instance) that whole primitives of ``mode`` use: a trailing
    partial line or triangle is not drawn, so not recorded."""
    per = {E.POINTS: 1, E.LINES: 2, E.TRIANGLES: 3}[mode]
    return np.arange(count // per * per, dtype=np.int64)


class TransformFeedbackAPI:
    # -- objects --------------------------------------------------------------------------
    def _new_tf_bindings(self: Any) -> list[IndexedBinding]:
        return [IndexedBinding() for _ in range(limits.MAX_TRANSFORM_FEEDBACK_SEPARATE_ATTRIBS)]

    def createTransformFeedback(self: Any) -> WebGLTransformFeedback:
        return WebGLTransformFeedback(self, self._new_id(), self._new_tf_bindings())

    def isTransformFeedback(self: Any, tf: WebGLTransformFeedback | None) -> bool:
        return self._is(tf, WebGLTransformFeedback, needs_bind=True)

    def deleteTransformFeedback(self: Any, tf: WebGLTransformFeedback | None) -> None:
        if not self._owned_for_delete(tf, WebGLTransformFeedback, "transform feedback"):
            return
        if tf._active:
            self._error(E.INVALID_OPERATION, "deleteTransformFeedback: it is active")
            return
        tf._deleted = True
        if self._transform_feedback_binding is tf:
            self._transform_feedback_binding = None
            self._transform_feedback = self._default_transform_feedback

    def bindTransformFeedback(self: Any, target: int, tf: WebGLTransformFeedback | None) -> None:
        fn = "bindTransformFeedback"
        if V.to_int(target) != E2.TRANSFORM_FEEDBACK:
            self._error(E.INVALID_ENUM, f"{fn}: target")
            return
        if tf is not None and not self._check_object(tf, WebGLTransformFeedback,
                                                     "transform feedback", bind=True):
            return
        current = self._transform_feedback
        if current._active and not current._paused:
            self._error(E.INVALID_OPERATION, f"{fn}: transform feedback is active")
            return
        if tf is None:
            self._transform_feedback_binding = None
            self._transform_feedback = self._default_transform_feedback
            return
        tf._ever_bound = True
        self._transform_feedback_binding = tf
        self._transform_feedback = tf

    # -- varyings (applied at link) ------------------------------------------------------
    def transformFeedbackVaryings(self: Any, program: WebGLProgram, varyings: Any,
                                  bufferMode: int) -> None:  # noqa: N803
        fn = "transformFeedbackVaryings"
        if isinstance(varyings, (str, bytes)) or not hasattr(varyings, "__iter__"):
            raise TypeError(f"{fn}: varyings must be a sequence of strings")
        names = list(varyings)
        if not all(isinstance(n, str) for n in names):
            raise TypeError(f"{fn}: varyings must be a sequence of strings")
        if not self._program_ok(program):
            return
        mode = V.to_int(bufferMode)
        if mode not in (E2.INTERLEAVED_ATTRIBS, E2.SEPARATE_ATTRIBS):
            self._error(E.INVALID_ENUM, f"{fn}: bufferMode")
            return
        separate_max = limits.MAX_TRANSFORM_FEEDBACK_SEPARATE_ATTRIBS
        if mode == E2.SEPARATE_ATTRIBS and len(names) > separate_max:
            self._error(E.INVALID_VALUE, f"{fn}: more varyings than SEPARATE attribs")
            return
        program._tf_requested = (names, mode)

    def linkProgram(self: Any, program: WebGLProgram) -> None:
        tf = self._transform_feedback
        if tf._active and tf._program is program:
            self._error(E.INVALID_OPERATION, "linkProgram: the program is in use by active "
                        "transform feedback")
            return
        super().linkProgram(program)  # type: ignore[misc]
        if not isinstance(program, WebGLProgram) or program._context is not self:
            return
        names, mode = getattr(program, "_tf_requested", ([], E2.INTERLEAVED_ATTRIBS))
        program._tf_varyings, program._tf_mode = [], mode
        if not program._link_status or not names:
            return
        slots = {v.name: v for v in program._link.executable.varyings}
        captured, problem = [], None
        for name in names:
            if name in _BUILTINS:
                comps, gl_type = _BUILTINS[name]
                captured.append((name, None, comps, gl_type, 1))
            elif name in slots:
                slot = slots[name]
                gl_type = BASIC_TYPES.get(slot.type_name, (E.FLOAT,))[0]
                captured.append((name, slot.offset, slot.components, gl_type, slot.array_size))
            else:
                problem = f"transform feedback varying {name!r} is not a vertex shader output"
            if names.count(name) > 1:
                problem = f"transform feedback varying {name!r} is named twice"
        total = sum(c[2] for c in captured)
        if problem is None and mode == E2.INTERLEAVED_ATTRIBS and (
            total > limits.MAX_TRANSFORM_FEEDBACK_INTERLEAVED_COMPONENTS
        ):
            problem = "too many interleaved transform feedback components"
        if problem is not None:  # ES 3.0.6 section 2.12.3: the link fails
            program._link_status = False
            program._info_log += f"ERROR: {problem}\n"
            program._uniform_values = {}
            return
        program._tf_varyings = captured

    def getTransformFeedbackVarying(self: Any, program: WebGLProgram,
                                    index: int) -> WebGLActiveInfo | None:
        if not self._program_ok(program):
            return None
        captured = getattr(program, "_tf_varyings", [])
        i = V.to_int(index) & 0xFFFFFFFF
        if i >= len(captured):
            self._error(E.INVALID_VALUE, "getTransformFeedbackVarying: index")
            return None
        name, _, _, gl_type, size = captured[i]
        return WebGLActiveInfo(name, size, gl_type)

    # -- begin / pause / resume / end (ES 3.0.6 section 2.15.2) ----------------------------
    def beginTransformFeedback(self: Any, primitiveMode: int) -> None:  # noqa: N803
        fn = "beginTransformFeedback"
        mode = V.to_int(primitiveMode)
        if mode not in _BEGIN_MODES:
            self._error(E.INVALID_ENUM, f"{fn}: primitiveMode")
            return
        tf, program = self._transform_feedback, self._program.current
        if tf._active:
            self._error(E.INVALID_OPERATION, f"{fn}: already active")
            return
        captured = [] if program is None else getattr(program, "_tf_varyings", [])
        if not captured:
            self._error(E.INVALID_OPERATION, f"{fn}: the program records no varyings")
            return
        used = 1 if program._tf_mode == E2.INTERLEAVED_ATTRIBS else len(captured)
        if any(tf._bindings[i].buffer is None for i in range(used)):
            self._error(E.INVALID_OPERATION, f"{fn}: a transform feedback buffer is missing")
            return
        tf._active, tf._paused, tf._program, tf._primitive_mode = True, False, program, mode
        tf._written = [0] * len(tf._bindings)  # bytes written per binding

    def pauseTransformFeedback(self: Any) -> None:
        tf = self._transform_feedback
        if not tf._active or tf._paused:
            self._error(E.INVALID_OPERATION, "pauseTransformFeedback: not active, or paused")
            return
        tf._paused = True

    def resumeTransformFeedback(self: Any) -> None:
        tf = self._transform_feedback
        if not tf._active or not tf._paused or tf._program is not self._program.current:
            self._error(E.INVALID_OPERATION, "resumeTransformFeedback: not paused, or another "
                        "program is in use")
            return
        tf._paused = False

    def endTransformFeedback(self: Any) -> None:
        tf = self._transform_feedback
        if not tf._active:
            self._error(E.INVALID_OPERATION, "endTransformFeedback: not active")
            return
        tf._active = tf._paused = False
        tf._program = None

    def useProgram(self: Any, program: WebGLProgram | None) -> None:
        tf = self._transform_feedback
        if tf._active and not tf._paused:
            self._error(E.INVALID_OPERATION, "useProgram: transform feedback is active")
            return
        super().useProgram(program)  # type: ignore[misc]

    # -- draws --------------------------------------------------------------------------
    def _check_draw_start(self: Any, fn: str, mode: int, primcount: int, instanced: bool,
                          state: Any) -> tuple[bool, Any]:
        ok, state = super()._check_draw_start(fn, mode, primcount, instanced, state)  # type: ignore[misc]
        tf = self._transform_feedback
        bound = {id(p.buffer) for p in tf._bindings if p.buffer is not None}
        va = self._vertex_array
        sources = [a.buffer for a in va.attribs if a.enabled] + [va.element_array_buffer]
        if ok and bound and any(b is not None and id(b) in bound for b in sources):
            # WebGL 2.0 section 5.x: a buffer of the bound transform feedback object's
            # bindings cannot feed the draw at the same time (active or not, as Chromium)
            self._error(E.INVALID_OPERATION, f"{fn}: a vertex buffer is bound for transform "
                        "feedback")
            return False, None
        if ok and tf._active and not tf._paused:
            if "Elements" in fn:
                self._error(E.INVALID_OPERATION, f"{fn}: indexed draws with active transform "
                            "feedback (ES 3.0)")
                return False, None
            if mode != tf._primitive_mode:
                self._error(E.INVALID_OPERATION, f"{fn}: mode is not the transform feedback's")
                return False, None
        return ok, state

    def _dispatch_draw(self: Any, call: Any) -> None:
        tf = self._transform_feedback
        if tf._active and not tf._paused and not self._capture(tf, call):
            return
        if self._misc2.rasterizer_discard:  # primitives end before rasterization
            return
        super()._dispatch_draw(call)  # type: ignore[misc]

    def _capture(self: Any, tf: Any, call: Any) -> bool:
        """Record ``call``'s primitives; False after INVALID_OPERATION (no room)."""
        program = tf._program
        captured = program._tf_varyings
        per_instance = primitive_vertices(call.mode, call.count)
        instances = max(int(call.instance_count), 1)
        vertices = per_instance.shape[0] * instances
        interleaved = program._tf_mode == E2.INTERLEAVED_ATTRIBS
        groups = [captured] if interleaved else [[c] for c in captured]
        needs = [vertices * sum(c[2] for c in g) * 4 for g in groups]
        for i, need in enumerate(needs):
            point = tf._bindings[i]
            room = (point.size or point.buffer._data.size - point.offset) - tf._written[i]
            if need > room:
                self._error(E.INVALID_OPERATION, "draw: not enough room in transform feedback "
                            f"buffer {i}")
                return False
        capture = getattr(self.renderer, "transform_feedback_vertices", None)
        if capture is not None and vertices:
            position, varyings, sizes = capture(call)
            n = call.count
            rows = (np.arange(instances, dtype=np.int64)[:, None] * n + per_instance).reshape(-1)
            for i, group in enumerate(groups):
                cols = []
                for name, offset, comps, _, _ in group:
                    if name == "gl_Position":
                        cols.append(position[rows])
                    elif name == "gl_PointSize":
                        cols.append(sizes[rows][:, None])
                    else:
                        cols.append(varyings[rows, offset:offset + comps])
                record = np.ascontiguousarray(np.concatenate(cols, axis=1), dtype=np.float32)
                point = tf._bindings[i]
                start = point.offset + tf._written[i]
                point.buffer._data[start:start + record.nbytes] = record.view(np.uint8).reshape(-1)
        for i, need in enumerate(needs):
            tf._written[i] += need
        query = self._misc2.active_queries.get(E2.TRANSFORM_FEEDBACK_PRIMITIVES_WRITTEN)
        if query is not None:
            query._counter += vertices // _BEGIN_MODES[tf._primitive_mode]
        return True
