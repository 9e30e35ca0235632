"""The command's progress line fits an 80-column terminal; into a log it is plain lines, no "\\r"."""

import fcntl
import os
import pty
import struct
import subprocess
import termios

from conftest import EXE, SMALL_TUNE, set_args

TUNE = ["tune", "--max-evals", "40", *set_args(SMALL_TUNE)]


def test_into_a_log_the_progress_is_plain_lines(tmp_path):
    done = subprocess.run([EXE, *TUNE, "--verbose", "--out", tmp_path], capture_output=True, text=True)
    assert done.returncode in (0, 1), done.stderr
    assert "\r" not in done.stderr and "\033[K" not in done.stderr
    progress = [line for line in done.stderr.splitlines() if line.startswith("dctsync tune: point ")]
    assert progress, done.stderr


def test_on_a_terminal_every_progress_line_fits_its_width(tmp_path):
    controller, terminal = pty.openpty()
    fcntl.ioctl(terminal, termios.TIOCSWINSZ, struct.pack("HHHH", 24, 80, 0, 0))
    child = subprocess.Popen([EXE, *TUNE, "--out", tmp_path], stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL,
                             stderr=terminal)
    os.close(terminal)
    output = b""
    while True:
        try:
            chunk = os.read(controller, 65536)
        except OSError:  # the child closed the terminal
            break
        if not chunk:
            break
        output += chunk
    child.wait()
    os.close(controller)
    text = output.decode("utf-8")
    shown = [part.replace("\033[K", "") for line in text.split("\n") for part in line.split("\r")]
    progress = [s for s in shown if s.startswith("dctsync tune: point ")]
    assert progress, text
    assert max(len(s) for s in progress) <= 79, max(progress, key=len)
