# %% [markdown]
# # The five questions of the bench dragon, from Python
#
# Each cell runs one of the contest's scenes (`scenes/q*.ron`, the same
# files the command line runs) with the analytic model and reads the answer
# from the run's numpy arrays or its summary (the dict equal to
# `summary.json`). The last cell plots question 1 with matplotlib, if it is
# installed (`pip install matplotlib`), into `results/python/` (or
# $BENCHDRAGON_EXAMPLE_OUT); everything else needs only numpy.
#
# Run it as a script from anywhere (`python python/examples/five_questions.py`)
# or cell by cell in an editor that knows `# %%` cells.

# %%
import os
import pathlib

import numpy as np

import benchdragon

ROOT = pathlib.Path(__file__).resolve().parents[2]
SCENES = ROOT / "scenes"

# %% [markdown]
# ## Question 1: positions and speeds while coiling in, t = 0 … 300 s

# %%
q1 = benchdragon.load(SCENES / "q1_coil_in.ron").run()
handles = {"head": 0, "body 1": 1, "body 51": 51, "body 101": 101, "body 151": 151, "body 201": 201, "tail (rear)": 223}
rows = [int(np.flatnonzero(q1.t == t)[0]) for t in (0, 60, 120, 180, 240, 300)]
print("Q1: handle x, y (m) and speed (m/s) at t = 0, 60, …, 300 s")
for name, h in handles.items():
    cells = "  ".join(f"({q1.x[k, h]:9.6f}, {q1.y[k, h]:9.6f}) {q1.speed[k, h]:.6f}" for k in rows)
    print(f"  {name:12} {cells}")

# %% [markdown]
# ## Question 2: when do boards first touch?

# %%
q2 = benchdragon.load(SCENES / "q2_collision.ron").run()
a, b = q2.summary["colliding_boards"]
print(f"Q2: boards {a} and {b} touch first, at t = {q2.summary['collision_time']:.6f} s")
print(f"    the head is then at ({q2.x[-1, 0]:.6f}, {q2.y[-1, 0]:.6f}) m, at {q2.speed[-1, 0]:.6f} m/s")

# %% [markdown]
# ## Question 3: the smallest pitch that lets the head reach the turnaround circle

# %%
q3 = benchdragon.load(SCENES / "q3_min_pitch.ron").run()
print(f"Q3: minimum pitch {q3.summary['min_pitch']:.6f} m")

# %% [markdown]
# ## Question 4: the S-shaped turnaround, and whether it can be shortened

# %%
q4 = benchdragon.load(SCENES / "q4_turnaround.ron").run()
print(f"Q4: the S-curve is {q4.summary['turnaround_length']:.6f} m long")
for row in q4.summary["report"]:
    if row["handle"] == 0:
        print(f"    head at t = {row['t']:6.1f} s: ({row['x']:10.6f}, {row['y']:10.6f}) m, {row['speed']:.6f} m/s")
print("    " + q4.summary["shortening_conclusion"])

# %% [markdown]
# ## Question 5: the fastest head speed with every handle at most 2 m/s

# %%
q5 = benchdragon.load(SCENES / "q5_speed_limit.ron").run()
print(
    f"Q5: the head may go at most {q5.summary['max_head_speed']:.6f} m/s "
    f"(handle {q5.summary['peak_handle']} then reaches {q5.summary['speed_limit']} m/s)"
)

# %% [markdown]
# ## A sweep: how the first contact moves with the pitch
#
# `sweep` runs the scene at every value, on all cores, as
# `benchdragon sweep --set path.pitch=…` does.

# %%
pitches = [0.50, 0.55, 0.60, 0.65]
swept = benchdragon.sweep(benchdragon.load(SCENES / "q2_collision.ron"), {"path.pitch": pitches})
for p, t in zip(pitches, swept["collision_time"]):
    print(f"    pitch {p:.2f} m: " + ("no contact within the scene's span" if np.isnan(t) else f"first contact at {t:.3f} s"))

# %% [markdown]
# ## Plot: question 1's dragon at t = 300 s and the head's track

# %%
try:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError:
    print("matplotlib is not installed: no plot (pip install matplotlib)")
else:
    fig, ax = plt.subplots(figsize=(7, 7))
    ax.plot(q1.x[:, 0], q1.y[:, 0], lw=0.8, color="0.6", label="head, t = 0 … 300 s")
    ax.plot(q1.x[-1], q1.y[-1], "-o", ms=1.5, lw=0.8, color="tab:red", label="all 224 handles at t = 300 s")
    ax.set_aspect("equal")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_title("Question 1: coiling in")
    ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.09), ncol=2, frameon=False)
    fig.tight_layout()
    out = pathlib.Path(os.environ.get("BENCHDRAGON_EXAMPLE_OUT", ROOT / "results" / "python"))
    out.mkdir(parents=True, exist_ok=True)
    fig.savefig(out / "q1_dragon.png", dpi=120)
    print(f"plot written to {out / 'q1_dragon.png'}")
