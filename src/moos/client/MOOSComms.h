// The one capability an app needs to talk to a community: post messages, subscribe, fetch
// mail, and hear about connects and disconnects. The TCP client (MOOSAsyncCommClient) and the
// in-process fake used by unit tests (InProcessComms) both implement it, so app logic never
// depends on sockets.
#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "MOOSMsg.h"

class MOOSComms {
 public:
  virtual ~MOOSComms() = default;

  // Hands a fully built message to the transport. The transport stamps source (its own
  // name), id and, when the time is unset (-1), MOOS time. Returns false if it refuses the
  // message (empty name, closed transport).
  virtual bool Post(CMOOSMsg& msg) = 0;
  // As Post, but the message keeps the source it carries: pShare posts what arrives from
  // another community under the app that wrote it there, as the original's
  // Post(msg, true) does.
  virtual bool PostKeepingSource(CMOOSMsg& msg) = 0;

  // Subscriptions are remembered by the transport and restored after a reconnect.
  virtual bool Register(const std::string& var, double interval = 0) = 0;
  // Wildcard subscription: variables matching var_pattern written by clients matching
  // app_pattern (`*` any run, `?` one character).
  virtual bool Register(const std::string& var_pattern, const std::string& app_pattern,
                        double interval) = 0;
  virtual bool UnRegister(const std::string& var) = 0;
  virtual bool UnRegister(const std::string& var_pattern, const std::string& app_pattern) = 0;

  // Moves all waiting mail into `mail` (appended, in arrival order). Returns true if any.
  virtual bool Fetch(MOOSMSG_LIST& mail) = 0;
  // True when mail is waiting (cheap; no copy).
  virtual bool HasMail() const = 0;
  // Lock-step (docs/lockstep.md): a transport that has joined a lock-step clock reads on the
  // caller's thread, so that a tick wakes the app thread directly. Waits up to `timeout_s`
  // real seconds for mail and queues it for Fetch(): the number of messages queued, or
  // nothing if this transport does not read on the caller's thread now (wait as usual).
  virtual std::optional<size_t> ReadMailInline(double /*timeout_s*/) { return std::nullopt; }

  // Asks the DB for a summary (ALL, VAR_SUMMARY, PROC_SUMMARY...) and waits up to
  // `timeout_s` real seconds for the answers. Other mail arriving meanwhile stays queued.
  virtual bool ServerRequest(const std::string& what, MOOSMSG_LIST& answers,
                             double timeout_s = 2.0) = 0;

  virtual bool IsConnected() const = 0;
  // How the connection relates to lock-step time (docs/lockstep.md). Joined: connected to a
  // lock-step MOOSDB and taking part in its clock, so mail includes LOCKSTEP_TICK messages,
  // which the app answers with LOCKSTEP_DONE. WallClock: connected otherwise.
  enum class LockStepLink { NotConnected, Joined, WallClock };
  virtual LockStepLink GetLockStepLink() const {
    return IsConnected() ? LockStepLink::WallClock : LockStepLink::NotConnected;
  }
  bool InLockStep() const { return GetLockStepLink() == LockStepLink::Joined; }
  // The community named in the DB's welcome; empty before the first connection.
  virtual std::string GetCommunityName() const = 0;
  // The name this client registered with the DB.
  virtual std::string GetMOOSName() const = 0;

  // Callbacks run on the transport's own thread; keep them short and thread-safe.
  void SetOnConnectCallBack(std::function<void()> fn) { on_connect_ = std::move(fn); }
  void SetOnDisconnectCallBack(std::function<void()> fn) { on_disconnect_ = std::move(fn); }
  // Called whenever new mail has been queued (lets an app loop sleep until mail arrives).
  void SetOnMailCallBack(std::function<void()> fn) { on_mail_ = std::move(fn); }

  // Convenience posts (spec §9.1). `time` -1 means "stamp with MOOS time now".
  bool Notify(const std::string& var, double value, double time = -1);
  bool Notify(const std::string& var, double value, const std::string& source_aux,
              double time = -1);
  bool Notify(const std::string& var, const std::string& value, double time = -1);
  bool Notify(const std::string& var, const std::string& value, const std::string& source_aux,
              double time = -1);
  // Spelled out so a string literal never binds to the binary overload.
  bool Notify(const std::string& var, const char* value, double time = -1);
  bool Notify(const std::string& var, const char* value, const std::string& source_aux,
              double time = -1);
  // Binary payloads; an empty payload is refused (nothing is sent).
  bool Notify(const std::string& var, const void* data, size_t size, double time = -1);
  bool Notify(const std::string& var, const void* data, size_t size, const std::string& source_aux,
              double time = -1);
  bool Notify(const std::string& var, const std::vector<unsigned char>& data, double time = -1);
  bool Notify(const std::string& var, const std::vector<unsigned char>& data,
              const std::string& source_aux, double time = -1);

 protected:
  void FireConnect() const {
    if (on_connect_) on_connect_();
  }
  void FireDisconnect() const {
    if (on_disconnect_) on_disconnect_();
  }
  void FireMail() const {
    if (on_mail_) on_mail_();
  }

 private:
  std::function<void()> on_connect_;
  std::function<void()> on_disconnect_;
  std::function<void()> on_mail_;
};
