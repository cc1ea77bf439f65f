"""Implementation limits of pywebgl's WebGL 1.0 context.

One table that the API layer (getParameter), the GLSL compiler/linker (resource limits,
``gl_Max*`` built-in constants) and the pipeline agree on.  Values are at least the
WebGL 1.0 / OpenGL ES 2.0 minimums (ES 2.0.25 spec, table 6.18-6.20) and close to what
Chromium on SwiftShader reports, so lesson code behaves the same.
"""

from __future__ import annotations

MAX_VERTEX_ATTRIBS = 16
MAX_VERTEX_UNIFORM_VECTORS = 256
MAX_FRAGMENT_UNIFORM_VECTORS = 224
MAX_VARYING_VECTORS = 15
MAX_VERTEX_TEXTURE_IMAGE_UNITS = 16
MAX_TEXTURE_IMAGE_UNITS = 16
MAX_COMBINED_TEXTURE_IMAGE_UNITS = 32
MAX_TEXTURE_SIZE = 8192
MAX_CUBE_MAP_TEXTURE_SIZE = 8192
MAX_RENDERBUFFER_SIZE = 8192
MAX_VIEWPORT_DIMS = (8192, 8192)
ALIASED_POINT_SIZE_RANGE = (1.0, 1023.0)  # as Chromium (ANGLE/SwiftShader) reports
ALIASED_LINE_WIDTH_RANGE = (1.0, 1.0)
SUBPIXEL_BITS = 4  # window x/y snapped to 1/16 pixel before edge tests (SwiftShader's precision)
# Vertices (or indices, or the highest index + 1) one draw may process: the pipeline holds
# about 250 bytes per vertex, so 4M vertices is ~1 GiB; a larger draw is OUT_OF_MEMORY
# (ES 2.0.25 section 2.5) instead of exhausting RAM.  Enabled arrays do not bound a draw by
# themselves: a 1 GiB buffer of one-byte attributes would allow 2**30 vertices.
MAX_DRAW_COUNT = 1 << 22
# Bytes of buffer, texture and renderbuffer storage one context may hold (the drawing buffer
# aside, which MAX_VIEWPORT_DIMS bounds): a larger request is OUT_OF_MEMORY, as on a GPU
# whose memory is full (ES 2.0.25 section 2.5), instead of exhausting the host's RAM.
MAX_RESOURCE_BYTES = 1 << 30

# GLSL ES 1.00 (WebGL section 6): identifier length and the compiler's own safety limits.
MAX_IDENTIFIER_LENGTH = 256
# Every limit below fails the compile with an info-log line giving line and column
# ("ERROR: 0:LINE:COL: 'token' : ..."), never a RecursionError or an unbounded run.
MAX_SOURCE_BYTES = 4 * 1024 * 1024
MAX_TOKENS = 1 << 16  # tokens reaching the parser (before or after macro expansion)
MAX_NESTING_DEPTH = 256  # parser/checker recursion bound; deeper input gets an error log
MAX_MACRO_EXPANSION_TOKENS = 500_000  # tokens all macro substitutions of one shader produce
MAX_MACRO_DEPTH = 64  # macro arguments nested in macro arguments

VENDOR = "pywebgl"
RENDERER = "pywebgl software rasterizer (NumPy)"
VERSION = "WebGL 1.0 (pywebgl)"
SHADING_LANGUAGE_VERSION = "WebGL GLSL ES 1.0 (pywebgl)"


# WEBGL_draw_buffers: colour attachment points and fragment outputs (SwiftShader's 8; the
# extension requires at least 4, and MAX_COLOR_ATTACHMENTS >= MAX_DRAW_BUFFERS).
MAX_DRAW_BUFFERS = 8
MAX_COLOR_ATTACHMENTS = 8


# -- WebGL 2.0 / OpenGL ES 3.0 (ES 3.0.6 tables 6.28-6.33) -----------------------------------
# The limits WebGL 2 contexts add.  Where the compiler or the pipeline enforces a limit the
# WebGL 1 names above stay the source (ES 3.0 keeps them: MAX_*_UNIFORM_VECTORS are the
# components / 4, MAX_VARYING_COMPONENTS = 4 * MAX_VARYING_VECTORS); the others are what
# headless Chromium (ANGLE on SwiftShader) reports, probed into tests/webgl2/data.
WEBGL2_VERSION = "WebGL 2.0 (pywebgl)"
WEBGL2_SHADING_LANGUAGE_VERSION = "WebGL GLSL ES 3.00 (pywebgl)"
MAX_3D_TEXTURE_SIZE = 2048
MAX_ARRAY_TEXTURE_LAYERS = 2048
MAX_ELEMENT_INDEX = (1 << 30) - 1  # Chromium's 1073741823
MAX_ELEMENTS_VERTICES = (1 << 31) - 1
MAX_ELEMENTS_INDICES = (1 << 31) - 1
MAX_TEXTURE_LOD_BIAS = 15.0
MIN_PROGRAM_TEXEL_OFFSET = -8
MAX_PROGRAM_TEXEL_OFFSET = 7
MAX_VERTEX_UNIFORM_COMPONENTS = 4 * MAX_VERTEX_UNIFORM_VECTORS
MAX_FRAGMENT_UNIFORM_COMPONENTS = 4 * MAX_FRAGMENT_UNIFORM_VECTORS
MAX_VARYING_COMPONENTS = 4 * MAX_VARYING_VECTORS
MAX_VERTEX_OUTPUT_COMPONENTS = 64  # ES 3.0 minimum (Chromium 128 with 31 varying vectors)
MAX_FRAGMENT_INPUT_COMPONENTS = 60  # ES 3.0 minimum: MAX_VARYING_COMPONENTS
MAX_VERTEX_UNIFORM_BLOCKS = 14
MAX_FRAGMENT_UNIFORM_BLOCKS = 14
MAX_COMBINED_UNIFORM_BLOCKS = 28  # vertex + fragment (Chromium 60 counts other stages)
MAX_UNIFORM_BUFFER_BINDINGS = 72
MAX_UNIFORM_BLOCK_SIZE = 65536
UNIFORM_BUFFER_OFFSET_ALIGNMENT = 256
# ES 3.0.6 table 6.32: combined = blocks * block size / 4 + default-block components
MAX_COMBINED_VERTEX_UNIFORM_COMPONENTS = (
    MAX_VERTEX_UNIFORM_BLOCKS * MAX_UNIFORM_BLOCK_SIZE // 4 + MAX_VERTEX_UNIFORM_COMPONENTS
)
MAX_COMBINED_FRAGMENT_UNIFORM_COMPONENTS = (
    MAX_FRAGMENT_UNIFORM_BLOCKS * MAX_UNIFORM_BLOCK_SIZE // 4 + MAX_FRAGMENT_UNIFORM_COMPONENTS
)
MAX_TRANSFORM_FEEDBACK_INTERLEAVED_COMPONENTS = 128
MAX_TRANSFORM_FEEDBACK_SEPARATE_ATTRIBS = 4
MAX_TRANSFORM_FEEDBACK_SEPARATE_COMPONENTS = 4
MAX_SAMPLES = 4  # renderbufferStorageMultisample accepts up to 4 (stored single-sample)
MAX_SERVER_WAIT_TIMEOUT = 0
MAX_CLIENT_WAIT_TIMEOUT_WEBGL = 0  # clientWaitSync never blocks (WebGL 2.0 section 5.16)
