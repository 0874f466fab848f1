#!/bin/sh
# needs-shared.sh DIR PROGRAM [ARGS...]: runs a test that reads the shared specs and fixtures
# folder DIR, or, when DIR is not there (a clone on its own), says so and exits 77, which
# CTest reports as "Skipped" (SKIP_RETURN_CODE in cmake/ProjectTesting.cmake).
dir=$1
shift
if [ ! -d "$dir" ]; then
  echo "SKIPPED: this test reads the shared specs and fixtures folder $dir, which is not there"
  echo "(it sits beside the checkout in CI; configure with -DMOOSIVP_SHARED_DIR=PATH to point elsewhere)"
  exit 77
fi
exec "$@"
