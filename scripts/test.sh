#!/usr/bin/env bash
# Sets up (installs, builds) and runs the whole test suite; ctest's summary is the last line.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
ctest --test-dir build -j"$(nproc)" --output-on-failure --timeout 900
