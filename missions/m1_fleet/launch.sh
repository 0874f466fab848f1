#!/usr/bin/env bash
# The fleet mission headless (README.md): a shoreside and two vehicles (abe, ben, in
# vehicles.txt) surveying side by side, linked by pShare and the uField brokers.
# ./launch.sh [WARP] [OPTIONS]: see --help and ../launch_fleet.sh.
exec "$(dirname "$0")/../launch_fleet.sh" "$(dirname "$0")" "$@"
