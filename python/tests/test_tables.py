"""A run's arrays are the command line's trajectory.csv, and its dict and
files are the command line's summary.json and folder."""

import csv
import io
import json

import numpy as np
import pytest

import benchdragon
from conftest import ROOT, SCENES, rust_display, run_cli, short_engine_scene


def csv_text(result: benchdragon.Result) -> bytes:
    """trajectory.csv made from the arrays: t as Rust prints it, handles,
    x, y and speed with 12 decimals (correctly rounded, as the tool's)."""
    out = io.StringIO()
    out.write("t,handle,x,y,speed\n")
    for k, t in enumerate(result.t):
        ts = rust_display(float(t))
        for h in range(result.x.shape[1]):
            out.write(f"{ts},{h},{result.x[k, h]:.12f},{result.y[k, h]:.12f},{result.speed[k, h]:.12f}\n")
    return out.getvalue().encode()


def test_q1_arrays_equal_the_cli_trajectory_csv_bit_for_bit(cli_out):
    r = benchdragon.load(ROOT / "scenes" / "q1_coil_in.ron").run()
    assert r.t.shape == (301,) and r.x.shape == r.y.shape == r.speed.shape == (301, 224)
    expected = (cli_out / "q1_coil_in" / "trajectory.csv").read_bytes()
    assert csv_text(r) == expected
    # summary.json's rows (shortest round-trip floats) are the same states
    # evaluated again at the report times (model.state(t)), not copied from
    # the table: they agree to 1.9e-12 m (measured), not to the bit.
    rows = json.loads((cli_out / "q1_coil_in" / "summary.json").read_text())["report"]
    assert len(rows) == 6 * 7
    for row in rows:
        k = int(np.flatnonzero(r.t == row["t"])[0])
        h = row["handle"]
        got = np.array([r.x[k, h], r.y[k, h], r.speed[k, h]])
        assert np.abs(got - [row["x"], row["y"], row["speed"]]).max() < 1e-11


def test_the_arrays_are_float64_buffers_not_objects():
    r = benchdragon.load(ROOT / "scenes" / "q1_coil_in.ron").run()
    for a in (r.t, r.x, r.y, r.speed):
        assert a.dtype == np.float64 and a.flags.c_contiguous
    # One buffer per array, moved from Rust: a reshaped view of it.
    assert r.x.base is not None and r.x.base.shape == (301 * 224,)


@pytest.mark.parametrize("scene", SCENES, ids=[s.stem for s in SCENES])
def test_every_study_dict_and_folder_equal_the_cli(scene, cli_out, tmp_path):
    r = benchdragon.load(scene).run()
    expected_dir = cli_out / scene.stem
    assert r.summary == json.loads((expected_dir / "summary.json").read_text())
    written = r.write(tmp_path)
    assert written == tmp_path / scene.stem
    names = sorted(p.name for p in expected_dir.iterdir())
    assert sorted(p.name for p in written.iterdir()) == names
    for name in names:
        assert (written / name).read_bytes() == (expected_dir / name).read_bytes(), name


def test_an_engine_run_dict_and_table_equal_the_cli(tmp_path):
    scene = short_engine_scene(tmp_path)
    run_cli("run", scene, "--out", tmp_path / "cli", "--model", "engine", "--quiet")
    r = benchdragon.load(scene).run(model="engine")
    assert r.model == "engine"
    assert r.summary == json.loads((tmp_path / "cli" / "q1_short" / "summary.json").read_text())
    assert csv_text(r) == (tmp_path / "cli" / "q1_short" / "trajectory.csv").read_bytes()


def test_set_is_the_scene_written_with_that_value(tmp_path):
    text = (ROOT / "scenes" / "q2_collision.ron").read_text()
    assert text.count("pitch: 0.55") == 1
    changed = benchdragon.load(ROOT / "scenes" / "q2_collision.ron")
    changed.set("path.pitch", 0.6)
    assert changed.get("path.pitch") == 0.6 and changed.sets == [("path.pitch", 0.6)]
    written = benchdragon.loads(text.replace("pitch: 0.55", "pitch: 0.6"), file="q2_collision.ron")
    a, b = changed.run(), written.run()
    assert a.summary == b.summary
    assert np.array_equal(a.x, b.x) and np.array_equal(a.speed, b.speed)


def test_sweep_equals_the_cli_sweep_csv(tmp_path):
    scene_path = ROOT / "scenes" / "q2_collision.ron"
    values = [0.5, 0.55, 0.6]
    run_cli("sweep", scene_path, "--set", "path.pitch=0.5,0.55,0.6", "--out", tmp_path, "--quiet")
    got = benchdragon.sweep(benchdragon.load(scene_path), {"path.pitch": values})
    assert got["values"]["path.pitch"].tolist() == values
    rows = list(csv.DictReader((tmp_path / "q2_collision-sweep" / "sweep.csv").open()))
    assert len(rows) == 3
    for k, row in enumerate(rows):
        assert row["path.pitch"] == rust_display(values[k])
        if row["collision_time"]:
            assert row["collision_time"] == f"{got['collision_time'][k]:.9f}"
            boards = [str(b) for b in got["colliding_boards"][k]]
        else:
            assert np.isnan(got["collision_time"][k])
            boards = ["", ""] if list(got["colliding_boards"][k]) == [0, 0] else ["bad"]
        assert [row["colliding_board_a"], row["colliding_board_b"]] == boards
        assert row["min_separation"] == f"{got['min_separation'][k]:.12f}"
        assert row["peak_speed"] == f"{got['peak_speed'][k]:.12f}"
        assert row["peak_handle"] == str(got["peak_handle"][k])
        assert row["peak_time"] == rust_display(float(got["peak_time"][k]))


def test_a_sweep_keeps_the_scenes_sets():
    scene = benchdragon.load(ROOT / "scenes" / "q2_collision.ron")
    scene.set("head.speed", 1.5)
    swept = benchdragon.sweep(scene, {"path.pitch": [0.55]})
    assert swept["collision_time"][0] == scene.run().summary["collision_time"]


def test_compare_equals_the_cli_compare(tmp_path):
    scene = short_engine_scene(tmp_path)
    run_cli("compare", scene, "--out", tmp_path)
    expected = json.loads((tmp_path / "q1_short-compare" / "summary.json").read_text())
    got = benchdragon.compare(benchdragon.load(scene))
    for key in (
        "max_position_error",
        "rms_position_error",
        "max_speed_error",
        "max_joint_error",
        "max_path_error",
        "engine_steps",
        "max_position_error_at",
        "max_speed_error_at",
    ):
        assert got[key] == expected[key], key
    assert got["t"].shape == (expected["samples"],)
    assert got["position_error"].shape == (expected["samples"], 224)
    assert got["position_error"].max() == got["max_position_error"]
    assert got["analytic"].model == "analytic" and got["engine"].model == "engine"
