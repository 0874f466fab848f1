#!/usr/bin/env bash
# Alpha with a dead-man return, headless: ./launch.sh [WARP] [OPTIONS] (see --help,
# ../launch_mission.sh).
exec "$(dirname "$0")/../launch_mission.sh" "$(dirname "$0")/alpha_deadman.moos" "$@"
