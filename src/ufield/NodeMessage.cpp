#include "NodeMessage.h"

#include "MBUtils.h"

void NodeMessage::setStringVal(const std::string& s) {
  m_double_val.reset();
  m_string_val = (strContains(s, ",") && !isQuoted(s)) ? "\"" + s + "\"" : s;
}

void NodeMessage::setDoubleVal(double d) {
  m_string_val.reset();
  m_double_val = d;
}

std::string NodeMessage::getStringVal() const {
  return m_string_val ? stripQuotes(*m_string_val) : std::string();
}

std::vector<std::string> NodeMessage::destNodes() const {
  std::vector<std::string> out;
  for (const std::string& raw : parseString(m_dest_node, ':')) {
    const std::string n = stripBlankEnds(raw);
    if (!n.empty()) out.push_back(n);
  }
  return out;
}

bool NodeMessage::valid() const {
  return !m_src_node.empty() && !m_var_name.empty() && (isString() != isDouble()) &&
         (!m_dest_node.empty() || !m_dest_group.empty());
}

std::string NodeMessage::getSpec() const {
  std::string s = "src_node=" + m_src_node;
  if (!m_dest_node.empty()) s += ",dest_node=" + m_dest_node;
  if (!m_dest_group.empty()) s += ",dest_group=" + m_dest_group;
  s += ",var_name=" + m_var_name;
  if (m_double_val) s += ",double_val=" + doubleToStringX(*m_double_val, 8);
  if (m_string_val) s += ",string_val=" + *m_string_val;
  if (!m_src_app.empty()) s += ",src_app=" + m_src_app;
  if (!m_src_bridge.empty()) s += ",src_bridge=" + m_src_bridge;
  return s;
}

std::optional<NodeMessage> parseNodeMessage(const std::string& spec) {
  NodeMessage m;
  bool string_set = false;
  bool double_set = false;
  for (const std::string& raw : parseStringQ(spec, ',')) {
    std::string value = stripBlankEnds(raw);
    if (value.empty()) continue;
    if (!strContains(value, "=")) return std::nullopt;
    const std::string key = tolower(stripBlankEnds(biteString(value, '=')));
    value = stripBlankEnds(value);
    if (key == "src_node")
      m.setSourceNode(value);
    else if (key == "dest_node" || key == "dest_name")
      m.setDestNode(value);
    else if (key == "dest_group")
      m.setDestGroup(value);
    else if (key == "var_name")
      m.setVarName(value);
    else if (key == "string_val") {
      m.setStringVal(value);
      string_set = true;
    } else if (key == "double_val") {
      double d = 0;
      if (!setDoubleOnString(d, value)) return std::nullopt;
      m.setDoubleVal(d);
      double_set = true;
    } else if (key == "src_app")
      m.setSourceApp(value);
    else if (key == "src_bridge")
      m.setSourceBridge(value);
  }
  if (string_set && double_set) return std::nullopt;  // two values: which one is meant?
  return m;
}

NodeMessage string2NodeMessage(const std::string& spec) {
  return parseNodeMessage(spec).value_or(NodeMessage());
}
