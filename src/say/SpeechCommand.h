// The system command for an utterance (users guide 64.1): speech through the Linux speech
// program (espeak-ng by default: `espeak-ng -s RATE [-v VOICE] TEXT`) or the OS X `say`
// (`say -r RATE [-v VOICE] TEXT`), audio files through the audio player with the file
// found in the audio directories. Whichever program is named can be a stand-in (tests).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "Utterance.h"

enum class OsMode { Osx, Linux, Both };
std::optional<OsMode> parseOsMode(const std::string& text);
std::string osModeText(OsMode m);

struct SpeechSettings {
  OsMode os_mode = OsMode::Both;  // both: the system it runs on
  std::string speech_program = "espeak-ng";
  std::string audio_program = "aplay";
  std::vector<std::string> audio_dirs;
  std::string default_voice;  // "" -> the program's own default
  double default_rate = 200;
};

// The full path of `program` (as given if it holds a '/'), if it is an executable.
std::optional<std::string> findProgram(const std::string& program);

// argv for the utterance; nothing (with `why`) when an audio file is not found.
std::optional<std::vector<std::string>> speechCommand(const Utterance& u, const SpeechSettings& s,
                                                      std::string& why);
