"""`--realtime` and `bench latency --load`: the loop thread's priority, and load that ends with the run."""

import multiprocessing as mp
import os

import pytest

from democollect.core.realtime import RealtimeUnavailable, realtime_priority


def test_realtime_priority_is_the_calling_threads_and_is_restored() -> None:
    before = os.sched_getscheduler(0)
    if os.geteuid() != 0:
        with pytest.raises(RealtimeUnavailable, match="CAP_SYS_NICE"):
            with realtime_priority():
                pass
        return
    with realtime_priority(10) as granted:
        assert granted == "SCHED_FIFO priority 10"
        assert os.sched_getscheduler(0) & ~os.SCHED_RESET_ON_FORK == os.SCHED_FIFO
        assert os.sched_getparam(0).sched_priority == 10
    assert os.sched_getscheduler(0) == before


def test_bench_latency_runs_its_load_and_stops_it() -> None:
    from democollect.bench.latency_bench import bench_latency

    r = bench_latency(objects=2, rate_hz=60.0, duration_s=2.0, load=2, realtime=os.geteuid() == 0)
    assert r["load_processes"] == 2
    # goals flowed under the load, and each was counted once on its way (how many of the 120 a shared
    # machine's headset manages to send in the 2 s is the benchmark's figure, not a behaviour)
    assert 0 < r["goals_applied"] <= r["goals_received"] <= r["goals_sent"]
    if os.geteuid() == 0:
        assert r["realtime"].startswith("SCHED_FIFO")
    assert not [p for p in mp.active_children() if p.name.startswith("bench-load")]
    with pytest.raises(ValueError, match="--load"):
        bench_latency(load=-1)
