"""The console script answers single-call commands without loading numba (its import and
kernel loading cost more than the one call saves); results are the numpy path's, equal."""
from __future__ import annotations

import json
import os
import subprocess
import sys

import numpy as np
import pytest

from armkit.models import get

CODE = ("import sys, atexit\n"
        "atexit.register(lambda: print('NUMBA' if 'numba' in sys.modules else 'NONUMBA',"
        " file=sys.stderr))\n"
        "sys.argv = ['armkit'] + sys.argv[1:]\n"
        "from armkit.cli import console_main\n"
        "console_main()\n")


def _script(*argv, **env):
    e = {k: v for k, v in os.environ.items() if not k.startswith("ARMKIT_NO_NUMBA")}
    e.update(env)
    return subprocess.run([sys.executable, "-c", CODE, *argv], capture_output=True, text=True,
                          timeout=600, env=e, check=False)


@pytest.mark.parametrize("argv", [["fk", "puma560", "0.1", "0.2", "0.3", "0", "0", "0",
                                   "--json"], ["robots"], ["show", "puma560"]])
def test_single_call_commands_skip_numba(argv):
    p = _script(*argv)
    assert p.returncode == 0, p.stderr
    assert p.stderr.strip().endswith("NONUMBA")


def test_fk_result_is_the_same():
    p = _script("fk", "puma560", "0.1", "0.2", "0.3", "0.4", "0.5", "0.6", "--json")
    T = np.array(json.loads(p.stdout)["matrix"])
    q = np.array([0.1, 0.2, 0.3, 0.4, 0.5, 0.6])
    np.testing.assert_allclose(T, get("puma560").fk(q), atol=1e-12)


def test_asking_for_numba_keeps_it():
    p = _script("fk", "puma560", "0", "0", "0", "0", "0", "0", ARMKIT_NUMBA="1")
    assert p.returncode == 0, p.stderr
    assert p.stderr.strip().endswith("NUMBA") and not p.stderr.strip().endswith("NONUMBA")
