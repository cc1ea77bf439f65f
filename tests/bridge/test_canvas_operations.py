"""Bridge operations for the JavaScript windows' canvases: ``-13`` hands over the drawing
buffer and clears it (OffscreenCanvas ``transferToImageBitmap``), ``-12`` draws a 2D
canvas's text (``pywebgl.pages.text``)."""

from __future__ import annotations

import json

import numpy as np

from pywebgl.bridge.dispatch import OP_RASTERIZE_TEXT, OP_READ_CANVAS, OP_SELECT, OP_TRANSFER

from .test_dispatch import Client


def test_transfer_reads_the_drawing_buffer_then_clears_it_even_when_preserved() -> None:
    client = Client()
    cid = client.context(2, 2, {"preserveDrawingBuffer": True, "depth": True})
    reply, blobs = client.send([
        OP_SELECT, cid,
        client.op("clearColor"), 1, 1, 0, 1, client.op("clearDepth"), 0,
        client.op("clear"), 0x4100,  # COLOR_BUFFER_BIT | DEPTH_BUFFER_BIT
        OP_TRANSFER,
    ])  # fmt: skip
    assert (reply["r"]["w"], reply["r"]["h"]) == (2, 2)
    handed = np.frombuffer(blobs[reply["r"]["px"]], np.uint8).reshape(2, 2, 4)
    assert (handed == (255, 255, 0, 255)).all()
    reply, blobs = client.send([OP_SELECT, cid, OP_READ_CANVAS])
    assert not np.frombuffer(blobs[reply["r"]["px"]], np.uint8).any()
    reply, _ = client.send([OP_SELECT, cid, client.op("getParameter"), 0x0B73])  # DEPTH_CLEAR_VALUE
    assert reply["r"] == 0  # state is kept; only the buffers were reset
    reply, _ = client.send([OP_SELECT, cid, client.op("getError")])
    assert reply["r"] == 0


def test_text_comes_back_as_a_mask_with_its_metrics_or_an_error() -> None:
    client = Client()
    request = {"text": "Hi", "font": {"families": ["sans-serif"], "size": 20}}
    reply, blobs = client.send([OP_RASTERIZE_TEXT, json.dumps(request)])
    meta = reply["r"]
    mask = np.frombuffer(blobs[meta["px"]], np.uint8)
    assert mask.size == meta["w"] * meta["h"] and mask.max() == 255
    assert meta["metrics"]["width"] > 10 and meta["top"] < 0
    reply, _ = client.send([OP_RASTERIZE_TEXT, "[]"])
    assert reply["r"]["error"].startswith("cannot draw text")
