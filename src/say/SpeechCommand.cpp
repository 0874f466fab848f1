#include "SpeechCommand.h"

#include <unistd.h>

#include <cstdlib>

#include "MBUtils.h"

std::optional<OsMode> parseOsMode(const std::string& text) {
  const std::string t = tolower(stripBlankEnds(text));
  if (t == "osx") return OsMode::Osx;
  if (t == "linux") return OsMode::Linux;
  if (t == "both") return OsMode::Both;
  return std::nullopt;
}

std::string osModeText(OsMode m) {
  return m == OsMode::Osx ? "osx" : m == OsMode::Linux ? "linux" : "both";
}

std::optional<std::string> findProgram(const std::string& program) {
  if (program.empty()) return std::nullopt;
  if (program.find('/') != std::string::npos)
    return ::access(program.c_str(), X_OK) == 0 ? std::optional<std::string>(program)
                                                : std::nullopt;
  const char* path = std::getenv("PATH");
  for (const std::string& dir : parseString(path ? path : "", ':')) {
    const std::string full = (dir.empty() ? "." : dir) + "/" + program;
    if (::access(full.c_str(), X_OK) == 0) return full;
  }
  return std::nullopt;
}

std::optional<std::vector<std::string>> speechCommand(const Utterance& u, const SpeechSettings& s,
                                                      std::string& why) {
  if (!u.file.empty()) {
    std::vector<std::string> candidates{u.file};
    if (u.file.front() != '/')
      for (const std::string& dir : s.audio_dirs) candidates.push_back(dir + "/" + u.file);
    for (const std::string& path : candidates)
      if (::access(path.c_str(), R_OK) == 0) return std::vector<std::string>{s.audio_program, path};
    return why = "audio file not found: " + u.file, std::nullopt;
  }
#ifdef __APPLE__
  const bool osx = s.os_mode != OsMode::Linux;
#else
  const bool osx = s.os_mode == OsMode::Osx;
#endif
  const std::string voice = u.voice.empty() ? s.default_voice : u.voice;
  const std::string rate = doubleToStringX(u.rate.value_or(s.default_rate), 0);
  std::vector<std::string> argv{osx ? "say" : s.speech_program, osx ? "-r" : "-s", rate};
  if (!voice.empty()) argv.insert(argv.end(), {"-v", voice});
  argv.push_back(u.text);
  return argv;
}
