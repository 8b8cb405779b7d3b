#!/usr/bin/env bash
# The robots' CPU of two hamr-agent builds compared in the same games, for a
# busy machine where separate games' CPU seconds vary more than a cut saves:
# each game is one seeded synchronous HAMR-vs-HAMR match on hamr-sim (the
# robots joined one at a time, team A then B, so sides and numbers never
# race) with team A run by one build's hamr-agent and team B by the other's,
# and the next game swapped, so both builds meet the same load and roles.
# Robots of either build make the same decisions from the same messages
# (that is what it compares), so every game is the same game: the script
# checks that the RCL and the telemetry (decision_us aside) of each game are
# those of the first, and prints per game each build's robots' user and
# system CPU seconds (/usr/bin/time of each robot) and the change.
#   bench/match/robots_cpu_ab.sh BASE_BUILD NEW_BUILD [PAIRS] [PORT] [OUT]
# (BUILD: a build tree, or any directory with agent/hamr-agent; the sim is
# BASE_BUILD's unless SIM names one.)
set -euo pipefail
base="$1"; new="$2"; pairs="${3:-2}"; port="${4:-6720}"; out="${5:-$(mktemp -d)}"
sim="${SIM:-$base/sim/match/hamr-sim}"
mkdir -p "$out"

# play DIR LEFT_BUILD RIGHT_BUILD: one game, its logs and telemetry in DIR.
play() {
  local dir="$1" left="$2" right="$3"
  rm -rf "$dir"; mkdir -p "$dir/tel"
  "$sim" server::synch_mode=true server::auto_mode=true \
    server::kick_off_wait=1 server::game_over_wait=1 \
    server::game_logging=true server::text_logging=true server::game_log_dir="$dir" \
    server::text_log_dir="$dir" server::game_log_fixed=true server::text_log_fixed=true \
    hamr::seed=1 hamr::expected_players=22 hamr::result_file="$dir/result.json" \
    server::port="$port" server::coach_port=$((port + 1)) server::olcoach_port=$((port + 2)) \
    > "$dir/sim.out" &
  local sim_pid=$!
  trap 'kill "$sim_pid" 2>/dev/null || true' EXIT
  sleep 0.5
  local team build seed n
  for team in A B; do
    build="$left"; seed=1
    if [[ $team == B ]]; then build="$right"; seed=100; fi
    for ((n = 1; n <= 11; n++)); do
      local args=(--host 127.0.0.1 --port "$port" --team "HAMR-$team" --arch hamr
                  --seed "$((seed + n))" --no-control)
      if [[ $n -eq 1 ]]; then args+=(--goalie); fi
      /usr/bin/time -f "%U %S" -o "$dir/time-$team-$n" "$build/agent/hamr-agent" "${args[@]}" \
        > "$dir/tel/$team-$n.jsonl" 2>/dev/null < /dev/null &
      sleep 0.3
    done
  done
  wait "$sim_pid"
  trap - EXIT
  wait
  ( cd "$dir" && md5sum < rcssserver.rcl
    for f in tel/*.jsonl; do printf '%s ' "$f"; sed -E 's/"decision_us":[0-9]+,//' "$f" | md5sum; done
  ) > "$dir/digest.txt"
}

# cpu DIR TEAM: "user system" of the team's robots.
cpu() { awk '{u += $1; s += $2} END {printf "%.2f %.2f", u, s}' "$1"/time-"$2"-*; }

for ((i = 1; i <= pairs; i++)); do
  for order in base-new new-base; do
    dir="$out/game-$i-$order"
    if [[ $order == base-new ]]; then play "$dir" "$base" "$new"; b=A; n=B
    else play "$dir" "$new" "$base"; b=B; n=A; fi
    first="$out/game-1-base-new/digest.txt"
    same=same; cmp -s "$first" "$dir/digest.txt" || same=DIFFERENT
    read -r bu bs <<< "$(cpu "$dir" "$b")"; read -r nu ns <<< "$(cpu "$dir" "$n")"
    awk -v g="$i-$order" -v bu="$bu" -v bs="$bs" -v nu="$nu" -v ns="$ns" -v same="$same" \
      'BEGIN {printf "game %s: base user %.2f sys %.2f total %.2f, new user %.2f sys %.2f total %.2f, change %+.1f%% (%s game)\n",
              g, bu, bs, bu + bs, nu, ns, nu + ns, 100 * (nu + ns - bu - bs) / (bu + bs), same}'
  done
done
