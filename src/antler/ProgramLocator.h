// Finding the programs of a community. Antler looks next to its own executable first, so
// an uninstalled build tree (build/bin) runs its own apps, then on PATH.
#pragma once

#include <optional>
#include <string>

// The folder of the running executable ("" if it cannot be told).
std::string executableDirectory();

// `name` with a '/' is used as it is; a bare name is looked for in `own_dir`, then in each
// `path_env` entry. Returns the first executable regular file found.
std::optional<std::string> locateProgram(const std::string& name, const std::string& own_dir,
                                         const std::string& path_env);
