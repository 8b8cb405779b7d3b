# Telemetry ingest through the store's writer into a file database, and a
# history query on a 1M-row table.
hamr_add_benchmark(store_ingest_bench
  SOURCES ingest_bench.cpp
  DEPS hamr::server_store SQLiteCpp)
