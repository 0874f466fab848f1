#include "ISay.h"

#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>

#include "MBUtils.h"
#include "ReportTable.h"

extern char** environ;

namespace {
const char* kVolumes[] = {"mute", "vsoft", "soft", "normal", "loud", "vloud"};

bool validVolume(const std::string& v) {
  for (const char* name : kVolumes)
    if (MOOSStrCmp(v, name)) return true;
  double d = 0;
  return setDoubleOnString(d, v) && d >= 0 && d <= 2;
}
}  // namespace

ISay::ISay() {
  SetAppSynopsis(
      "iSay speaks the utterances posted on SAY_MOOS (or plays audio files) through the "
      "system's speech program, one at a time, by priority, min_utter_interval apart.");
  Params()
      .add(
          "audio_dir", "directory", "none", "a directory searched for audio files (repeatable)",
          [this](const std::string& v, std::string&) {
            m_settings.audio_dirs.push_back(v);
            return true;
          },
          true)
      .add("default_rate", "double > 0", "200", "words per minute unless a request says",
           [this](const std::string& v, std::string& why) {
             if (setPosDoubleOnString(m_settings.default_rate, v)) return true;
             return why = "expected a number > 0", false;
           })
      .add("default_voice", m_settings.default_voice,
           "voice unless a request says (empty: the speech program's own)")
      .add("interval_policy", "from_start|from_end", "from_end",
           "min_utter_interval from the start or the end of the last utterance",
           [this](const std::string& v, std::string& why) {
             auto p = parseIntervalPolicy(v);
             if (!p) return why = "expected from_start or from_end", false;
             m_policy = *p;
             return true;
           })
      .add("os_mode", "osx|linux|both", "both", "say (osx) or the Linux speech program",
           [this](const std::string& v, std::string& why) {
             auto m = parseOsMode(v);
             if (!m) return why = "expected osx, linux or both", false;
             m_settings.os_mode = *m;
             return true;
           })
      .add("min_utter_interval", "double >= 0", "1", "least seconds between utterances",
           [this](const std::string& v, std::string& why) {
             if (setNonNegDoubleOnString(m_min_interval, v)) return true;
             return why = "expected a number >= 0", false;
           })
      .add("volume", "mute|vsoft|soft|normal|loud|vloud|[0,2]", "normal",
           "audio file volume (OS X only, as SAY_VOLUME)",
           [this](const std::string& v, std::string& why) {
             if (!validVolume(v)) return why = "expected mute..vloud or a number in [0,2]", false;
             m_volume = v;
             return true;
           })
      .add("speech_command", m_settings.speech_program,
           "the Linux speech program (any stand-in taking -s RATE [-v VOICE] TEXT)")
      .add("audio_command", m_settings.audio_program, "the program playing audio files");
  Interface()
      .subscribes("SAY_MOOS", "say={text},priority=N|top,voice=V,rate=R,source=S or file=F")
      .subscribes("SAY_FILTER", "none, hold or ignore")
      .subscribes("SAY_VOLUME", "mute, vsoft, soft, normal, loud, vloud or [0,2]");
}

ISay::~ISay() {
  if (m_child > 0) {
    ::kill(m_child, SIGTERM);
    ::waitpid(m_child, nullptr, 0);
  }
}

bool ISay::OnStartUp() {
  AppCastingMOOSApp::OnStartUp();
  m_pacing.configure(m_min_interval, m_policy);
  const bool osx = m_settings.os_mode == OsMode::Osx;
  const std::string program = osx ? "say" : m_settings.speech_program;
  m_speech_found = findProgram(program).has_value();
  if (!m_speech_found)
    reportConfigWarning(program +
                        " not found: utterances are taken off the queue but not "
                        "spoken" +
                        (osx ? "" : " (install espeak-ng, or set speech_command)"));
  registerVariables();
  return true;
}

bool ISay::OnConnectToServer() {
  AppCastingMOOSApp::OnConnectToServer();
  registerVariables();
  return true;
}

void ISay::registerVariables() {
  for (const char* var : {"SAY_MOOS", "SAY_FILTER", "SAY_VOLUME"}) Register(var, 0);
}

bool ISay::OnNewMail(MOOSMSG_LIST& mail) {
  AppCastingMOOSApp::OnNewMail(mail);
  for (const CMOOSMsg& msg : mail) {
    const std::string& key = msg.GetKey();
    const std::string value = stripBlankEnds(msg.GetString());
    if (key == "SAY_MOOS") {
      request(msg);
    } else if (key == "SAY_FILTER") {
      const std::string f = tolower(value);
      if (f == "none" || f == "hold" || f == "ignore")
        m_filter = f;
      else
        reportRunWarning("SAY_FILTER: expected none, hold or ignore, got '" + value + "'");
    } else if (key == "SAY_VOLUME") {
      if (validVolume(value))
        m_volume = value;
      else
        reportRunWarning("SAY_VOLUME: expected mute..vloud or [0,2], got '" + value + "'");
    }
  }
  return true;
}

void ISay::request(const CMOOSMsg& msg) {
  std::string why;
  auto u = Utterance::parse(msg.GetString(), why);
  if (!u) {
    reportRunWarning("SAY_MOOS=" + msg.GetString() + ": " + why);
    return;
  }
  if (u->source.empty()) u->source = msg.GetCommunity() + ":" + msg.GetSource();
  u->time_received = MOOSTime() - m_start_time;
  reportEvent("Utter Rec'd:" + u->request);
  if (!m_queue.push(*u)) reportRunWarning("utterance queue full (100): dropped " + u->request);
}

bool ISay::Iterate() {
  AppCastingMOOSApp::Iterate();
  reapChild();
  if (m_filter != "hold" && m_pacing.ready(m_curr_time))
    if (auto u = m_queue.pop()) utter(std::move(*u));
  AppCastingMOOSApp::PostReport();
  return true;
}

void ISay::reapChild() {
  if (m_child <= 0) return;
  int status = 0;
  if (::waitpid(m_child, &status, WNOHANG) == m_child) {
    m_child = -1;
    m_pacing.ended(m_curr_time);
  }
}

void ISay::utter(Utterance u) {
  m_pacing.started(m_curr_time);
  std::string why;
  auto argv = speechCommand(u, m_settings, why);
  const bool audio = !u.file.empty();
  bool running = false;
  if (!argv) {
    ++m_unhandled_audios;
    reportEvent("Not played: " + why);
  } else if (m_filter == "ignore") {
    reportEvent("Ignored:" + u.shown());
  } else if (!audio && !m_speech_found) {
    reportEvent("Not spoken (no speech program):" + u.shown());
  } else {
    running = spawn(*argv);
    reportEvent((audio ? "Play:" : "Say:") + u.shown());
  }
  if (!running) m_pacing.ended(m_curr_time);
  m_done.emplace_front(std::move(u), m_curr_time - m_start_time);
  if (m_done.size() > 10) m_done.pop_back();
}

bool ISay::spawn(const std::vector<std::string>& argv) {
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  pid_t pid = -1;
  if (::posix_spawnp(&pid, args[0], nullptr, nullptr, args.data(), environ) != 0) {
    reportRunWarning("could not run " + argv[0]);
    return false;
  }
  m_child = pid;
  return true;
}

bool ISay::buildReport() {
  m_msgs << "Configuration Parameters:\n"
         << std::string(30, '-') << "\n"
         << "   Default Voice: "
         << (m_settings.default_voice.empty() ? "(program default)" : m_settings.default_voice)
         << "\n"
         << "    Default Rate: " << doubleToStringX(m_settings.default_rate, 2) << "\n"
         << " Max Utter Queue: " << m_queue.max() << "\n"
         << " Min Utter Inter: " << doubleToStringX(m_pacing.minInterval(), 3) << "\n"
         << " Interval Policy: " << intervalPolicyText(m_pacing.policy()) << "\n\n"
         << "Status:\n"
         << std::string(30, '-') << "\n"
         << "Utter Queue Size: " << m_queue.size() << "\n"
         << "Unhandled Audios: " << m_unhandled_audios << "\n"
         << "          Filter: " << m_filter << "\n"
         << "          Volume: " << m_volume << "\n\n";
  ReportTable table({{"Source", "Time", "Time", "Utterance"}, {"", "Recd", "Post", ""}});
  for (const auto& [u, posted] : m_done)
    table.addRow(
        {u.source, doubleToString(u.time_received, 1), doubleToString(posted, 1), u.shown()});
  m_msgs << table.text();
  return true;
}
