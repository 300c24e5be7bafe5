"""The AML lexer: source text -> tokens that know their line and column.

AML is case-insensitive: names come out upper-cased (``tok.value``), the original spelling
stays in ``tok.text``. ``--`` starts a comment that runs to the end of the line. Names are
letters, digits and ``_``. Strings are in single quotes (``'NO HOLE'``; ``''`` inside one is
a quote). ``<`` and ``>`` are the brackets of aggregates (``<1, 2, 3>``), so comparisons are
the words ``EQ NE LT LE GT GE`` (and ``=``).

>>> [(t.kind, t.value) for t in tokenize("move(<j1, j2>, <10, 20>); -- note")][:4]
[('NAME', 'MOVE'), ('OP', '('), ('OP', '<'), ('NAME', 'J1')]
>>> [(t.kind, t.value, t.line, t.col) for t in tokenize("X = 'a''b';")][2]
('STRING', "a'b", 1, 5)
"""
from __future__ import annotations

import re
from dataclasses import dataclass

from armkit.errors import AmlError

__all__ = ["Token", "tokenize"]


@dataclass(frozen=True, slots=True)
class Token:
    """One token. ``kind`` is NAME, NUMBER, STRING, OP or EOF; ``value`` is the upper-cased
    name, the float, the string's text or the operator; ``line`` and ``col`` are 1-based."""

    kind: str
    value: str | float
    line: int
    col: int
    text: str = ""


_SPEC = [
    ("WS", r"[ \t\r\f]+"),
    ("COMMENT", r"--[^\n]*"),
    ("NEWLINE", r"\n"),
    ("NUMBER", r"(?:\d+\.\d*|\.\d+|\d+)(?:[eE][+-]?\d+)?"),
    ("NAME", r"[A-Za-z_][A-Za-z0-9_]*"),
    ("STRING", r"'(?:[^'\n]|'')*'"),
    ("OP", r"\*\*|[-+*/(),:;=<>$]"),
]
_RX = re.compile("|".join(f"(?P<{k}>{p})" for k, p in _SPEC))


def tokenize(source: str) -> list[Token]:
    """Split AML source into tokens (comments, blanks and line ends dropped; a final EOF).

    Raises
    ------
    AmlError
        On a character that starts no token, or a string left open (line and column).

    >>> tokenize("A = 1 @ 2")
    Traceback (most recent call last):
    ...
    armkit.errors.AmlError: line 1, col 7: unexpected character '@'
    """
    if not isinstance(source, str):
        raise AmlError(f"an AML program is text, got {type(source).__name__}")
    out: list[Token] = []
    line, start, pos, n = 1, 0, 0, len(source)
    while pos < n:
        m = _RX.match(source, pos)
        col = pos - start + 1
        if m is None:
            ch = source[pos]
            if ch == "'":
                raise AmlError("a string ('...') is not closed on its line", line, col)
            raise AmlError(f"unexpected character {ch!r}", line, col)
        kind, text = m.lastgroup or "", m.group()
        if kind == "NEWLINE":
            line, start = line + 1, m.end()
        elif kind == "NUMBER":
            out.append(Token("NUMBER", float(text), line, col, text))
        elif kind == "NAME":
            out.append(Token("NAME", text.upper(), line, col, text))
        elif kind == "STRING":
            out.append(Token("STRING", text[1:-1].replace("''", "'"), line, col, text))
        elif kind == "OP":
            out.append(Token("OP", text, line, col, text))
        pos = m.end()
    out.append(Token("EOF", "", line, pos - start + 1))
    return out
