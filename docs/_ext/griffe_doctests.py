"""A griffe extension for the API reference: doctest lines (``>>>``) that a docstring writes
without a numpydoc ``Examples`` heading get one, so mkdocstrings renders them as code
instead of reading ``x[0][:3]`` as a Markdown link. The source files are not changed."""
from __future__ import annotations

from typing import Any

import griffe


def with_examples_heading(text: str) -> str:
    """``text`` with an ``Examples`` heading before the first doctest line that has none."""
    lines = text.split("\n")
    out: list[str] = []
    seen = False
    for ln in lines:
        s = ln.strip()
        if s == "Examples":
            seen = True
        if s.startswith(">>>") and not seen:
            if out and out[-1].strip():
                out.append("")
            out += ["Examples", "--------"]
            seen = True
        out.append(ln)
    return "\n".join(out)


class DoctestExamples(griffe.Extension):
    """Give every docstring's doctests an Examples section (see the module docstring)."""

    def on_object(self, *, obj: Any, **kwargs: Any) -> None:
        doc = getattr(obj, "docstring", None)
        if doc is not None and ">>>" in doc.value:
            doc.value = with_examples_heading(doc.value)
