// One SAY_MOOS request (users guide 64.4):
//   say={hello world}, priority=100, voice=Albert, rate=250, source=henry
//   file=file.wav
//   hello                      (a bare text, as `uPokeDB SAY_MOOS=hello`)
// priority is a number (default 0) or `top`; source defaults to "<community>:<app>" of the
// poster, filled in by the caller.
#pragma once

#include <optional>
#include <string>

struct Utterance {
  std::string text;  // what to say, or
  std::string file;  // an audio file to play
  double priority = 0;
  bool top = false;
  std::string voice;           // "" -> the default voice
  std::optional<double> rate;  // words per minute; nothing -> the default rate
  std::string source;
  std::string request;  // as received
  double time_received = 0;

  // Nothing (with `why`) for an empty or malformed request.
  static std::optional<Utterance> parse(const std::string& request, std::string& why);
  std::string shown() const { return file.empty() ? text : "file=" + file; }
};
