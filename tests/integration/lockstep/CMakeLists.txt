# Lock-step time with real processes (docs/lockstep.md): a MOOSDB running lock-step, our apps
# ticking on its clock, a wire participant (LockStepDriver) that decides when time moves,
# passive tools, the fallback to the wall clock, pShare's refusal.
moos_unit_test(test_lockstep_live SOURCES test_lockstep_live.cpp LIBS live_mission
               LABELS "integration;lockstep" TIMEOUT 120)
add_dependencies(test_lockstep_live MOOSDB pEchoVar uTimerScript uPokeDB pShare)
