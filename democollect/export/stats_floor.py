"""A floor under the dataset's per-column spread, so that normalisation does not amplify noise.

LeRobot normalises each column by the dataset's statistics (`meta/stats.json`): (x - mean) /
(std + 1e-8), or by min..max. A column that is constant for the task up to noise gets a
tiny std, and dividing by it turns the noise into a signal of unit size: in a top-down task
the end effector's qz and qw vary by about 5e-5 (the controller's wobble), so 1e-4 of sim
noise reads as two standard deviations. A policy learns to read it, and then acts on noise:
an ACT trained on pick_place moved its goal by 89 mm for a 1e-4 change of `ee.qz`, and in
closed loop it went for the wrong place (measured; docs/learning.md).

After the dataset is written, each column's std is raised to at least its floor, and its
min..max widened (about its middle) to at least twice the floor. The floor is what a column's
unit can mean: 1e-3 for positions (m), widths (m), joint angles (rad) and quaternion
components; 1 for a 0/1 flag (`*.visible`). Columns that vary more are untouched, and so is
the data itself. The measured values of each floored column are kept in
`meta/democollect_stats_floor.json`.
"""

from __future__ import annotations

import json
import math
from pathlib import Path

from democollect.export.features import ACTION, ENVIRONMENT, STATE

STATS = Path("meta") / "stats.json"
INFO = Path("meta") / "info.json"
FLOORED = Path("meta") / "democollect_stats_floor.json"
FEATURES = (STATE, ENVIRONMENT, ACTION)
DEFAULT_FLOOR = 1e-3  # m, rad or quaternion units
FLAG_FLOOR = 1.0
FLAG_SUFFIXES = (".visible",)


def column_floor(name: str) -> float:
    """The least std a column of this element name is normalised by."""
    return FLAG_FLOOR if name.endswith(FLAG_SUFFIXES) else DEFAULT_FLOOR


def floor_stats(root: str | Path) -> dict[str, dict[str, dict[str, float]]]:
    """Apply the floors to `root`'s meta/stats.json; returns {feature: {name: measured}} of the floored columns.

    Also writes that mapping to meta/democollect_stats_floor.json. A dataset without stats or
    names (nothing exported yet) is left as it is.
    """
    root = Path(root)
    if not (root / STATS).is_file() or not (root / INFO).is_file():
        return {}
    stats = json.loads((root / STATS).read_text())
    features = json.loads((root / INFO).read_text()).get("features", {})
    floored: dict[str, dict[str, dict[str, float]]] = {}
    for key in FEATURES:
        names = features.get(key, {}).get("names")
        s = stats.get(key)
        if not names or not s or "std" not in s:
            continue
        for i, name in enumerate(names):
            measured = _floor_column(s, i, column_floor(name))
            if measured:
                floored.setdefault(key, {})[name] = measured
    (root / STATS).write_text(json.dumps(stats, indent=4))
    (root / FLOORED).write_text(json.dumps({"floors": {"default": DEFAULT_FLOOR, "flags": FLAG_FLOOR},
                                            "columns": floored}, indent=2))
    return floored


def _floor_column(s: dict, i: int, floor: float) -> dict[str, float]:
    """Floor column i of one feature's stats in place; the measured values when it was floored."""
    measured: dict[str, float] = {}
    std = float(s["std"][i])
    if not std >= floor:  # NaN too
        measured["std"] = std
        s["std"][i] = floor
    if "min" in s and "max" in s:
        lo, hi = float(s["min"][i]), float(s["max"][i])
        if math.isfinite(lo) and math.isfinite(hi) and hi - lo < 2 * floor:
            measured.update(min=lo, max=hi)
            mid = 0.5 * (lo + hi)
            s["min"][i], s["max"][i] = mid - floor, mid + floor
    return measured
