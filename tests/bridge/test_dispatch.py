"""The bridge's Python side without Node: decode a request frame, run the calls on real
pywebgl contexts, encode the results (pywebgl/bridge/wire.py, dispatch.py)."""

from __future__ import annotations

import io
import json

import numpy as np
import pytest

from pywebgl.bridge import wire
from pywebgl.bridge.dispatch import (
    OP_CREATE,
    OP_DESTROY,
    OP_PRESENT,
    OP_READ_CANVAS,
    OP_RELEASE,
    OP_RESIZE,
    OP_SELECT,
    Session,
)
from pywebgl.webgl import enums as E

KIND_U8, KIND_F32, KIND_DATAVIEW = 2, 8, 12


class Client:
    """Speaks the wire format as node/lib/bridge.js does, straight to a Session."""

    def __init__(self) -> None:
        self.log = io.StringIO()
        self.session = Session(log=self.log)
        self.index = {(op.name, op.overload): op.index for op in self.session.table.operations}
        self.next_id = 1

    def op(self, name: str, overload: int = 0) -> int:
        return self.index[(name, overload)]

    def send(self, calls: list, blobs: list | None = None, reply: bool = True) -> tuple[dict, list]:
        frame = wire.encode_request(int(reply), json.dumps(calls), blobs or [])
        flags, text, parsed = wire.split_request(memoryview(frame)[4:])
        out_text, out_blobs = self.session.run(json.loads(text), parsed, bool(flags & 1))
        body = b"".join(wire.encode_reply(out_text, out_blobs))
        text2, blobs2 = wire.decode_reply(body[4:])
        return json.loads(text2), blobs2

    def context(self, width: int = 4, height: int = 4, attrs: dict | None = None) -> int:
        cid = self.next_id
        self.next_id += 1
        reply, _ = self.send([OP_SELECT, cid, OP_CREATE, cid, width, height, attrs or {}])
        assert reply["r"]["w"] == width
        return cid


@pytest.fixture
def client() -> Client:
    return Client()


def test_a_batch_runs_in_order_and_the_last_call_answers(client: Client):
    cid = client.context()
    reply, _ = client.send([
        OP_SELECT, cid,
        client.op("enable"), 0x1234,                     # INVALID_ENUM, queued
        client.op("clearColor"), 0.5, 0, 0, 1,
        client.op("getError"),
    ])  # fmt: skip
    assert reply == {"r": E.INVALID_ENUM}
    reply, blobs = client.send([client.op("getParameter"), E.COLOR_CLEAR_VALUE])
    assert reply["r"] == {"ta": "Float32Array", "b": 0}
    assert np.frombuffer(blobs[0], np.float32).tolist() == [0.5, 0, 0, 1]


def test_objects_use_the_ids_javascript_chose(client: Client):
    cid = client.context()
    client.send([OP_SELECT, cid, client.op("createBuffer"), 77,
                 client.op("bindBuffer"), E.ARRAY_BUFFER, 77], reply=False)
    reply, _ = client.send([client.op("getParameter"), E.ARRAY_BUFFER_BINDING])
    assert reply["r"] == {"o": 77, "c": "WebGLBuffer"}
    reply, _ = client.send([client.op("isBuffer"), 77])
    assert reply["r"] is True
    # a released id is forgotten; the still-bound object comes back under a new id
    client.send([OP_RELEASE, [77]], reply=False)
    reply, _ = client.send([client.op("getParameter"), E.ARRAY_BUFFER_BINDING])
    assert reply["r"]["c"] == "WebGLBuffer" and reply["r"]["o"] < 0


def test_bulk_data_travels_as_blobs_of_its_javascript_type(client: Client):
    cid = client.context(2, 2)
    data = np.arange(6, dtype=np.float32).tobytes()
    client.send([OP_SELECT, cid, client.op("createBuffer"), 5,
                 client.op("bindBuffer"), E.ARRAY_BUFFER, 5,
                 client.op("bufferData", 1), E.ARRAY_BUFFER, 0, E.STATIC_DRAW],
                [(KIND_F32, data)], reply=False)  # fmt: skip
    reply, _ = client.send([client.op("getBufferParameter"), E.ARRAY_BUFFER, E.BUFFER_SIZE])
    assert reply["r"] == 24
    # texImage2D pixels must be a Uint8Array for UNSIGNED_BYTE: a DataView is not
    client.send([client.op("createTexture"), 6, client.op("bindTexture"), E.TEXTURE_2D, 6,
                 client.op("texImage2D", 0), E.TEXTURE_2D, 0, E.RGBA, 1, 1, 0, E.RGBA,
                 E.UNSIGNED_BYTE, 0], [(KIND_DATAVIEW, bytes(4))], reply=False)  # fmt: skip
    reply, _ = client.send([client.op("getError")])
    assert reply["r"] == E.INVALID_OPERATION


def test_read_pixels_returns_the_filled_bytes(client: Client):
    cid = client.context(2, 2)
    reply, blobs = client.send([
        OP_SELECT, cid,
        client.op("clearColor"), 0, 1, 0, 1,
        client.op("clear"), E.COLOR_BUFFER_BIT,
        client.op("readPixels"), 0, 0, 2, 1, E.RGBA, E.UNSIGNED_BYTE, 0,
    ], [(KIND_U8, bytes(8))])  # fmt: skip
    assert reply["r"] == {"px": 0}
    assert list(blobs[0]) == [0, 255, 0, 255] * 2
    reply, _ = client.send([client.op("readPixels"), 0, 0, 1, 1, E.RGBA, E.UNSIGNED_BYTE, None,
                            client.op("getError")])
    assert reply["r"] == E.INVALID_VALUE  # null destination (WebGL 1.0 section 5.14.12)


def test_present_composites_the_canvas_and_clears_unless_preserved(client: Client):
    # -11 is the window compositing after an animation frame (WebGL 1.0 section 2.2); -7
    # then reads the drawing buffer as an image source does
    cleared, kept = client.context(1, 1), client.context(1, 1, {"preserveDrawingBuffer": True})
    for cid in (cleared, kept):
        client.send([OP_SELECT, cid, client.op("clearColor"), 0, 1, 0, 1,
                     client.op("clear"), E.COLOR_BUFFER_BIT,
                     client.op("enable"), E.SCISSOR_TEST, client.op("scissor"), 0, 0, 0, 0,
                     OP_PRESENT], reply=False)  # the composite's clear ignores the scissor
    for cid, want in ((cleared, [0, 0, 0, 0]), (kept, [0, 255, 0, 255])):
        reply, blobs = client.send([OP_SELECT, cid, OP_READ_CANVAS])
        assert list(blobs[reply["r"]["px"]]) == want
    reply, _ = client.send([OP_SELECT, cleared, client.op("getError")])
    assert reply["r"] == E.NO_ERROR


def test_results_are_encoded_by_type(client: Client):
    cid = client.context()
    client.send([OP_SELECT, cid], reply=False)
    r = lambda *call: client.send(list(call))[0]["r"]  # noqa: E731
    assert r(client.op("getParameter"), E.COLOR_WRITEMASK) == [True, True, True, True]
    assert r(client.op("getParameter"), E.VERSION).startswith("WebGL 1.0")
    assert r(client.op("getShaderPrecisionFormat"), E.FRAGMENT_SHADER, E.HIGH_FLOAT) == {
        "spf": [127, 127, 23]}
    attrs = r(client.op("getContextAttributes"))
    assert attrs["antialias"] is False and attrs["alpha"] is True
    ext = r(client.op("getExtension"), "OES_standard_derivatives")
    assert ext["c"] == "OES_standard_derivatives"
    assert ext["k"] == {"FRAGMENT_SHADER_DERIVATIVE_HINT_OES": E.FRAGMENT_SHADER_DERIVATIVE_HINT_OES}
    assert r(client.op("getExtension"), "OES_standard_derivatives")["o"] == ext["o"]
    assert client.session.encode(float("nan"), []) == {"f": "NaN"}
    assert client.session.encode(float("-inf"), []) == {"f": "-Infinity"}


def test_type_errors_are_thrown_only_for_the_answered_call(client: Client):
    cid = client.context()
    reply, _ = client.send([OP_SELECT, cid, client.op("compileShader"), None])
    assert reply["t"][0] == "TypeError" and "compileShader" in reply["t"][1]
    # the same error in a queued call is logged on one line and the batch carries on
    reply, _ = client.send([client.op("compileShader"), None,
                            client.op("enable"), 0x1234, client.op("getError")])
    assert reply == {"r": E.INVALID_ENUM}
    assert client.log.getvalue().count("\n") == 1
    assert client.log.getvalue().startswith("pywebgl.bridge: compileShader: TypeError")


def test_resize_destroy_and_calls_to_a_destroyed_context(client: Client):
    cid = client.context(4, 4)
    reply, _ = client.send([OP_SELECT, cid, OP_RESIZE, 8, 2])
    assert reply["r"] == {"w": 8, "h": 2}
    reply, _ = client.send([OP_DESTROY, client.op("enable"), E.BLEND, client.op("isEnabled"), E.BLEND])
    assert reply["r"] is None and client.log.getvalue() == ""


def test_context_loss_is_reported_once(client: Client):
    cid = client.context()
    ctx = client.session.contexts[cid]
    ctx.isContextLost = lambda: True  # as pywebgl's own loss (WEBGL_lose_context) would say
    reply, _ = client.send([OP_SELECT, cid, client.op("getError")])
    assert reply["l"] == [cid]
    reply, _ = client.send([client.op("getError")])
    assert "l" not in reply


def test_malformed_requests_are_wire_errors(client: Client):
    with pytest.raises(wire.WireError):
        client.send([9999])
    with pytest.raises(wire.WireError):
        wire.split_request(memoryview(b"\x01\x00\x00\x00\xff\x00\x00\x00"))


def test_an_id_never_seen_is_another_contexts_object(client: Client):
    cid = client.context()
    reply, _ = client.send([OP_SELECT, cid, client.op("bindBuffer"), E.ARRAY_BUFFER, 4242,
                            client.op("getError")])
    assert reply["r"] == E.INVALID_OPERATION


def test_a_restored_context_is_reported(client: Client):
    cid = client.context()
    ctx = client.session.contexts[cid]
    ctx.isContextLost = lambda: True
    assert client.send([OP_SELECT, cid, client.op("getError")])[0]["l"] == [cid]
    ctx.isContextLost = lambda: False  # WEBGL_lose_context.restoreContext()
    assert client.send([client.op("getError")])[0]["rs"] == [cid]


def test_calls_after_a_loss_in_the_same_batch_see_a_lost_context(client: Client):
    # WEBGL_lose_context.loseContext() swaps the Python context's class; the calls queued
    # behind it in the same batch must get the lost behaviour, not the live methods
    from pywebgl.bridge.dispatch import OP_EXT_CALL

    cid = client.context()
    reply, _ = client.send([OP_SELECT, cid, client.op("getExtension"), "WEBGL_lose_context"])
    assert reply["r"]["c"] == "WEBGL_lose_context"
    reply, _ = client.send([
        OP_SELECT, cid,
        OP_EXT_CALL, "WEBGL_lose_context", "loseContext", [],
        client.op("enable"), 0x1234,          # would be INVALID_ENUM on a live context
        client.op("getError"),
    ])  # fmt: skip
    assert reply["r"] == E.CONTEXT_LOST_WEBGL
    reply, _ = client.send([OP_SELECT, cid, client.op("getError")])
    assert reply["r"] == E.NO_ERROR        # the INVALID_ENUM never happened
    reply, _ = client.send([OP_SELECT, cid, client.op("isContextLost")])
    assert reply["r"] is True
