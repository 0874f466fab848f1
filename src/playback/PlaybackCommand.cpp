#include "PlaybackCommand.h"

#include "MBUtils.h"

std::optional<PlaybackCommand> PlaybackCommand::parse(const std::string& text) {
  using K = PlaybackCommand::Kind;
  // A lone space is the toggle key; anything else is read without blanks and case.
  std::string t = text == " " ? text : tolower(stripBlankEnds(text));
  std::string value = t;
  const std::string word = biteString(value, '=');
  PlaybackCommand c;
  if (word == "pause")
    c.kind = K::Pause;
  else if (word == "resume" || word == "play")
    c.kind = K::Resume;
  else if (word == "toggle" || word == "p" || word == " ")
    c.kind = K::Toggle;
  else if (word == "step" || word == "s")
    c.kind = K::Step;
  else if (word == "faster" || word == "+")
    c.kind = K::Faster;
  else if (word == "slower" || word == "-")
    c.kind = K::Slower;
  else if (word == "quit" || word == "q")
    c.kind = K::Quit;
  else if ((word == "speed" || word == "seek") && setDoubleOnString(c.value, value) && c.value >= 0)
    c.kind = word == "speed" ? K::Speed : K::Seek;
  else
    return std::nullopt;
  return c;
}
