#!/usr/bin/env bash
# One whole synchronous match, HAMR against HAMR: hamr-sim plus 22 hamr-agent
# processes on 127.0.0.1, 6000 cycles, no game logs. Time the whole command
# (e.g. /usr/bin/time -v bench/match/hamr_vs_hamr.sh BUILD_DIR) for the
# match wall-time figure; the target is 30 s on a 2-core machine. Prints
# the result line (teams, score, cycles). TRANSPORT is how the robots reach
# hamr-sim: local (its AF_UNIX sockets, what the manager uses for every
# hamr-sim match; the default) or udp (what other RCSS programs use).
#   bench/match/hamr_vs_hamr.sh [BUILD_DIR] [PORT] [TRANSPORT]
set -euo pipefail
root="$(cd "$(dirname "$0")/../.." && pwd)"
build="${1:-$root/build}"
port="${2:-6700}"
transport="${3:-local}"
case "$transport" in
  local) local_sockets=true ;;
  udp) local_sockets=false ;;
  *) echo "hamr_vs_hamr.sh: TRANSPORT is local or udp, not $transport" >&2; exit 64 ;;
esac

"$build/sim/match/hamr-sim" server::synch_mode=true server::auto_mode=true \
  server::kick_off_wait=1 server::game_over_wait=1 \
  server::game_logging=false server::text_logging=false hamr::seed=1 hamr::result_file=/dev/null \
  hamr::local_sockets="$local_sockets" \
  server::port="$port" server::coach_port=$((port + 1)) server::olcoach_port=$((port + 2)) \
  | grep --line-buffered -E '^\{"left"' &
sim=$!
trap 'kill "$sim" 2>/dev/null || true' EXIT
"$root/scripts/start-team" --port "$port" --team HAMR-A --agent "$build/agent/hamr-agent" \
  -- --transport "$transport" 2>/dev/null &
"$root/scripts/start-team" --port "$port" --team HAMR-B --agent "$build/agent/hamr-agent" \
  --seed 100 -- --transport "$transport" 2>/dev/null &
wait "$sim"
trap - EXIT
wait
