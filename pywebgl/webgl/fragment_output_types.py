"""A draw's fragment outputs must match the type of the draw buffers they write (WebGL 2.0
section 5.? "Fragment shader output types must match the color buffer", ES 3.0.6 section
4.2.1 leaves it undefined): an ``int``/``uint`` output (``layout(location = i) out uvec4``)
into a float or fixed-point buffer is INVALID_OPERATION, as in Chromium.

Integer colour attachments (RGBA8UI, R32I, ...) are not colour-renderable here yet (a
framebuffer with one is FRAMEBUFFER_INCOMPLETE_ATTACHMENT), so every draw buffer is float or
fixed-point and an integer output at a location with a draw buffer always fails.
"""

from __future__ import annotations

from typing import Any

from pywebgl.webgl import enums as E


class FragmentOutputTypeDrawAPI:
    def _prepare_draw(self: Any, fn: str, count: int, state: tuple | None = None) -> tuple | None:
        prepared = super()._prepare_draw(fn, count, state)  # type: ignore[misc]
        if prepared is None or count == 0:
            return prepared
        link, _, target, _ = prepared
        kinds = getattr(link.executable, "frag_output_kinds", None) or {}
        outputs = target.outputs()
        for loc, kind in sorted(kinds.items()):
            if kind in ("int", "uint") and loc < len(outputs) and outputs[loc] is not None:
                self._error(E.INVALID_OPERATION, f"{fn}: fragment output {loc} is {kind} but "
                            "its draw buffer is not an integer buffer")
                return None
        return prepared
