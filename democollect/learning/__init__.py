"""Policies on the sim: the gym env with the export's features, and `democollect eval` (docs/learning.md)."""
