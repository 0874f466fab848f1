// Seeds for the apps' random draws (a mission hash, uTimerScript's random times, a node
// report blackout's spread): from the system's entropy, or, once a fixed base is set (a
// lock-step community's LockStepSeed, docs/lockstep.md), from that base and a salt that
// tells the draws of one app apart, so a rerun draws the same numbers.
#pragma once

#include <cstdint>
#include <string>

void SetMOOSRandomSeedBase(uint32_t base);
void ClearMOOSRandomSeedBase();
// A fresh seed; with a base set, a fixed function of the base and `salt`.
uint32_t MOOSRandomSeed(const std::string& salt);
