// What a page sends over its WebSocket: one flat JSON object a message, e.g.
//   {"t":"click","side":"left","x":12.5,"y":-40,"key":"return_point"}
// read into name -> text (numbers as written, true/false as "true"/"false"). Nested values
// are refused: pages keep their messages flat so apps need no JSON of their own.
#pragma once

#include <map>
#include <optional>
#include <string>

using PageMessage = std::map<std::string, std::string>;

std::optional<PageMessage> parsePageMessage(const std::string& text);
// The field as a number, if it is one.
std::optional<double> pageNumber(const PageMessage& m, const std::string& name);
std::string pageText(const PageMessage& m, const std::string& name);
