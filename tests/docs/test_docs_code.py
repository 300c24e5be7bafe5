"""The Python blocks (python and pycon fences) of README.md and the documentation pages
run, in order, one namespace per page, in a scratch folder that sees the repository's
``examples/`` (the pages use those paths, as a reader in a checkout does). A block written
as an interactive session (``>>>`` lines) is run as a doctest: its printed results must
match."""
from __future__ import annotations

import doctest
import os
import re
from pathlib import Path

import pytest

DOCS = Path(__file__).resolve().parents[2] / "docs"
EXAMPLES = DOCS.parent / "examples"
#: every page with Python blocks (reference pages too: a newcomer copies from them all)
PAGES = ["../README.md", "index.md", "conventions.md", "errors.md", "plotting.md", "urdf.md",
         "aml.md", "cell.md", "collision.md", "dynamics.md", "export.md", "ik.md", "metrics.md",
         "scaling.md", "store.md", "studio.md", "teach.md", "trajectory.md", "val.md",
         *sorted(p.relative_to(DOCS).as_posix() for p in (DOCS / "lectures").glob("*.md"))]
BLOCK = re.compile(r"^```(?:python|pycon)\n(.*?)^```", re.DOTALL | re.MULTILINE)
FLAGS = doctest.ELLIPSIS | doctest.NORMALIZE_WHITESPACE


def test_the_pages_exist():
    for page in PAGES:
        assert (DOCS / page).is_file(), page
    assert len(PAGES) >= 10


def test_every_page_with_python_blocks_is_run():
    pages = {p.relative_to(DOCS).as_posix() for p in DOCS.rglob("*.md")
             if BLOCK.search(p.read_text())}
    assert not pages - set(PAGES), sorted(pages - set(PAGES))


def _run_block(code: str, name: str, ns: dict) -> None:
    if code.lstrip().startswith(">>>"):
        test = doctest.DocTestParser().get_doctest(code, ns, name, name, 0)
        runner = doctest.DocTestRunner(optionflags=FLAGS)
        report: list[str] = []
        runner.run(test, out=report.append, clear_globs=False)
        ns.update(test.globs)                  # later blocks use its names
        assert not runner.failures, "".join(report)
    else:
        exec(compile(code, name, "exec"), ns)  # noqa: S102 (the docs)


@pytest.mark.parametrize("page", PAGES)
def test_page_code_runs(page, tmp_path, monkeypatch):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    blocks = BLOCK.findall((DOCS / page).read_text())
    os.symlink(EXAMPLES, tmp_path / "examples")
    monkeypatch.chdir(tmp_path)          # blocks that save files write here
    ns: dict = {"__name__": "docs_page"}
    for k, code in enumerate(blocks):
        try:
            _run_block(code, f"{page}[block {k + 1}]", ns)
        finally:
            plt.close("all")
