#include "TiledAlog.h"

#include <algorithm>
#include <cstdlib>
#include <iostream>

#include "AlogFormat.h"
#include "AlogReader.h"
#include "OutputBuffer.h"

namespace fs = std::filesystem;

double writeTiledAlog(const fs::path& source, const fs::path& out_path, uintmax_t target_bytes) {
  OutputBuffer out;
  if (!out.openFile(out_path.string())) {
    std::cerr << out.error() << "\n";
    std::exit(1);
  }
  double offset = 0, span = 0;
  uintmax_t written = 0;
  bool header = true;
  while (written < target_bytes) {
    AlogReader reader;
    if (!reader.open(source.string())) {
      std::cerr << reader.error() << "\n";
      std::exit(1);
    }
    AlogEntry e;
    AlogLineKind kind;
    double last = 0;
    while (reader.next(e, kind) && written < target_bytes) {
      if (kind == AlogLineKind::Comment) {
        if (header) out.writeLine(e.line);
        continue;
      }
      if (kind != AlogLineKind::Entry) continue;
      std::string& buf = out.pending();
      const size_t before = buf.size();
      std::string time = formatAlogTime(e.timestamp + offset);
      if (time.size() < 15) time.append(15 - time.size(), ' ');
      buf.append(time).push_back(' ');
      buf.append(e.line.substr(static_cast<size_t>(e.var.data() - e.line.data())));
      buf.push_back('\n');
      written += buf.size() - before;
      out.maybeFlush();
      last = std::max(last, e.timestamp);
    }
    header = false;
    offset += last + 1.0;
    span = offset;
  }
  out.close();
  return span;
}
