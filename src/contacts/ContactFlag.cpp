#include "ContactFlag.h"

#include "MBUtils.h"

std::optional<ContactFlag> ContactFlag::parse(const std::string& text) {
  std::string rest = stripBlankEnds(text);
  if (rest.empty() || rest[0] != '@') return std::nullopt;
  const size_t space = rest.find_first_of(" \t");
  if (space == std::string::npos) return std::nullopt;
  ContactFlag f;
  const std::string tag = tolower(rest.substr(1, space - 1));
  if ((tag[0] == '<' || tag[0] == '>') && isNumber(tag.substr(1), false)) {
    f.tag = tag.substr(0, 1);
    f.range = std::stod(tag.substr(1));
  } else if (EncounterEvents::knownTag(tag)) {
    f.tag = tag;
  } else {
    return std::nullopt;
  }
  auto flag = MissionFlag::parse(rest.substr(space + 1));
  if (!flag) return std::nullopt;
  f.flag = *flag;
  return f;
}

bool ContactFlag::fires(const ContactRelation& before, const ContactRelation& now,
                        const EncounterEvents& events) const {
  if (tag == "<") return before.range >= range && now.range < range;
  if (tag == ">") return before.range <= range && now.range > range;
  return events.has(tag);
}
