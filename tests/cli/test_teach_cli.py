"""armkit teach: scripts on standard input, exit codes, two pendants at once."""
import os
import signal
import subprocess
import sys

import numpy as np
import pytest

from armkit import store

ARMKIT = [sys.executable, "-c",
          "import sys; from armkit.cli import main; sys.exit(main(sys.argv[1:]))"]

SCRIPT = """\
mode joint
step 10 deg
jog 2 + 2
jog 3 - 3
here P1
jog 1 + 3
here #P2
record R1 25
jog 1 - 6
stop
play 50
program DEMO
"""


def teach(db, text, *extra, user="ann"):
    env = {**os.environ, "ARMKIT_USER": user}
    return subprocess.run([*ARMKIT, "teach", "puma560", "--cell",
                           db, *extra], input=text, capture_output=True, text=True, env=env, check=False,
                          timeout=120)


def test_script_on_stdin(tmp_path):
    db = os.fspath(tmp_path / "c.db")
    r = teach(db, SCRIPT)
    assert r.returncode == 0, r.stderr
    assert "P1 taught (transformation)" in r.stdout
    assert "saved recording R1" in r.stdout
    with store.open(db) as c:
        assert c.path("TAUGHT").locations == ("P1", "#P2")
        assert c.location("P1").taught_by == "ann"
        assert c.recording("R1").rate == 25
        assert c.program("DEMO").source.splitlines()[-3:] == ["MOVE P1", "MOVE #P2", ".END"]


def test_exit_codes(tmp_path):
    db = os.fspath(tmp_path / "c.db")
    r = teach(db, "here A\nfly\nhere B\n")
    assert r.returncode == 2 and "line 2" in r.stderr and "unknown command" in r.stderr
    with store.open(db) as c:
        assert c.has_location("A") and not c.has_location("B")
    r = teach(db, "jog 3 + 100\nhere C\n")
    assert r.returncode == 1 and "FAULT JOINT_LIMIT" in r.stdout
    with store.open(db) as c:
        assert c.has_location("C")
    r = teach(db, "here D\n", "--robot-is-not-an-option")
    assert r.returncode == 2


def test_refuses_yaml_and_unknown_robot(tmp_path):
    y = tmp_path / "cell.yaml"
    y.write_text("armkit_cell: 1\nlocations: {}\n")
    r = teach(os.fspath(y), "here A\n")
    assert r.returncode == 2 and "armkit cell import" in r.stderr
    assert y.read_text() == "armkit_cell: 1\nlocations: {}\n"
    r = subprocess.run([*ARMKIT, "teach", "r2d2", "--cell",
                        os.fspath(tmp_path / "x.db")], input="", capture_output=True, check=False,
                       text=True, timeout=60)
    assert r.returncode == 2 and "unknown robot" in r.stderr


def test_two_pendants_teaching_into_one_cell(tmp_path):
    db = os.fspath(tmp_path / "c.db")
    store.open(db).close()
    n = 15

    def script(tag):
        lines = ["step 3 deg"]
        for i in range(n):
            lines += [f"jog {1 + i % 3} {'+' if i % 2 else '-'}", f"here {tag}{i}"]
        return "\n".join(lines) + "\n"

    env = dict(os.environ)
    procs = [subprocess.Popen([*ARMKIT, "teach", "puma560",
                               "--cell", db, "--path", f"PATH{tag}", "--user", tag],
                              stdin=subprocess.PIPE, stdout=subprocess.PIPE,
                              stderr=subprocess.PIPE, text=True, env=env)
             for tag in ("A", "B")]
    for p, tag in zip(procs, ("A", "B")):
        p.stdin.write(script(tag))
        p.stdin.close()
    for p in procs:
        p.wait(timeout=120)
        assert p.returncode == 0, p.stderr.read()
    with store.open(db) as c:
        names = {x.name for x in c.locations()}
        assert names == {f"{t}{i}" for t in "AB" for i in range(n)}
        assert c.path("PATHA").locations == tuple(f"A{i}" for i in range(n))
        assert c.path("PATHB").locations == tuple(f"B{i}" for i in range(n))
        assert {c.location("B3").taught_by, c.location("A3").taught_by} == {"A", "B"}


def test_key_pendant_on_a_terminal(tmp_path):
    pty = pytest.importorskip("pty")
    import select
    import time

    db = os.fspath(tmp_path / "k.db")
    pid, fd = pty.fork()
    if pid == 0:  # the child: armkit teach on the pseudo-terminal
        os.execv(sys.executable, [*ARMKIT, "teach", "puma560", "--cell", db])
    seen = b""

    def until(text, timeout=60.0):
        nonlocal seen
        end = time.time() + timeout
        while text.encode() not in seen:
            assert time.time() < end, f"no {text!r} on the screen: {seen[-600:]!r}"
            if select.select([fd], [], [], 0.2)[0]:
                try:
                    seen += os.read(fd, 65536)
                except OSError:
                    break

    try:
        until("pendant ready")
        for key, shows in (("]", "step 10 mm / 5 deg"), ("2", "jog joint 2 +: ok"),
                           ("w", "jog joint 2 -: ok"), ("2", "J2=  95.000"), ("m", "mode world")):
            os.write(fd, key.encode())
            until(shows)
        os.write(fd, b"h")
        until("HERE name")
        os.write(fd, b"#P1\n")
        until("#P1 taught (precision point)")
        os.write(fd, b"x")
    finally:
        # never hang the suite: give the pendant 20 s to exit, then kill it
        end = time.time() + 20.0
        done, status = os.waitpid(pid, os.WNOHANG)
        while done == 0 and time.time() < end:
            time.sleep(0.05)
            done, status = os.waitpid(pid, os.WNOHANG)
        if done == 0:
            os.kill(pid, signal.SIGKILL)
            _, status = os.waitpid(pid, 0)
        os.close(fd)
    assert os.waitstatus_to_exitcode(status) == 0
    with store.open(db) as c:
        assert c.path("TAUGHT").locations == ("#P1",)
        assert c.location("#P1").joints[1] == pytest.approx(np.radians(95.0))
