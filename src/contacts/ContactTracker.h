// The latest report of one named contact, picked out of the stream of node reports (every
// contact's) that a contact behavior sees in the helm's info buffer.
#pragma once

#include <string>

#include "ContactRecord.h"

class ContactTracker {
 public:
  void setName(const std::string& name) { m_name = name; }
  const std::string& name() const { return m_name; }

  // A report that arrived by local time `now`; true when it is about this contact and was
  // taken. Reports about other vehicles are passed over without being parsed.
  bool offer(const std::string& report, double now);

  bool known() const { return m_known; }
  const ContactRecord& record() const { return m_record; }
  // Local time at which the latest report was taken.
  double receivedAt() const { return m_received; }
  unsigned int reports() const { return m_reports; }

 private:
  std::string m_name;
  ContactRecord m_record;
  bool m_known = false;
  double m_received = 0;
  unsigned int m_reports = 0;
};
