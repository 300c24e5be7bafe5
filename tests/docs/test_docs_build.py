"""The documentation site builds with ``mkdocs build --strict`` (no warnings)."""
from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]


def test_mkdocs_build_strict(tmp_path):
    pytest.importorskip("mkdocs")
    pytest.importorskip("mkdocstrings")
    pytest.importorskip("material")
    env = dict(os.environ, NO_MKDOCS_2_WARNING="1")
    proc = subprocess.run([sys.executable, "-m", "mkdocs", "build", "--strict", "--site-dir",
                           str(tmp_path / "site")], cwd=ROOT, capture_output=True, text=True,
                          env=env, timeout=300, check=False)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    assert "WARNING" not in proc.stderr.replace("NO_MKDOCS_2_WARNING", "")
    assert (tmp_path / "site" / "index.html").is_file()
    assert (tmp_path / "site" / "figures" / "fig_11_10_puma_four_solutions.png").is_file()


def test_the_site_loads_no_script_from_outside():
    """The math renderer is served from the site itself (equations render offline)."""
    import yaml

    class _Loader(yaml.SafeLoader):
        pass

    _Loader.add_multi_constructor("", lambda loader, suffix, node: None)  # !!python/name tags
    conf = yaml.load((ROOT / "mkdocs.yml").read_text(encoding="utf-8"), Loader=_Loader)
    scripts = conf.get("extra_javascript", [])
    assert scripts and not [s for s in scripts if "://" in str(s)]
    for s in scripts:
        assert (ROOT / "docs" / s).is_file(), s
    assert any("mathjax" in s for s in scripts)
