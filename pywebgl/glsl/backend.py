"""Which back end runs a linked program: NumPy (``codegen_numpy``) or compiled
(``codegen_numba``), chosen by ``PYWEBGL_BACKEND``.

* ``numpy``: generated NumPy code only (the definition and oracle).
* ``compiled``: each stage the scalar generator covers runs as Numba kernels; a stage it
  declines (``codegen_numba.Decline``) stays on NumPy, so results never differ.  Without
  Numba this is ``numpy`` with a one-time warning naming the ``fast`` extra.
* ``auto`` (the default): ``compiled`` when Numba is importable, else ``numpy`` silently,
  *tiered*: a program's fragment batches run on NumPy until it has shaded ``HOT_LANES``
  lanes (or at once when its kernels are already in the disk cache), so a short-lived
  program (a test, a one-frame render) never waits seconds for Numba; both tiers give the
  same bytes.  ``compiled`` compiles before the first batch.
* anything else: one ``RuntimeWarning`` line naming the valid values, then ``auto``.

``PYWEBGL_COMPILED=0`` (no compiled kernels at all, ``pipeline/compiled.py``) also means
``numpy`` here.  The variable is read when a program is linked.  ``Executable.backend`` says
what runs each stage (``"compiled"`` or ``"numpy"`` per stage) and ``backend_reason`` why.
"""

from __future__ import annotations

import hashlib
import importlib.util
import os
import sys
import warnings
from pathlib import Path
from typing import Any

import numpy as np

from . import watchdog
from .codegen_numpy import _sload, _uload
from .interface import FragmentOutput

VALUES = ("numpy", "compiled", "auto")
HOT_LANES = 1 << 18  # auto: fragment lanes a program shades on NumPy before it is compiled
_STATE: dict[str, Any] = {"numba": None, "warned": set()}
_PROGRAMS: dict[str, Any] = {}  # module source hash -> (run, program)


def _warn_once(key: str, message: str) -> None:
    if key not in _STATE["warned"]:
        _STATE["warned"].add(key)
        warnings.warn(message, RuntimeWarning, stacklevel=3)


def numba_available() -> bool:
    if _STATE["numba"] is None:
        try:
            import numba  # noqa: F401

            _STATE["numba"] = True
        except Exception:  # noqa: BLE001 - any import failure means "not available"
            _STATE["numba"] = False
    return bool(_STATE["numba"])


def requested() -> str:
    """The back end asked for (``PYWEBGL_BACKEND``, an unknown value warns and means auto)."""
    v = os.environ.get("PYWEBGL_BACKEND", "auto").strip().lower() or "auto"
    if v not in VALUES:
        _warn_once("value:" + v, f"pywebgl: PYWEBGL_BACKEND={v!r} is not one of "
                   f"{', '.join(VALUES)}; using 'auto'")
        v = "auto"
    return v


def active() -> tuple[str, str]:
    """(``"compiled"`` | ``"numpy"``, why) for programs linked now."""
    req = requested()
    if os.environ.get("PYWEBGL_COMPILED", "1").strip().lower() in ("0", "false", "no", "off"):
        return "numpy", "PYWEBGL_COMPILED=0 turns compiled kernels off"
    if req == "numpy":
        return "numpy", "PYWEBGL_BACKEND=numpy"
    if not numba_available():
        why = "Numba is not installed (pip install 'pywebgl[fast]')"
        if req == "compiled":
            _warn_once("numba", f"pywebgl: PYWEBGL_BACKEND=compiled but {why}; using NumPy")
        return "numpy", why
    return "compiled", f"PYWEBGL_BACKEND={req}, Numba available"


def cache_dir() -> Path:
    """Where generated kernel modules are written (Numba caches beside them):
    ``PYWEBGL_KERNEL_CACHE``, else ``$XDG_CACHE_HOME/pywebgl/shaders``."""
    env = os.environ.get("PYWEBGL_KERNEL_CACHE")
    if env:
        return Path(env)
    base = os.environ.get("XDG_CACHE_HOME") or os.path.join(os.path.expanduser("~"), ".cache")
    return Path(base) / "pywebgl" / "shaders"


def _module_path(source: str) -> Path:
    digest = hashlib.sha1(source.encode()).hexdigest()[:20]  # noqa: S324 - a file name
    return cache_dir() / f"glsl_fs_{digest}.py"


def _load(source: str) -> Any:
    """Import a generated module from a file named by its content (a stable path keeps
    Numba's on-disk cache valid across processes)."""
    path = _module_path(source)
    digest = path.stem.removeprefix("glsl_fs_")
    hit = _PROGRAMS.get(digest)
    if hit is not None:
        return hit
    path.parent.mkdir(parents=True, exist_ok=True)
    if not path.exists() or path.read_text() != source:
        tmp = path.with_suffix(f".{os.getpid()}.tmp")
        tmp.write_text(source)
        os.replace(tmp, path)
    name = f"pywebgl_glsl_fs_{digest}"
    spec = importlib.util.spec_from_file_location(name, path)
    mod = importlib.util.module_from_spec(spec)
    sys.modules[name] = mod
    spec.loader.exec_module(mod)
    _PROGRAMS[digest] = mod
    return mod


def _uflat(u: dict, key: str, dtype: str, shape: tuple, array: int | None) -> np.ndarray:
    """A uniform's value flattened (array elements, then components column-major), as
    ``codegen_numpy._uload`` reads it."""
    v = u.get(key)
    want = _DTYPES[dtype]
    if type(v) is np.ndarray and v.dtype is want and v.flags.c_contiguous and \
            v.size == (array or 1) * _size(shape):
        return v.reshape(-1)  # the common case: the value as the API layer stores it
    v = _uload(u, key, dtype, shape, array)
    return np.ascontiguousarray(v, dtype=want).reshape(-1)


_DTYPES = {"float32": np.dtype(np.float32), "int32": np.dtype(np.int32),
           "bool": np.dtype(np.bool_)}


def _size(shape: tuple) -> int:
    n = 1
    for d in shape:
        n *= d
    return n


def _lanes(v: Any, m: int, width: int) -> np.ndarray:
    from .codegen_numba import _lanes as lanes

    return lanes(v, m, width)


_NONE2 = np.zeros((1, 1), np.float32)  # stands in for a lane input the program never reads


def _plain(a: np.ndarray, dtype: type, ndim: int) -> bool:
    """C-contiguous with the kernels' dtype and rank (usable without a copy)."""
    return (isinstance(a, np.ndarray) and a.dtype == dtype and a.ndim == ndim
            and a.flags.c_contiguous)


class CompiledFragment:
    """A fragment shader as generated scalar kernels (``codegen_numba``)."""

    def __init__(self, program: Any) -> None:
        self.program = program
        self.module = None
        self.compiled = False  # its kernels have run once (Numba compiled them)
        self._cached: bool | None = None

    def cached(self) -> bool:
        """Whether this program's kernels were compiled before (its module file exists in the
        kernel cache, so Numba loads them from disk instead of compiling)."""
        if self._cached is None:
            self._cached = self.module is not None or _module_path(self.program.source).exists()
        return self._cached

    def run(self, m: int, varyings: np.ndarray, frag_coord: np.ndarray,
            front_facing: np.ndarray, point_coord: np.ndarray | None,
            uniforms: dict, samplers: dict, quads: bool) -> tuple[np.ndarray, np.ndarray]:
        from . import runtime

        if self.module is None:
            self.module = _load(self.program.source)
        p = self.program
        need = p.inputs
        vy = fc = ff = pc = _NONE2
        if "VY" in need:
            vy = varyings if _plain(varyings, np.float32, 2) else \
                np.ascontiguousarray(varyings, dtype=np.float32).reshape(m, -1)
        if "FC" in need:
            fc = frag_coord if _plain(frag_coord, np.float32, 2) else \
                np.ascontiguousarray(np.broadcast_to(frag_coord, (m, 4)), dtype=np.float32)
        if "FF" in need:
            ff = front_facing if _plain(front_facing, np.bool_, 1) else \
                np.ascontiguousarray(np.broadcast_to(front_facing, (m,)), dtype=np.bool_)
        if "PC" in need:
            pc = np.zeros((m, 2), np.float32) if point_coord is None else \
                np.ascontiguousarray(np.broadcast_to(point_coord, (m, 2)), dtype=np.float32)
        with np.errstate(all="ignore"):
            if not self.compiled:
                # compile (or load from Numba's cache) on one lane, outside the draw's time
                # budget: compiling is not shading
                with watchdog.uncharged():
                    self.module.run(1, vy[:1], fc[:1], ff[:1], pc[:1], uniforms, samplers,
                                    False, p.kf, p.ki, p.loop_tables, runtime, _lanes, _uflat,
                                    _sload)  # fmt: skip
                self.compiled = True
            return self.module.run(m, vy, fc, ff, pc, uniforms, samplers, bool(quads), p.kf,
                                   p.ki, p.loop_tables, runtime, _lanes, _uflat, _sload)


class CompiledExecutable:
    """``interface.Executable`` over a NumPy ``ProgramExecutable``: the stages the scalar
    generator covers run compiled, the others on the NumPy kernels."""

    def __init__(self, numpy_exe: Any, fragment: CompiledFragment | None, reason: str,
                 tiered: bool = False) -> None:
        self._np = numpy_exe
        self._fs = fragment
        self._warmup = HOT_LANES if tiered and fragment is not None else 0
        self.backend = {"vertex": "numpy", "fragment": "compiled" if fragment else "numpy"}
        self.backend_reason = reason

    def __getattr__(self, name: str) -> Any:  # the Executable attributes of the program
        return getattr(self._np, name)

    def run_vertex(self, *args: Any, **kw: Any) -> Any:
        return self._np.run_vertex(*args, **kw)

    def run_fragment(self, varyings: np.ndarray, frag_coord: np.ndarray,
                     front_facing: np.ndarray, point_coord: np.ndarray | None,
                     uniforms: dict, samplers: dict, quads: bool) -> FragmentOutput:
        m = int(frag_coord.shape[0]) if frag_coord is not None else int(varyings.shape[0])
        if self._warmup > 0 and m > 0 and not self._fs.cached():
            self._warmup -= m  # auto: not hot yet (module docstring)
        else:
            self._warmup = 0
        if self._fs is None or m <= 0 or self._warmup > 0:
            return self._np.run_fragment(varyings, frag_coord, front_facing, point_coord,
                                         uniforms, samplers, quads)
        try:
            color, kept = self._fs.run(m, varyings, frag_coord, front_facing, point_coord,
                                       uniforms, samplers, quads)
        except watchdog.ShaderTimeout:
            raise
        except Exception as e:  # noqa: BLE001 - see below
            if self._fs.compiled:
                raise
            # the kernels could not be written, loaded or compiled here (a read-only cache
            # directory, a Numba that cannot compile): this program stays on NumPy
            why = f"{type(e).__name__}: {e}"[:200]
            _warn_once("load:" + why, f"pywebgl: a compiled fragment shader could not be "
                       f"built ({why}); using NumPy")
            self._fs = None
            self.backend = {"vertex": "numpy", "fragment": "numpy"}
            self.backend_reason = f"fragment shader on NumPy: compiling it failed ({why})"
            return self._np.run_fragment(varyings, frag_coord, front_facing, point_coord,
                                         uniforms, samplers, quads)
        return FragmentOutput(color, kept)


def choose(numpy_exe: Any, vs_unit: Any, fs_unit: Any) -> Any:
    """The executable of a linked program for the active back end (module docstring)."""
    kind, why = active()
    tiered = requested() == "auto"
    if kind == "numpy":
        numpy_exe.backend = {"vertex": "numpy", "fragment": "numpy"}
        numpy_exe.backend_reason = why
        return numpy_exe
    from .codegen_numba import Decline, generate

    if getattr(fs_unit, "version", 100) == 300:
        # the scalar generator knows GLSL ES 1.00's types and built-ins only
        return CompiledExecutable(numpy_exe, None, "fragment shader on NumPy: GLSL ES 3.00 is "
                                  "not compiled yet")
    try:
        program = generate(fs_unit)
    except Decline as e:
        return CompiledExecutable(numpy_exe, None, f"fragment shader on NumPy: {e} is not "
                                  "compiled yet")
    except Exception as e:  # noqa: BLE001 - a generator bug must not break linking
        return CompiledExecutable(numpy_exe, None, "fragment shader on NumPy: the scalar "
                                  f"generator failed ({type(e).__name__}: {e})"[:300])
    tier = f", after {HOT_LANES} lanes on NumPy unless cached" if tiered else ""
    return CompiledExecutable(numpy_exe, CompiledFragment(program),
                              f"fragment shader compiled ({program.segments} segments, "
                              f"{program.splits} NumPy calls{tier}); vertex shader on NumPy",
                              tiered)


def describe() -> str:
    """One line for ``pywebgl info``: the shader back end programs get, and why."""
    kind, why = active()
    if kind == "compiled":
        tier = (f"; a program is compiled once it has shaded {HOT_LANES} fragments, or at once "
                "when cached" if requested() == "auto" else "")
        return (f"compiled where covered ({why}{tier}; fragment shaders the scalar generator "
                "declines, and vertex shaders, run on NumPy); PYWEBGL_BACKEND=numpy for NumPy")
    return f"NumPy ({why})"
