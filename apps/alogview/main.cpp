// alogview: replay .alog files on a page, or render their frames (docs/alogview.md).
#include <chrono>
#include <csignal>
#include <fstream>
#include <iostream>
#include <sstream>
#include <thread>

#include "AlogView.h"

namespace {

volatile std::sig_atomic_t g_stop = 0;
void onSignal(int) { g_stop = 1; }

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

double steadySeconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace

int main(int argc, char* argv[]) {
  const std::vector<std::string> args(argv + 1, argv + argc);
  std::string files_text = readFile(".alogview");
  if (auto alc = alcFileOf(args)) {
    std::ifstream probe(*alc);
    if (!probe) {
      std::cerr << "alogview: cannot read --alc file " << *alc << "\n";
      return 1;
    }
    files_text += "\n" + readFile(*alc);
  }
  AlogViewOptions opt;
  std::string why;
  if (!parseAlogViewOptions(args, files_text, opt, why)) {
    std::cerr << "alogview: " << why << "\n";
    return 1;
  }
  if (opt.help) {
    std::cout << alogViewHelp();
    return 0;
  }
  if (opt.version) {
    std::cout << "alogview (moosivp) 1.0\n";
    return 0;
  }
  const auto t0 = std::chrono::steady_clock::now();
  AlogView view(opt);
  if (!view.open(why, std::cerr)) {
    std::cerr << "alogview: " << why << "\n";
    return 1;
  }
  auto elapsed = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  };
  if (!opt.timelapse.empty()) {
    if (!view.renderTimelapse(opt.timelapse, opt.step, why, std::cout)) {
      std::cerr << "alogview: " << why << "\n";
      return 1;
    }
    return 0;
  }
  if (!opt.png.empty()) {
    const double t =
        opt.time ? *opt.time : (view.logs().indexUntil(view.endTime()), view.endTime());
    if (!view.renderPng(opt.png, t, why)) {
      std::cerr << "alogview: " << why << "\n";
      return 1;
    }
    if (opt.verbose)
      std::cout << "alogview: frame at " << view.time() << " s written to " << opt.png << " in "
                << elapsed() << " s\n";
    return 0;
  }
  if (!view.serve(why)) {
    std::cerr << "alogview: " << why << "\n";
    return 1;
  }
  std::signal(SIGINT, onSignal);
  std::signal(SIGTERM, onSignal);
  view.tick(steadySeconds());  // the first frame, from the first lines indexed
  // Scripts and tests read the port from this line.
  std::cout << "alogview: serving http://" << opt.http_bind << ":" << view.port() << "/  ("
            << view.logs().size() << " log(s), first frame after " << elapsed() << " s)"
            << std::endl;
  bool told_complete = false;
  while (!g_stop) {
    view.tick(steadySeconds());
    if (!told_complete && view.logs().complete()) {
      told_complete = true;
      if (opt.verbose)
        std::cout << "alogview: indexed " << view.logs().size() << " log(s) in " << elapsed()
                  << " s" << std::endl;
    }
    // Faster while there is indexing to do.
    std::this_thread::sleep_for(std::chrono::milliseconds(told_complete ? 40 : 5));
  }
  view.stop();
  return 0;
}
