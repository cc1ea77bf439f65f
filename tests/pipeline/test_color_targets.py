"""pipeline/color_targets.py at the renderer seam: stores per attachment format (float32,
binary16, sRGB), colour masks on float and sRGB attachments, clears of several draw buffers,
and which draw buffers a shader's outputs reach."""

from __future__ import annotations

import numpy as np

from pywebgl.glsl.interface import FragmentOutput
from pywebgl.pipeline import color_targets as CT
from pywebgl.pipeline.fragment_ops import TargetViews
from pywebgl.renderer import ClearRequest, ColorAttachment, FixedFunctionState, RenderTarget


def target(*atts: ColorAttachment | None, size: int = 2) -> RenderTarget:
    first = atts[0]
    return RenderTarget(size, size, first.data if first else None, None, None,
                        color_format=first.format if first else "RGBA8", is_default=False,
                        draw_buffers=list(atts))


def att(fmt: str, size: int = 2) -> ColorAttachment:
    dtype = np.uint8 if fmt in ("RGBA8", "SRGB8_ALPHA8") else np.float32
    return ColorAttachment(np.zeros((size, size, 4), dtype), fmt)


def test_store_float_formats():
    c = np.float32([[0.1, -7.0, 1e6, 0.3]])
    assert CT.store_float(c, "RGBA32F").tolist() == c.tolist()
    assert CT.store_float(c, "RGBA16F").tolist() == [[0.0999755859375, -7.0, float("inf"),
                                                      0.300048828125]]
    assert CT.store_float(c, "RGB32F")[0, 3] == 1.0


def test_srgb_bytes_round_trip_within_a_step():
    b = np.arange(256, dtype=np.uint8)
    rgba = np.stack([b, b, b, b], axis=1)
    assert np.array_equal(CT.encode_srgb(CT.decode_srgb(rgba)), rgba)


def test_write_outputs_per_format_with_a_colour_mask():
    t = target(att("RGBA8"), att("RGBA32F"), None, att("SRGB8_ALPHA8"))
    views = TargetViews(t)
    assert views.multi
    state = FixedFunctionState(color_mask=(True, False, True, True))
    pix = np.array([0, 3])
    color = np.float32([[[0.5, 0.5, 2.0, 1.0]] * 4, [[0.25, 0.75, -1.0, 0.5]] * 4])
    t.draw_buffers[1].data[...] = 9.0
    CT.write_outputs(views, state, pix, np.zeros(2, np.int64), color)
    flat = [a.data.reshape(-1, 4) for a in (t.draw_buffers[0], t.draw_buffers[1],
                                            t.draw_buffers[3])]
    assert flat[0][0].tolist() == [128, 0, 255, 255]  # clamped, green masked
    assert flat[1][0].tolist() == [0.5, 9.0, 2.0, 1.0]  # unclamped, green kept
    assert flat[1][3].tolist() == [0.25, 9.0, -1.0, 0.5]
    assert flat[1][1].tolist() == [9.0] * 4  # not written
    assert flat[2][3].tolist() == [137, 0, 0, 128]  # sRGB(0.25) = 137, blue clamped to 0


def test_clear_writes_every_draw_buffer_in_its_format():
    t = target(att("RGBA8"), None, att("RGBA16F"))
    req = ClearRequest(color=(1.0, 0.5, 0.0, 1.0), depth=None, stencil=None,
                       color_unclamped=(3.0, 0.5, -2.0, 1.0))
    CT.clear(t, req)
    assert (t.draw_buffers[0].data == [255, 128, 0, 255]).all()
    assert (t.draw_buffers[2].data == [3.0, 0.5, -2.0, 1.0]).all()


def test_stack_outputs_broadcast_and_data():
    t = target(att("RGBA8"), att("RGBA8"), att("RGBA8"))
    color = np.float32([[1, 0, 0, 1]] * 3)
    out = FragmentOutput(color, np.ones(3, bool))
    assert CT.stack_outputs(out, t, frag_outputs=1).shape == (3, 1, 4)  # draw buffer 0 only
    assert CT.stack_outputs(out, t, frag_outputs=8).shape == (3, 3, 4)  # broadcast
    data = [np.full((3, 4), i, np.float32) for i in range(8)]
    stacked = CT.stack_outputs(FragmentOutput(color, np.ones(3, bool), data), t, 8)
    assert stacked.shape == (3, 3, 4) and stacked[0, :, 0].tolist() == [0.0, 1.0, 2.0]
