// Rounding a coordinate to the nearest multiple of a snap value (e.g. snap=1 for whole metres).
#pragma once

double snapValue(double value, double snap);
