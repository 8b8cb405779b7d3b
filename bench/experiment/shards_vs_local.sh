#!/usr/bin/env bash
# The determinism check of issue 14 (docs/bundles.md): plays PLAN_FILE (a
# plan document or POST /experiments body that fixes its seed) once as N
# shards (hamr-manager run-shard, one after the other, or all at once with
# SHARDS_AT_ONCE=1) imported into a fresh manager, and once locally on
# another manager, then compares the two reports without ids and timestamps
# and each game's record (score, cycles, messages per layer, bids, awards,
# tasks, kills). Prints the wall times and "reports identical" / "games
# identical" or the diffs (exit 1). A by-hand check, not a test (it plays
# the plan twice); the two must agree however loaded the machine is
# (docs/bundles.md, Determinism).
#   bench/experiment/shards_vs_local.sh [BUILD_DIR] PLAN_FILE [N]
#   e.g. bench/experiment/shards_vs_local.sh build bench/experiment/determinism_plan.json 2
# (two arms of two 3-v-3 games, 600 cycles, the second with a
# task at cycle 200 and a kill at 300)
set -euo pipefail
root="$(cd "$(dirname "$0")/../.." && pwd)"
build="${1:-$root/build}"
plan="$(realpath "$2")"
shards="${3:-2}"
manager_bin="$build/server/app/hamr-manager"

dir="$(mktemp -d)"
pids=()
trap 'for p in "${pids[@]}"; do kill "$p" 2>/dev/null || true; wait "$p" 2>/dev/null || true; done; rm -rf "$dir"' EXIT

# Starts a manager on $dir/$1/hamr.db; sets api and token.
start_manager() {
  mkdir -p "$dir/$1"
  "$manager_bin" --listen 127.0.0.1:0 --db "$dir/$1/hamr.db" --port-base "$2" \
    --port-blocks 8 >"$dir/$1/out" 2>"$dir/$1/err" &
  pids+=($!)
  local port=""
  for _ in $(seq 100); do
    port="$(sed -n 's|^hamr-manager listening on http://127.0.0.1:\([0-9]*\)/$|\1|p' "$dir/$1/out")"
    [ -n "$port" ] && break
    sleep 0.1
  done
  [ -n "$port" ] || { cat "$dir/$1/err" >&2; exit 1; }
  api="http://127.0.0.1:$port/api/v1"
  token="$(cat "$dir/$1/hamr-token")"
}
post() { curl -sf -H "Authorization: Bearer $token" -H 'Content-Type: application/json' -d "$2" "$api$1"; }
comparable() { jq -S 'del(.experiment.id, .experiment.created_at, .experiment.ended_at)'; }
# Each game's record (score, cycles, messages per layer, bids, awards, tasks,
# kills), in plan order, without what names a match or a moment. The
# possession is left out: the recorder counts it from monitor frames, which
# UDP may lose under load (docs/cluster.md).
games_of() {
  curl -sf "$api/experiments/$1" | jq -S '[.games | sort_by(.arm, .game)[]
    | {arm, game, seed, studied_side, state, studied_score, opponent_score, cycles,
       messages, auction, tasks, kills}]'
}

start="$(date +%s.%N)"
bundles=()
for i in $(seq 0 $((shards - 1))); do
  "$manager_bin" run-shard --plan "$plan" --shard "$i" --of "$shards" --out "$dir/shard-$i" \
    --port-base $((22000 + i * 30)) --port-blocks 8 >"$dir/shard-$i.log" &
  pids+=($!)
  [ "${SHARDS_AT_ONCE:-0}" = 1 ] || wait "${pids[-1]}"
  bundles+=("\"$dir/shard-$i\"")
done
wait
sharded="$(date +%s.%N)"

start_manager local 23000
id="$(post /experiments "$(cat "$plan")" | jq -r .id)"
while [ "$(curl -sf "$api/experiments/$id" | jq -r .status)" = running ]; do
  sleep 0.5
done
local_end="$(date +%s.%N)"
curl -sf "$api/experiments/$id/report" | comparable >"$dir/local.json"
games_of "$id" >"$dir/local-games.json"

start_manager merged 23500
merged="$(IFS=,; post /experiments/import "{\"bundles\":[${bundles[*]}]}" | jq -r .experiment.id)"
curl -sf "$api/experiments/$merged/report" | comparable >"$dir/sharded.json"
games_of "$merged" >"$dir/sharded-games.json"

awk -v s="$start" -v m="$sharded" -v e="$local_end" -v n="$shards" \
  'BEGIN { printf "%d shards: %.1f s wall, local run: %.1f s wall\n", n, m - s, e - m }'
status=0
if diff "$dir/local.json" "$dir/sharded.json"; then
  echo "reports identical"
else
  status=1
fi
if diff "$dir/local-games.json" "$dir/sharded-games.json"; then
  echo "games identical ($(jq length "$dir/local-games.json") records: score, cycles, messages per layer, bids, awards, tasks, kills)"
else
  status=1
fi
exit "$status"
