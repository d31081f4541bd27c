"""The figure of `bench overload --plot`: update rate and pose age against object count."""

from __future__ import annotations

from pathlib import Path
from typing import Any

PAPER_AVERAGE, PAPER_WORST = 240, 219  # objects at which the reference system failed


def plot_overload(result: dict[str, Any], out_png: str | Path) -> None:
    """Two panels over the object count (log scale): the station's update rate beside the
    headset's frame rate (mean and 1% low), and the age of the headset's object states
    (median, p99, p99 of the 10 nearest the hand); the paper's failure counts marked."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    counts = result["counts"]
    n = [c["objects"] for c in counts]
    fig = Figure(figsize=(8, 6.5), layout="constrained")
    FigureCanvasAgg(fig)
    ax_rate, ax_age = fig.subplots(2, 1, sharex=True)
    ax_rate.plot(n, [c["rate_hz_mean"] for c in counts], "o-", color="tab:blue", label="station updates, mean")
    ax_rate.plot(n, [c["rate_hz_p1_low"] for c in counts], "o--", color="tab:blue", label="station updates, 1% low")
    ax_rate.plot(n, [c["headset_rate_hz_mean"] for c in counts], "s-", color="tab:gray", label="headset frames, mean")
    ax_rate.plot(n, [c["headset_rate_hz_p1_low"] for c in counts], "s--", color="tab:gray", label="headset frames, 1% low")
    ax_rate.set_ylabel("rate (Hz)")
    ax_rate.set_ylim(bottom=0)
    for key, style, label in (("pose_age_ms_p50", "o-", "all objects, median"),
                              ("pose_age_ms_p99", "o--", "all objects, p99"),
                              ("pose_age_ms_p99_near_hand", "^-", "10 nearest the hand, p99")):
        pts = [(c["objects"], c[key]) for c in counts if c[key] is not None]
        if pts:
            ax_age.plot(*zip(*pts), style, label=label)
    ax_age.set_ylabel("pose age at the headset (ms)")
    ax_age.set_yscale("log")
    ax_age.set_xlabel("objects in the scene")
    ax_age.set_xscale("log")
    cap = result.get("bandwidth_bits")
    title = f"bench overload: {result['protocol']}, spawn {result['spawn_rate']:g}/s" + (
        f", cap {cap / 1e6:g} Mbit/s" if cap else "")
    fig.suptitle(f"{title}; reached {result['max_objects_reached']} objects, {result['errors']} errors")
    for ax in (ax_rate, ax_age):
        for x, text in ((PAPER_WORST, "paper: worst"), (PAPER_AVERAGE, "paper: average")):
            ax.axvline(x, color="tab:red", alpha=0.4, linestyle=":")
        ax.grid(True, alpha=0.3, which="both")
        ax.legend(fontsize=8, loc="best")
    ax_rate.annotate("reference fails (219-240)", (PAPER_WORST, 0), xytext=(4, 4), textcoords="offset points",
                     fontsize=8, color="tab:red")
    out = Path(out_png)
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out, format="png")
