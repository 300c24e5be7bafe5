"""The Python blocks of docs/store.md and docs/teach.md run as written."""
import re
from pathlib import Path

import pytest

DOCS = Path(__file__).resolve().parents[2] / "docs"
BLOCK = re.compile(r"^```python\n(.*?)^```", re.DOTALL | re.MULTILINE)


@pytest.mark.parametrize("page", ["store.md", "teach.md"])
def test_blocks_run(page, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    blocks = BLOCK.findall((DOCS / page).read_text())
    assert blocks
    ns: dict = {"__name__": "docs_page"}
    for k, code in enumerate(blocks):
        exec(compile(code, f"{page}[block {k + 1}]", "exec"), ns)  # noqa: S102
    assert (tmp_path / "armkit.db").exists()
