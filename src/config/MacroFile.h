// `--macros=FILE` (essentials.md §2.6): one `NAME = VALUE` per line, values expanded with
// what is defined when the file is read.
#pragma once

#include <string>

#include "MacroTable.h"
#include "NsplugMessages.h"

// Adds the definitions of `path` to `macros`. Bad lines are reported and skipped; an
// unreadable or empty file is ignored, as in the original.
void loadMacroFile(const std::string& path, MacroTable& macros, NsplugMessages& messages);
