# Benchmarks: Google Benchmark binaries, run by hand (see docs/benchmarks.md).
