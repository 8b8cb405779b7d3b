#!/usr/bin/env bash
# Experiment throughput (issue 11): a hamr-manager of its own plays the `aa`
# plan (HAMR vs HAMR, synchronous hamr-sim) with GAMES games of HALF_TIME
# seconds at each parallel level, and prints per level the wall time, games
# per hour and the CPU seconds per game (the manager's own CPU plus its
# reaped children's: hamr-sim and the 22 robots of each game). A benchmark,
# not a test: figures depend on the machine and its load.
#   bench/experiment/games_per_hour.sh [BUILD_DIR] [GAMES] [HALF_TIME] [LEVELS...]
#   e.g. bench/experiment/games_per_hour.sh build 6 300 1 2 3
set -euo pipefail
root="$(cd "$(dirname "$0")/../.." && pwd)"
build="${1:-$root/build}"
games="${2:-6}"
half_time="${3:-300}"
shift $(($# < 3 ? $# : 3))
levels=("$@")
[ ${#levels[@]} -gt 0 ] || levels=(1 2 3)

dir="$(mktemp -d)"
# The simulator and the robots of BUILD_DIR too, whatever the manager was
# built with (a copy of a build measures what it holds).
"$build/server/app/hamr-manager" --listen 127.0.0.1:0 --db "$dir/hamr.db" \
  --sim "$build/sim/match/hamr-sim" --agent "$build/agent/hamr-agent" \
  --port-base 21000 --port-blocks 8 >"$dir/out" 2>"$dir/err" &
manager=$!
trap 'kill "$manager" 2>/dev/null || true; wait "$manager" 2>/dev/null || true; rm -rf "$dir"' EXIT
port=""
for _ in $(seq 100); do
  port="$(sed -n 's|^hamr-manager listening on http://127.0.0.1:\([0-9]*\)/$|\1|p' "$dir/out")"
  [ -n "$port" ] && break
  sleep 0.1
done
[ -n "$port" ] || { cat "$dir/err" >&2; exit 1; }
token="$(cat "$dir/hamr-token")"
api="http://127.0.0.1:$port/api/v1"
ticks="$(getconf CLK_TCK)"

# CPU seconds of the manager and its reaped children so far.
cpu() { awk -v t="$ticks" '{print ($14 + $15 + $16 + $17) / t}' "/proc/$manager/stat"; }

printf 'parallel games half_time wall_s games_per_hour cpu_s_per_game\n'
for parallel in "${levels[@]}"; do
  start="$(date +%s.%N)"
  cpu_start="$(cpu)"
  id="$(curl -sf -H "Authorization: Bearer $token" -H 'Content-Type: application/json' \
    -d "{\"plan\":\"aa\",\"games\":$games,\"half_time\":$half_time,\"parallel\":$parallel,\"seed\":1}" \
    "$api/experiments" | jq -r .id)"
  while [ "$(curl -sf "$api/experiments/$id" | jq -r .status)" = running ]; do
    sleep 0.5
  done
  # The last game's processes are reaped just after its status is stored.
  sleep 1
  end="$(date +%s.%N)"
  cpu_end="$(cpu)"
  finished="$(curl -sf "$api/experiments/$id" | jq -r .progress.finished)"
  awk -v p="$parallel" -v g="$finished" -v h="$half_time" -v s="$start" -v e="$end" \
    -v c0="$cpu_start" -v c1="$cpu_end" \
    'BEGIN { w = e - s - 1; printf "%d %d %d %.1f %.0f %.1f\n", p, g, h, w, g * 3600 / w, (c1 - c0) / g }'
done
