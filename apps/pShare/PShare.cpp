#include "PShare.h"

#include <cstdlib>
#include <iomanip>
#include <iostream>
#include <random>

#include "LcmTransport.h"
#include "MBUtils.h"
#include "MOOSTime.h"

namespace {

constexpr double kSummaryPeriod = 1.0;  // MOOS seconds between PSHARE_*_SUMMARY posts
// The original runs at 40 Hz and handles mail as it arrives, whatever the block says. No
// MaxAppTick cap: mail is shared the moment it comes (a 40 Hz cap would add up to 25 ms).
constexpr double kAppTick = 40;
constexpr double kMaxAppTick = 0;
constexpr int kIterateMode = 2;

uint64_t randomSenderId() {
  std::random_device rd;
  return (uint64_t{rd()} << 32) ^ rd();
}

bool parseBasePort(const std::string& text, unsigned& port) {
  if (!isNumber(text)) return false;
  const double v = std::atof(text.c_str());
  if (v < 0 || v > 65535 || v != static_cast<unsigned>(v)) return false;
  port = static_cast<unsigned>(v);
  return true;
}

const char* const kBasePortError = "multicast_base_port must be a unsigned 16 bit number";

}  // namespace

PShare::PShare(TransportFactory factory) : factory_(std::move(factory)) {
  if (!factory_)
    factory_ = [](const TransportSettings&) -> std::unique_ptr<ShareTransport> {
      return std::make_unique<LcmTransport>();
    };
  SetAppSynopsis(
      "pShare shares variables of this MOOS community with other communities over LCM "
      "(UDP multicast, or a pShareHub over TCP where multicast is not available), "
      "renamed if asked, and posts what arrives from them under its original source.");
  declareParams();
  declareInterface();
}

PShare::~PShare() = default;

void PShare::declareParams() {
  auto collect = [](std::vector<std::string>& into) {
    return [&into](const std::string& v, std::string&) {
      into.push_back(v);
      return true;
    };
  };
  Params()
      .add("Output",
           "src_name=VAR[,dest_name=NEW],route=HOST:PORT|multicast_N[&...][,frequency=F]"
           "[,duration=S][,max_shares=N]  |  VAR->[NEW:]ROUTE[@F] & ...",
           "none", "share VAR (or a VARPAT[:APPPAT] wildcard) on the routes (repeatable)",
           collect(output_lines_), true)
      .add("Input", "route=HOST:PORT|multicast_N[&...][,white_list=P1&P2...]", "none",
           "listen on the routes, importing only white-listed names if given (repeatable)",
           collect(input_lines_), true)
      .add("verbose", verbose_, "print every forward")
      .add("multicast_base_port", "uint16", "24460", "UDP port of multicast_0",
           [this](const std::string& v, std::string& why) {
             if (parseBasePort(v, multicast_.base_port)) return true;
             why = kBasePortError;
             return false;
           })
      .add("multicast_address", multicast_.address, "group address of the multicast channels")
      .add("transport", "udpm | tcpq | tcpq://HOST:PORT", "udpm ($PSHARE_TRANSPORT)",
           "LCM provider: udpm (multicast) or a pShareHub over TCP",
           [this](const std::string& v, std::string&) {
             transport_text_ = v;
             return true;
           });
}

void PShare::declareInterface() {
  Interface()
      .subscribes("<APPNAME>_CMD", "cmd=output|input plus a long-form share: adds a route")
      .subscribes("<shared variables>", "each Output's src_name (wildcards by pattern)")
      .publishes("PSHARE_OUTPUT_SUMMARY", "SRC->DEST:HOST:PORT & ..., once a second")
      .publishes("PSHARE_INPUT_SUMMARY", "HOST:PORT,... listened on, once a second")
      .publishes("<imported variables>", "what arrives, under its original source");
}

void PShare::PrintHelp(std::ostream& out) const {
  AppCastingMOOSApp::PrintHelp(out);
  out << "\npShare switches:\n"
      << "  -o='SRC->[NEW:]HOST:PORT[@F] & ..., ...'\n      Short-hand outputs.\n"
      << "  -i='multicast_N,HOST:PORT,...'\n      Short-hand inputs.\n"
      << "  --verbose\n      Print every forward.\n"
      << "  --multicast_base_port=N\n      UDP port of multicast_0 (default 24460).\n"
      << "  --multicast_address=A\n      Multicast group address (default 224.1.1.11).\n"
      << "  --transport=udpm|tcpq|tcpq://HOST:PORT\n"
      << "      LCM provider (default udpm, or $PSHARE_TRANSPORT). tcpq needs a pShareHub.\n"
      << "\nExamples:\n"
      << "  pShare mission.moos -o='NODE_REPORT_LOCAL->NODE_REPORT:localhost:9201' "
         "-i=localhost:9200\n"
      << "  pShare mission.moos --transport=tcpq://127.0.0.1:7700   (with pShareHub)\n";
}

void PShare::PrintExample(std::ostream& out) const {
  out << "ProcessConfig = pShare\n"
      << "{\n"
      << "  // Outputs: the long form, or VAR->[NEW:]ROUTE[@Hz] & ... (routes HOST:PORT or\n"
      << "  // multicast_N). Options: frequency (Hz), duration (s), max_shares.\n"
      << "  Output = src_name=NODE_REPORT_LOCAL, dest_name=NODE_REPORT, route=localhost:9200\n"
      << "  Output = src_name=APPCAST, route=localhost:9200, frequency=2\n"
      << "  Output = VIEW_*->localhost:9200 & multicast_8\n"
      << "  Output = *_ALL->^:localhost:9201          // DEPLOY_ALL arrives as DEPLOY\n"
      << "\n"
      << "  // Inputs: where to listen; an optional white list of names to let in.\n"
      << "  Input  = route = localhost:9201, white_list = DEPLOY & MOOS_MANUAL_OVERRIDE\n"
      << "  Input  = route = multicast_8\n"
      << "\n"
      << "  verbose             = false\n"
      << "  multicast_base_port = 24460\n"
      << "  multicast_address   = 224.1.1.11\n"
      << "  transport           = udpm      // or tcpq://127.0.0.1:7700 with pShareHub\n"
      << "}\n";
}

void PShare::readCommandLine() {
  const AppCommandLine& cl = CommandLine();
  if (cl.flag("verbose")) verbose_ = true;
  if (auto v = cl.value("transport")) transport_text_ = *v;
  if (auto v = cl.value("multicast_base_port")) {
    if (!parseBasePort(*v, multicast_.base_port)) {
      // The original also skips the rest of its command line here.
      std::cerr << kBasePortError << "\n";
      reportConfigWarning(kBasePortError);
      return;
    }
  }
  if (auto v = cl.value("multicast_address")) multicast_.address = *v;
  ShareRequestParser p(multicast_, systemResolver());
  const std::optional<std::string> o = cl.value("o"), i = cl.value("i");
  if (o && !apply(p.shortOutputs(*o), "command line")) return;
  if (i) apply(p.shortInputs(*i), "command line");
}

namespace {
// Lock-step communities are not bridged (docs/lockstep.md): a share would carry one clock's
// posts into a community on another clock, so neither run would repeat exactly.
constexpr const char* kLockStepRefusal =
    "pShare: refusing to run in a lock-step community: its clock is the MOOSDB's, and posts "
    "shared with another community (on its own clock or on the wall clock) would make neither "
    "run repeatable. Run the communities without LockStep, or as one community.";
}  // namespace

bool PShare::OnStartUp() {
  AppCastingMOOSApp::OnStartUp();
  if (IsMOOSLockStep()) {
    std::cerr << kLockStepRefusal << "\n";
    return false;
  }
  SetAppFreq(kAppTick, kMaxAppTick);
  SetIterateMode(kIterateMode);
  cmd_var_ = toupper(GetAppName()) + "_CMD";

  std::string text = transport_text_;
  if (auto v = CommandLine().value("transport")) text = *v;
  if (text.empty())
    if (const char* env = std::getenv("PSHARE_TRANSPORT")) text = env;
  std::string error;
  auto settings = TransportSettings::parse(text, systemResolver(), error);
  if (!settings) {
    std::cerr << "pShare: " << error << "; using udpm\n";
    reportConfigWarning(error);
    settings = TransportSettings{};
  }
  transport_settings_ = *settings;
  transport_ = factory_(transport_settings_);
  ShareCoreOptions options;
  options.transport = transport_settings_;
  core_ =
      std::make_unique<ShareCore>(*transport_, options, randomSenderId(), [this](CMOOSMsg& msg) {
        if (Comms()) Comms()->PostKeepingSource(msg);
      });

  // Command-line shares first, then the block's lines in reverse order; the first error
  // ends the processing of the rest of its list (command line or block), as in the original.
  readCommandLine();
  ShareRequestParser parser(multicast_, systemResolver());
  bool ok = true;
  for (auto it = output_lines_.rbegin(); ok && it != output_lines_.rend(); ++it)
    ok = apply(parser.output(*it), "Output");
  for (auto it = input_lines_.rbegin(); ok && it != input_lines_.rend(); ++it)
    ok = apply(parser.input(*it), "Input");
  Register(cmd_var_, 0);
  std::cout << core_->routingTable() << std::flush;
  routing_changed_ = false;
  return true;
}

bool PShare::apply(const ShareRequest& request, const std::string& context) {
  for (const std::string& w : request.warnings) reportConfigWarning(context + ": " + w);
  if (!request.ok()) {
    std::cerr << "OnStartUp::exception " << request.error << "\n";
    reportConfigWarning(request.error);
    return false;
  }
  for (const ShareSpec& spec : request.outputs) applyOutput(spec);
  for (const InputSpec& spec : request.inputs) {
    std::string error = core_->addInput(spec);
    if (!error.empty()) {
      std::cerr << error << "\n";
      reportConfigWarning(error);
    }
  }
  routingChanged();
  return true;
}

void PShare::applyOutput(const ShareSpec& spec) {
  const OutputTable::Effect e = core_->addOutput(spec, MOOSTime());
  switch (e.kind) {
    case OutputTable::Effect::Register:
      Register(e.var, 0);
      break;
    case OutputTable::Effect::WildcardRegister:
      Register(e.var, e.app_pattern, 0);
      break;
    case OutputTable::Effect::Reregister:
      // duration=0 on a known route: the DB hands the current value over once more.
      UnRegister(e.var);
      Register(e.var, 0);
      break;
    case OutputTable::Effect::None:
      break;
  }
}

bool PShare::OnConnectToServer() {
  RegisterVariables();
  return true;
}

void PShare::handleCommand(const CMOOSMsg& msg) {
  // A value stamped before we started is a stale one the DB replays on subscription.
  if (msg.GetTime() < GetAppStartTime()) return;
  ShareRequest request = ShareRequestParser(multicast_, systemResolver()).command(msg.GetString());
  for (const std::string& w : request.warnings) reportEvent(cmd_var_ + ": " + w);
  if (!request.ok()) {
    ++commands_bad_;
    last_command_error_ = request.error;
    std::cerr << request.error << "\n";
    reportRunWarning(request.error);
    return;
  }
  ++commands_ok_;
  for (const ShareSpec& spec : request.outputs) applyOutput(spec);
  for (const InputSpec& spec : request.inputs) {
    std::string error = core_->addInput(spec);
    if (!error.empty()) {
      std::cerr << error << "\n";
      reportRunWarning(error);
    }
  }
  routingChanged();
}

bool PShare::OnNewMail(MOOSMSG_LIST& mail) {
  for (const CMOOSMsg& m : mail)
    if (m.GetKey() == "APPCAST_REQ") appcast_asked_ = true;
  AppCastingMOOSApp::OnNewMail(mail);
  if (!core_) return true;
  const double now = MOOSTime();
  MOOSMSG_LIST outgoing;
  for (const CMOOSMsg& m : mail) {
    if (m.GetKey() == cmd_var_) {
      handleCommand(m);
    } else {
      outgoing.push_back(m);
      if (verbose_) std::cerr << "pShare tx " << m.GetKey() << "\n";
    }
  }
  std::vector<std::string> notes;
  core_->share(outgoing, now, notes);
  if (!notes.empty()) routingChanged();
  for (const std::string& n : notes) std::cout << n << "\n";
  return true;
}

void PShare::postSummaries() {
  Notify("PSHARE_OUTPUT_SUMMARY", core_->outputSummary());
  Notify("PSHARE_INPUT_SUMMARY", core_->inputSummary());
}

bool PShare::Iterate() {
  AppCastingMOOSApp::Iterate();
  if (InLockStep()) {  // a lock-step DB that the mission file did not announce
    std::cerr << kLockStepRefusal << "\n";
    RequestQuit();
    return false;
  }
  const double now = MOOSTime();
  if (core_) {
    for (const std::string& e : core_->takeErrors()) {
      reportRunWarning(e);
      if (errors_printed_.insert(e).second) std::cerr << "pShare: " << e << "\n";
    }
    const bool changed = routing_changed_;
    if (changed) {
      std::cout << core_->routingTable() << std::flush;
      routing_changed_ = false;
    }
    // Once a second, and at once after a change so brokers see new routes without delay.
    if (changed || last_summary_ < 0 || now - last_summary_ >= kSummaryPeriod) {
      postSummaries();
      last_summary_ = now;
    }
  }
  AppCastingMOOSApp::PostReport();
  return true;
}

void PShare::OnQuit() {
  transport_.reset();  // joins the receive thread: nothing is imported from here on
}

bool PShare::buildReport() {
  // The original pShare posts no appcast; ours answers when a viewer asks.
  if (!appcast_asked_ || !core_) return false;
  const ShareStats s = core_->stats();
  m_msgs << "Transport: " << transport_settings_.text() << "   sender id: " << std::hex
         << core_->senderId() << std::dec << "\n\n";
  m_msgs << core_->routingTable() << "\n";
  m_msgs << "Sent:     " << s.sent << " msgs in " << s.frames_sent
         << " frames   send errors: " << s.send_errors << "   over 48 kB: " << s.too_big << "\n";
  m_msgs << "Received: " << s.received << " msgs in " << s.frames_received
         << " frames   imported: " << s.imported << "   white-listed out: " << s.white_listed
         << "   echoes: " << s.echoes << "\n";
  m_msgs << "Sequence:        lost " << s.lost << "   duplicates " << s.duplicates << "   late "
         << s.late << "   bad frames " << s.bad_frames << "\n";
  m_msgs << "PSHARE_CMD:      ok " << commands_ok_ << "   bad " << commands_bad_ << "\n";
  if (!last_command_error_.empty()) m_msgs << "  last error: " << last_command_error_ << "\n";
  return true;
}
