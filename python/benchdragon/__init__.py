"""The bench dragon (板凳龙, 2024 CUMCM problem A) from Python.

The benchdragon Rust library, not a second implementation: scenes are the
same RON files the command line runs, errors carry the same file, line and
field, and a run's arrays are the rows of the command line's
``trajectory.csv``.

>>> import benchdragon
>>> scene = benchdragon.load("scenes/q1_coil_in.ron")
>>> scene.set("path.pitch", 0.6)          # as --set path.pitch=0.6
>>> r = scene.run()                        # or run(model="engine")
>>> r.x.shape, r.summary["study"]
((301, 224), 'trajectory')
"""

# numpy first: the extension's arrays need its C API, and importing it here
# keeps its one-time cost (a few hundred ms) out of the first run.
import numpy as _numpy  # noqa: F401

from ._benchdragon import (
    HANDLES_CONTEST,
    Result,
    Scene,
    SceneError,
    compare,
    load,
    loads,
    sweep,
)

__all__ = [
    "HANDLES_CONTEST",
    "Result",
    "Scene",
    "SceneError",
    "compare",
    "load",
    "loads",
    "sweep",
]
