#include "AppCastRequest.h"

#include <algorithm>
#include <cstdlib>

#include "MBUtils.h"

std::optional<AppCastRequest> AppCastRequest::parse(const std::string& text) {
  AppCastRequest r;
  bool has_node = false, has_app = false;
  for (const std::string& part : parseString(text, ',')) {
    std::string value = part;
    std::string key = tolower(biteStringX(value, '='));
    value = stripBlankEnds(value);
    if (key == "node") {
      r.node = value;
      has_node = !value.empty();
    } else if (key == "app") {
      r.app = value;
      has_app = !value.empty();
    } else if (key == "duration") {
      if (!isNumber(value)) return std::nullopt;
      r.duration = std::clamp(std::atof(value.c_str()), 0.0, 30.0);
    } else if (key == "key") {
      r.key = value;
    } else if (key == "thresh") {
      if (MOOSStrCmp(value, "run_warning"))
        r.run_warning_only = true;
      else if (!MOOSStrCmp(value, "any"))
        return std::nullopt;
    }
  }
  if (!has_node || !has_app) return std::nullopt;
  return r;
}

bool AppCastRequest::matches(const std::string& my_node, const std::string& my_app) const {
  auto ok = [](const std::string& asked, const std::string& mine) {
    return MOOSStrCmp(asked, "any") || MOOSStrCmp(asked, "all") || MOOSStrCmp(asked, mine);
  };
  return ok(node, my_node) && ok(app, my_app);
}

void AppCastRequests::add(const AppCastRequest& request, double now) {
  // Viewers pick fresh keys (uMAC_<random>), so expired keys are dropped here.
  std::erase_if(entries_, [now](const auto& kv) { return kv.second.expires < now; });
  Entry& e = entries_[request.key];
  e.expires = now + request.duration;
  e.run_warning_only = request.run_warning_only;
}

bool AppCastRequests::requested(double now, unsigned run_warning_count) const {
  for (const auto& [key, e] : entries_)
    if (now <= e.expires && (!e.run_warning_only || run_warning_count > e.seen_run_warnings))
      return true;
  return false;
}

void AppCastRequests::published(unsigned run_warning_count) {
  for (auto& [key, e] : entries_) e.seen_run_warnings = run_warning_count;
}
