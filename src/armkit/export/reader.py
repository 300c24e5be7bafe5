"""What the three readers share to parse: tokens, a cursor over them, and the loop of one
level of left-associative binary operators.

Each reader (:mod:`~armkit.export.read_rapid`, :mod:`~armkit.export.read_krl`,
:mod:`~armkit.export.read_urscript`) keeps its own grammar: its token pattern, keywords,
statements, operators and their precedence. Nothing here is shared with the writers; the
replay's glue is in :mod:`armkit.export.replay`.

>>> import re
>>> pat = re.compile(r"(?P<ws>[ ]+)|(?P<num>\\d+)|(?P<id>[a-z]+)|(?P<op>[-+*])")
>>> c = Cursor(tokens("1 - 2 * 3", pat, {"and"}, "toy reader"), "toy reader")
>>> c.binary(("+", "-"), lambda: c.binary(("*",), lambda: ("num", c.next().text)))
('op', '-', ('num', '1'), ('op', '*', ('num', '2'), ('num', '3')))
"""
from __future__ import annotations

import re
from collections.abc import Callable, Collection
from dataclasses import dataclass
from typing import Any

from armkit.errors import ExportError

__all__ = ["Cursor", "Tok", "tokens"]


@dataclass
class Tok:
    """A token: ``kind`` (a group of the reader's pattern, "kw", "nl" or "eof"), its
    text and its line."""

    kind: str
    text: str
    line: int


def tokens(text: str, pattern: re.Pattern[str], keywords: Collection[str], reader: str, *,
           newlines: bool = True, fold_case: bool = True) -> list[Tok]:
    """The tokens of ``text`` by ``pattern`` (named groups; ``ws``, ``comment`` and
    ``header`` are dropped), ending with an ``eof`` token.

    A name (group ``id``) that is one of ``keywords`` becomes a ``kw`` token (compared and
    written in upper case when ``fold_case``); ``newlines``: a ``nl`` group is a token
    (a language of lines), else it only counts lines.
    """
    out: list[Tok] = []
    line, pos = 1, 0
    while pos < len(text):
        m = pattern.match(text, pos)
        if m is None:
            raise ExportError(f"{reader}: unexpected character {text[pos]!r}", line)
        kind = m.lastgroup or ""
        if kind == "nl":
            if newlines:
                out.append(Tok("nl", "\n", line))
            line += 1
        elif kind not in ("ws", "comment", "header"):
            t = m.group()
            if kind == "id":
                if fold_case and t.upper() in keywords:
                    kind, t = "kw", t.upper()
                elif not fold_case and t in keywords:
                    kind = "kw"
            out.append(Tok(kind, t, line))
        pos = m.end()
    out.append(Tok("eof", "", line))
    return out


class Cursor:
    """A position in a list of tokens, for a recursive-descent parser; errors name the
    ``reader``."""

    def __init__(self, toks: list[Tok], reader: str) -> None:
        self.t = toks
        self.k = 0
        self.reader = reader

    def peek(self, off: int = 0) -> Tok:
        return self.t[min(self.k + off, len(self.t) - 1)]

    def next(self) -> Tok:
        tok = self.t[self.k]
        self.k += 1
        return tok

    def expect(self, text: str) -> Tok:
        tok = self.next()
        if tok.text != text:
            raise ExportError(f"{self.reader}: expected {text!r}, got {tok.text!r}",
                              tok.line)
        return tok

    def accept(self, text: str) -> bool:
        if self.peek().text == text:
            self.k += 1
            return True
        return False

    def skip_nl(self) -> None:
        while self.peek().kind == "nl":
            self.k += 1

    def eol(self) -> None:
        tok = self.next()
        if tok.kind not in ("nl", "eof"):
            raise ExportError(f"{self.reader}: expected the end of the line, got "
                              f"{tok.text!r}", tok.line)

    def ident(self) -> str:
        tok = self.next()
        if tok.kind != "id":
            raise ExportError(f"{self.reader}: expected a name, got {tok.text!r}", tok.line)
        return tok.text

    def binary(self, ops: Collection[str], operand: Callable[[], Any]) -> Any:
        """One level of left-associative binary operators ``ops`` between ``operand``\\ s:
        ``("op", op, left, right)`` nodes."""
        left = operand()
        while self.peek().text in ops:
            op = self.next().text
            left = ("op", op, left, operand())
        return left
