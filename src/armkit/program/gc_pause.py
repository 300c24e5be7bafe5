"""A pause of Python's cyclic garbage collector while a front end builds a large tree.

Lexing, parsing and compiling a long program allocate hundreds of thousands of small
records (tokens, syntax nodes, instruction-set expressions) that form no reference cycles;
each pass of the cyclic collector over the growing tree is wasted work (about 40 % of the
parse time of a 10^5-term expression). Reference counting still frees everything as usual;
the collector runs again, as before, once the block ends.

>>> import gc
>>> with paused_gc():
...     gc.isenabled()
False
>>> gc.isenabled()
True
"""
from __future__ import annotations

import gc
from collections.abc import Iterator
from contextlib import contextmanager

__all__ = ["paused_gc"]


@contextmanager
def paused_gc() -> Iterator[None]:
    """Disable the cyclic garbage collector for the ``with`` block (if it was enabled);
    re-enable it afterwards, also on an exception."""
    if not gc.isenabled():
        yield
        return
    gc.disable()
    try:
        yield
    finally:
        gc.enable()
