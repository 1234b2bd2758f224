"""Type stubs of benchdragon (the extension module benchdragon._benchdragon)."""

from os import PathLike
from pathlib import Path
from typing import Any, Literal, TypedDict

import numpy as np
import numpy.typing as npt

__all__ = ["HANDLES_CONTEST", "Result", "Scene", "SceneError", "compare", "load", "loads", "sweep"]

HANDLES_CONTEST: int
"""Handles of the contest's dragon (224)."""

FloatArray = npt.NDArray[np.float64]
IntArray = npt.NDArray[np.int64]

class SceneError(Exception):
    """A scene that could not be loaded, changed or run.

    ``str(e)`` is the command line's message (``FILE:LINE: field `FIELD`: MESSAGE``).
    """

    message: str
    """What is wrong, without the place."""
    file: str | None
    """The scene file, as given (``loads``: its ``file`` argument)."""
    line: int | None
    """1-based line of the field (or of a syntax error)."""
    col: int | None
    """1-based column of a syntax error."""
    field: str | None
    """Dotted field path, e.g. ``path.pitch``."""

class Scene:
    """A checked scene: ``load(path)``, ``loads(text)``; ``set`` as ``--set``; ``run``."""

    def set(self, field: str, value: float) -> None:
        """Sets the number at ``field`` (dotted, e.g. ``"path.pitch"``) as
        ``--set field=value`` does and checks the scene again; on
        ``SceneError`` the scene is unchanged."""
    def get(self, field: str) -> Any:
        """The value at ``field`` (dotted, as for ``set``)."""
    @property
    def config(self) -> dict[str, Any]:
        """The whole configuration, defaults filled in, every ``set`` applied."""
    @property
    def sets(self) -> list[tuple[str, float]]:
        """The ``set`` calls so far, in order."""
    @property
    def file(self) -> str:
        """The file named in errors."""
    @property
    def stem(self) -> str:
        """The file stem: the output folder's name."""
    @property
    def name(self) -> str:
        """The scene's title."""
    @property
    def source(self) -> str:
        """The scene's text."""
    @property
    def study(self) -> Literal["trajectory", "first_contact", "min_pitch", "turnaround", "max_head_speed"]:
        """The study the scene asks for."""
    @property
    def times(self) -> FloatArray:
        """Sample times (s), shape (T,)."""
    @property
    def t_end(self) -> float:
        """End of the time span (s)."""
    @property
    def head_speed(self) -> float:
        """Head speed (m/s)."""
    @property
    def handle_count(self) -> int:
        """Handles (224 for the contest's dragon)."""
    @property
    def board_count(self) -> int:
        """Boards (223 for the contest's dragon)."""
    def run(self, model: Literal["analytic", "engine"] = "analytic") -> Result:
        """Runs the study, GIL released; Ctrl-C stops an engine run at its
        next step and an analytic run at its next chain solve
        (``KeyboardInterrupt``). Raises ``SceneError``."""

class Result:
    """One run: arrays of the rows of ``trajectory.csv``, the summary dict, ``write``."""

    @property
    def t(self) -> FloatArray:
        """Sample times (s), shape (T,)."""
    @property
    def x(self) -> FloatArray:
        """Handle x (m), shape (T, H); column 0 is the head's front handle."""
    @property
    def y(self) -> FloatArray:
        """Handle y (m), shape (T, H)."""
    @property
    def speed(self) -> FloatArray:
        """Handle speed (m/s), shape (T, H)."""
    @property
    def summary(self) -> dict[str, Any]:
        """The dict equal to the run's ``summary.json``."""
    @property
    def model(self) -> Literal["analytic", "engine"]:
        """The model that ran."""
    @property
    def study(self) -> str:
        """The study."""
    @property
    def rust_seconds(self) -> float:
        """Seconds the run took in Rust (without making the arrays and dict)."""
    def write(
        self,
        out_dir: str | PathLike[str],
        labels: Literal["en", "zh"] | None = None,
        pictures: Literal["svg", "png"] | None = None,
        animation: bool | None = None,
    ) -> Path:
        """Writes ``out_dir/STEM/`` exactly as ``benchdragon run`` does; returns the folder."""

class Comparison(TypedDict):
    """What ``compare`` returns."""

    analytic: Result
    engine: Result
    t: FloatArray
    position_error: FloatArray
    speed_error: FloatArray
    max_position_error: float
    rms_position_error: float
    max_speed_error: float
    max_position_error_at: dict[str, float] | None
    max_speed_error_at: dict[str, float] | None
    max_joint_error: float
    max_path_error: float
    engine_steps: int
    summary: dict[str, Any]
    """The summary ``benchdragon compare`` writes as ``summary.json``."""

class Sweep(TypedDict):
    """What ``sweep`` returns: one entry per grid point."""

    values: dict[str, FloatArray]
    collision_time: FloatArray
    colliding_boards: IntArray
    min_separation: FloatArray
    peak_speed: FloatArray
    peak_handle: IntArray
    peak_time: FloatArray

def load(path: str | PathLike[str]) -> Scene:
    """Reads and checks the scene file at ``path``. Raises ``SceneError``."""

def loads(text: str, file: str = "scene.ron") -> Scene:
    """Parses and checks scene text; ``file`` names it in errors and outputs."""

def compare(scene: Scene) -> Comparison:
    """Both models on the scene's samples, as ``benchdragon compare``."""

def sweep(scene: Scene, grid: dict[str, list[float]]) -> Sweep:
    """The analytic model over the grid (last field fastest), as ``benchdragon sweep``."""
