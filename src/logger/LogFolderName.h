// The name shared by a session's log folder and files (essentials.md §4.4): the `File` stem,
// plus by default a date-time stamp `_<day>_<month>_<year>_____<HH>_<MM>_<SS>` with day and
// month not zero-padded, e.g. `LOG_ABE_5_8_2026_____18_22_55`.
#pragma once

#include <ctime>
#include <string>

// The stamp for `when` in local time, or in UTC when `utc` is set.
std::string logTimeStamp(std::time_t when, bool utc);

// `stem` followed by the stamp when `time_stamp` is set.
std::string logRootName(const std::string& stem, bool time_stamp, std::time_t when, bool utc);
