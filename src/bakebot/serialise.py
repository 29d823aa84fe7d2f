"""Dataclasses as JSON-ready data and back: the one serialiser of what a run saves.

:func:`to_data` turns a dataclass (nested dataclasses, enums, tuples, frozensets, dicts)
into plain JSON values; :func:`from_data` rebuilds a value of a given type from them,
led by the type hints: an enum from its value, a tuple or frozenset from a list, a
nested dataclass from its dict. Two field markers keep compact shapes where a value
type needs them to stay hashable: :data:`AS_MAP` writes a tuple of ``(key, value)``
pairs as a JSON object, :data:`AS_ROWS` writes a tuple of dataclasses as a list of
lists (their fields in order). A class may name properties in ``__json_properties__``:
they are written as extra keys and ignored when read back.

A leaf module: it imports the standard library only.
"""

from __future__ import annotations

import dataclasses
import enum
import types
import typing
from collections.abc import Mapping
from functools import cache
from typing import Any, TypeVar

#: field metadata: a tuple of (key, value) pairs, written as a JSON object
AS_MAP: Mapping[str, str] = types.MappingProxyType({"json": "map"})
#: field metadata: a tuple of dataclasses, each written as the list of its field values
AS_ROWS: Mapping[str, str] = types.MappingProxyType({"json": "rows"})

T = TypeVar("T")


def to_data(value: Any) -> Any:
    """``value`` as JSON-ready data (dicts, lists, strings, numbers, booleans, None)."""
    if dataclasses.is_dataclass(value) and not isinstance(value, type):
        out: dict[str, Any] = {}
        for f in dataclasses.fields(value):
            item = getattr(value, f.name)
            shape = f.metadata.get("json")
            if shape == "map":
                out[f.name] = {str(k): to_data(v) for k, v in item}
            elif shape == "rows":
                out[f.name] = [[to_data(getattr(row, g.name)) for g in dataclasses.fields(row)] for row in item]
            else:
                out[f.name] = to_data(item)
        for name in getattr(type(value), "__json_properties__", ()):
            out[name] = to_data(getattr(value, name))
        return out
    if isinstance(value, enum.Enum):
        return value.value
    if isinstance(value, Mapping):
        return {str(k): to_data(v) for k, v in value.items()}
    if isinstance(value, frozenset | set):
        return sorted(to_data(v) for v in value)
    if isinstance(value, tuple | list):
        return [to_data(v) for v in value]
    return value


def from_data(cls: type[T], data: Any) -> T:
    """The value of type ``cls`` that :func:`to_data` wrote as ``data``.

    Raises ``ValueError`` naming the field when ``data`` does not fit the type.
    """
    return typing.cast(T, _load(cls, data, cls.__name__))


@cache
def _hints(cls: type) -> dict[str, Any]:
    return typing.get_type_hints(cls)


def _load(hint: Any, data: Any, where: str) -> Any:
    if hint is Any or hint is object:
        return data
    if isinstance(hint, type) and issubclass(hint, enum.Enum):
        return hint(data)
    if isinstance(hint, type) and dataclasses.is_dataclass(hint):
        return _load_dataclass(hint, data, where)
    origin, args = typing.get_origin(hint), typing.get_args(hint)
    if origin is typing.Union or origin is types.UnionType:
        if data is None and type(None) in args:
            return None
        for arg in args:
            if isinstance(arg, type) and type(data) is arg and not dataclasses.is_dataclass(arg):
                return data
        for arg in args:
            if arg is not type(None):
                try:
                    return _load(arg, data, where)
                except (ValueError, TypeError, KeyError):
                    continue
        raise ValueError(f"{where}: {data!r} is none of {hint}")
    if origin is tuple:
        if len(args) == 2 and args[1] is Ellipsis:
            return tuple(_load(args[0], x, f"{where}[{n}]") for n, x in enumerate(data))
        if len(args) != len(data):
            raise ValueError(f"{where}: expected {len(args)} values, got {len(data)}")
        return tuple(_load(a, x, f"{where}[{n}]") for n, (a, x) in enumerate(zip(args, data, strict=True)))
    if origin is list:
        return [_load(args[0] if args else Any, x, f"{where}[{n}]") for n, x in enumerate(data)]
    if origin in (frozenset, set):
        return frozenset(_load(args[0] if args else Any, x, where) for x in data)
    if origin in (dict, Mapping) or origin is typing.get_origin(Mapping[str, Any]):
        value_type = args[1] if args else Any
        return {k: _load(value_type, v, f"{where}.{k}") for k, v in data.items()}
    return data


def _load_dataclass(cls: type, data: Any, where: str) -> Any:
    if not isinstance(data, Mapping):
        raise ValueError(f"{where}: expected an object for {cls.__name__}, got {type(data).__name__}")
    hints = _hints(cls)
    known = {f.name for f in dataclasses.fields(cls)} | set(getattr(cls, "__json_properties__", ()))
    unknown = sorted(set(data) - known)
    if unknown:
        raise ValueError(f"{where}: unknown keys {', '.join(unknown)} for {cls.__name__}")
    kwargs: dict[str, Any] = {}
    for f in dataclasses.fields(cls):
        if not f.init or f.name not in data:
            continue
        hint, raw, at = hints[f.name], data[f.name], f"{where}.{f.name}"
        shape = f.metadata.get("json")
        if shape == "map":
            key_type, value_type = typing.get_args(typing.get_args(hint)[0])
            kwargs[f.name] = tuple((_load(key_type, k, at), _load(value_type, v, f"{at}.{k}")) for k, v in raw.items())
        elif shape == "rows":
            row_type = typing.get_args(hint)[0]
            names = [g.name for g in dataclasses.fields(row_type)]
            kwargs[f.name] = tuple(_load(row_type, dict(zip(names, row, strict=True)), f"{at}[{n}]")
                                   for n, row in enumerate(raw))
        else:
            kwargs[f.name] = _load(hint, raw, at)
    return cls(**kwargs)
