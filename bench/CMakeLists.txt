# Benchmark programs: speed is measured by programs, not by timed tests.
