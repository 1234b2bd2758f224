"""The notebook-style example answers the five questions (and draws its
plot when matplotlib is installed; without it the answers still print)."""

import importlib.util
import json
import subprocess
import sys

from conftest import ROOT

EXAMPLE = ROOT / "python" / "examples" / "five_questions.py"


def test_the_example_prints_the_five_answers_of_the_summaries(tmp_path, cli_out):
    done = subprocess.run(
        [sys.executable, str(EXAMPLE)],
        capture_output=True,
        text=True,
        timeout=600,
        env={"BENCHDRAGON_EXAMPLE_OUT": str(tmp_path), "MPLBACKEND": "Agg", "PATH": "/usr/bin:/bin"},
    )
    assert done.returncode == 0, done.stderr
    summary = {s: json.loads((cli_out / s / "summary.json").read_text()) for s in ("q2_collision", "q3_min_pitch", "q5_speed_limit")}
    assert f"at t = {summary['q2_collision']['collision_time']:.6f} s" in done.stdout
    assert f"minimum pitch {summary['q3_min_pitch']['min_pitch']:.6f} m" in done.stdout
    assert f"at most {summary['q5_speed_limit']['max_head_speed']:.6f} m/s" in done.stdout
    for q in ("Q1:", "Q2:", "Q3:", "Q4:", "Q5:"):
        assert q in done.stdout
    if importlib.util.find_spec("matplotlib") is not None:
        assert (tmp_path / "q1_dragon.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    else:
        assert "matplotlib is not installed" in done.stdout
