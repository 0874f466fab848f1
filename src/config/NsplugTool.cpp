#include "NsplugTool.h"

#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "MacroFile.h"
#include "MissionPreprocessor.h"
#include "NsplugCommandLine.h"

namespace {

const char* kUsage =
    "Usage: nsplug INPUT OUTPUT [OPTIONS] [NAME=VALUE ...] [NAME ...]\n"
    "\n"
    "Expands the nsplug directives and macros of INPUT into OUTPUT. INPUT and OUTPUT\n"
    "must be the first two arguments.\n"
    "\n"
    "Options:\n"
    "  -f, --force         overwrite OUTPUT without asking, print nothing on success\n"
    "  -x, --xfile         try INPUT followed by 'x' first (e.g. meta.moosx)\n"
    "  --path=DIR[:DIR]    add directories to the #include search path ('.' is first)\n"
    "  -p DIR, --path DIR  add DIR to the search path (DIR is also read as a macro name)\n"
    "  --tag=TAG           expand only the <tag><TAG> section(s) of INPUT\n"
    "  -s, --strict        an undefined macro or a mixed ||/&& #ifdef is an error\n"
    "  -l, --lenient       keep partially expanded lines\n"
    "  -i, --interactive   ask before continuing past an undefined macro\n"
    "  -I, --impatient     as -i, and any answer but y/Enter aborts\n"
    "  --macros=FILE       read NAME = VALUE definitions from FILE\n"
    "  -t, --terminal      print the result instead of writing OUTPUT\n"
    "  -m, --manual        describe the directives and macro forms\n"
    "  -v, --version       print the version\n"
    "  -h, --help          print this help\n"
    "\n"
    "NAME=VALUE defines macro NAME (NAME= defines it empty); a bare NAME defines it\n"
    "with no value, which is enough for #ifdef NAME.\n";

const char* kManual =
    "nsplug directives (a directive may be indented; it never reaches the output):\n"
    "  #include FILE [<TAG>]    insert FILE, or only its <tag><TAG> section; FILE is\n"
    "                           looked for in '.' and then in the --path directories\n"
    "  #define NAME [VALUE]     define a macro from here on\n"
    "  #ifdef COND              COND: NAME, NAME VALUE, joined by || or by &&\n"
    "  #elseifdef COND\n"
    "  #ifndef NAME [NAME ...]  true when none of the names has a value\n"
    "  #else\n"
    "  #endif\n"
    "Macros in ordinary lines and #include arguments:\n"
    "  $(NAME)        the value of NAME        %(NAME)        the value upper-cased\n"
    "  $(NAME=DFLT)   DFLT if NAME is undefined\n"
    "  $(NAME:=DFLT)  DFLT if NAME is undefined or empty (and the %( ) forms)\n"
    "A line with an undefined macro is warned about and kept as written (--lenient keeps\n"
    "the partial expansion, --strict stops). Lines starting with // are never warned.\n"
    "A line <tag><NAME> starts the section NAME of a file.\n";

// Answers the replace question; false means the user declined. End of input declines
// too: the original asks forever there, which only hangs scripts that forgot -f.
bool confirmReplace(const std::string& output, NsplugIo& io) {
  while (true) {
    io.out << "Warning: File " << output << " already exists. Replace? (y/N)" << std::flush;
    int key = io.read_key ? io.read_key() : -1;
    io.out << "\n";
    if (key == 'y' || key == 'Y') return true;
    if (key == 'n' || key == 'N' || key == '\n' || key == '\r' || key == -1) return false;
  }
}

}  // namespace

int runNsplug(const std::vector<std::string>& args, NsplugIo io) {
  NsplugCommandLine cl = NsplugCommandLine::parse(args);
  switch (cl.action) {
    case NsplugCommandLine::Action::Version:
      io.out << "nsplug " << MOOSIVP_VERSION << " (moosivp, C++ reimplementation)\n";
      return 0;
    case NsplugCommandLine::Action::Help:
      io.out << kUsage;
      return 0;
    case NsplugCommandLine::Action::Manual:
      io.out << kManual;
      return 0;
    case NsplugCommandLine::Action::Run:
      break;
  }
  if (cl.input.empty()) {
    io.out << "Aborted: An input file must be provided.\n";
    return 1;
  }
  if (cl.output.empty()) {
    io.out << "Aborted: An output file must be provided\n";
    return 1;
  }
  std::error_code ec;
  if (!std::filesystem::is_regular_file(cl.input, ec) || access(cl.input.c_str(), R_OK) != 0) {
    io.out << "Aborted: " << cl.input << " cannot be opened. \n";
    return 1;
  }

  NsplugMessages messages(io.out, cl.input, cl.output, io.colour);
  MacroTable macros;
  for (const NsplugCommandLine::MacroArgument& m : cl.macros) {
    if (m.is_file)
      loadMacroFile(m.name, macros, messages);
    else
      macros.define(m.name, m.value);
  }

  std::string source = cl.input;
  if (cl.xfile) {
    io.out << "Looking for:" << cl.input << "x\n";
    if (std::filesystem::is_regular_file(cl.input + "x", ec)) source = cl.input + "x";
  }

  if (!cl.terminal && std::filesystem::exists(cl.output, ec)) {
    if (access(cl.output.c_str(), W_OK) != 0) {
      io.out << "Aborted: The file " << cl.output << " already exists and cannot be overwritten.\n";
      return 0;
    }
    if (!cl.force && !confirmReplace(cl.output, io)) {
      io.out << "Aborted: The file " << cl.output << " will not be created\n";
      return 0;
    }
  }

  PreprocessorOptions options;
  options.search_path = cl.path;
  options.strict = cl.strict;
  options.lenient = cl.lenient;
  options.interactive = cl.interactive;
  options.impatient = cl.impatient;
  options.tag = cl.tag;
  options.read_key = io.read_key;
  MissionPreprocessor preprocessor(options, macros, messages);
  PreprocessResult result = preprocessor.run(source, source);
  if (!result.ok) return 1;

  if (cl.terminal) {
    io.out << result.text << std::flush;
    return 0;
  }
  std::ofstream file(cl.output, std::ios::binary | std::ios::trunc);
  if (file) file << result.text;
  if (!file || !file.flush()) {
    io.out << "Aborted: The file [" << cl.output << "] cannot be written to\n";
    return 0;
  }
  if (!cl.force) io.out << "...successfully completed\n";
  return 0;
}
