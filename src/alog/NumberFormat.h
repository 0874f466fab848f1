// Number renderings shared by the tools' reports (fixed decimals: doubleToString in MBUtils).
#pragma once

#include <cstdint>
#include <string>

// 1234567 -> "1,234,567".
std::string withCommas(uint64_t value);

// 100 * part / whole with two decimals; "0.00" when whole is 0.
std::string percentOf(double part, double whole);
