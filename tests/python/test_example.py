"""The worked example of docs/python.md runs and writes its figure."""

import os
import subprocess
import sys

from conftest import SOURCE_DIR


def test_the_paper_study_example_runs(tmp_path):
    figure = tmp_path / "tracking.png"
    p = subprocess.run([sys.executable, str(SOURCE_DIR / "python" / "examples" / "paper_study.py"), str(figure)],
                       capture_output=True, text=True, env=dict(os.environ), check=False)
    assert p.returncode == 0, p.stderr
    lines = p.stdout.splitlines()
    assert [line.split()[0] for line in lines] == ["proposed", "classic", "wrote", "lqr"]
    assert figure.stat().st_size > 10_000 and figure.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
