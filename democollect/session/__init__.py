"""Sessions: the episode lifecycle (manager.py), the station assembled for a session
(stations.py), the runs behind `record`, `teleop` and `sim` (runs.py) and the operator's
status view (status_view.py)."""

from democollect.session.manager import EpisodeManager, EpisodeResult, SessionConfig, SessionSummary
from democollect.session.runs import run_record, run_sim, run_teleop
from democollect.session.stations import open_sim_station, open_station, sim_headset_thread

__all__ = [
    "EpisodeManager", "EpisodeResult", "SessionConfig", "SessionSummary", "open_sim_station", "open_station",
    "run_record", "run_sim", "run_teleop", "sim_headset_thread",
]
