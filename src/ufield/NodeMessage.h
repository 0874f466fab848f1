// NodeMessage: a variable-value pair addressed from one node to others (users guide 95.4,
// 96.4-96.5), serialized as
//   src_node=alpha,dest_node=bravo,var_name=SPEED,double_val=2.5
//   src_node=alpha,dest_group=red,var_name=INFO,string_val="good,bad,ugly"
// dest_node may list several names separated by ':' ("all" for every node). The names and
// setters are the guide's, so its example code reads the same against this class.
#pragma once

#include <optional>
#include <string>
#include <vector>

class NodeMessage {
 public:
  void setSourceNode(const std::string& s) { m_src_node = s; }
  void setDestNode(const std::string& s) { m_dest_node = s; }
  void setDestGroup(const std::string& s) { m_dest_group = s; }
  void setVarName(const std::string& s) { m_var_name = s; }
  // Quotes are added when the value holds a comma and is not quoted yet (guide 96.5).
  void setStringVal(const std::string& s);
  void setDoubleVal(double d);
  void setSourceApp(const std::string& s) { m_src_app = s; }
  void setSourceBridge(const std::string& s) { m_src_bridge = s; }

  const std::string& getSourceNode() const { return m_src_node; }
  const std::string& getDestNode() const { return m_dest_node; }
  const std::string& getDestGroup() const { return m_dest_group; }
  const std::string& getVarName() const { return m_var_name; }
  const std::string& getSourceApp() const { return m_src_app; }
  const std::string& getSourceBridge() const { return m_src_bridge; }
  // The string value without its protecting quotes.
  std::string getStringVal() const;
  double getDoubleVal() const { return m_double_val.value_or(0); }
  bool isDouble() const { return m_double_val.has_value(); }
  bool isString() const { return m_string_val.has_value(); }
  // The names in dest_node (split on ':'), as given.
  std::vector<std::string> destNodes() const;
  // Characters of the string value (quotes excluded): what max_msg_length limits (95.4.3).
  size_t length() const { return getStringVal().size(); }

  // A source, a variable, exactly one value and at least one destination.
  bool valid() const;
  std::string getSpec() const;

 private:
  std::string m_src_node;
  std::string m_dest_node;
  std::string m_dest_group;
  std::string m_var_name;
  std::optional<std::string> m_string_val;
  std::optional<double> m_double_val;
  std::string m_src_app;
  std::string m_src_bridge;
};

// Parses a serialized message; nothing if a component lacks '=' or a double_val is not a
// number. A parsed message may still be !valid() (missing parts).
std::optional<NodeMessage> parseNodeMessage(const std::string& spec);

// The guide's spelling (96.4): an empty, invalid message when the string does not parse.
NodeMessage string2NodeMessage(const std::string& spec);
