#!/usr/bin/env bash
# The Bravo mission headless: ./launch.sh [WARP] [OPTIONS] (see --help, ../launch_mission.sh).
exec "$(dirname "$0")/../launch_mission.sh" "$(dirname "$0")/bravo.moos" "$@"
