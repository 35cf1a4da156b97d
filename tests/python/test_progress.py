# SPDX-License-Identifier: MIT
"""Progress on standard error only when it is a terminal (issue 18): the
report's progress line, drawn on a terminal and absent from a pipe."""
import io
import os
import pty
import subprocess
import sys

from ffe._progress import Progress

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))


class _Tty(io.StringIO):
    def isatty(self):
        return True


def test_progress_draws_on_a_terminal_only():
    tty, pipe = _Tty(), io.StringIO()
    for stream in (tty, pipe):
        with Progress("work", 4, stream=stream) as p:
            for k in range(4):
                p.step("item %d" % k)
    out = tty.getvalue()
    assert "work: 4/4 (100%) item 3" in out and "work: done in" in out
    assert pipe.getvalue() == ""


def test_report_shows_progress_on_a_terminal(tmp_path):
    """The cases-file report run under a pseudo-terminal writes 'report: k/N'
    lines to it; the same run into a pipe writes none to stderr."""
    cases = tmp_path / "cases.json"
    cases.write_text('[{"center": [0.3, 0.2, 2], "axis_x": [1, 0, 0], "axis_y": [0, 1, 0],'
                     ' "len_x": 1, "len_y": 0.5}]')
    env = dict(os.environ, PYTHONPATH=os.environ.get("FFE_PYTHONPATH") or os.path.join(ROOT, "python"))
    cmd = [sys.executable, "-m", "ffe", "report", str(cases), "--out", str(tmp_path / "out")]
    master, slave = pty.openpty()
    r = subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=slave, env=env, timeout=600)
    os.close(slave)
    seen = b""
    try:
        while True:
            chunk = os.read(master, 4096)
            if not chunk:
                break
            seen += chunk
    except OSError:
        pass
    os.close(master)
    assert r.returncode == 0
    assert b"report: 1/1" in seen, seen
    r = subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, env=env, timeout=600)
    assert r.returncode == 0 and b"report:" not in r.stderr
