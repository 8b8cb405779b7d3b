#!/usr/bin/env bash
# The manager's own CPU for one full-length synchronous game, two managers
# compared at the same moment (issue 11): manager A and manager B each start
# on an empty database, with the same hamr-sim and hamr-agent, and play one
# `aa` game (HAMR vs HAMR, seed 1) at the same time; per pair it prints each
# manager's user and system CPU seconds over its game (its own threads only,
# /proc/PID/stat fields 14 and 15: not the simulator's nor the robots'),
# and the wall time. PAIRS pairs run one after the other. A benchmark, not a
# test: the figures depend on the machine and its load, so only the two
# managers of one pair compare.
#   bench/experiment/manager_cpu_pairs.sh MANAGER_A MANAGER_B SIM AGENT [PAIRS] [HALF_TIME]
#   e.g. bench/experiment/manager_cpu_pairs.sh /tmp/base/hamr-manager build/server/app/hamr-manager \
#          build/sim/match/hamr-sim build/agent/hamr-agent 3
set -euo pipefail
[ $# -ge 4 ] || { sed -n '2,13p' "$0" >&2; exit 2; }
manager_a="$1"
manager_b="$2"
sim="$3"
agent="$4"
pairs="${5:-3}"
half_time="${6:-300}"
ticks="$(getconf CLK_TCK)"
dir="$(mktemp -d)"
trap 'rm -rf "$dir"' EXIT

# one_game MANAGER PORT_BASE OUT: one game through a manager of its own;
# writes "user sys wall" to OUT.
one_game() {
  local run
  run="$(mktemp -d "$dir/game.XXXXXX")"
  nice -n 10 "$1" --listen 127.0.0.1:0 --db "$run/hamr.db" --sim "$sim" --agent "$agent" \
    --port-base "$2" --port-blocks 4 >"$run/out" 2>"$run/err" &
  local manager=$! port="" token api id start u0 s0 u1 s1
  for _ in $(seq 300); do
    port="$(sed -n 's|^hamr-manager listening on http://127.0.0.1:\([0-9]*\)/$|\1|p' "$run/out")"
    [ -n "$port" ] && break
    sleep 0.1
  done
  [ -n "$port" ] || { cat "$run/err" >&2; kill "$manager"; return 1; }
  token="$(cat "$run/hamr-token")"
  api="http://127.0.0.1:$port/api/v1"
  read -r u0 s0 < <(awk '{print $14, $15}' "/proc/$manager/stat")
  start="$(date +%s.%N)"
  id="$(curl -sf -H "Authorization: Bearer $token" -H 'Content-Type: application/json' \
    -d "{\"plan\":\"aa\",\"games\":1,\"half_time\":$half_time,\"parallel\":1,\"seed\":1}" \
    "$api/experiments" | jq -r .id)"
  while [ "$(curl -sf "$api/experiments/$id" | jq -r .status)" = running ]; do sleep 1; done
  # The game's processes are reaped just after its status is stored.
  sleep 1
  read -r u1 s1 < <(awk '{print $14, $15}' "/proc/$manager/stat")
  awk -v t="$ticks" -v u0="$u0" -v s0="$s0" -v u1="$u1" -v s1="$s1" -v b="$start" \
    -v e="$(date +%s.%N)" 'BEGIN { printf "%.2f %.2f %.1f\n", (u1 - u0) / t, (s1 - s0) / t, e - b - 1 }' \
    >"$3"
  kill "$manager"
  wait "$manager" || true
}

printf 'pair a_user a_sys a_total a_wall b_user b_sys b_total b_wall\n'
for pair in $(seq "$pairs"); do
  one_game "$manager_a" 23000 "$dir/a" &
  a=$!
  one_game "$manager_b" 24000 "$dir/b" &
  b=$!
  wait "$a" "$b"
  read -r au as aw <"$dir/a"
  read -r bu bs bw <"$dir/b"
  awk -v p="$pair" -v au="$au" -v as="$as" -v aw="$aw" -v bu="$bu" -v bs="$bs" -v bw="$bw" \
    'BEGIN { printf "%d %.2f %.2f %.2f %.1f %.2f %.2f %.2f %.1f\n", p, au, as, au + as, aw, bu, bs, bu + bs, bw }'
done
