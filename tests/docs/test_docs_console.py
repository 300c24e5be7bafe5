"""The command-line sessions in README.md and docs/*.md that show their output (``$ armkit
...`` followed by what it prints) print that output today: each command is run from the
repository root and compared with doctest's ELLIPSIS rules (``...`` stands for any text).
Commands that serve or prompt (studio, val, teach) are left out."""
from __future__ import annotations

import contextlib
import doctest
import io
import re
import shlex
from pathlib import Path

import pytest

from armkit.cli import main

ROOT = Path(__file__).resolve().parents[2]
PAGES = [ROOT / "README.md", *sorted((ROOT / "docs").rglob("*.md"))]
FENCE = re.compile(r"^```[a-z]*\n(.*?)^```", re.DOTALL | re.MULTILINE)
INTERACTIVE = {"studio", "val", "teach"}


def sessions() -> list[tuple[str, str, str]]:
    """(page, command, expected output) for every ``$ armkit`` line followed by output."""
    found = []
    for page in PAGES:
        for block in FENCE.findall(page.read_text()):
            lines = block.splitlines()
            i = 0
            while i < len(lines):
                if not lines[i].startswith("$ armkit "):
                    i += 1
                    continue
                cmd = lines[i][2:]
                while cmd.endswith("\\") and i + 1 < len(lines):
                    i += 1
                    cmd = cmd[:-1] + " " + lines[i].strip()
                out = []
                i += 1
                while i < len(lines) and not lines[i].startswith("$ "):
                    out.append(lines[i])
                    i += 1
                words = shlex.split(cmd, comments=True)
                text = "\n".join(out).strip("\n")
                if text and words[1] not in INTERACTIVE:
                    found.append((page.relative_to(ROOT).as_posix(), cmd, text + "\n"))
    return found


SESSIONS = sessions()


def test_the_sessions_are_found():
    pages = {p for p, _, _ in SESSIONS}
    assert {"README.md", "docs/metrics.md", "docs/collision.md"} <= pages, pages


@pytest.mark.parametrize("page,cmd,expected", SESSIONS,
                         ids=[f"{p}:{c.split('#')[0].strip()[:60]}" for p, c, _ in SESSIONS])
def test_session_prints_what_the_page_shows(page, cmd, expected, monkeypatch):
    monkeypatch.chdir(ROOT)
    words = shlex.split(cmd, comments=True)[1:]
    buf = io.StringIO()
    with contextlib.redirect_stdout(buf):
        code = main(words)
    got = buf.getvalue()
    checker = doctest.OutputChecker()
    ok = checker.check_output(expected, got, doctest.ELLIPSIS)
    assert ok, f"{page}: $ {cmd}\n--- the page shows:\n{expected}--- the command prints:\n{got}"
    assert code == 0, (page, cmd, code)
