"""The top-level command line: dispatch and what it does with the process's streams."""

import subprocess
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]


def test_output_into_a_closed_pipe_is_no_traceback():
    """`polysusp campaign ... --list | head -1`: the reader stops after one line; the command
    ends quietly with status 0 (it used to print a BrokenPipeError traceback)."""
    proc = subprocess.Popen(
        [sys.executable, "-c", "import sys; from polysusp.cli import main; sys.exit(main())",
         "campaign", str(REPO / "config/config.yaml"), str(REPO / "config/paper.yaml"),
         "--list"],
        stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    first = proc.stdout.readline()
    proc.stdout.close()  # as `head -1` does
    err = proc.stderr.read().decode()
    assert proc.wait(timeout=120) == 0
    assert first.startswith(b"tier paper") and "Traceback" not in err, err
