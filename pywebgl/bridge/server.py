"""The bridge's serving loop: read request frames from one FIFO, answer on the other.

Open order (both sides, so neither blocks forever): the request FIFO first (Python reads,
Node writes), then the reply FIFO (Python writes, Node reads).  Python greets with one reply
frame (``{"hello": ...}``: protocol version and the IDL table's digest) and then answers
every request that asks for a reply.  End of file on the request FIFO (Node exited) ends
the loop; so does a broken reply pipe.
"""

from __future__ import annotations

import fcntl
import json
import os
import sys
from typing import BinaryIO

from pywebgl.bridge import wire
from pywebgl.bridge.dispatch import Session

PROTOCOL = 1
_F_SETPIPE_SZ = 1031  # Linux fcntl: grow the pipe buffer (fewer context switches for bulk data)
PIPE_SIZE = 1 << 20


def _grow_pipe(fd: int) -> None:
    try:
        fcntl.fcntl(fd, _F_SETPIPE_SZ, PIPE_SIZE)
    except OSError:
        pass  # not Linux, or above /proc/sys/fs/pipe-max-size: the default size works too


def _read_exact(stream: BinaryIO, size: int) -> memoryview | None:
    buf = bytearray(size)
    view = memoryview(buf)
    got = 0
    while got < size:
        n = stream.readinto(view[got:])
        if not n:
            return None
        got += n
    return view


def _write_all(fd: int, parts: list[bytes]) -> None:
    data = b"".join(parts) if len(parts) > 1 and sum(map(len, parts)) < 65536 else None
    if data is not None:
        parts = [data]
    for part in parts:
        view = memoryview(part)
        while view:
            n = os.write(fd, view)
            view = view[n:]


def serve(request_path: str, reply_path: str, session: Session | None = None) -> int:
    session = session or Session()
    with open(request_path, "rb", buffering=1 << 16) as requests:
        _grow_pipe(requests.fileno())
        reply_fd = os.open(reply_path, os.O_WRONLY)
        _grow_pipe(reply_fd)
        try:
            hello = {
                "hello": {
                    "protocol": PROTOCOL,
                    "idl": session.table.sha256,
                    "ext": session.ext_calls.table.sha256,
                }
            }
            _write_all(reply_fd, wire.encode_reply(json.dumps(hello), []))
            while True:
                header = requests.read(4)
                if len(header) < 4:
                    return 0
                payload = _read_exact(requests, wire.U32.unpack(header)[0])
                if payload is None:
                    return 0
                flags, text, blobs = wire.split_request(payload)
                calls = json.loads(text)
                reply = session.run(calls, blobs, bool(flags & wire.FLAG_REPLY))
                if flags & wire.FLAG_REPLY:
                    _write_all(reply_fd, wire.encode_reply(*reply))
        except BrokenPipeError:
            return 0
        except (wire.WireError, ValueError) as exc:
            print(f"pywebgl.bridge: error: malformed request: {exc}", file=sys.stderr)
            return 2
        finally:
            os.close(reply_fd)
