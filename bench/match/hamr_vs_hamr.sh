#!/usr/bin/env bash
# One whole synchronous match, HAMR against HAMR: hamr-sim plus 22 hamr-agent
# processes on 127.0.0.1, 6000 cycles, no game logs. Time the whole command
# (e.g. /usr/bin/time -v bench/match/hamr_vs_hamr.sh BUILD_DIR) for the
# match wall-time figure; the target is 30 s on a 2-core machine. Prints
# the result line (teams, score, cycles).
#   bench/match/hamr_vs_hamr.sh [BUILD_DIR] [PORT]
set -euo pipefail
root="$(cd "$(dirname "$0")/../.." && pwd)"
build="${1:-$root/build}"
port="${2:-6700}"

"$build/sim/match/hamr-sim" server::synch_mode=true server::auto_mode=true \
  server::kick_off_wait=1 server::game_over_wait=1 \
  server::game_logging=false server::text_logging=false hamr::seed=1 hamr::result_file=/dev/null \
  server::port="$port" server::coach_port=$((port + 1)) server::olcoach_port=$((port + 2)) \
  | grep --line-buffered -E '^\{"left"' &
sim=$!
trap 'kill "$sim" 2>/dev/null || true' EXIT
"$root/scripts/start-team" --port "$port" --team HAMR-A --agent "$build/agent/hamr-agent" 2>/dev/null &
"$root/scripts/start-team" --port "$port" --team HAMR-B --agent "$build/agent/hamr-agent" \
  --seed 100 2>/dev/null &
wait "$sim"
trap - EXIT
wait
