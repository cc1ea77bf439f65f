"""Extension calls on the wire (``-9, extension object id, method index, args...``,
``pywebgl/bridge/ext_calls.py``): decoded with the extension table and run on the very
extension object getExtension handed out."""

from __future__ import annotations

import numpy as np

from pywebgl.bridge.dispatch import OP_LOSS_PREVENTED, OP_SELECT, OP_TASK_BOUNDARY
from pywebgl.bridge.ext_calls import OP_EXT_METHOD
from pywebgl.webgl import enums as E
from pywebgl.webgl.extensions import table as ext_table

from .test_dispatch import Client

TABLE = ext_table.load()
INDEX = {f"{op.extension}.{op.name}": op.index for op in TABLE.operations}


def get_extension(client: Client, cid: int, name: str) -> dict:
    reply, _ = client.send([OP_SELECT, cid, client.op("getExtension"), name])
    return reply["r"]


def test_lose_and_restore_through_the_extension_object():
    client = Client()
    cid = client.context()
    ext = get_extension(client, cid, "WEBGL_lose_context")
    assert ext["c"] == "WEBGL_lose_context" and ext["o"] < 0
    lose = INDEX["WEBGL_lose_context.loseContext"]
    restore = INDEX["WEBGL_lose_context.restoreContext"]
    reply, _ = client.send([OP_SELECT, cid, OP_EXT_METHOD, ext["o"], lose, client.op("isContextLost")])
    assert reply["r"] is True and reply["l"] == [cid]
    reply, _ = client.send([OP_SELECT, cid, OP_EXT_METHOD, ext["o"], lose, client.op("getError")])
    assert reply["r"] == E.CONTEXT_LOST_WEBGL  # loseContext on a lost context: its error waits
    # without the page's preventDefault() on webglcontextlost, no restore (WebGL 1.0 5.15.3)
    reply, _ = client.send([OP_SELECT, cid, OP_EXT_METHOD, ext["o"], restore, client.op("getError")])
    assert reply["r"] == E.INVALID_OPERATION
    # with it, restoreContext() schedules the restore: still lost until the next task boundary
    reply, _ = client.send([OP_SELECT, cid, OP_LOSS_PREVENTED, OP_EXT_METHOD, ext["o"], restore,
                            client.op("isContextLost")])
    assert reply["r"] is True
    reply, _ = client.send([OP_SELECT, cid, OP_TASK_BOUNDARY, client.op("isContextLost")])
    assert reply["r"] is False and reply["rs"] == [cid]


def test_a_bad_extension_call_is_logged_and_the_batch_goes_on():
    client = Client()
    cid = client.context()
    ext = get_extension(client, cid, "OES_standard_derivatives")
    vao = INDEX["OES_vertex_array_object.bindVertexArrayOES"]  # not a method of that object
    reply, _ = client.send([
        OP_SELECT, cid, OP_EXT_METHOD, ext["o"], vao, None,
        client.op("clearColor"), 1, 0, 0, 1, client.op("getParameter"), E.COLOR_CLEAR_VALUE,
    ])  # fmt: skip
    assert reply["r"]["ta"] == "Float32Array"
    assert "OES_vertex_array_object.bindVertexArrayOES" in client.log.getvalue()
    assert np.frombuffer(_[0], np.float32).tolist() == [1, 0, 0, 1]
