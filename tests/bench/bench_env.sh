# Sourced by the benchmark scripts of tests/bench: the checkout's root, our programs' folder
# (MOOSIVP_BIN, default build/bin, exported for the programs they start) and a clock.
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
bin=${MOOSIVP_BIN:-$root/build/bin}
bin=$(cd "$bin" && pwd)
export MOOSIVP_BIN=$bin

now() { date +%s.%N; }
# Seconds since a now() reading.
since() { echo "$(now) - $1" | bc -l; }
