"""Small JSON and YAML files read within bounds: size, nesting depth, no YAML aliases.

Model files, ``meta.json``, schemas and robot mappings are small; a hostile one must not
exhaust memory or the stack. Each reader here refuses, with a :class:`ValueError` saying what
is wrong, a file larger than its bound, nesting deeper than :data:`MAX_DEPTH`, a YAML alias
(``*name``: a kilobyte of aliases can stand for gigabytes), or an integer of more digits than
Python converts. The callers turn that message into their own error, naming the file.
"""

from __future__ import annotations

import errno
import json
import os
import re
import stat
import sys
from pathlib import Path

__all__ = ["MAX_DEPTH", "check_regular_file", "json_depth", "load_json", "load_yaml", "read_small_text"]

#: Deeper nesting than this is no file of ours (a model nests 5 deep, a mapping 4).
MAX_DEPTH = 32


def check_regular_file(path: str | Path, max_bytes: int, what: str = "file") -> int:
    """The size of ``path``, after checking that it is a regular file of at most ``max_bytes``.

    A device (``/dev/zero``), a named pipe or a socket has no end a reader could wait for, so
    an input read whole must be a regular file; its size is known before a byte is read.

    Raises
    ------
    ValueError
        If ``path`` is not a regular file, or is larger than ``max_bytes``.
    OSError
        If it does not exist (or cannot be looked at); a folder is :class:`IsADirectoryError`.
    """
    mode = os.stat(path)
    if stat.S_ISDIR(mode.st_mode):
        raise IsADirectoryError(errno.EISDIR, os.strerror(errno.EISDIR), str(path))
    if not stat.S_ISREG(mode.st_mode):
        raise ValueError(f"is not a regular file (a device, a pipe or a socket), which a {what} must be")
    if mode.st_size > max_bytes:
        raise ValueError(f"is larger than {max_bytes:,} bytes, more than any {what} should be")
    return mode.st_size


def read_small_text(path: str | Path, max_bytes: int, what: str = "file") -> str:
    """The UTF-8 text of ``path``, refused if it is larger than ``max_bytes``.

    Raises
    ------
    ValueError
        If the file is larger than ``max_bytes`` or is not UTF-8 text.
    OSError
        If it cannot be read.
    """
    with open(path, "rb") as handle:
        data = handle.read(max_bytes + 1)
    if len(data) > max_bytes:
        raise ValueError(f"is larger than {max_bytes:,} bytes, more than any {what} should be")
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError:
        raise ValueError("is not UTF-8 text") from None


def json_depth(text: str) -> int:
    """The deepest nesting of brackets outside strings (an upper bound of the JSON's depth).

    Examples
    --------
    >>> json_depth('{"a": [1, [2, "]]]"]]}')
    3
    """
    # The strings (to their end, or the text's if one is not closed) and everything but the
    # brackets go first, by regular expressions in C: a character-by-character loop took 1 s
    # of the 1.4 s a 15 MB model of CY101 takes to load.
    brackets = _NOT_BRACKET.sub("", _STRING.sub("", text))
    depth = deepest = 0
    for char in brackets:
        if char in "[{":
            depth += 1
            deepest = max(deepest, depth)
        else:
            depth -= 1
    return deepest


#: A JSON string: from its quote to the closing one, an escaped character (``\\"``) kept inside.
#: Possessive (``*+``), so that a hostile string of a gigabyte keeps no state to backtrack into:
#: the plain alternation ``(?:[^"\\]|\\.)*`` held memory for every character.
_STRING = re.compile(r'"[^"\\]*+(?:\\.[^"\\]*+)*+"?', re.DOTALL)
_NOT_BRACKET = re.compile(r"[^\[\]{}]+")


def load_json(text: str, *, max_depth: int = MAX_DEPTH):
    """Parse JSON whose nesting is at most ``max_depth`` deep.

    Raises
    ------
    ValueError
        Saying what is wrong: not JSON (with the line and column), too deep, an integer too long.

    Examples
    --------
    >>> load_json('{"object": "box_01"}')
    {'object': 'box_01'}
    >>> load_json("[" * 40 + "]" * 40)
    Traceback (most recent call last):
    ...
    ValueError: nested deeper than 32 levels
    """
    # Checked before parsing: the parser's recursion is what a deep file would exhaust.
    if json_depth(text) > max_depth:
        raise ValueError(f"nested deeper than {max_depth} levels")
    try:
        return json.loads(text)
    except json.JSONDecodeError as exc:
        raise ValueError(f"not valid JSON ({exc})") from None
    except ValueError as exc:
        raise ValueError(_TOO_MANY_DIGITS if "limit" in str(exc) else f"not valid JSON ({exc})") from None
    except RecursionError:
        raise ValueError(f"nested deeper than {max_depth} levels") from None


_TOO_MANY_DIGITS = f"holds an integer of more than {sys.get_int_max_str_digits()} digits"


def load_yaml(text: str, *, max_depth: int = MAX_DEPTH):
    """Parse YAML safely (plain data only), refusing aliases and nesting deeper than ``max_depth``.

    Raises
    ------
    ValueError
        Saying what is wrong: not YAML (with the line), an alias, too deep, an integer too long.

    Examples
    --------
    >>> load_yaml("cloud: {topic: /points}")
    {'cloud': {'topic': '/points'}}
    >>> load_yaml("a: &x [1, 2]\\nb: *x")
    Traceback (most recent call last):
    ...
    ValueError: uses the alias *x (line 2); aliases are not accepted, write the value out
    """
    import yaml

    class BoundedLoader(yaml.SafeLoader):
        depth = 0

        def compose_node(self, parent, index):
            if self.check_event(yaml.AliasEvent):
                event = self.peek_event()
                raise ValueError(
                    f"uses the alias *{event.anchor} (line {event.start_mark.line + 1}); "
                    "aliases are not accepted, write the value out"
                )
            self.depth += 1
            if self.depth > max_depth:
                raise ValueError(f"nested deeper than {max_depth} levels")
            try:
                return super().compose_node(parent, index)
            finally:
                self.depth -= 1

    loader = BoundedLoader(text)
    try:
        return loader.get_single_data()
    except yaml.YAMLError as exc:
        raise ValueError(f"not valid YAML ({' '.join(str(exc).split())})") from None
    except ValueError as exc:
        if str(exc).startswith(("uses the alias", "nested deeper")):
            raise
        raise ValueError(_TOO_MANY_DIGITS if "limit" in str(exc) else f"not valid YAML ({exc})") from None
    except RecursionError:
        raise ValueError(f"nested deeper than {max_depth} levels") from None
    finally:
        loader.dispose()
