"""``SoftwareRenderer``: the NumPy implementation of ``pywebgl.renderer.Renderer``.

One ``draw`` runs the numbered stages of ``pipeline/README.md`` over whole batches.  The
results equal processing primitives one at a time in submission order; two strategies get
there while staying vectorised (``../shared/DESIGN.md`` "Rasterization and ordering"):

* **resolve first** (no blending, no active stencil test, a shader that cannot discard, and
  not NOTEQUAL with depth writes): every fragment's effect is decided by one winner per
  pixel.  One int64 key per fragment — quantised depth in the high bits, primitive order in
  the low bits, arranged so the sequential winner is the minimum — is reduced per pixel with
  ``np.minimum.at``; only the winners are shaded (early depth) and go through the normal
  per-fragment operations, which repeat the depth test against the buffer.
  LESS keeps the nearest, ties to the earliest; LEQUAL the nearest, ties to the latest;
  GREATER/GEQUAL likewise reversed; ALWAYS, a disabled depth test, EQUAL and depthMask(false)
  keep the latest fragment that passes against the unchanged buffer.
* **layers** (everything else): fragments are shaded in chunks in primitive order; inside a
  chunk each fragment gets its rank among the chunk's fragments on the same pixel, and rank
  0, 1, ... are each one vectorised pass of stencil/depth/blend over distinct pixels.

**Deferred colour** (``defer=True``, what the WebGL context uses): a resolve-first draw with
the colour mask all on (or all off) writes its depth at once but only *claims* its winning
pixels in a frame-level owner image (the draw's index); the colour of the pixels still owned
at ``flush()`` is shaded once, by the draw that owns them.  A later draw that wins a pixel
takes it over, so fragments hidden by later draws are never shaded (hidden-surface removal
across draws, as tile-based GPUs do).  The result equals immediate execution because such
draws' colour writes replace the pixel whatever was there, shading reads nothing the later
draws change (uniforms, vertices and textures are the draw's snapshot; depth is current), and
quads are evaluated analytically per primitive.  Anything else flushes first: a draw that is
not resolve-first (blending, stencil, discard, partial colour mask), a draw to other storage,
``clear``, ``read_pixels``, and ``flush()`` — which the API layer calls before it reads or
changes storage itself (canvas compositing, texture uploads, finish/flush).
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from pywebgl.glsl import watchdog
from pywebgl.glsl.interface import Sampler
from pywebgl.glsl.watchdog import ShaderTimeout
from pywebgl.pipeline import color_targets, gl
from pywebgl.pipeline import compiled as compiled_kernels
from pywebgl.pipeline.assemble import assemble
from pywebgl.pipeline.batches import (
    KIND_LINE,
    KIND_POINT,
    KIND_TRIANGLE,
    PrimitiveSetup,
    WindowVertices,
)
from pywebgl.pipeline.clip import (
    VOLUME_PLANES,
    clip_lines,
    clip_planes,
    clip_points,
    clip_triangles,
)
from pywebgl.pipeline.fragment_ops import (
    TargetViews,
    apply_fragment_ops,
    compare,
    write_fragments,
)
from pywebgl.pipeline.fragment_stage import needs_quads, shade_fragments
from pywebgl.pipeline.framebuffer import clear as fb_clear
from pywebgl.pipeline.framebuffer import depth_from_keys, depth_key_max, stored_depth_keys
from pywebgl.pipeline.framebuffer import read_pixels as fb_read_pixels
from pywebgl.pipeline.interpolate import (
    _const,
    _const_bool,
    _plane_table,
    _uniform_front,
    build_fragments,
    flat_columns,
    flat_varyings,
    make_quads,
    plane_z_keys,
    plane_z_sort_keys,
    quantize_depth,
    single_primitive,
)
from pywebgl.pipeline.memory import tune_malloc
from pywebgl.pipeline.polygon_mode import line_mode, triangle_edges
from pywebgl.pipeline.rasterize import DEFAULT_CHUNK, _raster_table, rasterize, row_groups
from pywebgl.pipeline.setup import (
    clip_rect,
    setup_lines,
    setup_points,
    setup_triangles,
    to_window,
)
from pywebgl.pipeline.vertex_stage import shade_vertices
from pywebgl.pipeline.view_volume import (
    apply_clip_control,
    clamp_keys,
    needs_key_clamp,
    without_near_far,
)
from pywebgl.renderer import (
    ClearRequest,
    DrawCall,
    FixedFunctionState,
    RenderTarget,
    TextureSnapshot,
)

_KEY_MAX = np.iinfo(np.int64).max
_QUAD_DX = np.array([0, 1, 0, 1], dtype=np.int64)
_QUAD_DY = np.array([0, 0, 1, 1], dtype=np.int64)

_MAX_PENDING_DRAWS = 1024  # deferred draws held before a forced flush (and their arrays)
_MAX_PENDING_BYTES = 1 << 28  # ... and the bytes of their varyings and claimed winners

_PRIM_BITS = 33  # low key bits: index into the draw's set-up primitives (30 bits of z above:
# float32 depth keys of [0, 1] are < 2**30, framebuffer.quantize_depth)


def default_sampler_factory(snapshot: TextureSnapshot, compiled: bool | None = None) -> Sampler:
    """``pywebgl.pipeline.sampler.TextureSampler`` (imported lazily); ``compiled`` as its."""
    from pywebgl.pipeline.sampler import TextureSampler

    return TextureSampler(snapshot, compiled=compiled)


def _split_sorted(pix: np.ndarray, width: int) -> tuple[np.ndarray, np.ndarray]:
    """``np.divmod(pix, width)`` for sorted flat pixel indices, without integer division:
    the row boundaries come from one searchsorted over the rows spanned (exact integers)."""
    if pix.shape[0] == 0:
        return np.divmod(pix, width)
    y0, y1 = int(pix[0]) // width, int(pix[-1]) // width
    rows = np.arange(y0, y1 + 1, dtype=pix.dtype)
    bounds = np.searchsorted(pix, rows * width)  # first lane of each row
    counts = np.diff(bounds, append=pix.shape[0])
    py = rows.repeat(counts)
    px = pix - py * width
    return py, px


def _take_rows(a: np.ndarray, sel: np.ndarray) -> np.ndarray:
    """Rows ``sel`` of a lane array; a broadcast of one row (a lane-constant shader output)
    stays a broadcast."""
    if a.ndim and a.shape[0] and a.strides[0] == 0:
        return np.broadcast_to(a[0], (sel.shape[0], *a.shape[1:]))
    return a.take(sel, axis=0)


def _balanced_step(m: int, chunk: int) -> int:
    """Chunk length for ``m`` independent lanes: the nearest whole number of chunks of about
    ``chunk`` lanes, of equal length (a small tail chunk costs a whole round of per-call
    overhead; lanes are shaded independently, so the split changes no result)."""
    parts = max(1, round(m / chunk))
    return max(-(-m // parts), 1)


def _by_primitive(tri: np.ndarray, *lanes: np.ndarray) -> tuple[np.ndarray, ...]:
    """Resolved winners (distinct pixels, independent lanes) regrouped by primitive, stable,
    when they alternate between primitives (pixel order over a mesh): shading chunks then
    hold runs of one primitive, interpolated with scalar plane coefficients instead of
    per-lane gathers.  The output is unchanged — lanes are shaded independently and write
    distinct pixels, so their order does not matter."""
    m = tri.shape[0]
    if m < 2048:
        return (tri, *lanes)
    if (int(tri.max()) - int(tri.min()) + 1) << 8 > m:
        return (tri, *lanes)  # many small primitives: runs would stay short, not worth a sort
    if np.count_nonzero(tri[1:] != tri[:-1]) < (m >> 11) + 8:
        return (tri, *lanes)  # already in long runs
    small = tri.astype(np.int16) if int(tri.max()) < 32768 else tri  # radix sort
    order = np.argsort(small, kind="stable")
    return tuple(a.take(order) for a in (tri, *lanes))


class SoftwareRenderer:
    """Renders DrawCalls into RenderTargets in place.

    ``chunk`` bounds the fragments handled per NumPy batch (memory and cache);
    ``sampler_factory`` turns a TextureSnapshot into a Sampler; ``early_depth`` can be set
    False to force the layered path (tests compare both); ``compiled`` chooses the Numba
    kernels of ``pipeline/compiled.py`` for the resolve-first loop (None: when available;
    the NumPy path gives identical results).  ``defer`` enables deferred
    colour (module docstring): the owner of the storage must then call ``flush()`` before
    it reads or writes colour or texture storage other than through this renderer.
    """

    def __init__(
        self,
        chunk: int = DEFAULT_CHUNK,
        sampler_factory=None,
        early_depth: bool = True,
        defer: bool = False,
        compiled: bool | None = None,
    ) -> None:
        tune_malloc()  # keep large temporaries in the heap (pipeline/memory.py)
        self.chunk = chunk
        # the Numba kernels of pipeline/compiled.py (None: when Numba is there)
        if compiled is None:
            compiled = compiled_kernels.available()
        elif compiled:
            compiled_kernels.build()  # asked for explicitly: ImportError without Numba
        self.compiled = compiled
        self.sampler_factory = sampler_factory or default_sampler_factory
        self.early_depth = early_depth
        self.defer = defer
        self._pending: _Deferred | None = None
        self._owner: np.ndarray | None = None  # int16 per pixel: claiming draw, -1 none
        # Optional tracer (insight tools): called as tracer(stage, draw_id, batch) with the
        # stage's output batch: "vertices", "primitives", "clipped", "setup", "fragments"
        # (FragmentBatch), "shaded" (FragmentOutput).  None costs nothing.
        self.tracer = None
        self._scratch: np.ndarray | None = None
        self._rows: tuple | None = None  # per-row extents of the compiled resolve
        self._stamp: np.ndarray | None = None  # int32 image for _distinct
        self._sampler_cache: dict = {}
        self._views: TargetViews | None = None  # the last draw's, reused for the same storage
        self.stats = {"draws": 0, "fragments_rasterized": 0, "fragments_shaded": 0}

    # -- Renderer protocol ------------------------------------------------------------------

    def clear(self, target: RenderTarget, request: ClearRequest) -> None:
        self.flush()
        if target.multi():  # several draw buffers, float or sRGB attachments
            color_targets.clear(target, request)
        else:
            fb_clear(target, request)

    def read_pixels(
        self, target: RenderTarget, x: int, y: int, width: int, height: int
    ) -> np.ndarray:
        self.flush()
        return fb_read_pixels(target, x, y, width, height)

    def read_pixels_into(
        self, target: RenderTarget, x: int, y: int, width: int, height: int, out: np.ndarray
    ) -> None:
        """``read_pixels`` of a rectangle inside the colour attachment, written into ``out``
        (a (height, width, 4) uint8 view of the caller's array) without an extra copy."""
        self.flush()
        out[...] = target.color[y : y + height, x : x + width]

    def flush(self) -> None:
        """Shade and write the colour of deferred draws (no-op when nothing is pending)."""
        try:
            self._flush()
        except ShaderTimeout as exc:
            self._timed_out(exc)

    def _flush(self) -> None:
        pending = self._pending
        if pending is None:
            return
        self._pending = None
        with np.errstate(invalid="ignore", divide="ignore", over="ignore"):
            self._flush_pending(pending)

    def draw(self, call: DrawCall) -> None:
        try:
            # NaN/inf from shaders must neither raise nor warn (their results are undefined)
            with np.errstate(invalid="ignore", divide="ignore", over="ignore"), \
                    watchdog.budget(owner=call):
                self._draw(call)
        except ShaderTimeout as exc:
            self._timed_out(exc)

    def discard(self) -> None:
        """Drop deferred work without executing it (the context was lost), forget cached
        samplers (their textures belong to the lost context) and the scratch images (a
        draw aborted mid-way may have left keys in them; they are rebuilt on use)."""
        self._pending = None
        self._owner = None
        self._scratch = None
        self._rows = None
        self._stamp = None
        self._sampler_cache.clear()
        self._views = None

    def _target_views(self, target: RenderTarget) -> TargetViews:
        """The flat views of ``target``'s attachments: the previous draw's when ``target``
        is the same storage (the API builds a new RenderTarget per call; a run of draws into
        one framebuffer then builds its views once).  Targets of the general colour path
        (draw buffers, float, sRGB: ``multi()``) get fresh views."""
        v = self._views
        if v is not None and _same_storage(v.target, target):
            return v
        v = TargetViews(target)
        self._views = None if v.multi else v
        return v

    def _timed_out(self, exc: ShaderTimeout) -> None:
        """A draw's shading ran past its time budget (``pywebgl.glsl.watchdog``): drop every
        deferred draw (their storage is about to be lost with the context) and tell the
        draw's owner through ``DrawCall.on_timeout``; without one, re-raise."""
        self.discard()
        report = getattr(exc.owner, "on_timeout", None)
        if report is None:
            raise exc
        report(exc)

    def transform_feedback_vertices(self, call: DrawCall) -> tuple[np.ndarray, ...]:
        """The vertex shader's outputs for ``call``'s vertices in draw order, instance major
        (WebGL 2 transform feedback captures them): float32 positions (k, 4), the packed
        varyings (k, V) and point sizes (k,) (ones when the shader writes none)."""
        self.flush()
        vb = shade_vertices(call, self.make_samplers(call.textures))
        rows = vb.elements
        sizes = np.ones(rows.shape[0], np.float32) if vb.point_size is None else (
            vb.point_size[rows])
        return vb.position[rows].astype(np.float32), vb.varyings[rows], sizes

    def _draw(self, call: DrawCall) -> None:
        target = call.target
        if target is None or call.count <= 0 or call.instance_count <= 0:
            return
        if self._pending is not None and not self._pending.holds(target):
            self._flush()  # before vertex shading: it may sample the pending target's texture
        state = call.state
        vx, vy, vw, vh = state.viewport
        rect = clip_rect(state, target.width, target.height)
        if vw <= 0 or vh <= 0 or rect[2] <= rect[0] or rect[3] <= rect[1]:
            return
        self.stats["draws"] += 1
        samplers = self.make_samplers(call.textures)
        # 1-2. vertex fetch + vertex shading (pipeline/vertex_fetch.py, vertex_stage.py)
        vb = shade_vertices(call, samplers)
        trace = self.tracer
        if trace:
            trace("vertices", call.draw_id, vb)
        # EXT_clip_control: y flip (facing with it) and z in [0, 1] (pipeline/view_volume.py)
        vb, state = apply_clip_control(vb, state)
        # 3. primitive assembly
        prims = assemble(call.mode, vb.elements, call.draw_id, vb.instances)
        edges = None
        polygon_lines = prims.kind == KIND_TRIANGLE and line_mode(state)
        # GLSL ES 3.00 flat varyings: the provoking vertices, before clipping (ES 3.0 2.18)
        flat_cols = flat_columns(getattr(call.executable, "varyings", ()))
        flat = flat_varyings(flat_cols, prims, vb.varyings, 3 if polygon_lines else 1)
        if polygon_lines:  # WEBGL_polygon_mode LINE
            prims, edges = triangle_edges(vb, prims, state, target.depth_bits)
        if trace:
            trace("primitives", call.draw_id, prims)
        if prims.verts.shape[0] == 0:
            return
        # 4. clipping (EXT_depth_clamp: not against the near and far planes)
        planes = clip_planes(state.viewport)
        volume = VOLUME_PLANES
        if state.depth_clamp:
            planes, volume = without_near_far(planes), without_near_far(volume)
        if prims.kind == KIND_POINT:
            prims = clip_points(vb, prims, planes)
        elif prims.kind == KIND_LINE:
            vb, prims = clip_lines(vb, prims, planes)
        else:
            vb, prims = clip_triangles(vb, prims, volume, state.viewport, state.depth_range)
        if trace:
            trace("clipped", call.draw_id, prims)
        if prims.verts.shape[0] == 0:
            return
        # 5. perspective divide, viewport, culling, setup
        win = to_window(vb.position, state.viewport, state.depth_range)
        if prims.kind == KIND_POINT:
            setup = setup_points(prims, vb, win, rect)
        elif prims.kind == KIND_LINE:
            setup = setup_lines(prims, win, rect)
            if edges is not None:  # polygon edges: the polygon's offset
                edges.apply(setup, win)
        else:
            setup = setup_triangles(
                prims, win, state, rect, target.depth_bits, compiled=self.compiled
            )
        setup.flat = flat
        if trace:
            trace("setup", call.draw_id, setup)
        if setup.count == 0:
            return
        # 6-8. rasterize, shade, per-fragment operations
        exe = call.executable
        quads = needs_quads(exe, call.textures)
        views = self._target_views(target)
        ctx = _DrawContext(call, setup, win, vb.varyings, samplers, quads, views, rect)
        key_mode = self._resolve_mode(call, views)
        if key_mode == "never":
            return
        if key_mode is not None and self._deferrable(call, views, vb.varyings):
            ctx.defer = True
        elif self._pending is not None:
            self._flush()  # this draw reads or partially writes colour: pending first
        if key_mode is None:
            self._draw_layers(ctx)
        else:
            self._draw_resolved(ctx, key_mode)

    # -- helpers ----------------------------------------------------------------------------

    def make_samplers(self, textures: dict[str, list[TextureSnapshot]]) -> dict[str, list]:
        """One Sampler per bound unit (None entries sample as (0, 0, 0, 1))."""
        if not textures:
            return {}
        black = None
        out: dict[str, list] = {}
        for name, snaps in textures.items():
            row = []
            for snap in snaps:
                if snap is None:
                    if black is None:
                        from pywebgl.pipeline.sampler import BlackSampler

                        black = BlackSampler()
                    row.append(black)
                else:
                    row.append(self._sampler_for(snap))
            out[name] = row
        return out

    def _sampler_for(self, snap: TextureSnapshot) -> Sampler:
        """A Sampler for ``snap``, reused across draws when the snapshot carries a
        ``cache_key`` (hashable; the API layer must change it whenever the texture's images or
        parameters change).  Without one, a new sampler per draw."""
        key = snap.cache_key
        if key is None:
            # the default sampler reads single-level images live: safe to reuse by identity
            live = self.sampler_factory is default_sampler_factory
            key = _identity_key(snap) if live else None
            if key is None:
                return self._new_sampler(snap)
        cache = self._sampler_cache
        sampler = cache.get(key)
        if sampler is None:
            if len(cache) >= 64:
                cache.clear()
            sampler = cache[key] = self._new_sampler(snap)
        return sampler

    def _new_sampler(self, snap: TextureSnapshot) -> Sampler:
        if self.sampler_factory is default_sampler_factory:  # the renderer's compiled flag
            return default_sampler_factory(snap, compiled=self.compiled)
        return self.sampler_factory(snap)

    def _resolve_mode(self, call: DrawCall, views: TargetViews) -> str | None:
        """How the resolve-first path orders fragments, or None for the layered path."""
        if not self.early_depth:
            return None
        state = call.state
        if needs_key_clamp(state):  # EXT_depth_clamp to a narrow range: keys clamped per layer
            return None
        exe = call.executable
        if views.multi or getattr(exe, "writes_frag_depth", False):
            return None  # the general colour writes / the shader's depth: layered
        has_color = views.target.color is not None and any(state.color_mask)
        if (state.blend and has_color) or exe.may_discard:
            return None
        if state.stencil_test and views.has_stencil:
            return None
        if not (state.depth_test and views.has_depth):
            return "last"
        f = state.depth_func
        if f == gl.NEVER:
            return "never"
        if f == gl.ALWAYS:
            return "last"
        if not state.depth_mask or f == gl.EQUAL:
            return "last_passing"
        return {
            gl.LESS: "less",
            gl.LEQUAL: "lequal",
            gl.GREATER: "greater",
            gl.GEQUAL: "gequal",
        }.get(f)

    def _deferrable(self, call: DrawCall, views: TargetViews, varyings: np.ndarray) -> bool:
        """Whether a resolve-first draw can join the deferred colour (module docstring)."""
        if not self.defer or self.tracer is not None or views.color is None:
            return False
        mask = call.state.color_mask
        if any(mask) and not all(mask):
            return False
        p = self._pending
        if p is not None and (
            len(p.draws) >= _MAX_PENDING_DRAWS or p.nbytes + varyings.nbytes > _MAX_PENDING_BYTES
        ):
            self._flush()
        return True

    def _defer_winners(
        self,
        ctx: _DrawContext,
        touched: np.ndarray,
        tri: np.ndarray,
        zq: np.ndarray | None,
        box: tuple | None = None,
        px: np.ndarray | None = None,
        py: np.ndarray | None = None,
    ) -> None:
        """A deferred draw's resolved winners (distinct flat pixels that pass every test;
        sorted unless their coordinates ``px``/``py`` are given): write their depth now,
        claim their colour in the owner image.  ``box``: the (xlo, ylo, xhi, yhi)
        rectangle holding them, when the caller knows it."""
        views, state = ctx.views, ctx.call.state
        width = views.width
        bits = views.target.depth_bits
        write_depth = state.depth_test and views.has_depth and state.depth_mask
        if (self.compiled and py is not None and (zq is not None or not write_depth)
                and (views.depth is not None or not write_depth)):  # fmt: skip
            # one kernel pass: depth written, pixels claimed (the code below, compiled)
            claim = any(state.color_mask)
            p = self._pending_for(views) if claim else None
            d = len(p.draws) if claim else 0
            ylo, yhi = compiled_kernels.claim_winners(
                touched, zq if write_depth else None, py,
                views.depth if write_depth else None, bits, self._owner if claim else None, d,
            )  # fmt: skip
            if claim:
                p.draws.append(ctx)
                ctx.claim = (touched, tri, box, px, py)
                p.nbytes += ctx.varyings.nbytes + 4 * touched.nbytes
                p.ylo, p.yhi = min(p.ylo, ylo), max(p.yhi, yhi)
            return
        if write_depth:
            if zq is None:
                if px is None:
                    py, px = _split_sorted(touched, width)
                zq = plane_z_keys(ctx.setup, tri, px, py, bits)
            views.set_depth(touched, depth_from_keys(zq, bits))
        if not any(state.color_mask):
            return  # depth only: the pixels keep their colour and its owner
        p = self._pending_for(views)
        d = len(p.draws)
        p.draws.append(ctx)
        ctx.claim = (touched, tri, box, px, py)
        p.nbytes += ctx.varyings.nbytes + 4 * touched.nbytes
        self._owner[touched] = d
        if py is None:
            p.ylo = min(p.ylo, int(touched[0]) // width)
            p.yhi = max(p.yhi, int(touched[-1]) // width)
        else:
            p.ylo = min(p.ylo, int(py.min()))
            p.yhi = max(p.yhi, int(py.max()))

    def _pending_for(self, views: TargetViews) -> _Deferred:
        """The pending deferred draws (started for ``views`` when there are none), with an
        owner image large enough for the target."""
        p = self._pending
        if p is None:
            p = self._pending = _Deferred(views)
            size = views.width * views.target.height
            if self._owner is None or self._owner.shape[0] < size:
                self._owner = np.full(size, -1, dtype=np.int16)
        return p

    def _flush_pending(self, p: _Deferred) -> None:
        """Shade the pixels each deferred draw still owns, one draw at a time."""
        owner = self._owner
        last = len(p.draws) - 1
        for d, ctx in enumerate(p.draws):
            pix, tri, box, px, py = ctx.claim
            ctx.claim = None
            if d < last:  # later draws may have taken pixels over
                still = owner.take(pix) == d
                if not still.all():
                    sel = np.flatnonzero(still)
                    if sel.shape[0] == 0:
                        continue
                    pix, tri = pix.take(sel), tri.take(sel)
                    if px is not None:
                        px, py = px.take(sel), py.take(sel)
            with watchdog.budget(owner=ctx.call):  # each deferred draw its own budget
                self._shade_owned(ctx, pix, tri, box, px, py)
        width = p.views.width
        owner[p.ylo * width : (p.yhi + 1) * width] = -1

    def _shade_owned(self, ctx: _DrawContext, pix: np.ndarray, tri: np.ndarray,
                     box: tuple | None, px: np.ndarray | None,
                     py: np.ndarray | None) -> None:  # fmt: skip
        """Colour of the pixels ``pix`` owned by primitives ``tri`` of a deferred draw (see
        ``_defer_winners``): the immediate path's shading and colour write, depth left as
        it is."""
        width = ctx.views.width
        height = ctx.views.target.height
        if ctx.quads:
            sc2 = self._scratch_for(width * height)
            top = (1 << _PRIM_BITS) - 1
            sc2[pix] = top - tri  # the "last" mode key: quads read the primitive from it
            if box is None:
                if px is None:
                    py, px = _split_sorted(pix, width)
                box = (int(px.min()), int(py.min()), int(px.max()), int(py.max()))
            sc = sc2[: width * height].reshape(height, width)
            self._resolved_quads(ctx, "last", sc, *box)
            return
        if px is None:
            py, px = _split_sorted(pix, width)
        if not self.compiled:  # (compiled interpolation does not need runs)
            tri, px, py, pix = _by_primitive(tri, px, py, pix)
        self._shade_winners(ctx, tri, px, py, None, pix)

    def _shade_winners(self, ctx: _DrawContext, tri, px, py, zq, pix) -> None:
        """``_shade_resolved`` over resolved winners without quads, in chunks of lanes."""
        step = _balanced_step(tri.shape[0], self.chunk)
        for s in range(0, tri.shape[0], step):
            e = s + step
            self._shade_resolved(
                ctx, tri[s:e], px[s:e], py[s:e], None, None if zq is None else zq[s:e], pix[s:e]
            )

    def _distinct(self, pix: np.ndarray, size: int) -> bool:
        """Whether the flat pixel indices are pairwise distinct: lane i writes i into a stamp
        image; a pixel hit twice keeps only its last lane's number (no sort, no reset)."""
        stamp = self._stamp
        if stamp is None or stamp.shape[0] < size:
            stamp = self._stamp = np.zeros(size, np.int32)
        lanes = np.arange(pix.shape[0], dtype=np.int32)
        stamp[pix] = lanes
        return bool((stamp.take(pix) == lanes).all())

    def _scratch_for(self, size: int) -> np.ndarray:
        s = self._scratch
        if s is None or s.shape[0] < size:
            s = self._scratch = np.full(size, _KEY_MAX, dtype=np.int64)
        return s

    def _draw_resolved(self, ctx: _DrawContext, mode: str) -> None:
        views, setup = ctx.views, ctx.setup
        if self.compiled and setup.kind == KIND_TRIANGLE and mode != "last_passing":
            bits = views.target.depth_bits
            if mode == "last" or (views.depth is not None and 0 < bits <= 24):
                self._draw_resolved_compiled(ctx, mode)
                return
        width = views.width
        height = views.target.height
        scratch = self._scratch_for(width * height)
        top = (1 << _PRIM_BITS) - 1
        bits = views.target.depth_bits
        zmax = depth_key_max(bits)
        total = 0
        bbox = setup.bbox
        track = bbox is None  # lines: the reached rectangle comes from the fragments
        ylo, yhi, xlo, xhi = height, -1, width, -1
        # disjoint primitives and no quads: every fragment is its pixel's winner, so the
        # fragments go straight to the depth test and shading (no scatter/scan); lane order
        # does not matter (lanes are shaded independently and land on distinct pixels)
        direct = ctx.disjoint and not ctx.quads and mode != "last_passing"
        parts: list[tuple] = []
        for cov in rasterize(setup, ctx.rect, max(self.chunk, 65536)):
            pix = cov.py * width
            pix += cov.px
            tri = cov.tri
            if direct:
                zq = None
                if mode != "last":
                    zq = plane_z_keys(setup, tri, cov.px, cov.py, bits)
                parts.append((pix, tri, cov.px, cov.py, zq))
                total += pix.shape[0]
                continue
            if mode in ("last", "last_passing"):
                if mode == "last_passing":
                    zq = plane_z_keys(setup, tri, cov.px, cov.py, bits)
                    db = stored_depth_keys(views.get_depth(pix), bits)
                    ok = compare(ctx.call.state.depth_func, zq, db)
                    pix, tri = pix[ok], tri[ok]
                key = top - tri
            else:
                key = plane_z_sort_keys(
                    setup, tri, cov.px, cov.py, bits, _PRIM_BITS,
                    zmax if mode in ("greater", "gequal") else None,
                    None if mode in ("less", "greater") else top,
                )  # fmt: skip
            if pix.shape[0] == 0:
                continue
            if ctx.disjoint:  # no pixel is covered twice: the key is the winner
                scratch[pix] = key
            else:
                np.minimum.at(scratch, pix, key)
            total += pix.shape[0]
            if track:
                ylo = min(ylo, int(cov.py.min()))
                yhi = max(yhi, int(cov.py.max()))
                xlo = min(xlo, int(cov.px.min()))
                xhi = max(xhi, int(cov.px.max()))
        self.stats["fragments_rasterized"] += total
        if total == 0:
            return
        if direct:
            self._resolved_direct(ctx, parts)
            return
        if not track:  # the union of the (clipped) bounding boxes holds every fragment
            live = (bbox[:, 2] >= bbox[:, 0]) & (bbox[:, 3] >= bbox[:, 1])
            b = bbox[live] if not live.all() else bbox
            xlo, ylo = int(b[:, 0].min()), int(b[:, 1].min())
            xhi, yhi = int(b[:, 2].max()), int(b[:, 3].max())
        with_z = mode not in ("last", "last_passing")
        sc2 = scratch[: width * height].reshape(height, width)
        if with_z:
            # Early depth: the winner passes the test against the buffer iff some fragment
            # of the pixel would (monotone functions), so test winners before shading and
            # drop the losers from the scratch image.
            lo = ylo * width
            touched = np.flatnonzero(scratch[lo : (yhi + 1) * width] != _KEY_MAX)
            touched += lo
            keys = scratch.take(touched)
            zq = keys >> _PRIM_BITS
            if mode in ("greater", "gequal"):
                zq = zmax - zq
            db = stored_depth_keys(views.get_depth(touched), bits)
            ok = compare(ctx.call.state.depth_func, zq, db)
            if not ok.all():
                scratch[touched[~ok]] = _KEY_MAX
        if ctx.quads and not ctx.defer:
            self._resolved_quads(ctx, mode, sc2, xlo, ylo, xhi, yhi)
            return
        if not with_z:
            lo = ylo * width
            touched = np.flatnonzero(scratch[lo : (yhi + 1) * width] != _KEY_MAX)
            touched += lo
            keys = scratch.take(touched)
            zq = None
        else:
            sel = np.flatnonzero(ok) if not ok.all() else None
            if sel is not None:
                touched, keys, zq = touched[sel], keys[sel], zq[sel]
        scratch[touched] = _KEY_MAX
        low = keys & top
        tri = low if mode in ("less", "greater") else top - low
        if ctx.defer:
            if touched.shape[0]:
                self._defer_winners(ctx, touched, tri, zq, (xlo, ylo, xhi, yhi))
            return
        # winners stay in pixel order (framebuffer locality)
        py, px = _split_sorted(touched, width)
        if zq is None:
            tri, px, py, touched = _by_primitive(tri, px, py, touched)
        else:
            tri, px, py, touched, zq = _by_primitive(tri, px, py, touched, zq)
        self._shade_winners(ctx, tri, px, py, zq, touched)

    def _draw_resolved_compiled(self, ctx: _DrawContext, mode: str) -> None:
        """``_draw_resolved`` for triangles with the compiled kernels: one loop rasterizes,
        keys, depth-tests and reduces every fragment into the scratch image, widening each
        row's reached extent; a second reads the winners within those extents
        (pipeline/compiled.py; identical results).  Disjoint primitives without quads emit
        their fragments directly."""
        views, setup = ctx.views, ctx.setup
        width = views.width
        height = views.target.height
        scratch = self._scratch_for(width * height)
        bits = views.target.depth_bits
        top = (1 << _PRIM_BITS) - 1
        with_z = mode != "last"
        flip = depth_key_max(bits) if mode in ("greater", "gequal") else None
        order_top = None if mode in ("less", "greater") else top
        test = compiled_kernels.TEST_CODES.get(mode, 0)
        if ctx.disjoint and not ctx.quads:  # as _resolved_direct: no scratch image
            pix, tri, zq, px, py, total = compiled_kernels.emit_triangles(
                _raster_table(setup), _plane_table(setup)[:, 2], width, views.depth, test,
                bits, with_z,
            )  # fmt: skip
            self.stats["fragments_rasterized"] += total
            if pix.shape[0] == 0:
                return
            if ctx.defer:
                self._defer_winners(ctx, pix, tri, zq, None, px, py)
            else:
                self._shade_winners(ctx, tri, px, py, zq, pix)
            return
        bbox = setup.bbox
        live = (bbox[:, 2] >= bbox[:, 0]) & (bbox[:, 3] >= bbox[:, 1])
        if not live.any():
            return
        b = bbox[live] if not live.all() else bbox
        box = (int(b[:, 0].min()), int(b[:, 1].min()), int(b[:, 2].max()), int(b[:, 3].max()))
        rows = self._rows_for(height)
        total = compiled_kernels.resolve_triangles(
            _raster_table(setup), _plane_table(setup)[:, 2], width, scratch, views.depth,
            test, bits, flip, order_top, _PRIM_BITS, with_z, ctx.disjoint, rows,
        )  # fmt: skip
        self.stats["fragments_rasterized"] += total
        if total == 0:
            return
        if ctx.quads and not ctx.defer:
            sc2 = scratch[: width * height].reshape(height, width)
            self._resolved_quads(ctx, mode, sc2, *box)
            compiled_kernels.empty_rows(rows, box[1], box[3])
            return
        pix, tri, zq, px, py = compiled_kernels.collect_winners(
            scratch, width, box[1], box[3], rows, _PRIM_BITS, flip, order_top
        )
        if pix.shape[0] == 0:
            return
        if not with_z:
            zq = None
        if ctx.defer:
            self._defer_winners(ctx, pix, tri, zq, box, px, py)
            return
        self._shade_winners(ctx, tri, px, py, zq, pix)

    def _rows_for(self, height: int) -> tuple[np.ndarray, np.ndarray]:
        """The per-row extents of the compiled resolve (kept empty between draws)."""
        rows = self._rows
        if rows is None or rows[0].shape[0] < height:
            rows = self._rows = compiled_kernels.row_extents(height)
        return rows

    def _resolved_direct(self, ctx: _DrawContext, parts: list[tuple]) -> None:
        """``_draw_resolved`` without the scratch image: every fragment is its pixel's winner.
        ``parts``: per rasterizer chunk (pix, tri, px, py, zq or None)."""
        if len(parts) == 1:
            pix, tri, px, py, zq = parts[0]
        else:
            pix, tri, px, py = (np.concatenate([q[k] for q in parts]) for k in range(4))
            zq = None if parts[0][4] is None else np.concatenate([q[4] for q in parts])
        views = ctx.views
        if zq is not None:
            bits = views.target.depth_bits
            db = stored_depth_keys(views.get_depth(pix), bits)
            ok = compare(ctx.call.state.depth_func, zq, db)
            if not ok.all():
                sel = np.flatnonzero(ok)
                if sel.shape[0] == 0:
                    return
                pix, tri, px, py, zq = (a.take(sel) for a in (pix, tri, px, py, zq))
        if ctx.defer:
            self._defer_winners(ctx, pix, tri, zq, None, px, py)
            return
        self._shade_winners(ctx, tri, px, py, zq, pix)

    def _resolved_quads(self, ctx: _DrawContext, mode: str, sc2: np.ndarray, xlo, ylo, xhi, yhi):
        """2x2 quads straight from the per-pixel winner image: one quad per (block, winning
        primitive) — no sort.  Lanes of a quad that another primitive won are helper lanes
        (values are evaluated analytically, so they equal any other construction's)."""
        if self.compiled:
            self._resolved_quads_compiled(ctx, mode, sc2, (xlo, ylo, xhi, yhi))
            return
        height, width = sc2.shape
        top = (1 << _PRIM_BITS) - 1
        x0, y0 = xlo & ~1, ylo & ~1
        x1, y1 = xhi | 1, yhi | 1  # inclusive, odd: whole blocks
        if x1 < width and y1 < height:
            reg = sc2[y0 : y1 + 1, x0 : x1 + 1]
        else:  # blocks reaching past the framebuffer: pad with empty pixels
            reg = np.full((y1 - y0 + 1, x1 - x0 + 1), _KEY_MAX, np.int64)
            ye, xe = min(y1 + 1, height), min(x1 + 1, width)
            reg[: ye - y0, : xe - x0] = sc2[y0:ye, x0:xe]
        qw = (x1 - x0 + 1) >> 1
        lanes = [reg[0::2, 0::2], reg[0::2, 1::2], reg[1::2, 0::2], reg[1::2, 1::2]]
        m01 = np.minimum(lanes[0], lanes[1])
        m23 = np.minimum(lanes[2], lanes[3])
        np.minimum(m01, m23, out=m01)
        blocks = np.flatnonzero(m01 != _KEY_MAX)
        if blocks.shape[0] == m01.size:  # every block reached (full-screen draws): no gather
            keys = [k.flatten() for k in lanes]  # copies: the scratch is reset below
        else:
            keys = [np.ascontiguousarray(k).reshape(-1).take(blocks) for k in lanes]
        sc2[y0 : min(y1 + 1, height), x0 : min(x1 + 1, width)] = _KEY_MAX  # reset scratch
        tris = []
        for k in keys:
            low = k & top
            t = low if mode in ("less", "greater") else top - low
            t[k == _KEY_MAX] = -1
            tris.append(t)
        t0, t1, t2, t3 = tris
        # quad kinds: the primitive of lane j when no earlier lane of the block has it
        picks = [
            t0 >= 0,
            (t1 >= 0) & (t1 != t0),
            (t2 >= 0) & (t2 != t0) & (t2 != t1),
            (t3 >= 0) & (t3 != t0) & (t3 != t1) & (t3 != t2),
        ]
        sels = [np.flatnonzero(p) for p in picks]
        qb = np.concatenate(sels)  # each quad's row in keys / tris
        qt = np.concatenate([tris[j].take(sel) for j, sel in enumerate(sels)])
        nq = qb.shape[0]
        if nq > 1 and single_primitive(qt) is None:
            # Group the quads by primitive (stable): the chunks below then mostly hold one
            # primitive and interpolate with scalar plane coefficients instead of gathers.
            # Output is unchanged: covered lanes are distinct pixels (each pixel's winner),
            # so write order does not matter, and quads are shaded independently.
            small = qt.astype(np.int16) if int(qt.max()) < 32768 else qt  # radix sort
            order = np.argsort(small, kind="stable")
            qb, qt = qb.take(order), qt.take(order)
        cov = np.empty((nq, 4), bool)
        for lane in range(4):
            cov[:, lane] = tris[lane].take(qb) == qt
        with_z = mode not in ("last", "last_passing")
        zq4 = None
        if with_z:
            zq = np.empty((nq, 4), np.int64)
            zmax = depth_key_max(ctx.views.target.depth_bits)
            for lane in range(4):
                z = keys[lane].take(qb) >> _PRIM_BITS
                zq[:, lane] = (zmax - z) if mode in ("greater", "gequal") else z
            zq4 = zq.reshape(-1)
        block = blocks.take(qb)
        qy, qx = np.divmod(block, qw)
        qx *= 2
        qx += x0
        qy *= 2
        qy += y0
        cov4 = cov.reshape(-1)
        # lanes are built per chunk of quads, so every per-lane array stays cache-sized
        step = max(self.chunk >> 2, 1)
        for s in range(0, nq, step):
            e = min(s + step, nq)
            n = e - s
            tri4 = qt[s:e].repeat(4)
            px4 = np.empty((n, 4), np.int64)
            py4 = np.empty((n, 4), np.int64)
            x, y = qx[s:e], qy[s:e]
            px4[:, 0] = x
            np.add(x, 1, out=px4[:, 1])
            px4[:, 2] = x
            np.add(x, 1, out=px4[:, 3])
            py4[:, 0] = y
            py4[:, 1] = y
            np.add(y, 1, out=py4[:, 2])
            np.add(y, 1, out=py4[:, 3])
            self._shade_resolved(
                ctx,
                tri4,
                px4.reshape(-1),
                py4.reshape(-1),
                cov4[4 * s : 4 * e],
                None if zq4 is None else zq4[4 * s : 4 * e],
            )

    def _resolved_quads_compiled(self, ctx: _DrawContext, mode: str, sc2: np.ndarray,
                                 box: tuple) -> None:  # fmt: skip
        """``_resolved_quads`` through compiled.winner_quads (the same quads, block order)."""
        top = (1 << _PRIM_BITS) - 1
        with_z = mode not in ("last", "last_passing")
        flip = depth_key_max(ctx.views.target.depth_bits) if mode in ("greater", "gequal") else None
        tri4, px4, py4, cov4, zq4 = compiled_kernels.winner_quads(
            sc2, box, _PRIM_BITS, flip, None if mode in ("less", "greater") else top, with_z
        )
        step = 4 * _balanced_step(tri4.shape[0] >> 2, max(self.chunk >> 2, 1))
        for s in range(0, tri4.shape[0], step):
            e = s + step
            self._shade_resolved(ctx, tri4[s:e], px4[s:e], py4[s:e], cov4[s:e],
                                 None if zq4 is None else zq4[s:e])  # fmt: skip

    def _shade_resolved(self, ctx: _DrawContext, tri, px, py, covered, zq, pix=None) -> None:
        """Shade resolved winners (every covered lane passes every test) and write them.

        ``pix``: the lanes' flat pixel indices when the caller has them (no quads: the lanes
        are exactly (px, py)), saving their recomputation."""
        traced = self.tracer is not None
        state = ctx.call.state
        if ctx.defer:  # a deferred draw at flush: colour only, its depth is written already
            zq = _const("zq0", tri.shape[0], (), np.int64, 0)
            state = ctx.color_state()
        batch = build_fragments(
            ctx.setup,
            ctx.win,
            ctx.varyings,
            tri,
            px,
            py,
            covered,
            ctx.quads,
            need_z=zq is None or traced,
            need_frag_coord=ctx.frag_coord or traced,
            compiled=self.compiled,
        )
        out = shade_fragments(ctx.call.executable, batch, ctx.call.uniforms, ctx.samplers)
        if traced:
            self.tracer("fragments", ctx.call.draw_id, batch)
            self.tracer("shaded", ctx.call.draw_id, out)
        self.stats["fragments_shaded"] += batch.count
        live = batch.covered & out.kept
        sel = None if live.all() else np.flatnonzero(live)
        if sel is not None and sel.shape[0] == 0:
            return
        if pix is None:
            pix = batch.py * ctx.views.width
            pix += batch.px
        if zq is None:
            zq = quantize_depth(batch.z, ctx.views.target.depth_bits)
        write_fragments(ctx.views, state, pix, zq, out.color, sel, self.compiled)

    def _draw_layers(self, ctx: _DrawContext) -> None:
        setup = ctx.setup
        if self.compiled and setup.kind == KIND_TRIANGLE:  # the same pixels, in order
            x0, _, x1, _ = ctx.rect
            for tri, px, py in compiled_kernels.raster_triangles(
                _raster_table(setup), row_groups(setup, ctx.rect)[0], self.chunk, x1 - x0
            ):
                self.stats["fragments_rasterized"] += tri.shape[0]
                self._shade_and_apply(ctx, tri, px, py, distinct=ctx.disjoint)
            return
        for cov in rasterize(setup, ctx.rect, self.chunk):
            self.stats["fragments_rasterized"] += cov.count
            self._shade_and_apply(ctx, cov.tri, cov.px, cov.py, distinct=ctx.disjoint)

    def _shade_and_apply(self, ctx: _DrawContext, tri, px, py, distinct: bool) -> None:
        covered = None
        if ctx.quads:
            tri, px, py, covered = make_quads(tri, px, py)
        batch = build_fragments(
            ctx.setup,
            ctx.win,
            ctx.varyings,
            tri,
            px,
            py,
            covered,
            ctx.quads,
            need_z=ctx.depth_on or self.tracer is not None,
            need_frag_coord=ctx.frag_coord or self.tracer is not None,
            compiled=self.compiled,
        )
        out = shade_fragments(ctx.call.executable, batch, ctx.call.uniforms, ctx.samplers)
        if self.tracer:
            self.tracer("fragments", ctx.call.draw_id, batch)
            self.tracer("shaded", ctx.call.draw_id, out)
        self.stats["fragments_shaded"] += batch.count
        live = batch.covered & out.kept
        sel = None if live.all() else np.flatnonzero(live)
        width = ctx.views.width
        pix = batch.py * width
        pix += batch.px
        front, color = batch.front_facing, out.color
        if ctx.views.multi:  # one colour per draw buffer (pipeline/color_targets.py)
            color = color_targets.stack_outputs(out, ctx.views.target, ctx.frag_outputs)
        if out.depth is not None:  # EXT_frag_depth: the shader's depth, clamped to [0, 1]
            z = np.fmin(np.fmax(out.depth, np.float32(0.0)), np.float32(1.0))
            shader_zq = quantize_depth(z if sel is None else z.take(sel),
                                       ctx.views.target.depth_bits)
        else:
            shader_zq = None
        if sel is not None:  # gathers of the live lanes; constants are rebuilt, not gathered
            k = sel.shape[0]
            if k == 0:
                return
            pix = pix.take(sel)
            fa = _uniform_front(ctx.setup)
            front = front.take(sel) if fa is None else _const_bool(k, fa)
            color = _take_rows(color, sel)
        k = pix.shape[0]
        if k == 0:
            return
        if shader_zq is not None:
            zq = shader_zq
        elif batch.z is not None:
            z = batch.z if sel is None else batch.z.take(sel)
            zq = quantize_depth(z, ctx.views.target.depth_bits)
            if needs_key_clamp(ctx.call.state):  # EXT_depth_clamp (pipeline/view_volume.py)
                zq = clamp_keys(zq, ctx.call.state, ctx.views.target.depth_bits)
        else:  # no depth test: the depth value is never read (a read-only constant)
            zq = _const("zq0", k, (), np.int64, 0)
        state = ctx.call.state
        write = color_targets.write_outputs if ctx.views.multi else None
        if distinct or single_primitive(batch.tri) is not None:  # one primitive: no overlaps
            apply_fragment_ops(ctx.views, state, pix, zq, front, color, write)
            return
        if self._distinct(pix, ctx.views.width * ctx.views.target.height):
            apply_fragment_ops(ctx.views, state, pix, zq, front, color, write)
            return
        # layers: rank each fragment among the earlier fragments on its pixel
        order = np.argsort(pix, kind="stable")
        sp = pix[order]
        new_group = np.empty(k, bool)
        new_group[0] = True
        np.not_equal(sp[1:], sp[:-1], out=new_group[1:])
        starts = np.flatnonzero(new_group)
        group_start = np.repeat(starts, np.diff(np.r_[starts, k]))
        rank = np.empty(k, np.int64)
        rank[order] = np.arange(k) - group_start
        by_rank = np.argsort(rank, kind="stable")
        bounds = np.r_[0, np.cumsum(np.bincount(rank))]
        for r0, r1 in zip(bounds[:-1], bounds[1:], strict=False):
            i = by_rank[r0:r1]
            apply_fragment_ops(ctx.views, state, pix[i], zq[i], front[i], color[i], write)


def _same_storage(a: RenderTarget, b: RenderTarget) -> bool:
    """Whether two single-output targets are the same arrays with the same formats."""
    return (a.color is b.color and a.depth is b.depth and a.stencil is b.stencil
            and a.width == b.width and a.height == b.height and a.depth_bits == b.depth_bits
            and a.stencil_bits == b.stencil_bits and a.color_format == b.color_format
            and a.is_default == b.is_default and not b.draw_buffers)  # fmt: skip


def disjoint_primitives(setup: PrimitiveSetup, win: WindowVertices) -> bool:
    """True when no pixel can be covered by two primitives of the draw: a single primitive,
    or two triangles sharing an edge (same snapped endpoints) with their third vertices
    strictly on opposite sides of it — a convex quad as two triangles, the most common small
    draw.  Their interiors lie in opposite half-planes and the fill rule gives each centre on
    the shared edge to exactly one of them.  (Exact: integer fixed-point coordinates.)"""
    t = setup.count
    if t <= 1:
        return True
    if t != 2 or setup.kind != KIND_TRIANGLE:
        return False
    v = setup.verts
    fx, fy = win.fx.take(v).tolist(), win.fy.take(v).tolist()
    pa = list(zip(fx[0], fy[0], strict=True))
    pb = list(zip(fx[1], fy[1], strict=True))
    shared = [p for p in pa if p in pb]
    if len(shared) != 2 or len(set(pa)) != 3 or len(set(pb)) != 3:
        return False
    (px, py), (qx, qy) = shared
    ra = next(p for p in pa if p not in shared)
    rb = next(p for p in pb if p not in shared)

    def side(r: tuple[int, int]) -> int:
        return (qx - px) * (r[1] - py) - (qy - py) * (r[0] - px)

    return side(ra) * side(rb) < 0


def _identity_key(snap: TextureSnapshot) -> tuple | None:
    """A cache key for textures whose sampler reads the level image itself (no copy): one
    face, one level used (no mipmap filter or a single level), a C-contiguous uint8 (rgba8)
    or float32 ("float" storage) image.
    Everything else a sampler derives (filters, wraps, completeness, size) is in the key, and
    the image is read live, so texSubImage2D or render-to-texture writing the array in place
    cannot make the cached sampler stale; a new image (texImage2D) is a new array, a new key.
    The cached sampler holds the arrays, so their ids cannot be reused while cached."""
    levels = snap.levels
    if len(levels) != 1 or not levels[0]:
        return None
    if snap.min_filter in gl.MIPMAP_FILTERS and len(levels[0]) > 1:
        return None
    img = levels[0][0]
    # rgba8 bytes and float32 texels are read in place (texels.py); sRGB and depth levels are
    # converted into a copy, which in-place writes would leave stale: never cached
    live = {"rgba8": np.uint8, "float": np.float32}.get(snap.storage)
    if not (isinstance(img, np.ndarray) and img.dtype == live and img.flags.c_contiguous):
        return None
    return (
        "identity",
        snap.storage,
        snap.max_anisotropy,
        snap.target,
        snap.min_filter,
        snap.mag_filter,
        snap.wrap_s,
        snap.wrap_t,
        bool(snap.complete),
        id(img),
        img.shape,
        len(levels[0]),
    )


class _DrawContext:
    __slots__ = (
        "call",
        "setup",
        "win",
        "varyings",
        "samplers",
        "quads",
        "views",
        "rect",
        "frag_coord",
        "depth_on",
        "disjoint",
        "defer",
        "claim",
        "frag_outputs",
        "_color_state",
    )

    def __init__(
        self,
        call: DrawCall,
        setup: PrimitiveSetup,
        win: WindowVertices,
        varyings: np.ndarray,
        samplers: dict,
        quads: bool,
        views: TargetViews,
        rect: tuple[int, int, int, int],
    ) -> None:
        self.call = call
        self.setup = setup
        self.win = win
        self.varyings = varyings
        self.samplers = samplers
        self.quads = quads
        self.views = views
        self.rect = rect
        self.frag_coord = bool(getattr(call.executable, "uses_frag_coord", True))
        self.depth_on = bool(call.state.depth_test and views.has_depth)
        self.disjoint = disjoint_primitives(setup, win)
        self.defer = False  # set when the draw's colour is deferred (SoftwareRenderer.flush)
        self.frag_outputs = int(getattr(call.executable, "frag_outputs", 1))
        self.claim: tuple | None = None  # its winners (pixels, primitives, box) until flush
        self._color_state: FixedFunctionState | None = None

    def color_state(self) -> FixedFunctionState:
        """The draw's state without depth writes (a deferred draw's colour pass)."""
        if self._color_state is None:
            self._color_state = replace(self.call.state, depth_mask=False)
        return self._color_state


class _Deferred:
    """Deferred colour of draws into one storage (SoftwareRenderer.flush): the draws that
    claimed pixels, in order (the owner image holds, per pixel, the index of the last one),
    the bytes they hold and the rows of the owner image they claimed."""

    __slots__ = ("views", "draws", "nbytes", "ylo", "yhi")

    def __init__(self, views: TargetViews) -> None:
        self.views = views
        self.draws: list[_DrawContext] = []
        self.nbytes = 0
        self.ylo = views.target.height
        self.yhi = -1

    def holds(self, target: RenderTarget) -> bool:
        """Whether ``target`` is the same storage (targets are rebuilt per call)."""
        t = self.views.target
        return (
            target.color is t.color
            and target.depth is t.depth
            and target.stencil is t.stencil
            and target.color_format == t.color_format
            and target.depth_bits == t.depth_bits
        )
