"""The station core: one loop (station.py) for live, recording, sim runs and benchmarks,
given a clock (clock.py) and a transport (transport.py), emitting recording events to a
tap (tap.py)."""
