"""clear, drawArrays, drawElements and readPixels (ES 2.0.25 sections 2.8, 4.2.3, 4.3.1;
WebGL 1.0 sections 5.14.11-5.14.12, 6.2, 6.6, 6.8, 6.10, 6.25-6.27).

Everything is validated here; what passes is handed to the renderer as a ``ClearRequest`` or a
``DrawCall`` snapshot (``pywebgl.renderer``).  A draw with count 0 is validated and then does
nothing.
"""

from __future__ import annotations

import copy
from dataclasses import dataclass
from typing import Any

import numpy as np

from pywebgl import limits
from pywebgl.renderer import (
    AttributeSource,
    ClearRequest,
    DrawCall,
    TextureSnapshot,
)
from pywebgl.webgl import draw_buffers as DB
from pywebgl.webgl import enums as E
from pywebgl.webgl import formats as F
from pywebgl.webgl import texel_formats as TF
from pywebgl.webgl import validate as V
from pywebgl.webgl.api_programs import SAMPLER_TYPES
from pywebgl.webgl.context_loss import is_lost, timeout_handler
from pywebgl.webgl.objects import WebGLTexture
from pywebgl.webgl.state import snapshot_fixed

_CLEAR_BITS = E.COLOR_BUFFER_BIT | E.DEPTH_BUFFER_BIT | E.STENCIL_BUFFER_BIT
_INDEX_TYPES = {E.UNSIGNED_BYTE: np.dtype("u1"), E.UNSIGNED_SHORT: np.dtype("<u2")}
_READ_FORMATS = frozenset({E.ALPHA, E.RGB, E.RGBA})
_READ_TYPES = frozenset({E.UNSIGNED_BYTE, *F.PACKED_TYPES})  # FLOAT needs an extension
_MAX_READ_BYTES = 1 << 31
# EXT_float_blend, and WEBGL_color_buffer_float, which Chromium enables float blending with
# (conformance ext-float-blend and oes-texture-float expect blending allowed once it is on)
_FLOAT_BLEND_EXTS = frozenset({"EXT_float_blend", "WEBGL_color_buffer_float"})
# readPixels type FLOAT is an enum once a float texture extension is enabled (Chromium:
# WEBGL_color_buffer_float alone leaves it INVALID_ENUM; differential probe)
_FLOAT_READ_EXTS = frozenset({"OES_texture_float", "OES_texture_half_float"})


def texture_snapshot(
    tex: WebGLTexture | None, sampler_type: int, ctx: Any = None
) -> TextureSnapshot:
    """What a sampler reads from one unit: an incomplete (or absent) texture samples as
    (0, 0, 0, 1) (ES 2.0.25 section 3.8.2).  ``ctx``: the context whose enabled extensions
    decide whether float textures may be filtered (OES_texture_float_linear and the half
    pair: without it, LINEAR filtering makes a float texture incomplete)."""
    target = E.TEXTURE_2D if sampler_type == E.SAMPLER_2D else E.TEXTURE_CUBE_MAP
    if tex is None:
        return TextureSnapshot(target, [], E.NEAREST, E.NEAREST, E.REPEAT, E.REPEAT, False)
    levels = []
    for face in tex._faces:
        chain = []
        k = 0
        while k in face:
            chain.append(face[k].data)
            k += 1
        levels.append(chain)
    base = tex._faces[0].get(0) if tex._faces else None
    storage = "rgba8" if base is None else TF.storage_kind(base.internal_format, base.type)
    complete = V.texture_complete(tex, npot_ok=getattr(ctx, "_context_kind", "") == "webgl2")
    need = TF.filter_requirement(base.internal_format, base.type) if base is not None else None
    if complete and need is not None:
        linear = tex._mag_filter == E.LINEAR or tex._min_filter not in (
            E.NEAREST, E.NEAREST_MIPMAP_NEAREST
        )  # OES_texture_float_linear: anything but these filters
        complete = not linear or (need != "never" and ctx is not None
                                  and ctx._extension_enabled(need))
    if storage in ("int", "uint"):  # WebGL 2 integer textures: a float sampler cannot read
        complete = False  # them (ES 3.0.6 section 3.8.13); isampler / usampler come with ES 3.00
    aniso = min(float(tex._max_anisotropy), TF.MAX_ANISOTROPY)
    return TextureSnapshot(
        target, levels, tex._min_filter, tex._mag_filter, tex._wrap_s, tex._wrap_t,
        complete, storage=storage, max_anisotropy=aniso,
    )  # fmt: skip


class DrawAPI:
    # -- clear ----------------------------------------------------------------------------
    def clear(self: Any, mask: int) -> None:
        m = V.to_int(mask, "mask")
        if m & ~_CLEAR_BITS:
            self._error(E.INVALID_VALUE, "clear: mask has unknown bits")
            return
        target = self._framebuffer_target("clear")
        if target is None or not m:
            return
        f = self._fixed
        cv = self._clear_values
        request = ClearRequest(
            color=cv.color if m & E.COLOR_BUFFER_BIT and _has_draw_color(target) else None,
            depth=cv.depth if m & E.DEPTH_BUFFER_BIT and target.depth is not None else None,
            stencil=cv.stencil if m & E.STENCIL_BUFFER_BIT and target.stencil is not None
            else None,
            scissor=copy.copy(f.scissor),
            color_mask=f.color_mask,
            depth_mask=f.depth_mask,
            stencil_write_mask=f.stencil_front.write_mask,
            dither=f.dither,
            color_unclamped=cv.color_unclamped,
        )  # fmt: skip
        if request.color is None and request.depth is None and request.stencil is None:
            return
        self.renderer.clear(target, request)
        self._mark_default_dirty(target)

    # -- draws ----------------------------------------------------------------------------
    # Each draw is validated into a _DrawPlan first and executed after: the multi-draw
    # extension validates all of its draws before it executes any (WEBGL_multi_draw).
    def drawArrays(self: Any, mode: int, first: int, count: int) -> None:
        self._run_plan(self._plan_arrays("drawArrays", mode, first, count, 1))

    def drawElements(self: Any, mode: int, count: int, type: int, offset: int) -> None:  # noqa: A002
        self._run_plan(self._plan_elements("drawElements", mode, count, type, offset, 1))

    def _run_plan(self: Any, plan: _DrawPlan | bool | None, draw_id: int = 0) -> None:
        """Execute a validated draw; ``draw_id`` is its index in a multi-draw (gl_DrawID)."""
        if not isinstance(plan, _DrawPlan):
            return
        if plan.restart is not None:  # ES 3.0.6 section 2.9: each run between restarts
            cuts = np.flatnonzero(plan.indices == plan.restart)
            for run in np.split(plan.indices, cuts):
                run = run[run != plan.restart]
                if run.size:
                    self._submit_draw(plan.prepared, plan.mode, int(run.size), first=0,
                                      indices=run, instances=plan.instances,
                                      draw_index=draw_id)
            return
        self._submit_draw(plan.prepared, plan.mode, plan.count, first=plan.first,
                          indices=plan.indices, instances=plan.instances, draw_index=draw_id)

    def _plan_arrays(
        self: Any, fn: str, mode: int, first: int, count: int, primcount: int,
        *, instanced: bool = False, state: tuple | None = None,
    ) -> _DrawPlan | bool | None:  # fmt: skip
        """Validate a drawArrays(Instanced): a plan to execute, True for a valid draw of
        nothing, None after recording an error.  ``state``: ``_draw_state``'s result, when
        the caller (a multi-draw) checked it already."""
        md, fi, n, inst = V.to_int(mode), V.to_int(first), V.to_int(count), V.to_int(primcount)
        ok, state = self._check_draw_start(fn, md, inst, instanced, state)
        if not ok:
            return None
        if fi < 0 or n < 0 or inst < 0:
            self._error(E.INVALID_VALUE, f"{fn}: negative first/count/primcount")
            return None
        drawn = n if inst else 0  # primcount 0 draws nothing: no range checks
        prepared = self._prepare_draw(fn, drawn, state)
        if prepared is None or (instanced and inst and not self._zero_divisor_active(prepared, fn)):
            return None
        if drawn and not self._check_attrib_ranges(prepared, fi + n - 1, fn, inst):
            return None
        if drawn == 0:
            return True
        if n * inst > limits.MAX_DRAW_COUNT:  # after every spec check (see limits.py)
            self._error(E.OUT_OF_MEMORY, f"{fn}: count too large")
            return None
        return _DrawPlan(prepared, md, n, fi, None, inst)

    def _plan_elements(
        self: Any, fn: str, mode: int, count: int, type: int, offset: int,  # noqa: A002
        primcount: int, *, instanced: bool = False, state: tuple | None = None,
    ) -> _DrawPlan | bool | None:  # fmt: skip
        """Validate a drawElements(Instanced), as ``_plan_arrays``."""
        md, n, ty = V.to_int(mode), V.to_int(count), V.to_int(type)
        off, inst = V.to_intptr(offset), V.to_int(primcount)
        ok, state = self._check_draw_start(fn, md, inst, instanced, state)
        if not ok:
            return None
        if n < 0 or inst < 0:
            self._error(E.INVALID_VALUE, f"{fn}: negative count/primcount")
            return None
        dtype = _INDEX_TYPES.get(ty)
        if ty == E.UNSIGNED_INT and self._extension_enabled("OES_element_index_uint"):
            dtype = np.dtype("<u4")
        if dtype is None:
            self._error(E.INVALID_ENUM, f"{fn}: type")
            return None
        if off < 0:
            self._error(E.INVALID_VALUE, f"{fn}: negative offset")
            return None
        # WebGL 1.0 section 6.4; an instanced draw of 0 instances skips it, as Chromium does
        if off % dtype.itemsize and (inst or not instanced):
            self._error(E.INVALID_OPERATION, f"{fn}: offset not a multiple of the type")
            return None
        ebuf = self._vertex_array.element_array_buffer
        if ebuf is None:
            self._error(E.INVALID_OPERATION, f"{fn}: no ELEMENT_ARRAY_BUFFER bound")
            return None
        drawn = n if inst else 0  # primcount 0 draws nothing: no range checks
        # WebGL 1.0 section 6.6; a draw of 0 indices reads nothing, so any offset is fine
        if drawn and off + n * dtype.itemsize > ebuf._data.size:
            self._error(E.INVALID_OPERATION, f"{fn}: indices outside the buffer")
            return None
        prepared = self._prepare_draw(fn, drawn, state)
        if prepared is None or (instanced and inst and not self._zero_divisor_active(prepared, fn)):
            return None
        if drawn == 0:
            return True
        indices = np.frombuffer(ebuf._data, dtype=dtype, count=n, offset=off).astype(np.int64)
        restart = self._restart_index(dtype)
        if restart is not None and (indices == restart).any():  # WebGL 2 primitive restart
            live = indices[indices != restart]
            if live.size == 0:
                return True  # only restarts: nothing is drawn
            highest = int(live.max())
        else:
            restart = None
            highest = int(indices.max())
        if not self._check_attrib_ranges(prepared, highest, fn, inst):
            return None
        if max(n, highest + 1) * inst > limits.MAX_DRAW_COUNT:  # after every spec check
            self._error(E.OUT_OF_MEMORY, f"{fn}: too many indices or vertices")
            return None
        return _DrawPlan(prepared, md, n, 0, indices, inst, restart)

    def _restart_index(self: Any, dtype: np.dtype) -> int | None:
        """The index that restarts primitives (WebGL 2: always the type's maximum); None in
        WebGL 1, where it is an ordinary index."""
        return None

    def _check_draw_start(
        self: Any, fn: str, mode: int, primcount: int, instanced: bool, state: tuple | None,
    ) -> tuple[bool, tuple | None]:  # fmt: skip
        """The checks every draw starts with, in Chromium's order: for the instanced entry
        points the WebGL layer's rendering state (program, framebuffer, stencil rule:
        ``_draw_state``) then primcount < 0 (INVALID_VALUE); then the mode (INVALID_ENUM),
        before the other arguments.  ``(False, None)`` after recording an error, else
        ``(True, state)`` with the state when it was checked."""
        if instanced:
            if state is None:
                state = self._draw_state(fn)
                if state is None:
                    return False, None
            if primcount < 0:
                self._error(E.INVALID_VALUE, f"{fn}: negative primcount")
                return False, None
        if mode not in V.DRAW_MODES:
            self._error(E.INVALID_ENUM, f"{fn}: mode")
            return False, None
        return True, state

    def _zero_divisor_active(self: Any, prepared: tuple, fn: str) -> bool:
        """ANGLE_instanced_arrays: an instanced draw needs an attribute the program reads with
        divisor 0 (INVALID_OPERATION otherwise).  As ANGLE (Chromium) checks it, the
        attribute's array need not be enabled."""
        attribs = self._vertex_array.attribs
        if any(attribs[loc].divisor == 0 for loc in self._active_locations(prepared[0])):
            return True
        self._error(E.INVALID_OPERATION, f"{fn}: no active attribute has divisor 0")
        return False

    def _draw_state(self: Any, fn: str) -> tuple | None:
        """The rendering state every draw needs: a program in use, a complete framebuffer,
        the WebGL stencil rule.  (link, uniform values, target) or None after an error."""
        exe = self._executable(self._program.current)
        if exe is None:
            self._error(E.INVALID_OPERATION, f"{fn}: no valid program in use")
            return None
        link, values = exe
        target = self._framebuffer_target(fn)
        if target is None:
            return None
        if _stencil_faces_differ(self._fixed, target.stencil_bits):
            self._error(E.INVALID_OPERATION, f"{fn}: front/back stencil settings differ")
            return None
        if not self._draw_buffers_ok(link, target, fn):
            return None
        return link, values, target

    def _prepare_draw(self: Any, fn: str, count: int, state: tuple | None = None) -> tuple | None:
        """Validation shared by the draws (everything but the vertex range); ``state`` is
        ``_draw_state``'s result when the caller checked it already."""
        if state is None:
            state = self._draw_state(fn)
            if state is None:
                return None
        link, values, target = state
        if count == 0:
            # A draw of nothing is validated up to here (program, framebuffer, WebGL stencil
            # rule) and then skipped, as browsers do: conformance webgl-specific draws 0
            # vertices with an enabled array that has no buffer and expects NO_ERROR.
            return link, values, target, {}
        for attrib in self._vertex_array.attribs:
            if attrib.enabled and attrib.buffer is None:  # WebGL 1.0 section 6.6
                self._error(E.INVALID_OPERATION, f"{fn}: enabled attribute without a buffer")
                return None
        if self._sampler_conflict(link, values) is not None:
            self._error(E.INVALID_OPERATION, f"{fn}: samplers of two types share a unit")
            return None
        textures = self._sampler_snapshots(link, values, fn)
        if textures is None:
            return None
        return link, values, target, textures

    def _reads_float(self: Any) -> bool:
        """Whether the bound framebuffer's COLOR_ATTACHMENT0 is a float attachment."""
        return self._read_format() in V.FLOAT_COLOR_FORMATS

    def _read_format(self: Any) -> str | None:
        """The format string of the bound framebuffer object's COLOR_ATTACHMENT0."""
        fb = self._framebuffers.framebuffer
        att = fb._attachments.get(E.COLOR_ATTACHMENT0) if fb is not None else None
        return None if att is None else V.color_format_of(att, self._enabled_extensions)

    def _read_pixels_float(self: Any, xi: int, yi: int, w: int, h: int, fmt: int, ty: int,
                           pixels: Any) -> np.ndarray | None:
        """readPixels of a float colour attachment (WEBGL_color_buffer_float,
        EXT_color_buffer_half_float): RGBA/FLOAT into a Float32Array, values as stored, and
        for half-float attachments RGBA/HALF_FLOAT_OES (their IMPLEMENTATION_COLOR_READ_TYPE,
        as Chromium) into a Uint16Array of binary16 values."""
        if w < 0 or h < 0:
            self._error(E.INVALID_VALUE, "readPixels: negative size")
            return None
        target = self._framebuffer_target("readPixels")  # INVALID_FRAMEBUFFER_OPERATION first
        if target is None:
            return None
        half = ty == V.HALF_FLOAT_OES
        read_format = self._read_format()
        if fmt != E.RGBA or ty not in (E.FLOAT, V.HALF_FLOAT_OES) or (
            read_format not in V.FLOAT_COLOR_FORMATS
        ) or (half and not read_format.endswith("16F")):
            self._error(E.INVALID_OPERATION, "readPixels: float attachments read as RGBA/FLOAT "
                        "(half-float ones also as RGBA/HALF_FLOAT_OES), and only they do")
            return None
        want = np.uint16 if half else np.float32
        if pixels is not None and (not isinstance(pixels, np.ndarray) or pixels.dtype != want):
            self._error(E.INVALID_OPERATION, "readPixels: pixels must be a "
                        + ("Uint16Array" if half else "Float32Array"))
            return None
        if pixels is not None and pixels.size < w * h * 4:
            self._error(E.INVALID_OPERATION, "readPixels: pixels too small")
            return None
        block = _read_float_block(self, target, xi, yi, w, h)
        if half:  # the stored values are binary16 already: their bit patterns
            block = block.astype(np.float16).view(np.uint16)
        if pixels is None:
            return block
        pixels.reshape(-1)[: w * h * 4] = block.reshape(-1)
        return pixels

    def _draw_buffers_ok(self: Any, link: Any, target: Any, fn: str) -> bool:
        """WEBGL_draw_buffers: every active draw buffer needs a fragment output;
        EXT_float_blend: blending into a 32-bit float attachment needs that extension."""
        outputs = int(getattr(link.executable, "frag_outputs", 1))
        if DB.missing_outputs(self, outputs):
            self._error(E.INVALID_OPERATION, f"{fn}: active draw buffers with missing "
                        "fragment shader outputs")
            return False
        if self._fixed.blend and not self._enabled_extensions & _FLOAT_BLEND_EXTS and any(
            att is not None and att.format in ("RGBA32F", "RGB32F") for att in target.outputs()
        ):
            self._error(E.INVALID_OPERATION, f"{fn}: blending a 32-bit float attachment "
                        "needs EXT_float_blend")
            return False
        return True

    def _active_locations(self: Any, link: Any) -> list[int]:
        """The attribute locations the linked program reads (matrices take several).  A
        program's LinkResult does not change after its link (a relink makes a new one), so
        the list is computed once per program switch, not at each of a draw's checks."""
        cached = self._active_locs_cache
        if cached is not None and cached[0] is link:
            return cached[1]
        locs: list[int] = []
        for a in link.attributes:
            locs.extend(range(a.location, a.location + max(a.locations_used, 1)))
        out = [loc for loc in locs if 0 <= loc < limits.MAX_VERTEX_ATTRIBS]
        self._active_locs_cache = (link, out)
        return out

    def _check_attrib_ranges(
        self: Any, prepared: tuple, last_vertex: int, fn: str, instances: int = 1
    ) -> bool:
        """Every enabled attribute the program reads must hold the last element the draw
        fetches (WebGL 1.0 section 6.6): ``last_vertex``, or for an instanced attribute of
        divisor d element (instances - 1) // d (ANGLE_instanced_arrays)."""
        for loc in self._active_locations(prepared[0]):
            a = self._vertex_array.attribs[loc]
            if not a.enabled:
                continue
            tsize = V.ATTRIB_TYPES[a.type]
            stride = a.stride or a.size * tsize
            last = last_vertex if a.divisor == 0 else (instances - 1) // a.divisor
            need = a.offset + last * stride + a.size * tsize
            if need > a.buffer._data.size:
                self._error(E.INVALID_OPERATION, f"{fn}: attribute {loc} reads past its buffer")
                return False
        return True

    def _sampler_snapshots(self: Any, link: Any, values: dict, fn: str) -> dict | None:
        units = self._textures
        fb = self._framebuffers.framebuffer
        feedback: set[int] = set()  # textures attached to the framebuffer (any point)
        if fb is not None:
            feedback = {id(att.obj) for att in fb._attachments.values()
                        if isinstance(att.obj, WebGLTexture)}
        cache: dict[tuple[int, int], TextureSnapshot] = {}
        out: dict[str, list[TextureSnapshot]] = {}
        for slot in link.uniforms:
            if slot.gl_type not in SAMPLER_TYPES:
                continue
            snaps = []
            for unit in values[slot.base_name].reshape(-1).tolist():
                table = units.binding_2d if slot.gl_type == E.SAMPLER_2D else units.binding_cube
                tex = table[unit]
                if tex is not None and id(tex) in feedback:  # WebGL 1.0 section 6.27
                    self._error(E.INVALID_OPERATION, f"{fn}: texture feedback loop")
                    return None
                key = (unit, slot.gl_type)
                if key not in cache:
                    cache[key] = texture_snapshot(self._sampled_texture(tex, unit),
                                                  slot.gl_type, self)
                snaps.append(cache[key])
            out[slot.base_name] = snaps
        return out

    def _sampled_texture(self: Any, tex: WebGLTexture | None, unit: int) -> Any:
        """The texture a unit samples with its filter and wrap parameters (a WebGL 2
        context's sampler objects override them: samplers.py)."""
        return tex

    def _submit_draw(
        self: Any, prepared: tuple, mode: int, count: int, *, first: int,
        indices: np.ndarray | None, instances: int = 1, draw_index: int = 0,
    ) -> None:  # fmt: skip
        link, values, target, textures = prepared
        attributes: dict[int, AttributeSource] = {}
        current = self._generic_attribs.values
        for loc in self._active_locations(link):
            a = self._vertex_array.attribs[loc]
            if a.enabled:
                attributes[loc] = AttributeSource(
                    True, current[loc].copy(), a.buffer._data, a.size, a.type, a.normalized,
                    a.stride, a.offset, a.divisor,
                )  # fmt: skip
            else:
                attributes[loc] = AttributeSource(False, current[loc].copy())
        self._draw_counter += 1
        uniforms = dict(values)
        if draw_index:  # WEBGL_multi_draw's gl_DrawID (the shader reads 0 when absent)
            uniforms["gl_DrawID"] = np.array([draw_index], dtype=np.int32)
        call = DrawCall(
            executable=link.executable,
            mode=mode,
            count=count,
            first=first,
            indices=indices,
            attributes=attributes,
            uniforms=uniforms,
            textures=textures,
            state=snapshot_fixed(self._fixed),
            target=target,
            draw_id=self._draw_counter,
            instance_count=instances,
            on_timeout=timeout_handler(self, getattr(self._program.current, "_id", 0),
                                       self._draw_counter),
        )
        self._dispatch_draw(call)

    def _dispatch_draw(self: Any, call: DrawCall) -> None:
        """Hand a validated draw to the renderer (a WebGL 2 context captures transform
        feedback and honours RASTERIZER_DISCARD here: transform_feedback.py)."""
        self.renderer.draw(call)
        self._mark_default_dirty(call.target)

    # -- readPixels -------------------------------------------------------------------------
    def readPixels(
        self: Any, x: int, y: int, width: int, height: int, format: int, type: int,  # noqa: A002
        pixels: np.ndarray | None = None,
    ) -> np.ndarray | None:  # fmt: skip
        """Read a block of the current framebuffer, rows bottom-up (ES 2.0.25 4.3.1).

        RGBA/UNSIGNED_BYTE is accepted (and IMPLEMENTATION_COLOR_READ_FORMAT/TYPE), float
        colour attachments read as RGBA/FLOAT instead (``_read_pixels_float``).
        Returns a new uint8 (height, width, 4) array when ``pixels`` is None, else fills the
        caller's uint8 array (PACK_ALIGNMENT row padding) and returns it.  Pixels outside the
        framebuffer are left untouched (zero in a new array)."""
        xi, yi, w, h = (V.to_int(v) for v in (x, y, width, height))
        fmt, ty = V.to_int(format), V.to_int(type)
        if pixels is not None and not isinstance(pixels, (np.ndarray, bytearray)):
            raise TypeError("readPixels: pixels must be an ArrayBufferView (NumPy array)")
        float_ok = (ty == E.FLOAT and bool(self._enabled_extensions & _FLOAT_READ_EXTS)) or (
            ty == V.HALF_FLOAT_OES and self._extension_enabled("OES_texture_half_float"))
        if fmt not in _READ_FORMATS or (ty not in _READ_TYPES and not float_ok):
            self._error(E.INVALID_ENUM, "readPixels: format/type")
            return None
        if float_ok or self._reads_float():  # float attachments read as RGBA/FLOAT only
            return self._read_pixels_float(xi, yi, w, h, fmt, ty, pixels)
        if (fmt, ty) != (E.RGBA, E.UNSIGNED_BYTE):  # WebGL 1.0 section 5.14.12
            self._error(E.INVALID_OPERATION, "readPixels: only RGBA/UNSIGNED_BYTE")
            return None
        if w < 0 or h < 0:
            self._error(E.INVALID_VALUE, "readPixels: negative size")
            return None
        if isinstance(pixels, bytearray):
            pixels_arr = np.frombuffer(pixels, dtype=np.uint8)
        else:
            pixels_arr = pixels
        if pixels_arr is not None and pixels_arr.dtype != np.uint8:
            self._error(E.INVALID_OPERATION, "readPixels: pixels must be a Uint8Array")
            return None
        target = self._framebuffer_target("readPixels")
        if target is None:
            return None
        if target.color is None:
            self._error(E.INVALID_OPERATION, "readPixels: no colour attachment")
            return None
        align = self._pixel_store.pack_alignment
        if pixels_arr is not None and pixels_arr.nbytes < F.required_bytes(w, h, 4, align):
            self._error(E.INVALID_OPERATION, "readPixels: pixels too small")
            return None
        # the part of the rectangle inside the framebuffer; pixels outside stay untouched
        x0, y0 = max(xi, 0), max(yi, 0)
        x1, y1 = min(xi + w, target.width), min(yi + h, target.height)
        inside = x1 > x0 and y1 > y0
        if inside:
            self._flush_renderer()  # deferred draws first: their shading may lose the context
            if is_lost(self):
                return None  # nothing is read from a lost context (WebGL 1.0 5.15.2)
        if pixels_arr is None:
            block = self.renderer.read_pixels(target, x0, y0, x1 - x0, y1 - y0) if inside else None
            if block is not None and block.shape == (h, w, 4):
                return block  # the renderer's new array is the result
            try:
                if w * h * 4 > _MAX_READ_BYTES:
                    raise MemoryError
                out = np.zeros((h, w, 4), dtype=np.uint8)
            except MemoryError:
                self._error(E.OUT_OF_MEMORY, "readPixels: result too large")
                return None
            if block is not None:
                out[y0 - yi : y1 - yi, x0 - xi : x1 - xi] = block
            return out
        if inside:
            flat = pixels_arr.reshape(-1) if pixels_arr.flags.c_contiguous else None
            work = flat if flat is not None else pixels_arr.reshape(-1).copy()
            stride = F.row_stride(w, 4, align)
            view = np.lib.stride_tricks.as_strided(
                work, shape=(h, w, 4), strides=(stride, 4, 1), writeable=True
            )
            dest = view[y0 - yi : y1 - yi, x0 - xi : x1 - xi]
            into = getattr(self.renderer, "read_pixels_into", None)
            if into is not None:  # straight into the caller's rows (Renderer protocol)
                into(target, x0, y0, x1 - x0, y1 - y0, dest)
            else:
                dest[...] = self.renderer.read_pixels(target, x0, y0, x1 - x0, y1 - y0)
            if flat is None:
                pixels_arr[...] = work.reshape(pixels_arr.shape)
        return pixels


def _has_draw_color(target: Any) -> bool:
    """Whether a clear writes colour somewhere: the draw buffers' attachments when the
    target lists them (WEBGL_draw_buffers), else COLOR_ATTACHMENT0."""
    if target.draw_buffers:
        return any(att is not None for att in target.draw_buffers)
    return target.color is not None


def _read_float_block(ctx: Any, target: Any, x: int, y: int, w: int, h: int) -> np.ndarray:
    """float32 (h, w, 4) of a float colour attachment; outside it 0."""
    out = np.zeros((h, w, 4), np.float32)
    x0, y0 = max(x, 0), max(y, 0)
    x1, y1 = min(x + w, target.width), min(y + h, target.height)
    if x1 > x0 and y1 > y0:
        ctx._flush_renderer()
        out[y0 - y : y1 - y, x0 - x : x1 - x] = target.color[y0:y1, x0:x1]
    return out


def _stencil_faces_differ(fixed: Any, stencil_bits: int) -> bool:
    """WebGL 1.0 section 6.11 (Stencil Separate Mask and Reference Value): with the stencil
    test enabled and a stencil buffer in the bound framebuffer, a draw is INVALID_OPERATION
    when the front and back write masks, value masks (both masked to the s stencil bits) or
    references (clamped to [0, 2^s - 1]) differ.  Without the test or the buffer, anything
    goes (conformance misc/webgl-specific-stencil-settings)."""
    if not fixed.stencil_test or stencil_bits <= 0:
        return False
    bits = (1 << stencil_bits) - 1
    sf, sb = fixed.stencil_front, fixed.stencil_back
    return (
        (sf.write_mask & bits) != (sb.write_mask & bits)
        or (sf.value_mask & bits) != (sb.value_mask & bits)
        or min(max(int(sf.ref), 0), bits) != min(max(int(sb.ref), 0), bits)
    )


@dataclass
class _DrawPlan:
    """A validated draw, ready to hand to the renderer."""

    prepared: tuple  # _prepare_draw's (link, uniform values, target, textures)
    mode: int
    count: int
    first: int
    indices: np.ndarray | None
    instances: int
    restart: int | None = None  # WebGL 2: the index value that cuts the primitives
