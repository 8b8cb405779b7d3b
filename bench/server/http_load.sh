#!/usr/bin/env bash
# HTTP load on a real hamr-manager: requests/s and latency p50/p99 for
# GET /api/v1/health, GET /api/v1/matches (with ~200 finished matches stored),
# GET /api/v1/matches/{id} of a finished match and of a running one (a
# real-time 1-v-1 match, so it is still playing while wrk runs), and a static
# file (/index.html from the web root), measured with wrk.
#
#   cmake --build build --target hamr-manager hamr-sim hamr-agent
#   bench/server/http_load.sh [BUILD_DIR]            (BUILD_DIR defaults to build)
#
# Environment: MATCHES (200), DURATION (10s), THREADS (2), CONNECTIONS (16),
# PORT_BASE (first simulator port the manager may give out, 47000).
# It starts the manager on 127.0.0.1:0 with a database in a temp directory,
# creates the matches (1 player a side, half_time 1, retrying while every
# port block is busy) and waits until none is starting or running, then runs
# wrk once per endpoint; the running match is started for its own run and
# stopped after it. Everything it started is stopped on exit.
# Needs wrk (Debian package wrk), curl and python3.

set -euo pipefail

repo=$(cd "$(dirname "$0")/../.." && pwd)
build=$(cd "${1:-$repo/build}" && pwd)
manager=$build/server/app/hamr-manager
matches=${MATCHES:-200}
duration=${DURATION:-10s}
threads=${THREADS:-2}
connections=${CONNECTIONS:-16}
port_base=${PORT_BASE:-47000}

for tool in wrk curl python3; do
  command -v "$tool" >/dev/null || { echo "http_load: $tool is not installed" >&2; exit 2; }
done
[[ -x $manager ]] || { echo "http_load: no $manager (build hamr-manager first)" >&2; exit 2; }

work=$(mktemp -d)
manager_pid=
cleanup() {
  if [[ -n $manager_pid ]] && kill -0 "$manager_pid" 2>/dev/null; then
    kill -TERM "$manager_pid"
    wait "$manager_pid" || true
  fi
  rm -rf "$work"
}
trap cleanup EXIT
trap 'exit 130' INT TERM

export HAMR_TOKEN=http-load-bench
"$manager" --listen 127.0.0.1:0 --db "$work/hamr.db" --web-root "$repo/web" \
  --sim "$build/sim/match/hamr-sim" --agent "$build/agent/hamr-agent" \
  --port-base "$port_base" >"$work/manager.log" 2>&1 &
manager_pid=$!

url=
for _ in $(seq 100); do
  url=$(grep -o 'listening on http://[^ ]*/' "$work/manager.log" | sed 's/listening on //' || true)
  [[ -n $url ]] && break
  kill -0 "$manager_pid" 2>/dev/null || { cat "$work/manager.log" >&2; exit 1; }
  sleep 0.1
done
[[ -n $url ]] || { echo "http_load: manager did not report its port" >&2; exit 1; }
api=${url}api/v1

# The total of a list endpoint's answer.
total() {
  curl -sf "$api/matches?status=$1&limit=1" | python3 -c 'import json,sys; print(json.load(sys.stdin)["total"])'
}

# Creates the match of `body` ($1), retrying while every port block is
# busy; prints its id.
create() {
  local status
  while true; do
    status=$(curl -s -o "$work/create.json" -w '%{http_code}' -X POST \
      -H "Authorization: Bearer $HAMR_TOKEN" -H 'Content-Type: application/json' \
      -d "$1" "$api/matches")
    [[ $status == 201 ]] && break
    if [[ $status != 503 ]]; then
      echo "http_load: creating a match got $status: $(cat "$work/create.json")" >&2
      exit 1
    fi
    sleep 0.1
  done
  python3 -c 'import json,sys; print(json.load(sys.stdin)["id"])' <"$work/create.json"
}

# The status of match $1.
status_of() {
  curl -sf "$api/matches/$1" | python3 -c 'import json,sys; print(json.load(sys.stdin)["status"])'
}

body='{"server":{"half_time":1},"left":{"name":"Left","players":1},"right":{"name":"Right","players":1}}'
started=$(date +%s.%N)
for i in $(seq "$matches"); do
  finished_id=$(create "$body")
done
# Over means a terminal status; starting and running must read 0 as well,
# since a list filter may see the store's row and the live runner apart.
over() {
  echo $(( $(total finished) + $(total failed) + $(total aborted) + $(total stopped) ))
}
for _ in $(seq 1200); do
  [[ $(over) == "$matches" && $(total starting) == 0 && $(total running) == 0 ]] && break
  sleep 0.1
done
[[ $(total finished) == "$matches" ]] || {
  echo "http_load: $(total finished) of $matches matches finished; the newest:" >&2
  curl -s "$api/matches?limit=1" >&2
  exit 1
}
created=$(python3 -c "import time; print(f'{time.time() - $started:.1f}')")
echo "stored $matches finished matches in ${created}s"
echo "wrk -t$threads -c$connections -d$duration --latency, manager at $url"
printf '%-34s %12s %10s %10s\n' endpoint 'requests/s' p50 p99

# One wrk run against `path`; prints requests/s and the p50/p99 latency
# under `label` (default "GET path").
load() {
  local path=$1 label=${2:-GET $1} out
  out=$(wrk -t"$threads" -c"$connections" -d"$duration" --latency "$url${path#/}")
  if grep -q 'Non-2xx' <<<"$out"; then
    echo "http_load: $path answered non-2xx:" >&2
    echo "$out" >&2
    exit 1
  fi
  printf '%-34s %12s %10s %10s\n' "$label" \
    "$(awk '/^Requests\/sec:/ {print $2}' <<<"$out")" \
    "$(awk '$1 == "50%" {print $2}' <<<"$out")" \
    "$(awk '$1 == "99%" {print $2}' <<<"$out")"
}

load /api/v1/health
load /api/v1/matches
load "/api/v1/matches?limit=1000"
load "/api/v1/matches/$finished_id" "GET /api/v1/matches/{id} finished"

# A real-time match (10 cycles/s) of 1 v 1 plays for its 2 x 300 s while wrk
# runs; its GET lays the live runner's state over the stored row.
running_id=$(create '{"server":{"synch_mode":false,"half_time":300},"left":{"name":"Left","players":1},"right":{"name":"Right","players":1}}')
for _ in $(seq 300); do
  [[ $(status_of "$running_id") == running ]] && break
  sleep 0.1
done
[[ $(status_of "$running_id") == running ]] || { echo "http_load: match $running_id is not running" >&2; exit 1; }
load "/api/v1/matches/$running_id" "GET /api/v1/matches/{id} running"
[[ $(status_of "$running_id") == running ]] || { echo "http_load: match $running_id ended under load" >&2; exit 1; }
curl -sf -o /dev/null -X POST -H "Authorization: Bearer $HAMR_TOKEN" "$api/matches/$running_id/stop"
for _ in $(seq 300); do
  [[ $(status_of "$running_id") == stopped ]] && break
  sleep 0.1
done
[[ $(status_of "$running_id") == stopped ]] || { echo "http_load: match $running_id did not stop" >&2; exit 1; }

load /index.html
