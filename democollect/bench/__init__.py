"""The benchmarks behind `democollect bench ...`: plain functions that return figures."""
