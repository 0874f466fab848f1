#!/usr/bin/env bash
# The COLREGS mission headless (README.md): a shoreside and two vehicles (abe, ben, in
# vehicles.txt). Leg 1 puts them head-on (abe north from (0,-100), ben south from (0,100));
# leg 2 has ben, faster, overtake abe from astern on the way north.
# ./launch.sh [WARP] [OPTIONS]: see --help and ../launch_fleet.sh.
exec "$(dirname "$0")/../launch_fleet.sh" "$(dirname "$0")" "$@"
