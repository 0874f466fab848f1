// pShare (essentials.md §5, docs/pshare.md): shares chosen variables of this MOOS community
// with others over LCM, renamed if asked, and posts what arrives from them under its
// original source. The routing logic is ShareCore (src/share); this class reads the block
// and the command line, subscribes to what is shared, answers PSHARE_CMD, and posts the
// summaries and the appcast.
#pragma once

#include <functional>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "AppCastingMOOSApp.h"
#include "ShareCore.h"
#include "ShareRequest.h"

class PShare : public AppCastingMOOSApp {
 public:
  using TransportFactory = std::function<std::unique_ptr<ShareTransport>(const TransportSettings&)>;

  // The default factory makes an LcmTransport; unit tests pass an in-process one.
  explicit PShare(TransportFactory factory = {});
  ~PShare() override;

  const ShareCore* core() const { return core_.get(); }

  void PrintHelp(std::ostream& out) const override;
  void PrintExample(std::ostream& out) const override;

 protected:
  bool OnStartUp() override;
  bool OnConnectToServer() override;
  bool OnNewMail(MOOSMSG_LIST& mail) override;
  bool Iterate() override;
  bool buildReport() override;
  void OnQuit() override;

 private:
  void declareParams();
  void declareInterface();
  // Applies one parsed request; false (after reporting) on an error.
  bool apply(const ShareRequest& request, const std::string& context);
  void applyOutput(const ShareSpec& spec);
  void readCommandLine();
  void handleCommand(const CMOOSMsg& msg);
  void routingChanged() { routing_changed_ = true; }
  void postSummaries();

  TransportFactory factory_;
  // Block settings.
  std::vector<std::string> output_lines_;
  std::vector<std::string> input_lines_;
  bool verbose_ = false;
  MulticastSettings multicast_;
  std::string transport_text_;
  bool base_port_bad_ = false;

  // Run state: the core outlives the transport (declared first, destroyed last), since the
  // transport's thread calls into it until the transport is gone.
  std::unique_ptr<ShareCore> core_;
  std::unique_ptr<ShareTransport> transport_;
  TransportSettings transport_settings_;
  std::string cmd_var_;
  double last_summary_ = -1;
  bool routing_changed_ = true;
  bool appcast_asked_ = false;
  unsigned commands_ok_ = 0;
  unsigned commands_bad_ = 0;
  std::string last_command_error_;
  std::set<std::string> errors_printed_;  // transport errors go to stderr once each
};
