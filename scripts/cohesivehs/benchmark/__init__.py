"""The parts of scripts/benchmark.py, one module each (calibrate, table,
scaling, speed, accuracy, stability), on their shared core."""
