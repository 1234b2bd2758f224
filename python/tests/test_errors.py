"""Bad input raises SceneError (or ValueError/OSError) with the command
line's text, file, line and field; never a PanicException."""

import math
import time

import pytest

import benchdragon
from conftest import ROOT, run_cli

Q1 = ROOT / "scenes" / "q1_coil_in.ron"


def line_of(text: str, needle: str) -> int:
    """1-based line of the first line containing `needle`."""
    return next(i for i, line in enumerate(text.splitlines(), 1) if needle in line)


def cli_error(path) -> str:
    """The command line's error for the scene file at `path`."""
    done = run_cli("run", path, "--out", path.parent / "out", check=False)
    assert done.returncode != 0
    assert done.stderr.startswith("Error: "), done.stderr
    return done.stderr.removeprefix("Error: ").rstrip("\n")


@pytest.mark.parametrize(
    "change, field, needle",
    [
        (("pitch: 0.55", "pitch: -0.55"), "path.pitch", "pitch: -0.55"),
        (("width: 0.30", "width: -0.30"), "dragon.width", "width: -0.30"),
        (("step: 1.0)", "step: 0.0)"), "time.step", "step: 0.0)"),
    ],
)
def test_an_invalid_value_names_its_file_line_and_field_as_the_cli(tmp_path, change, field, needle):
    text = Q1.read_text().replace(*change)
    path = tmp_path / "bad.ron"
    path.write_text(text)
    with pytest.raises(benchdragon.SceneError) as caught:
        benchdragon.load(path)
    e = caught.value
    assert (e.file, e.line, e.field) == (str(path), line_of(text, needle), field)
    assert e.message and e.message in str(e)
    assert str(e) == cli_error(path)


def test_a_syntax_error_names_its_line_and_column_as_the_cli(tmp_path):
    text = Q1.read_text().replace("speed: 1.0,", "speed: 1.0,,")
    path = tmp_path / "broken.ron"
    path.write_text(text)
    with pytest.raises(benchdragon.SceneError) as caught:
        benchdragon.load(path)
    e = caught.value
    assert e.line == line_of(text, "speed: 1.0,,") and e.col is not None and e.field is None
    assert str(e) == cli_error(path)


def test_loads_names_the_file_it_is_given():
    with pytest.raises(benchdragon.SceneError) as caught:
        benchdragon.loads("Scene(\n  nonsense: 1,\n)", file="mine.ron")
    assert caught.value.file == "mine.ron" and caught.value.line == 2


def test_a_missing_file_is_a_scene_error(tmp_path):
    with pytest.raises(benchdragon.SceneError) as caught:
        benchdragon.load(tmp_path / "nowhere.ron")
    assert caught.value.file == str(tmp_path / "nowhere.ron") and caught.value.line is None


@pytest.mark.parametrize(
    "field, value, named",
    [
        ("path.pitch", -1.0, "path.pitch"),
        ("path.pitch", math.nan, "path.pitch"),
        ("path.pitch", math.inf, "path.pitch"),
        ("path.nope", 1.0, "path.nope"),
        ("dragon.body_count", 1.5, "dragon.body_count"),
        ("dragon.body_count", 1e9, "dragon.body_count"),
        ("name", 1.0, "name"),
    ],
)
def test_a_bad_set_names_the_field_and_leaves_the_scene_unchanged(field, value, named):
    scene = benchdragon.load(Q1)
    before = scene.config
    with pytest.raises(benchdragon.SceneError) as caught:
        scene.set(field, value)
    assert caught.value.field == named and caught.value.file == str(Q1)
    assert caught.value.line is not None
    assert scene.config == before and scene.sets == []


def test_a_bad_set_says_what_the_cli_sweep_says(tmp_path):
    scene = benchdragon.load(Q1)
    with pytest.raises(benchdragon.SceneError) as caught:
        scene.set("path.pitch", -1.0)
    done = run_cli("sweep", Q1, "--set", "path.pitch=-1", "--out", tmp_path, "--quiet", check=False)
    assert done.returncode != 0
    assert caught.value.message in done.stderr


def test_bad_arguments_are_value_errors(tmp_path):
    scene = benchdragon.load(Q1)
    with pytest.raises(ValueError, match="model"):
        scene.run(model="quantum")
    with pytest.raises(benchdragon.SceneError):
        scene.get("path.nope")
    with pytest.raises(ValueError, match="at most"):
        benchdragon.sweep(scene, {"path.pitch": [0.5] * 1000, "head.speed": [1.0] * 1000})
    with pytest.raises(benchdragon.SceneError) as caught:
        benchdragon.sweep(scene, {"path.pitch": [0.55, -1.0]})
    assert caught.value.field == "path.pitch" and caught.value.line is not None
    with pytest.raises(benchdragon.SceneError):
        benchdragon.sweep(scene, {"path.pitch": []})
    with pytest.raises(ValueError):
        benchdragon.sweep(scene, {})
    result = benchdragon.load(ROOT / "scenes" / "q3_min_pitch.ron").run()
    with pytest.raises(ValueError, match="labels"):
        result.write(tmp_path, labels="fr")
    not_a_folder = tmp_path / "file"
    not_a_folder.write_text("mine")
    with pytest.raises(OSError):
        result.write(not_a_folder)
    assert not_a_folder.read_text() == "mine"


def test_an_engine_run_past_its_step_limit_is_refused_before_it_starts():
    text = Q1.read_text().replace("    outputs:", "    engine: (step_hz: 1e6),\n    outputs:", 1)
    scene = benchdragon.loads(text, file="q1_fast_engine.ron")
    start = time.monotonic()
    with pytest.raises(benchdragon.SceneError) as caught:
        scene.run(model="engine")
    assert time.monotonic() - start < 1.0
    assert caught.value.field == "engine.step_hz"
    assert caught.value.line == line_of(text, "step_hz: 1e6")
