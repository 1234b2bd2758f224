"""Ctrl-C (SIGINT) stops a run: the run releases the GIL, the caller's
thread runs Python's signal handlers, and the engine stops at its next
step, an analytic run (its study and every sweep point included) at its
next chain solve."""

import signal
import subprocess
import sys
import time

from conftest import ROOT

SCRIPT = """
import sys, time, benchdragon
scene = benchdragon.load(sys.argv[1])
print("running", flush=True)
start = time.monotonic()
try:
    scene.run(model="engine")
except KeyboardInterrupt:
    print(f"interrupted after {time.monotonic() - start:.3f} s", flush=True)
    raise
print("finished", flush=True)
"""


def interrupt_child(what: str, script: str, *args: str) -> float:
    """Runs `script` with `args` in a child interpreter, sends it SIGINT a
    second after it prints "running", checks that it stopped with
    KeyboardInterrupt, and returns the seconds from the signal to its exit."""
    child = subprocess.Popen(
        [sys.executable, "-c", script, *args],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )
    try:
        assert child.stdout.readline() == "running\n"
        time.sleep(1.0)
        assert child.poll() is None, f"the {what} ended before it could be interrupted"
        sent = time.monotonic()
        child.send_signal(signal.SIGINT)
        out, err = child.communicate(timeout=60)
        stopped_after = time.monotonic() - sent
    finally:
        if child.poll() is None:
            child.kill()
    assert "interrupted after" in out, (out, err)
    assert "finished" not in out
    assert "KeyboardInterrupt" in err
    assert child.returncode != 0
    print(f"{what}: SIGINT to exit {stopped_after:.3f} s")
    return stopped_after


def test_sigint_stops_an_engine_run_promptly():
    # Question 1 by the engine: 36 000 steps, about 15 s of CPU.
    stopped_after = interrupt_child("engine run", SCRIPT, str(ROOT / "scenes" / "q1_coil_in.ron"))
    # Seen within 20 ms, one engine step (well under a millisecond) later
    # stopped; the bound leaves room for a loaded machine and Python's exit.
    assert stopped_after < 5.0, stopped_after


def test_a_run_on_another_thread_is_not_disturbed():
    # The GIL is released: another thread runs Python while a run is under way.
    import threading

    import benchdragon

    scene = benchdragon.load(ROOT / "scenes" / "q1_coil_in.ron")
    ticks = []
    done = threading.Event()

    def tick():
        while not done.is_set():
            ticks.append(time.monotonic())
            time.sleep(0.001)

    ticker = threading.Thread(target=tick)
    ticker.start()
    try:
        result = scene.run()
    finally:
        done.set()
        ticker.join()
    assert result.rust_seconds > 0
    # With the GIL held through the run the ticker would get at most a tick or two.
    assert len(ticks) >= 3, (len(ticks), result.rust_seconds)


# Question 4 with 50 shortening candidates instead of 25, each checked for
# collisions over its whole passage: about 8 s of CPU in the analytic model.
LONG_ANALYTIC = """
import sys, time, benchdragon
text = open(sys.argv[1]).read()
old = "ratios: [1.0, 1.5, 2.0, 3.0, 4.0]"
assert old in text
text = text.replace(old, "ratios: [1.0, 1.25, 1.5, 1.75, 2.0, 2.5, 3.0, 3.5, 4.0, 5.0]")
scene = benchdragon.loads(text, "q4_long.ron")
print("running", flush=True)
start = time.monotonic()
try:
    if sys.argv[2] == "run":
        scene.run()
    else:
        benchdragon.sweep(scene, {"path.ratio": [2.0, 2.5]})
except KeyboardInterrupt:
    print(f"interrupted after {time.monotonic() - start:.3f} s", flush=True)
    raise
print(f"finished after {time.monotonic() - start:.3f} s", flush=True)
"""


def interrupt_long_analytic(how: str) -> float:
    """Interrupts the long analytic `how` ("run" or "sweep") a second in;
    the seconds from the signal to the child's exit."""
    return interrupt_child(f"analytic {how}", LONG_ANALYTIC, str(ROOT / "scenes" / "q4_turnaround.ron"), how)


def test_sigint_stops_an_analytic_study_promptly():
    # The study stops at its next chain solve (microseconds), seen within
    # 20 ms; uninterrupted it would run seconds more. The bound leaves room
    # for a loaded machine and Python's exit.
    assert interrupt_long_analytic("run") < 1.5


def test_sigint_stops_an_analytic_sweep_inside_its_points():
    # Two points of the long study at once: stopped inside them, not after.
    assert interrupt_long_analytic("sweep") < 1.5
