"""The VAL lexer: source text -> tokens that know their line and column.

VAL is case-insensitive: names and keywords come out upper-cased (``tok.value``), the
original spelling stays in ``tok.text``. A ``;`` starts a comment that runs to the end of
the line. Names may contain letters, digits, ``_``, ``.`` and ``-`` (the notes' ``PICK-UP``):
a ``-`` followed by a letter or digit continues the name, so subtraction must be written
with spaces (``N - 1``). ``#name`` is a precision-point name; ``.PROGRAM`` and ``.END`` are
directives.

>>> [(t.kind, t.value) for t in tokenize("move pick-up ; go")][:2]
[('NAME', 'MOVE'), ('NAME', 'PICK-UP')]
>>> [(t.kind, t.value, t.line, t.col) for t in tokenize("APPRO P1, 50")][2:4]
[('OP', ',', 1, 9), ('NUMBER', 50.0, 1, 11)]
"""
from __future__ import annotations

import re
from dataclasses import dataclass

from armkit.errors import ValError

__all__ = ["Token", "tokenize"]


@dataclass(frozen=True, slots=True)
class Token:
    """One token. ``kind`` is NAME, PNAME (``#name``), NUMBER, STRING, OP, DIRECTIVE,
    NEWLINE or EOF; ``value`` is the upper-cased name, the float, the string's text or the
    operator; ``line`` and ``col`` are 1-based."""

    kind: str
    value: str | float
    line: int
    col: int
    text: str = ""


_NAME = r"[A-Za-z_][A-Za-z0-9_.]*(?:-[A-Za-z0-9_][A-Za-z0-9_.]*)*"
_SPEC = [
    ("WS", r"[ \t\r\f]+"),
    ("COMMENT", r";[^\n]*"),
    ("NEWLINE", r"\n"),
    ("NUMBER", r"(?:\d+\.\d*|\.\d+|\d+)(?:[eE][+-]?\d+)?"),
    ("DIRECTIVE", r"\.(?:PROGRAM|END)\b"),
    ("PNAME", r"#" + _NAME),
    ("NAME", _NAME),
    ("STRING", r"\"[^\"\n]*\"|'[^'\n]*'"),
    ("OP", r"==|<>|!=|<=|>=|[-+*/^(),:=<>]"),
]
_RX = re.compile("|".join(f"(?P<{k}>{p})" for k, p in _SPEC), re.IGNORECASE)


def tokenize(source: str) -> list[Token]:
    """Split VAL source into tokens (comments and blanks dropped; one NEWLINE per line end;
    a final EOF).

    Raises
    ------
    ValError
        On a character that starts no token (with its line and column).

    >>> [t.kind for t in tokenize('TYPE "hi"')]
    ['NAME', 'STRING', 'NEWLINE', 'EOF']
    """
    if not isinstance(source, str):
        raise ValError(f"VAL source must be a string, got {type(source).__name__}")
    out: list[Token] = []
    line, start, pos, n = 1, 0, 0, len(source)
    while pos < n:
        m = _RX.match(source, pos)
        col = pos - start + 1
        if m is None:
            ch = source[pos]
            if ch in "\"'":
                raise ValError("a string is not closed on this line", line, col)
            raise ValError(f"unexpected character {ch!r}", line, col)
        kind, text = m.lastgroup or "", m.group()
        pos = m.end()
        if kind == "NEWLINE":
            if out and out[-1].kind != "NEWLINE":
                out.append(Token("NEWLINE", "\n", line, col, text))
            line, start = line + 1, pos
        elif kind == "NUMBER":
            value = float(text)
            if value == float("inf"):
                raise ValError(f"the number {text} is too large", line, col)
            out.append(Token(kind, value, line, col, text))
        elif kind == "STRING":
            out.append(Token(kind, text[1:-1], line, col, text))
        elif kind in ("NAME", "PNAME", "DIRECTIVE"):
            out.append(Token(kind, text.upper(), line, col, text))
        elif kind == "OP":
            out.append(Token(kind, "<>" if text == "!=" else text, line, col, text))
    if out and out[-1].kind != "NEWLINE":
        out.append(Token("NEWLINE", "\n", line, pos - start + 1, ""))
    out.append(Token("EOF", "", line, pos - start + 1, ""))
    return out
