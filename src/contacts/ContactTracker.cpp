#include "ContactTracker.h"

#include "MBUtils.h"

bool ContactTracker::offer(const std::string& report, double now) {
  if (m_name.empty()) return false;
  // Cheap screen first: with many contacts most reports are someone else's.
  if (report.find(m_name) == std::string::npos &&
      tolower(report).find(tolower(m_name)) == std::string::npos)
    return false;
  const auto record = contactFromReport(report);
  if (!record || !MOOSStrCmp(record->name, m_name)) return false;
  m_record = *record;
  m_known = true;
  m_received = now;
  ++m_reports;
  return true;
}
