// The one clock every app, the DB and the helm read. MOOS time on the wire is Unix time
// multiplied by the time-warp factor (plus, in a client, the skew to its DB); pauses that the
// original warps are divided by the factor.
#pragma once

// Unix time in seconds times the warp factor.
double MOOSLocalTime();
// MOOSLocalTime() plus the skew the comms layer measured against the DB.
double MOOSTime();
// Unix time in seconds, unwarped.
double MOOSRealTime();

void SetMOOSTimeWarp(double warp);  // warp > 0; values <= 0 are ignored
double GetMOOSTimeWarp();
void SetMOOSSkew(double skew);
double GetMOOSSkew();

// Sleeps for `ms` milliseconds of MOOS time (ms / warp real milliseconds) when warped is
// true, real milliseconds otherwise.
void MOOSPause(int ms, bool warped = true);
