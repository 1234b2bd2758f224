"""Shared fixtures: the repository, its scenes, and the command line's own
output for them, made by running the built binary (the independent truth
the Python results are checked against)."""

import os
import pathlib
import subprocess

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
SCENES = sorted((ROOT / "scenes").glob("*.ron"))
IN_CI = os.environ.get("CI") == "true"


def cli_binary() -> pathlib.Path:
    """The command line, `target/release/benchdragon` (or $BENCHDRAGON_BIN).

    Missing: a failure under CI=true, else a skip saying how to build it."""
    path = pathlib.Path(os.environ.get("BENCHDRAGON_BIN", ROOT / "target" / "release" / "benchdragon"))
    if not path.is_file():
        message = f"{path} is missing: build it with `cargo build --release` first"
        if IN_CI:
            pytest.fail(message)
        pytest.skip(message)
    return path


def run_cli(*args, check=True) -> subprocess.CompletedProcess:
    """Runs the command line with `args`, capturing its output as text."""
    done = subprocess.run([str(cli_binary()), *map(str, args)], capture_output=True, text=True, timeout=900)
    if check and done.returncode != 0:
        raise AssertionError(f"benchdragon {' '.join(map(str, args))} failed:\n{done.stderr}")
    return done


@pytest.fixture(scope="session")
def cli_out(tmp_path_factory) -> pathlib.Path:
    """The folder `benchdragon run scenes/*.ron --out OUT` wrote."""
    out = tmp_path_factory.mktemp("cli")
    run_cli("run", *SCENES, "--out", out, "--quiet")
    return out


def short_engine_scene(tmp_path: pathlib.Path) -> pathlib.Path:
    """Question 1 over its first 8 s: an engine run of a few seconds."""
    text = (ROOT / "scenes" / "q1_coil_in.ron").read_text()
    text = text.replace("end: 300.0", "end: 8.0")
    text = text.replace("report_times: [0.0, 60.0, 120.0, 180.0, 240.0, 300.0]", "report_times: [0.0, 4.0, 8.0]")
    assert "end: 8.0" in text and "[0.0, 4.0, 8.0]" in text, "scenes/q1_coil_in.ron changed its time fields"
    path = tmp_path / "q1_short.ron"
    path.write_text(text)
    return path


def rust_display(v: float) -> str:
    """Rust's `{}` of an f64 (shortest round-trip digits, never an
    exponent, `1` for 1.0) for the values a sample time takes."""
    if v == int(v) and abs(v) < 2**53:
        return ("-" if str(v).startswith("-") else "") + str(abs(int(v)))
    text = repr(v)
    assert "e" not in text, f"{text}: an exponent form this helper does not convert"
    return text
