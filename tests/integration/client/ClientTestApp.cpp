// A small appcasting app that proves the framework end to end for the integration tests.
// It answers IN_VAR (double) with OUT_VAR = 2 x value and IN_STR (string) with
// OUT_STR = "echo:<value>", both from Iterate(), so an answer shows that the mail reached
// OnNewMail() first. Every lifecycle callback is logged on stderr as "EVENT <what>". With
// iterate_sleep it is a deliberately slow app (the lock-step tests: only wall time changes).
#include <chrono>
#include <cstdio>
#include <string>
#include <thread>
#include <vector>

#include "AppCastingMOOSApp.h"

namespace {

class ClientTestApp : public AppCastingMOOSApp {
 public:
  ClientTestApp() {
    Params()
        .add("in_var", in_var_, "double input; answered on out_var with twice its value")
        .add("out_var", out_var_, "output of in_var")
        .add("in_str", in_str_, "string input; answered on out_str with echo:<value>")
        .add("out_str", out_str_, "output of in_str")
        .add("iterate_sleep", iterate_sleep_, "real seconds each Iterate() sleeps");
    Interface()
        .subscribes("IN_VAR", "doubles to double")
        .subscribes("IN_STR", "strings to echo")
        .publishes("OUT_VAR", "twice the last IN_VAR")
        .publishes("OUT_STR", "echo of the last IN_STR")
        .publishes("BYE", "the app's name, posted when it quits");
    SetAppSynopsis("Test app of the CMOOSApp framework integration tests.");
  }

 protected:
  bool OnStartUp() override {
    AppCastingMOOSApp::OnStartUp();
    log("startup");
    return true;
  }
  bool OnConnectToServer() override {
    AppCastingMOOSApp::OnConnectToServer();
    Register(in_var_, 0);
    Register(in_str_, 0);
    log("connect");
    return true;
  }
  bool OnDisconnectFromServer() override {
    log("disconnect");
    return true;
  }
  bool OnNewMail(MOOSMSG_LIST& mail) override {
    AppCastingMOOSApp::OnNewMail(mail);
    for (const CMOOSMsg& m : mail) {
      log("mail " + m.GetKey());
      if (m.GetKey() == in_var_ && m.IsDouble()) pending_double_.push_back(m.GetDouble());
      if (m.GetKey() == in_str_ && m.IsString()) pending_string_.push_back(m.GetString());
      ++mail_count_;
    }
    return true;
  }
  bool Iterate() override {
    AppCastingMOOSApp::Iterate();
    if (iterate_sleep_ > 0)
      std::this_thread::sleep_for(std::chrono::duration<double>(iterate_sleep_));
    if (!pending_double_.empty() || !pending_string_.empty()) log("iterate-with-mail");
    for (double d : pending_double_) Notify(out_var_, 2 * d);
    for (const std::string& s : pending_string_) Notify(out_str_, "echo:" + s);
    pending_double_.clear();
    pending_string_.clear();
    AppCastingMOOSApp::PostReport();
    return true;
  }
  void OnQuit() override {
    log("quit");
    Notify("BYE", GetAppName());  // must still reach the DB: the outbox is flushed after
  }
  bool buildReport() override {
    m_msgs << "Mail received: " << mail_count_ << "\n";
    return true;
  }

 private:
  static void log(const std::string& what) {
    std::fprintf(stderr, "EVENT %s\n", what.c_str());
    std::fflush(stderr);
  }
  std::string in_var_ = "IN_VAR", out_var_ = "OUT_VAR", in_str_ = "IN_STR", out_str_ = "OUT_STR";
  std::vector<double> pending_double_;
  std::vector<std::string> pending_string_;
  int mail_count_ = 0;
  double iterate_sleep_ = 0;
};

}  // namespace

int main(int argc, char* argv[]) {
  ClientTestApp app;
  return app.Main(argc, argv, "uClientTestApp");
}
