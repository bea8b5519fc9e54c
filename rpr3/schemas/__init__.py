"""JSON Schemas (draft 2020-12) of the ``--json`` output of every ``rpr3`` subcommand.

One schema per command, ``rpr3/schemas/<command>.json``, shipped with the
package and read through :mod:`importlib.resources`.  Every output carries
``"schema_version"`` (:data:`SCHEMA_VERSION`, raised whenever a field changes
meaning or type) and ``"command"``, and echoes its inputs: ``"geometry"`` as
:meth:`rpr3.core.geometry.Geometry.to_dict` writes it, leg lengths as exact
rational strings (``"7/2"``), for ``map`` the ranges and ``n``, for ``batch`` the files.

Examples
--------
>>> schema("solve")["properties"]["schema_version"]["const"] == SCHEMA_VERSION
True
>>> sorted(COMMANDS)
['basis', 'batch', 'connect', 'count', 'cusps', 'map', 'singular', 'solve', 'sweep', 'track']
"""

from __future__ import annotations

import json
from functools import cache
from importlib.resources import files
from typing import Any

from ..errors import InputError

__all__ = ["SCHEMA_VERSION", "COMMANDS", "schema"]

#: The version of the JSON output of every command (the ``"schema_version"`` field).
SCHEMA_VERSION = 1
#: The subcommands with a ``--json`` output, each with a schema.
COMMANDS = ("solve", "basis", "count", "map", "batch", "cusps", "track", "connect", "singular", "sweep")


@cache
def _text(command: str) -> str:
    return files(__name__).joinpath(f"{command}.json").read_text(encoding="utf-8")


def schema(command: str) -> dict[str, Any]:
    """The JSON Schema of ``rpr3 <command> --json`` (a fresh dict each call).

    Raises
    ------
    InputError
        If ``command`` has no JSON output.

    Examples
    --------
    >>> schema("count")["$schema"]
    'https://json-schema.org/draft/2020-12/schema'
    >>> schema("help")  # doctest: +ELLIPSIS
    Traceback (most recent call last):
        ...
    rpr3.errors.InputError: no JSON schema for 'help'; known: solve, basis, count, map, batch, cusps, track, ...
    """
    if command not in COMMANDS:
        raise InputError(f"no JSON schema for {command!r:.40}; known: {', '.join(COMMANDS)}")
    return json.loads(_text(command))
