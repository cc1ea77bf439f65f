"""pywebgl: WebGL 1.0 in Python and NumPy.

Layers (see each subpackage's docstring):
    webgl/     the API: Canvas, WebGLRenderingContext, objects, state, validation, errors
    glsl/      the GLSL ES 1.00 compiler: preprocess -> parse -> check -> NumPy code, link
    pipeline/  the software renderer: vertex fetch -> shade -> assemble -> clip -> raster
               -> fragment shade -> fragment ops -> framebuffer
    lessons/   the Learning WebGL lessons and their host
    viewer/    ``pywebgl serve``: lessons in a browser page
The seams between them are written down in ``glsl/interface.py`` and ``renderer.py``.
"""

from __future__ import annotations

__version__ = "0.1.0"

from pywebgl.webgl.canvas import Canvas  # noqa: E402
from pywebgl.webgl.context import WebGLRenderingContext  # noqa: E402
from pywebgl.webgl.context_webgl2 import WebGL2RenderingContext  # noqa: E402

__all__ = ["Canvas", "WebGL2RenderingContext", "WebGLRenderingContext", "__version__"]
