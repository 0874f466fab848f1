// Exact number <-> text conversion for the IvP string formats.
#pragma once

#include <string>
#include <vector>

// Shortest text that reads back to exactly the same double.
std::string numberToText(double value);
// Whole-string parse of a finite double; false on anything else.
bool textToNumber(const std::string& text, double& value);
bool textToInt(const std::string& text, int& value);
std::vector<std::string> splitText(const std::string& text, char separator);
