"""The extension table (``idl_extensions.json``, from the registry's IDL in ``extensions.idl``)
agrees with itself and with the Python extension classes: every constant and method the IDL
gives an extension pywebgl offers exists on its class with that value."""

from __future__ import annotations

import importlib.util
import inspect
from pathlib import Path

import pytest

from pywebgl.webgl import Canvas
from pywebgl.webgl.extensions import REGISTRY
from pywebgl.webgl.extensions import table as ext_table

ROOT = Path(__file__).resolve().parents[2]
TABLE = ext_table.load()


def test_the_checked_in_table_is_generated_from_the_idl():
    spec = importlib.util.spec_from_file_location("gen_ext", ROOT / "tools" / "gen_extension_idl.py")
    gen = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(gen)
    assert gen.main(["--check"]) == 0


def test_method_indices_are_positions_and_creates_return_new_object_types():
    assert [op.index for op in TABLE.operations] == list(range(len(TABLE.operations)))
    made = {op.creates for op in TABLE.operations if op.creates}
    assert made == set(TABLE.objects) == {"WebGLVertexArrayObjectOES", "WebGLTimerQueryEXT"}


def test_every_offered_extension_but_headless_gls_pair_is_in_the_table():
    offered = [n for n in REGISTRY if not n.startswith("STACKGL_")]
    assert set(offered) <= set(TABLE.names)


@pytest.mark.parametrize("name", TABLE.names)
def test_the_python_class_has_the_idl_members(name: str):
    if name not in REGISTRY:
        pytest.skip(f"{name} is not offered by pywebgl yet")
    ext = Canvas(1, 1).getContext("webgl").getExtension(name)
    assert type(ext).__name__ == name
    for const, value in TABLE.constants[name].items():
        assert getattr(ext, const, None) == value, f"{name}.{const}"
    for op in TABLE.operations_of(name):
        fn = getattr(ext, op.name, None)
        assert callable(fn), f"{name}.{op.name} is missing"
        params = inspect.signature(fn).parameters.values()
        positional = [p for p in params if p.kind in (p.POSITIONAL_ONLY, p.POSITIONAL_OR_KEYWORD)]
        if not any(p.kind == p.VAR_POSITIONAL for p in params):
            assert len(positional) >= len(op.args), f"{name}.{op.name} takes too few arguments"
