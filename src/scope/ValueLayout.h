// Fitting long values into uXMS's value column (users guide 53.4.9-53.4.10): truncation
// keeps the first N characters and marks the cut with "...", wrapping splits the text into
// lines of at most N characters.
#pragma once

#include <string>
#include <vector>

std::string truncateValue(const std::string& text, size_t max_len);
// At least one line, even for empty text.
std::vector<std::string> wrapValue(const std::string& text, size_t line_len);
