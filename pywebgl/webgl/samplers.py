"""Sampler objects (ES 3.0.6 section 3.8.2; WebGL 2.0 section 3.3): createSampler,
bindSampler, samplerParameter[if], getSamplerParameter.

A sampler bound to a texture unit replaces the sampling parameters of whatever texture the
unit samples (filters, wraps, LOD range, compare mode and function); the texture's own
parameters are untouched.  At a draw, ``_sampled_texture`` gives the sampler snapshot a
shallow copy of the texture with the sampler's parameters, so completeness (a mipmap filter
needs a complete mip chain) is decided with the sampler's filters as ES 3.0.6 section 3.8.14
says.  TEXTURE_WRAP_R, the LOD range and the compare parameters are stored and answered; the
pipeline's sampler does not read them yet (3D textures, LOD clamps and shadow samplers come
with GLSL ES 3.00).
"""

from __future__ import annotations

import copy
import math
from typing import Any

from pywebgl.webgl import enums as E
from pywebgl.webgl import enums_webgl2 as E2
from pywebgl.webgl import validate as V
from pywebgl.webgl.objects_webgl2 import WebGLSampler

_FILTERS_MIN = frozenset({E.NEAREST, E.LINEAR, E.NEAREST_MIPMAP_NEAREST,
                          E.LINEAR_MIPMAP_NEAREST, E.NEAREST_MIPMAP_LINEAR,
                          E.LINEAR_MIPMAP_LINEAR})
_WRAPS = frozenset({E.REPEAT, E.CLAMP_TO_EDGE, E.MIRRORED_REPEAT})
_COMPARE_FUNCS = frozenset(range(E.NEVER, E.ALWAYS + 1))
# pname -> the values it accepts (None: any float)
_PARAMS: dict[int, frozenset[int] | None] = {
    E.TEXTURE_MIN_FILTER: _FILTERS_MIN,
    E.TEXTURE_MAG_FILTER: frozenset({E.NEAREST, E.LINEAR}),
    E.TEXTURE_WRAP_S: _WRAPS,
    E.TEXTURE_WRAP_T: _WRAPS,
    E2.TEXTURE_WRAP_R: _WRAPS,
    E2.TEXTURE_MIN_LOD: None,
    E2.TEXTURE_MAX_LOD: None,
    E2.TEXTURE_COMPARE_MODE: frozenset({E.NONE, E2.COMPARE_REF_TO_TEXTURE}),
    E2.TEXTURE_COMPARE_FUNC: _COMPARE_FUNCS,
}
_FLOAT_PARAMS = frozenset({E2.TEXTURE_MIN_LOD, E2.TEXTURE_MAX_LOD})


class SamplerAPI:
    def createSampler(self: Any) -> WebGLSampler:
        return WebGLSampler(self, self._new_id())

    def isSampler(self: Any, sampler: WebGLSampler | None) -> bool:
        return self._is(sampler, WebGLSampler, needs_bind=False)

    def deleteSampler(self: Any, sampler: WebGLSampler | None) -> None:
        if not self._owned_for_delete(sampler, WebGLSampler, "sampler"):
            return
        sampler._deleted = True
        units = self._units2.samplers
        for i, s in enumerate(units):  # ES 3.0.6 section 3.8.2: units revert to no sampler
            if s is sampler:
                units[i] = None

    def bindSampler(self: Any, unit: int, sampler: WebGLSampler | None) -> None:
        u = V.to_int(unit) & 0xFFFFFFFF
        if u >= len(self._units2.samplers):
            self._error(E.INVALID_VALUE, "bindSampler: unit past MAX_COMBINED_TEXTURE_IMAGE_UNITS")
            return
        if sampler is not None and not self._check_object(sampler, WebGLSampler, "sampler",
                                                          bind=True):
            return
        self._units2.samplers[u] = sampler

    def _sampler_param(self: Any, fn: str, sampler: Any, pname: Any, param: Any,
                       is_float: bool) -> None:
        if not self._check_object(sampler, WebGLSampler, "sampler"):
            return
        p = V.to_int(pname)
        if p not in _PARAMS:
            self._error(E.INVALID_ENUM, f"{fn}: pname")
            return
        if p in _FLOAT_PARAMS:
            value: int | float = V.to_float(param) if is_float else float(V.to_int(param))
        else:
            f = V.to_float(param) if is_float else None
            value = int(f) if f is not None and math.isfinite(f) else V.to_int(param)
            if value not in _PARAMS[p]:  # type: ignore[operator]
                self._error(E.INVALID_ENUM, f"{fn}: param")
                return
        sampler._params[p] = value

    def samplerParameteri(self: Any, sampler: WebGLSampler, pname: int, param: int) -> None:
        self._sampler_param("samplerParameteri", sampler, pname, param, False)

    def samplerParameterf(self: Any, sampler: WebGLSampler, pname: int, param: float) -> None:
        self._sampler_param("samplerParameterf", sampler, pname, param, True)

    def getSamplerParameter(self: Any, sampler: WebGLSampler, pname: int) -> Any:
        if not self._check_object(sampler, WebGLSampler, "sampler"):
            return None
        p = V.to_int(pname)
        if p not in _PARAMS:
            self._error(E.INVALID_ENUM, "getSamplerParameter: pname")
            return None
        value = sampler._params[p]
        return float(value) if p in _FLOAT_PARAMS else int(value)

    def _sampled_texture(self: Any, tex: Any, unit: int) -> Any:
        """What a draw samples on ``unit``: the texture seen through its level range
        (TEXTURE_BASE_LEVEL / MAX_LEVEL, ES 3.0.6 section 3.8.10: the base level is level 0
        of the snapshot) and the bound sampler's parameters."""
        sampler = self._units2.samplers[unit]
        if tex is None or (sampler is None and tex._base_level == 0 and tex._max_level >= 1000):
            return tex
        view = copy.copy(tex)  # the texture's images with other parameters
        if tex._base_level or tex._max_level < 1000:
            base, top = tex._base_level, tex._max_level
            if tex._immutable_levels:  # clamped to the levels texStorage made
                base = min(base, tex._immutable_levels - 1)
                top = min(max(top, base), tex._immutable_levels - 1)
            view._faces = [{k - base: lv for k, lv in face.items() if base <= k <= top}
                           for face in tex._faces]
        if sampler is not None:
            params = sampler._params
            view._min_filter = params[E.TEXTURE_MIN_FILTER]
            view._mag_filter = params[E.TEXTURE_MAG_FILTER]
            view._wrap_s = params[E.TEXTURE_WRAP_S]
            view._wrap_t = params[E.TEXTURE_WRAP_T]
        return view
