// A temporary file a test writes (MOOSDBProcess.h's writeTempFile) and that goes away at the
// end of its scope, on every way out:
//
//   TempFile moos{moos::test::writeTempFile(text, ".moos")};
//   TestProcess app("pContactMgrV20", {moos.path});
#pragma once

#include <cstdio>
#include <string>

namespace moos::test {

struct TempFile {
  std::string path;
  ~TempFile() { std::remove(path.c_str()); }
};

}  // namespace moos::test
