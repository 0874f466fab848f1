// The folder a logging session writes into, and the copies of other files put in it
// (essentials.md §4.4, §4.9).
#pragma once

#include <optional>
#include <string>

// Path of the session folder: `parent` (trailing '/' removed) + "/" + `root`.
std::string logFolderPath(const std::string& parent, const std::string& root);

// Creates the session folder (mode 0755; an existing folder is fine) under `parent`, falling
// back to ./<root> as the original does. Returns the path used, or nothing with `error`.
// `fell_back` is set when the folder had to go to ./ instead.
std::optional<std::string> createLogFolder(const std::string& parent, const std::string& root,
                                           std::string& error, bool& fell_back);

// The name a copied file gets in the folder: "alpha.bhv" -> "alpha._bhv",
// "dir/notes" -> "notes._bak".
std::string copiedFileName(const std::string& source_path);

// Copies `source` into `folder` under copiedFileName(). Returns the destination path, or
// nothing with `error`.
std::optional<std::string> copyIntoLogFolder(const std::string& source, const std::string& folder,
                                             std::string& error);
