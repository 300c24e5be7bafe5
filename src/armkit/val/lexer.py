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
from typing import NamedTuple

from armkit.errors import ValError

__all__ = ["Token", "tokenize"]


class Token(NamedTuple):
    """One token. ``kind`` is NAME, PNAME (``#name``), NUMBER, STRING, OP, DIRECTIVE,
    NEWLINE or EOF; ``value`` is the upper-cased name, the float, the string's text or the
    operator; ``line`` and ``col`` are 1-based. (An immutable named tuple: a program of
    10^5 terms has 2 x 10^5 tokens, and a tuple is the cheapest record to build.)"""

    kind: str
    value: str | float
    line: int
    col: int
    text: str = ""


_INF = float("inf")
_NAME = r"[A-Za-z_][A-Za-z0-9_.]*(?:-[A-Za-z0-9_][A-Za-z0-9_.]*)*"
_SPEC = [
    ("COMMENT", r";[^\n]*"),
    ("NEWLINE", r"\n"),
    ("NUMBER", r"(?:\d+\.\d*|\.\d+|\d+)(?:[eE][+-]?\d+)?"),
    ("DIRECTIVE", r"\.(?:PROGRAM|END)\b"),
    ("PNAME", r"#" + _NAME),
    ("NAME", _NAME),
    ("STRING", r"\"[^\"\n]*\"|'[^'\n]*'"),
    ("OP", r"==|<>|!=|<=|>=|[-+*/^(),:=<>]"),
    ("BAD", r"."),            # a character that starts no token
    ("END", r"\Z"),           # blanks at the end of the text
]
# Blanks are eaten in front of each token, and every position matches something (BAD,
# END): one finditer pass over the text, linear in its length.
_RX = re.compile(r"[ \t\r\f]*(?:" + "|".join(f"(?P<{k}>{p})" for k, p in _SPEC) + ")",
                 re.IGNORECASE)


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
    append = out.append
    new = tuple.__new__          # Token(...) without the named tuple's Python __new__
    line, start, pos = 1, 0, 0
    for m in _RX.finditer(source):
        kind = m.lastgroup
        text = m.group(kind)  # type: ignore[arg-type]
        pos = m.end()
        col = pos - len(text) - start + 1
        if kind == "OP":
            append(new(Token, (kind, "<>" if text == "!=" else text, line, col, text)))
        elif kind == "NUMBER":
            value = float(text)
            if value == _INF:
                raise ValError(f"the number {text} is too large", line, col)
            append(new(Token, (kind, value, line, col, text)))
        elif kind == "NAME" or kind == "PNAME" or kind == "DIRECTIVE":
            append(new(Token, (kind, text.upper(), line, col, text)))
        elif kind == "NEWLINE":
            if out and out[-1].kind != "NEWLINE":
                append(Token("NEWLINE", "\n", line, col, text))
            line, start = line + 1, pos
        elif kind == "STRING":
            append(Token(kind, text[1:-1], line, col, text))  # type: ignore[arg-type]
        elif kind == "BAD":
            if text in "\"'":
                raise ValError("a string is not closed on this line", line, col)
            raise ValError(f"unexpected character {text!r}", line, col)
    if out and out[-1].kind != "NEWLINE":
        out.append(Token("NEWLINE", "\n", line, pos - start + 1, ""))
    out.append(Token("EOF", "", line, pos - start + 1, ""))
    return out
