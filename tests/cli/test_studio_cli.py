"""armkit studio from the shell: the temporary cell it names is a real file, and a kill
(SIGTERM, as a newcomer stops a background server) ends it as Ctrl-C does, leaving no
temporary folder behind."""
from __future__ import annotations

import os
import signal
import socket
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


def test_sigterm_ends_the_studio_and_removes_its_temporary_cell(tmp_path):
    pytest.importorskip("viser")
    scratch = tmp_path / "tmp"
    scratch.mkdir()
    env = dict(os.environ, TMPDIR=str(scratch),
               PYTHONPATH=os.pathsep.join([str(ROOT / "src"), os.environ.get("PYTHONPATH", "")]))
    code = "import sys; from armkit.cli import main; sys.exit(main(sys.argv[1:]))"
    p = subprocess.Popen([sys.executable, "-c", code, "studio", "--port", str(_free_port())],
                         stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env,
                         cwd=str(ROOT))
    try:
        assert "http://127.0.0.1:" in p.stdout.readline()    # waits for the server
        line = p.stdout.readline()
        assert "temporary cell" in line and "bound method" not in line, line
        path = line.split("(", 1)[1].split(")", 1)[0]
        assert path.endswith(".db") and os.path.exists(path), line
        p.send_signal(signal.SIGTERM)
        _, err = p.communicate(timeout=60)
        assert p.returncode == 0, err
        assert not any(scratch.iterdir()), list(scratch.iterdir())
    finally:
        if p.poll() is None:
            p.kill()
            p.communicate()
