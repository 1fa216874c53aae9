"""Validating located YAML against a model, turning every pydantic error into a located Diagnostic.

A pydantic error location (``loc``) follows the *model*: it holds the tags of tagged unions
(``('position', 'box', 'box', 2)``: union tag, then field, then index) and ``'[key]'`` for an
invalid mapping key. :func:`yaml_path` walks the model's types beside the ``loc`` to drop the
tags and recover the path in the YAML document, and the model that owns each place, so that an
unknown key can be answered with "did you mean".
"""

from __future__ import annotations

import types
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Annotated, Any, Literal, TypeVar, Union, get_args, get_origin

from pydantic import BaseModel, Tag, ValidationError
from pydantic_core import ErrorDetails

from r2op import codes
from r2op.diagnostics import Diagnostic, Severity
from r2op.errors import did_you_mean
from r2op.language.source import PathElement, SourceTree, node_data
from r2op.language.types import PATTERN_DESCRIPTIONS

__all__ = ["ModelPlace", "error_diagnostics", "validate_tree", "yaml_path"]

M = TypeVar("M", bound=BaseModel)

_UNION_ORIGINS = (Union, types.UnionType)
_TYPE_MESSAGES = {
    "float_type": "expected a number",
    "float_parsing": "expected a number",
    "int_type": "expected an integer",
    "int_parsing": "expected an integer",
    "int_from_float": "expected an integer",
    "string_type": "expected a string",
    "bool_type": "expected `true` or `false`",
    "bool_parsing": "expected `true` or `false`",
    "dict_type": "expected a mapping of keys",
    "model_type": "expected a mapping of keys",
    "model_attributes_type": "expected a mapping of keys",
    "tuple_type": "expected a list",
    "list_type": "expected a list",
    "iterable_type": "expected a list",
}


@dataclass(frozen=True, slots=True)
class ModelPlace:
    """Where a pydantic ``loc`` lands in the YAML document and in the model's types.

    Attributes:
        path: Keys and indices in the YAML document.
        is_key: The error is about the mapping key at ``path``, not its value.
        owner: The model whose field holds the place (for an unknown key: the model that
            refused it), or None.
        leaf: The type expected at the place, as far as known.
        arity: The length of the last fixed-length list on the way, if any.
        derived: The place is in a value converted from a ``*_deg`` field.
    """

    path: tuple[PathElement, ...]
    is_key: bool
    owner: type[BaseModel] | None
    leaf: Any
    arity: int | None = None
    derived: bool = False


def _strip(tp: Any) -> Any:
    """Removes ``Annotated`` and ``Optional`` wrappers."""
    while True:
        if get_origin(tp) is Annotated:
            tp = get_args(tp)[0]
            continue
        if get_origin(tp) in _UNION_ORIGINS:
            members = [a for a in get_args(tp) if a is not type(None)]
            if len(members) == 1:
                tp = members[0]
                continue
        return tp


def _tags(union: Any) -> dict[str, Any]:
    """The members of a tagged union by tag; empty for an untagged union."""
    tagged: dict[str, Any] = {}
    for member in get_args(union):
        if get_origin(member) is Annotated:
            for meta in member.__metadata__:
                if isinstance(meta, Tag):
                    tagged[meta.tag] = member
    return tagged


def _is_model(tp: Any) -> bool:
    return isinstance(tp, type) and issubclass(tp, BaseModel)


def yaml_path(model: type[BaseModel], loc: Sequence[int | str], data: Any) -> ModelPlace:
    """Maps a pydantic error location to the YAML path, dropping union tags.

    Args:
        model: The model that was validated.
        loc: The error's ``loc``.
        data: The plain data that was validated (used where the types do not decide).
    """
    tp: Any = model
    path: list[PathElement] = []
    owner: type[BaseModel] | None = None
    is_key = False
    arity: int | None = None
    derived = via_deg = False
    container: Any = None
    for element in loc:
        element = _actual_key(data, element)
        tp = _strip(tp)
        if get_origin(tp) in _UNION_ORIGINS:
            tagged = _tags(tp)
            if isinstance(element, str) and element in tagged:
                tp = tagged[element]
                continue
            tp = None
        if element == "[key]":
            is_key = True
            args = get_args(container)
            tp = args[0] if get_origin(container) is dict and args else None
            continue
        container = tp
        if _is_model(tp):
            owner = tp
            # A value converted from a `*_deg` field (`rpy` from `rpy_deg`, `joints` merged
            # with `joints_deg`): the `*_deg` field reports its own errors.
            via_deg = isinstance(data, dict) and f"{element}_deg" in data
            derived = derived or (via_deg and element not in data)
            field = tp.model_fields.get(str(element))
            tp = field.annotation if field is not None else None
        elif get_origin(tp) is dict:
            derived = derived or (via_deg and not _present(data, element))
            args = get_args(tp)
            tp = args[1] if len(args) == 2 else None
        elif get_origin(tp) in (tuple, list):
            args = get_args(tp)
            if (len(args) == 2 and args[1] is Ellipsis) or get_origin(tp) is list:
                tp = args[0] if args else None
            elif isinstance(element, int) and 0 <= element < len(args):
                arity = len(args)
                tp = args[element]
            else:
                tp = None
        elif not _present(data, element):
            continue  # a tag or a validator name the types could not explain
        path.append(element)
        data = _child(data, element)
    return ModelPlace(tuple(path), is_key, owner, _strip(tp), arity, derived)


def _actual_key(data: Any, element: Any) -> Any:
    """The data's own key for a ``loc`` element (pydantic writes a ``None`` key as ``'None'``)."""
    if isinstance(data, dict) and element not in data:
        for key in data:
            if not isinstance(key, str) and str(key) == element:
                return key
    return element


def _present(data: Any, element: Any) -> bool:
    if isinstance(data, dict):
        return element in data
    return isinstance(data, list) and isinstance(element, int) and 0 <= element < len(data)


def _child(data: Any, element: Any) -> Any:
    return data[element] if _present(data, element) else None


def _resolves_to_plain(text: str) -> bool:
    """Whether the quoted text would be a number or boolean without its quotes."""
    try:
        float(text)
    except ValueError:
        return text in ("true", "false")
    return True


def _describe(value: Any) -> str:
    if value is None:
        return "null"
    if isinstance(value, bool):
        return "`true`" if value else "`false`"
    if isinstance(value, str):
        shown = value if len(value) <= 40 else value[:37] + "..."
        return f"the string `{shown}`"
    if isinstance(value, int | float):
        shown = str(value)
        return f"`{shown}`" if len(shown) <= 40 else f"`{shown[:37]}...`"
    if isinstance(value, dict):
        return "a mapping"
    if isinstance(value, list | tuple):
        return f"a list of {len(value)}"
    return type(value).__name__


def _literal_values(tp: Any) -> list[str]:
    if get_origin(tp) is Literal:
        return [str(v) for v in get_args(tp)]
    return []


def _describe_error(error: ErrorDetails, place: ModelPlace) -> tuple[str, str, str | None]:
    """The (code, message, hint) of one pydantic error."""
    kind = error["type"]
    value = error.get("input")
    ctx: dict[str, Any] = dict(error.get("ctx") or {})
    loc = error["loc"]
    last = loc[-1] if loc else None
    if kind == "extra_forbidden":
        names = list(place.owner.model_fields) if place.owner is not None else []
        hint = did_you_mean(str(last), names)
        if hint is None and names:
            hint = "allowed here: " + ", ".join(f"`{n}`" for n in names)
        return codes.UNKNOWN_KEY, f"unknown key `{last}`", hint
    if kind == "missing":
        if isinstance(last, int):
            size = len(value) if isinstance(value, list | tuple) else 0
            wanted = place.arity if place.arity is not None else last + 1
            return codes.WRONG_TYPE, f"expected {wanted} values, got {size}", None
        if place.path == ("version",):
            hint = "add `version: 1` at the top of the file"
        elif place.owner is not None:
            required = [n for n, f in place.owner.model_fields.items() if f.is_required()]
            hint = "required here: " + ", ".join(f"`{n}`" for n in required)
        else:
            hint = None
        return codes.MISSING_KEY, f"missing required key `{last}`", hint
    if kind in ("unknown_form", "union_tag_invalid", "union_tag_not_found"):
        forms = list(_tags(place.leaf)) if get_origin(place.leaf) in _UNION_ORIGINS else []
        hint = None
        if isinstance(value, dict):
            for key in value:
                hint = did_you_mean(str(key), forms) or hint
        return codes.UNKNOWN_FORM, error["msg"], hint
    if kind == "invalid_key":
        return codes.WRONG_TYPE, f"a key must be a string, got {_describe(value)}", None
    if kind in _TYPE_MESSAGES:
        hint = None
        if isinstance(value, str) and kind.startswith(("float", "int", "bool")):
            hint = "remove the quotes" if _resolves_to_plain(value) else None
        return codes.WRONG_TYPE, f"{_TYPE_MESSAGES[kind]}, got {_describe(value)}", hint
    if kind in ("too_short", "too_long"):
        bound = "at least" if kind == "too_short" else "at most"
        limit = ctx.get("min_length" if kind == "too_short" else "max_length")
        return (
            codes.WRONG_TYPE,
            f"expected {bound} {limit} item{'s' if limit != 1 else ''}, "
            f"got {ctx.get('actual_length')}",
            None,
        )
    if kind == "literal_error" and place.path == ("version",):
        return (
            codes.INVALID_VALUE,
            f"unsupported version {_describe(value)}",
            "this r2op reads operations of version 1",
        )
    if kind == "literal_error":
        choices = _literal_values(place.leaf)
        hint = did_you_mean(str(value), choices) if isinstance(value, str) else None
        return codes.INVALID_VALUE, f"expected {ctx.get('expected')}, got {_describe(value)}", hint
    if kind == "string_pattern_mismatch":
        pattern = str(ctx.get("pattern"))
        form = PATTERN_DESCRIPTIONS.get(pattern, f"of the form {pattern}")
        return codes.INVALID_VALUE, f"`{value}` is not {form}", None
    for bound, text in (("ge", "at least"), ("gt", "greater than"), ("le", "at most")):
        if bound in ctx:
            return codes.INVALID_VALUE, f"must be {text} {ctx[bound]}, got {_describe(value)}", None
    if kind == "string_too_short":
        return codes.INVALID_VALUE, "must not be empty", None
    # The rest are range checks and this package's own value errors (negative, NaN, ...).
    return codes.INVALID_VALUE, error["msg"].removeprefix("Value error, "), None


def _contains_errors(loc: tuple[int | str, ...], entries: list[ErrorDetails]) -> bool:
    return any(len(e["loc"]) > len(loc) and e["loc"][: len(loc)] == loc for e in entries)


def error_diagnostics(
    error: ValidationError,
    model: type[BaseModel],
    tree: SourceTree,
    data: Any,
    *,
    prefix: tuple[PathElement, ...] = (),
) -> list[Diagnostic]:
    """Turns each entry of a ValidationError into a Diagnostic located in ``tree``.

    Args:
        error: The error raised by ``model.model_validate(data)``.
        model: The model validated.
        tree: The source the data came from.
        data: The plain data validated.
        prefix: Where ``data`` sits in ``tree`` (empty when it is the whole document).
    """
    found: list[Diagnostic] = []
    entries = error.errors(include_url=False)
    for entry in entries:
        if entry["type"] == "too_short" and _contains_errors(entry["loc"], entries):
            continue  # pydantic counts only the items that validated: the real error is inside
        place = yaml_path(model, entry["loc"], data)
        if place.derived:
            continue
        path = prefix + place.path
        is_key = place.is_key or entry["type"] in ("extra_forbidden", "invalid_key")
        ctx = entry.get("ctx") or {}
        for name, at_key in (("at", False), ("at_key", True)):
            at = ctx.get(name)
            extra = (at,) if isinstance(at, str | int) else tuple(at or ())
            if extra and tree.node_at(path + extra) is not None:
                path += extra
                is_key = at_key
        code, message, hint = _describe_error(entry, place)
        diagnostic = Diagnostic(code, Severity.ERROR, message, tree.span_at(path, key=is_key), hint)
        if diagnostic not in found:  # a scalar broadcast to [x, y, z] fails three times
            found.append(diagnostic)
    return found


def validate_tree(
    model: type[M], tree: SourceTree, *, path: tuple[PathElement, ...] = ()
) -> tuple[M | None, list[Diagnostic]]:
    """Validates (part of) a source tree with a model.

    Args:
        model: The model class.
        tree: The parsed file.
        path: Which node of the tree to validate; the whole document when empty.

    Returns:
        The model instance (None when invalid) and the diagnostics, located in the tree.
    """
    node = tree.node_at(path)
    data: Any = None if node is None else node_data(node)
    try:
        return model.model_validate(data), []
    except ValidationError as exc:
        return None, error_diagnostics(exc, model, tree, data, prefix=path)
