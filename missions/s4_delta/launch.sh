#!/usr/bin/env bash
# The Delta mission headless: ./launch.sh [WARP] [OPTIONS] (see --help, ../launch_mission.sh).
exec "$(dirname "$0")/../launch_mission.sh" "$(dirname "$0")/delta.moos" "$@"
