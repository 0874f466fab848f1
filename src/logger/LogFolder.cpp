#include "LogFolder.h"

#include <sys/stat.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <system_error>

namespace {

bool makeFolder(const std::string& path, std::string& error) {
  if (::mkdir(path.c_str(), 0755) == 0) return true;
  const int err = errno;
  struct stat st {};
  if (err == EEXIST && ::stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode)) return true;
  error = path + ": " + std::strerror(err);
  return false;
}

}  // namespace

std::string logFolderPath(const std::string& parent, const std::string& root) {
  std::string p = parent.empty() ? "." : parent;
  while (p.size() > 1 && p.back() == '/') p.pop_back();
  if (p == "/") return "/" + root;
  return p + "/" + root;
}

std::optional<std::string> createLogFolder(const std::string& parent, const std::string& root,
                                           std::string& error, bool& fell_back) {
  fell_back = false;
  const std::string wanted = logFolderPath(parent, root);
  std::string first_error;
  if (makeFolder(wanted, first_error)) return wanted;
  const std::string local = logFolderPath(".", root);
  std::string second_error;
  if (local != wanted && makeFolder(local, second_error)) {
    fell_back = true;
    error = first_error;
    return local;
  }
  error = "Failed to create a logging directory either in specified path or locally (" +
          first_error + (second_error.empty() ? "" : "; " + second_error) + ")";
  return std::nullopt;
}

std::string copiedFileName(const std::string& source_path) {
  const std::filesystem::path p(source_path);
  const std::string stem = p.stem().string();
  const std::string ext = p.extension().string();  // ".bhv", or "" without one
  if (ext.empty()) return p.filename().string() + "._bak";
  return stem + "._" + ext.substr(1);
}

std::optional<std::string> copyIntoLogFolder(const std::string& source, const std::string& folder,
                                             std::string& error) {
  const std::string dest = folder + "/" + copiedFileName(source);
  std::error_code ec;
  std::filesystem::copy_file(source, dest, std::filesystem::copy_options::overwrite_existing, ec);
  if (ec) {
    error = "could not copy " + source + " to " + dest + ": " + ec.message();
    return std::nullopt;
  }
  return dest;
}
