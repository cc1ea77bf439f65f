"""Asset loading for the lessons: pywebgl's own generated assets, or the original files.

``AssetSource()`` answers every name the lessons load from :mod:`pywebgl.lessons.builtin`
(procedurally generated, deterministic, cached per process).  ``AssetSource(directory)`` loads
files of those names from a directory instead (``pywebgl render --assets DIR``), the way a page
would fetch them: images decoded by Pillow (GIF, JPEG, PNG; also BMP and WebP) and returned as
RGBA, text and JSON read as UTF-8.

Every failure — a missing file, an undecodable image, invalid UTF-8 or JSON, an absurd size — is
an :class:`AssetError` whose message names the file and says what is wrong.
"""

from __future__ import annotations

import io
import json as _json
import os
import warnings
from pathlib import Path, PurePosixPath, PureWindowsPath
from typing import Any

import numpy as np
from PIL import Image, ImageOps, UnidentifiedImageError

from pywebgl.lessons import builtin

__all__ = [
    "AssetError",
    "AssetSource",
    "IMAGE_FORMATS",
    "MAX_FILE_BYTES",
    "MAX_IMAGE_SIDE",
    "decode_image_bytes",
    "write_builtin_assets",
]

#: Files larger than this are refused before reading (64 MiB).
MAX_FILE_BYTES = 64 * 1024 * 1024
#: Images wider or taller than this are refused before decoding.
MAX_IMAGE_SIDE = 16384
#: Pillow formats accepted for images (the ones browsers decode for <img>).
IMAGE_FORMATS = ("GIF", "JPEG", "PNG", "BMP", "WEBP")


class AssetError(Exception):
    """An asset could not be found or loaded; the message names the file and the problem.

    ``name`` is the asset name asked for and ``path`` the file involved (None for built-ins or
    when no file was found)."""

    def __init__(self, message: str, *, name: str | None = None, path: Path | None = None):
        super().__init__(message)
        self.name = name
        self.path = path


class AssetSource:
    """Where a lesson's textures, models and world come from.

    ``directory=None`` gives pywebgl's built-in generated assets; otherwise files are loaded by
    name from ``directory``.  ``alternatives`` are further names tried in order when ``name`` is
    absent (lessons 12, 13 and 16 ask for "moon-small.gif", then "moon.gif")."""

    def __init__(self, directory: str | os.PathLike[str] | None = None) -> None:
        if directory is None:
            self.directory: Path | None = None
            return
        if not isinstance(directory, (str, os.PathLike)):
            kind = type(directory).__name__
            raise TypeError(f"asset directory must be a path or None, not {kind}")
        path = Path(directory)
        if not path.is_dir():
            what = "does not exist" if not path.exists() else "is not a directory"
            raise AssetError(f"asset directory {str(path)!r} {what}", path=path)
        self.directory = path

    def __repr__(self) -> str:
        where = "built-in" if self.directory is None else repr(str(self.directory))
        return f"AssetSource({where})"

    # -- public API ----------------------------------------------------------------------------
    def image(self, name: str, *alternatives: str) -> Image.Image:
        """The image ``name`` (or the first alternative present) as a new RGBA PIL image."""
        if self.directory is None:
            found = self._builtin(name, alternatives, "image")
            data = builtin.generate(found)
            assert isinstance(data, np.ndarray)
            h, w = data.shape[:2]
            return Image.frombytes("RGBA", (w, h), data.tobytes())
        path, found = self._find(name, alternatives)
        return _decode_image(_read_bytes(path, found), path, found)

    def text(self, name: str, *alternatives: str) -> str:
        """The text of ``name`` (or the first alternative present), decoded as UTF-8."""
        if self.directory is None:
            found = self._builtin(name, alternatives, "text")
            data = builtin.generate(found)
            assert isinstance(data, str)
            return data
        path, found = self._find(name, alternatives)
        return _decode_text(_read_bytes(path, found), path, found)

    def json(self, name: str, *alternatives: str) -> Any:
        """The parsed JSON document ``name`` (or the first alternative present); a fresh object
        each call."""
        if self.directory is None:
            found = self._builtin(name, alternatives, "json")
            data = builtin.generate(found)
            assert isinstance(data, str)
            return _parse_json(data, None, found)
        path, found = self._find(name, alternatives)
        return _parse_json(_decode_text(_read_bytes(path, found), path, found), path, found)

    def names(self) -> list[str]:
        """Asset names available: the built-in ones, or the regular files in the directory."""
        if self.directory is None:
            return builtin.names()
        try:
            return sorted(p.name for p in self.directory.iterdir() if p.is_file())
        except OSError as exc:
            raise AssetError(
                f"cannot list asset directory {str(self.directory)!r}: {exc.strerror or exc}",
                path=self.directory,
            ) from None

    # -- lookup --------------------------------------------------------------------------------
    def _builtin(self, name: str, alternatives: tuple[str, ...], want: str) -> str:
        candidates = _check_names(name, alternatives)
        for candidate in candidates:
            kind = builtin.kind(candidate)
            if kind is None:
                continue
            if want == "image" and kind != "image":
                raise AssetError(f"built-in asset {candidate!r} is {kind}, not an image",
                                 name=candidate)
            if want != "image" and kind == "image":
                raise AssetError(f"built-in asset {candidate!r} is an image, not {want}",
                                 name=candidate)
            return candidate
        tried = _tried(candidates)
        raise AssetError(
            f"no built-in asset named {name!r}{tried}; built-in assets are: "
            + ", ".join(builtin.names()),
            name=name,
        )

    def _find(self, name: str, alternatives: tuple[str, ...]) -> tuple[Path, str]:
        assert self.directory is not None
        candidates = _check_names(name, alternatives)
        for candidate in candidates:
            path = self.directory / candidate
            if path.is_file():
                return path, candidate
        raise AssetError(
            f"asset {name!r} not found in {str(self.directory)!r}{_tried(candidates)}",
            name=name,
        )


# --------------------------------------------------------------------------------------------
# helpers


def _check_names(name: Any, alternatives: tuple[Any, ...]) -> list[str]:
    names = [name, *alternatives]
    for n in names:
        if not isinstance(n, str):
            raise TypeError(f"asset name must be a str, not {type(n).__name__}")
        bad = (
            not n
            or "\x00" in n
            or PurePosixPath(n).is_absolute()
            or PureWindowsPath(n).is_absolute()
            or ".." in PurePosixPath(n.replace("\\", "/")).parts
        )
        if bad:
            raise AssetError(f"invalid asset name {n!r} (expected a file name inside the asset "
                             "directory)", name=n)
    return names


def _tried(candidates: list[str]) -> str:
    if len(candidates) == 1:
        return ""
    return " (also tried " + ", ".join(repr(c) for c in candidates[1:]) + ")"


def _read_bytes(path: Path, name: str) -> bytes:
    try:
        size = path.stat().st_size
        if size > MAX_FILE_BYTES:
            raise AssetError(
                f"asset file {str(path)!r} is too large ({size} bytes; the limit is "
                f"{MAX_FILE_BYTES} bytes)",
                name=name,
                path=path,
            )
        with open(path, "rb") as f:
            data = f.read(MAX_FILE_BYTES + 1)
    except OSError as exc:
        raise AssetError(f"cannot read asset file {str(path)!r}: {exc.strerror or exc}",
                         name=name, path=path) from None
    if len(data) > MAX_FILE_BYTES:  # grew while we read it
        raise AssetError(f"asset file {str(path)!r} is too large (over {MAX_FILE_BYTES} bytes)",
                         name=name, path=path)
    return data


def decode_image_bytes(data: bytes, name: str = "image") -> Image.Image:
    """Decode an image file's bytes exactly as the lessons' asset files are decoded (first
    frame, RGBA, transparent GIF pixels as (0, 0, 0, 0), the same limits); ``name`` is used
    in the :class:`AssetError` messages."""
    return _decode_image(data, Path(name), name)


def _decode_image(data: bytes, path: Path, name: str) -> Image.Image:
    where = repr(str(path))
    if not data:
        raise AssetError(f"image file {where} is empty", name=name, path=path)
    try:
        with warnings.catch_warnings():
            # our own size limit applies; Pillow's bomb warning would only be noise
            warnings.simplefilter("ignore", Image.DecompressionBombWarning)
            im = Image.open(io.BytesIO(data), formats=IMAGE_FORMATS)
            w, h = im.size
            if w <= 0 or h <= 0:
                raise AssetError(f"image file {where} has an empty size {w}x{h}",
                                 name=name, path=path)
            if w > MAX_IMAGE_SIDE or h > MAX_IMAGE_SIDE:
                raise AssetError(
                    f"image file {where} is {w}x{h} pixels; the limit is {MAX_IMAGE_SIDE} per side",
                    name=name, path=path,
                )
            fmt = im.format
            im.seek(0)  # first frame of an animation, as WebGL uploads
            im.load()
            # browsers show (and upload) a photo as its EXIF Orientation tag turns it
            # (CSS image-orientation: from-image)
            rgba = _to_rgba(ImageOps.exif_transpose(im) or im)
    except AssetError:
        raise
    except Image.DecompressionBombError:
        raise AssetError(f"image file {where} is too large to decode", name=name,
                         path=path) from None
    except UnidentifiedImageError:
        raise AssetError(
            f"image file {where} is not a recognised image (expected one of "
            + ", ".join(IMAGE_FORMATS) + ")",
            name=name, path=path,
        ) from None
    except (OSError, ValueError, SyntaxError, EOFError, IndexError, TypeError,
            MemoryError) as exc:
        # Pillow reports truncated or corrupt data with any of these
        raise AssetError(f"image file {where} is corrupt or truncated: {exc}", name=name,
                         path=path) from None
    if fmt == "GIF":
        # a browser's GIF decoder yields transparent pixels as (0, 0, 0, 0)
        arr = np.asarray(rgba)
        clear = arr[..., 3] == 0
        if clear.any():
            arr = arr.copy()
            arr[clear] = 0
            rgba = Image.fromarray(arr, "RGBA")
    return rgba


def _to_rgba(im: Image.Image) -> Image.Image:
    """Convert any decoded mode to 8-bit RGBA (palette transparency becomes alpha)."""
    if im.mode in ("I;16", "I;16L", "I;16B", "I;16N", "I"):
        # 16-bit grey: scale to 8 bits (Pillow's own conversion clips instead of scaling)
        v = np.asarray(im).astype(np.int64)
        v = np.clip((v * 255 + 32767) // 65535, 0, 255).astype(np.uint8)
        im = Image.fromarray(v, "L")
    return im.convert("RGBA")


def _decode_text(data: bytes, path: Path, name: str) -> str:
    try:
        return data.decode("utf-8-sig")  # a leading byte-order mark is dropped, as browsers do
    except UnicodeDecodeError as exc:
        raise AssetError(
            f"asset file {str(path)!r} is not valid UTF-8 text (bad byte at offset {exc.start})",
            name=name, path=path,
        ) from None


def _reject_constant(token: str) -> Any:
    raise ValueError(f"{token} is not valid JSON")


def _parse_json(text: str, path: Path | None, name: str) -> Any:
    where = f"built-in asset {name!r}" if path is None else f"JSON file {str(path)!r}"
    try:
        return _json.loads(text, parse_constant=_reject_constant)
    except _json.JSONDecodeError as exc:
        raise AssetError(
            f"{where} is not valid JSON: {exc.msg} at line {exc.lineno} column {exc.colno}",
            name=name, path=path,
        ) from None
    except (ValueError, RecursionError) as exc:
        raise AssetError(f"{where} is not valid JSON: {exc}", name=name, path=path) from None


def write_builtin_assets(directory: str | os.PathLike[str]) -> list[Path]:
    """Write every built-in asset to ``directory`` as a file of its name (GIF/JPEG images through
    Pillow, so the GIFs are palette-quantised and the JPEGs lossy like real files); returns the
    paths written.  Useful for inspecting the assets or editing them for ``--assets``."""
    out_dir = Path(directory)
    out_dir.mkdir(parents=True, exist_ok=True)
    from pywebgl import atomic

    written = []
    source = AssetSource()
    for name in builtin.names():
        path = out_dir / name
        kind = builtin.kind(name)
        if kind == "image":
            im = source.image(name)
            if name.lower().endswith((".jpg", ".jpeg")):
                atomic.save_image(im.convert("RGB"), path, "JPEG", quality=95)
            elif name.lower().endswith(".gif"):
                atomic.save_image(im.convert("RGB"), path, "GIF")
            else:
                atomic.save_image(im, path)
        else:
            atomic.write_text(path, source.text(name))
        written.append(path)
    return written
