// The MOOS message (users guide Table 1): a named value with its type, time stamp, source,
// auxiliary source and originating community, plus the protocol fields (message type, id,
// second double). Member and method names follow the original CMOOSMsg so application code
// written against libMOOS compiles unchanged.
#pragma once

#include <cstdint>
#include <list>
#include <string>
#include <vector>

// Message types (wire byte values, spec §3.4).
constexpr char MOOS_NOTIFY = 'N';
constexpr char MOOS_REGISTER = 'R';
constexpr char MOOS_UNREGISTER = 'U';
constexpr char MOOS_WILDCARD_REGISTER = '*';
constexpr char MOOS_WILDCARD_UNREGISTER = '/';
constexpr char MOOS_SERVER_REQUEST = 'Q';
constexpr char MOOS_TIMING = 'T';
constexpr char MOOS_NULL_MSG = '.';
constexpr char MOOS_DATA = 'i';
constexpr char MOOS_WELCOME = 'W';
constexpr char MOOS_POISON = 'K';
constexpr char MOOS_COMMAND = 'C';
constexpr char MOOS_ANONYMOUS = 'A';
constexpr char MOOS_NOT_SET = '~';
constexpr char MOOS_TERMINATE_CONNECTION = '^';

// Data types.
constexpr char MOOS_DOUBLE = 'D';
constexpr char MOOS_STRING = 'S';
constexpr char MOOS_BINARY_STRING = 'B';

// Ids the libraries use for their own messages (spec §3.5).
constexpr int32_t MOOS_ID_LIBRARY = -1;
constexpr int32_t MOOS_ID_SERVER_REQUEST = -2;

// Seconds by which a message's time may differ from MOOS time before it counts as skewed.
constexpr double MOOS_SKEW_TOLERANCE = 5.0;

class CMOOSMsg {
 public:
  CMOOSMsg() = default;
  CMOOSMsg(char msg_type, const std::string& key, double value, double time = -1);
  CMOOSMsg(char msg_type, const std::string& key, const std::string& value, double time = -1);
  CMOOSMsg(char msg_type, const std::string& key, const void* data, size_t size,
           double time = -1);  // binary payload

  const std::string& GetKey() const { return m_sKey; }
  const std::string& GetName() const { return m_sKey; }
  const std::string& GetString() const { return m_sVal; }
  double GetDouble() const { return m_dfVal; }
  double GetDoubleAux() const { return m_dfVal2; }
  double GetTime() const { return m_dfTime; }
  const std::string& GetSource() const { return m_sSrc; }
  const std::string& GetSourceAux() const { return m_sSrcAux; }
  const std::string& GetCommunity() const { return m_sOriginatingCommunity; }
  char GetType() const { return m_cDataType; }
  char GetMsgType() const { return m_cMsgType; }
  int32_t GetMsgID() const { return m_nID; }

  bool IsDouble() const { return m_cDataType == MOOS_DOUBLE; }
  bool IsString() const { return m_cDataType == MOOS_STRING; }
  bool IsBinary() const { return m_cDataType == MOOS_BINARY_STRING; }
  bool IsType(char msg_type) const { return m_cMsgType == msg_type; }
  bool IsDataType(char data_type) const { return m_cDataType == data_type; }
  bool IsName(const std::string& name) const { return m_sKey == name; }
  // True when the time stamp is more than MOOS_SKEW_TOLERANCE from `now`.
  bool IsSkewed(double now, double* skew = nullptr) const;

  const unsigned char* GetBinaryData() const {
    return reinterpret_cast<const unsigned char*>(m_sVal.data());
  }
  size_t GetBinaryDataSize() const { return m_sVal.size(); }
  std::vector<unsigned char> GetBinaryDataAsVector() const {
    return {m_sVal.begin(), m_sVal.end()};
  }
  void MarkAsBinary() { m_cDataType = MOOS_BINARY_STRING; }

  void SetSourceAux(const std::string& aux) { m_sSrcAux = aux; }
  void SetSource(const std::string& src) { m_sSrc = src; }
  void SetDoubleAux(double value) { m_dfVal2 = value; }
  void SetTime(double time) { m_dfTime = time; }

  // The value as text: the string, the double in %.6g-style, or "<n bytes>" for binary.
  std::string GetAsString(int field_width = 12, int precision = 5) const;

  // Bytes this message occupies on the wire (spec §3.3).
  size_t GetSizeInBytesWhenSerialised() const {
    return 54 + m_sSrc.size() + m_sSrcAux.size() + m_sOriginatingCommunity.size() +
           m_sKey.size() + m_sVal.size();
  }

  bool operator==(const CMOOSMsg&) const = default;

  // Wire fields, in wire order (public, as in the original).
  int32_t m_nID = MOOS_ID_LIBRARY;
  char m_cMsgType = MOOS_NOT_SET;
  char m_cDataType = MOOS_DOUBLE;
  std::string m_sSrc;
  std::string m_sSrcAux;
  std::string m_sOriginatingCommunity;
  std::string m_sKey;
  double m_dfTime = -1;
  double m_dfVal = -1;
  double m_dfVal2 = -1;
  std::string m_sVal;
};

using MOOSMSG_LIST = std::list<CMOOSMsg>;
