// The original MOOSDB as recorded: one captured connection of the real core-moos 10.5 MOOSDB
// (../shared/spec/moos-wire-vectors/*.hex, format in that folder's README.md) played back to
// ONE client of ours on a free loopback port, so our client library and apps can be checked
// against the original's behaviour although the original cannot run here.
//
//   moos::test::RecordedMOOSDB db("01-async-umm-subscriber.hex");   // listening at once
//   TestProcess app("uXMS", {"--serverport=" + std::to_string(db.port()), ...});
//   auto x = db.waitForMessage([](const CMOOSMsg& m) { return m.GetKey() == "X"; }, 10);
//   db.bannerMatched(); db.messages(); db.problems();
//
// It serves the client like the recorded DB served the recorded (asynchronous) client:
//  * the client's first 32 bytes must be the recorded banner, else it closes without a word
//    (as the original does with a bad banner);
//  * the handshake packet gets the recorded reply (WELCOME or POISON) byte for byte. The
//    recorded replies do not name the client (spec §3.6: empty source, sval "asynchronous"),
//    so there is nothing to substitute; the constructor refuses a recording whose reply does
//    mention the recorded client's name rather than send it a wrong one;
//  * every TIMING gets an echo shaped like the recorded echoes: the recorded echo with `time`
//    = the client's TIMING time and `dval` = our clock (dval2 and the rest as recorded);
//  * after the client's first packet holding a REGISTER or wildcard REGISTER, every recorded
//    push (an S->C packet of mail that is not a server-request answer) goes out byte for byte,
//    in capture order;
//  * a SERVER_REQUEST for something the recorded client also asked gets the recorded answer
//    packet byte for byte; any other request gets nothing;
//  * everything the client sends is recorded for the test.
// A recording answers only what was recorded: the client's own posts never change what it
// is sent, the DB_* variables never move, unrecorded requests go unanswered.
#pragma once

#include <condition_variable>
#include <functional>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "MOOSMsg.h"

namespace moos::test {

// One chunk of a wire vector: the 32-byte banner or one packet, in capture order.
struct WireVectorChunk {
  bool from_client = false;  // "C->S"; false = sent by the MOOSDB ("S->C")
  int number = 0;            // chunk=<n>
  bool banner = false;       // kind=banner
  std::string bytes;
};

// $MOOSIVP_SHARED/spec/moos-wire-vectors/<file> (../shared when the variable is not set).
std::string wireVectorPath(const std::string& file);
// Parses a vector file; throws std::runtime_error if it cannot be read.
std::vector<WireVectorChunk> loadWireVector(const std::string& file);

class RecordedMOOSDB {
 public:
  // Loads `vector_file` (a name in the vectors folder) and listens on a kernel-chosen
  // 127.0.0.1 port. Throws std::runtime_error on an unusable recording or socket error.
  explicit RecordedMOOSDB(const std::string& vector_file);
  ~RecordedMOOSDB();
  RecordedMOOSDB(const RecordedMOOSDB&) = delete;
  RecordedMOOSDB& operator=(const RecordedMOOSDB&) = delete;

  int port() const { return port_; }

  // The recording: its chunks, the recorded client's name (handshake sval) and every
  // message the recorded client sent (handshake first), for comparisons.
  const std::vector<WireVectorChunk>& recording() const { return chunks_; }
  const std::string& recordedClientName() const { return recorded_name_; }
  const std::vector<CMOOSMsg>& recordedClientMessages() const { return recorded_client_msgs_; }

  // What our client did so far.
  std::string receivedBanner() const;
  bool bannerMatched() const;
  std::vector<std::vector<CMOOSMsg>> packets() const;  // handshake packet first
  std::vector<CMOOSMsg> messages() const;              // the same, flattened
  std::vector<std::string> problems() const;           // bad banner, undecodable packet, ...
  bool pushesSent() const;
  int timingEchoes() const;

  // Waits up to `timeout_s` for `done(messages())`; returns its last value.
  bool waitFor(const std::function<bool(const std::vector<CMOOSMsg>&)>& done, double timeout_s);
  // Waits for a message matching `match`; the first one, or nothing on time-out.
  std::optional<CMOOSMsg> waitForMessage(const std::function<bool(const CMOOSMsg&)>& match,
                                         double timeout_s);
  // Waits for the client to close the connection (or for it to be closed after a fault).
  bool waitClosed(double timeout_s);

 private:
  void serve();
  bool readSome();     // false on EOF, error or stop
  bool handleInput();  // false: close the connection
  bool handlePacket(const std::vector<CMOOSMsg>& msgs);
  void sendBytes(const std::string& bytes);
  void sendPushes();
  void problem(const std::string& what);
  std::vector<CMOOSMsg> flattened() const;  // every received message; caller holds mutex_
  template <class T>
  T locked(const T& field) const {  // a copy of a field shared with serve()
    std::lock_guard<std::mutex> lock(mutex_);
    return field;
  }

  // The recording, read-only after construction.
  std::vector<WireVectorChunk> chunks_;
  std::string recorded_banner_;
  std::string recorded_name_;
  std::vector<CMOOSMsg> recorded_client_msgs_;
  std::string handshake_reply_;
  bool reply_is_poison_ = false;
  std::optional<CMOOSMsg> echo_template_;
  std::vector<std::string> pushes_;
  std::map<std::string, std::string> answers_;  // request key -> recorded answer packet

  int listen_fd_ = -1;
  int client_fd_ = -1;
  int wake_[2] = {-1, -1};  // the destructor writes to wake_[1] to stop serve()
  int port_ = 0;
  std::string in_;           // serve() only
  bool handshaken_ = false;  // serve() only

  mutable std::mutex mutex_;
  std::condition_variable cv_;
  std::string banner_;
  bool banner_matched_ = false;
  std::vector<std::vector<CMOOSMsg>> packets_;
  std::vector<std::string> problems_;
  bool pushes_sent_ = false;
  int echoes_ = 0;
  bool closed_ = false;
  std::thread thread_;
};

}  // namespace moos::test
