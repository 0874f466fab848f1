#!/usr/bin/env bash
# Alpha through an obstacle field, headless: ./launch.sh [WARP] [OPTIONS] (see --help,
# ../launch_mission.sh).
exec "$(dirname "$0")/../launch_mission.sh" "$(dirname "$0")/obstacles.moos" "$@"
