#include "HostInfoPublisher.h"

#include "PShareRoutes.h"

void HostInfoPublisher::onInputSummary(const std::string& summary) {
  const std::string routes = iroutesFromInputSummary(summary);
  if (routes == iroutes_) return;
  iroutes_ = routes;
  requested_ = true;
}

Postings HostInfoPublisher::iterate(double now, const std::vector<NetInterface>& interfaces) {
  Postings out;
  if (start_ < 0) start_ = now;
  const bool due = requested_ || now - last_post_ >= kRepostInterval ||
                   (!info_posted_ && (!iroutes_.empty() || now - start_ >= kRoutesWait));
  if (!due) return out;
  requested_ = false;
  last_post_ = now;

  result_ = chooseHostIP(interfaces, settings_.ip);
  std::string all;
  for (const std::string& ip : result_.all) all += (all.empty() ? "" : ",") + ip;
  out.push_back(Posting::text("PHI_HOST_IP", result_.ip));
  out.push_back(Posting::text("PHI_HOST_IP_ALL", all));
  out.push_back(Posting::text("PHI_HOST_IP_VERBOSE", result_.verbose));
  out.push_back(Posting::text("PHI_HOST_PORT_DB", settings_.port_db));

  record_ = HostRecord();
  record_.community = settings_.community;
  record_.hostip = result_.ip;
  record_.port_db = settings_.port_db;
  record_.port_udp = firstRoutePort(iroutes_);
  record_.pshare_iroutes = iroutes_;
  for (size_t i = 1; i < result_.all.size(); ++i)
    record_.hostip_alts += (i > 1 ? ":" : "") + result_.all[i];
  record_.timewarp = settings_.timewarp;
  if (!iroutes_.empty() || now - start_ >= kRoutesWait) {
    out.push_back(Posting::text("PHI_HOST_INFO", record_.hostInfoSpec()));
    info_posted_ = true;
  }
  return out;
}
