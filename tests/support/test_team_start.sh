#!/bin/sh
# The suite's external team (issue 12), started the way HELIOS base's
# start.sh starts its players: hamr-test-team in the background, then the
# script exits, so the team lives on in the command's process group.
#   test_team_start.sh HAMR_TEST_TEAM TEAM PORT PLAYERS
"$1" "$2" "$3" "$4" &
echo "started $2 on port $3"
