# hamr::sim — the RCSS-compatible soccer server, and the hamr-sim program.
