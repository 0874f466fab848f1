# Our own targets are built warning-clean with these; third-party headers come in as SYSTEM.
add_library(project_warnings INTERFACE)
target_compile_options(project_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow=local
                                                  -Wno-unused-parameter)
