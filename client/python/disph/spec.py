"""Scenario specs: read from a file or taken as a dict, edited by JSON pointer.

``sets`` is the Python spelling of disph-run's and disphctl's ``--set /json/pointer=value``: a mapping from a JSON
pointer (RFC 6901) to the value to put there, already a Python value — ``{"/stop/steps": 100,
"/numerics/scheme": "disph-raw"}`` is ``--set /stop/steps=100 --set /numerics/scheme=disph-raw``.
"""

import copy
import json
import os


def load_spec(spec):
    """A copy of the spec: ``spec`` is a dict or the path of a JSON file."""
    if isinstance(spec, dict):
        return copy.deepcopy(spec)
    if isinstance(spec, (str, os.PathLike)):
        with open(spec, encoding="utf-8") as f:
            return json.load(f)
    raise TypeError(f"a spec is a dict or the path of a JSON file, not {type(spec).__name__}")


def _tokens(pointer):
    if not isinstance(pointer, str) or not pointer.startswith("/"):
        raise ValueError(f"{pointer!r}: a set names its value by a JSON pointer starting with '/'")
    return [t.replace("~1", "/").replace("~0", "~") for t in pointer[1:].split("/")]


def _index(token, size, pointer):
    """The array index a token names; size (one past the end) for '-' or size itself, which appends."""
    if token == "-":
        return size
    if token.isdigit() and (token == "0" or not token.startswith("0")) and int(token) <= size:
        return int(token)
    raise ValueError(f"{pointer}: cannot set: '{token}' is not an index of an array of size {size}")


def apply_sets(spec, sets):
    """A copy of ``spec`` with each ``pointer: value`` of ``sets`` put in place, in order.

    As ``--set``: an object member is replaced or added, an array element replaced, or appended with the
    index one past the end (or ``-``). A missing object on the way is created, so that ``/numerics/preset``
    works on a spec without ``numerics``; keys the schema does not know are then named by the server's
    validation (a 422 with the pointer). Raises ValueError for a malformed pointer or a path through a value
    that is neither an object nor an array.
    """
    spec = copy.deepcopy(spec)
    for pointer, value in (sets or {}).items():
        *path, last = _tokens(pointer)
        node = spec
        for depth, token in enumerate(path):
            where = "/" + "/".join(path[:depth + 1])
            if isinstance(node, dict):
                node = node.setdefault(token, {})
            elif isinstance(node, list) and _index(token, len(node), pointer) < len(node):
                node = node[int(token)]
            else:
                raise ValueError(f"{pointer}: cannot set: {where} is not in the spec")
        if isinstance(node, dict):
            node[last] = copy.deepcopy(value)
        elif isinstance(node, list):
            i = _index(last, len(node), pointer)
            if i == len(node):
                node.append(copy.deepcopy(value))
            else:
                node[i] = copy.deepcopy(value)
        else:
            raise ValueError(f"{pointer}: cannot set: its parent is neither an object nor an array")
    return spec
