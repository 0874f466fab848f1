// The one clock every app, the DB and the helm read. MOOS time on the wire is Unix time
// multiplied by the time-warp factor (plus, in a client, the skew to its DB); pauses that the
// original warps are divided by the factor. In lock-step (docs/lockstep.md) the community's
// MOOSDB is the clock instead: MOOSTime() is the time the DB last granted this process.
#pragma once

// Unix time in seconds times the warp factor; the lock-step time in lock-step.
double MOOSLocalTime();
// MOOSLocalTime() plus the skew the comms layer measured against the DB; the lock-step time
// (no skew) in lock-step.
double MOOSTime();
// Unix time in seconds, unwarped, in every mode.
double MOOSRealTime();

void SetMOOSTimeWarp(double warp);  // warp > 0; values <= 0 are ignored
double GetMOOSTimeWarp();
void SetMOOSSkew(double skew);
double GetMOOSSkew();

// Sleeps for `ms` milliseconds of MOOS time (ms / warp real milliseconds) when warped is
// true, real milliseconds otherwise.
void MOOSPause(int ms, bool warped = true);

// Lock-step: on, MOOSLocalTime() and MOOSTime() return `start` until the first
// SetMOOSLockStepTime(); off, the warped wall clock again.
void SetMOOSLockStep(bool on, double start = 0);
bool IsMOOSLockStep();
void SetMOOSLockStepTime(double t);

// The clock for what the original paces in real seconds (appcast and realmcast requests,
// report and sampling intervals, date macros): the wall clock, or in lock-step the lock-step
// clock, so those reports come at the same simulated moments on every run.
double MOOSPacingTime();
// Seconds for measuring how long work took (loop and solve times, CPU loads): a steady clock,
// or a constant in lock-step, so that those figures read 0 and reruns repeat exactly.
double MOOSStopwatchTime();
