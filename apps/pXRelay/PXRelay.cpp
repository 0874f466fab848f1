#include "PXRelay.h"

#include <iostream>

PXRelay::PXRelay() {
  SetAppSynopsis(
      "pXRelay posts OUTGOING_VAR (its post count) on the iteration after each mail on "
      "INCOMING_VAR; two of them with swapped variables relay a counter back and forth.");
  Params()
      .add("INCOMING_VAR", m_incoming_var, "the variable whose mail is relayed")
      .add("OUTGOING_VAR", m_outgoing_var, "the variable posted, with the post count");
  Interface()
      .subscribes("<INCOMING_VAR>", "each mail arms one post")
      .publishes("<OUTGOING_VAR>", "the number of posts made so far")
      .publishes("<OUTGOING_VAR>_ITER_HZ", "iterations per second")
      .publishes("<OUTGOING_VAR>_POST_HZ", "posts per second");
}

bool PXRelay::OnStartUp() {
  if (m_incoming_var.empty() || m_outgoing_var.empty()) {
    std::cerr << GetAppName() << ": INCOMING_VAR and OUTGOING_VAR are both needed\n";
    return false;
  }
  Register(m_incoming_var, 0);
  return true;
}

bool PXRelay::OnConnectToServer() { return Register(m_incoming_var, 0); }

bool PXRelay::OnNewMail(MOOSMSG_LIST& mail) {
  for (const CMOOSMsg& msg : mail)
    if (msg.GetKey() == m_incoming_var) m_relay.onIncoming();
  return true;
}

bool PXRelay::Iterate() {
  const double now = MOOSTime();
  m_iterations.event(now);
  if (auto count = m_relay.iterate()) {
    Notify(m_outgoing_var, *count);
    m_posts.event(now);
  }
  Notify(m_outgoing_var + "_ITER_HZ", m_iterations.rate(now));
  Notify(m_outgoing_var + "_POST_HZ", m_posts.rate(now));
  return true;
}
