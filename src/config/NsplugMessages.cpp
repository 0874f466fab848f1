#include "NsplugMessages.h"

namespace {
const char* kMagenta = "\033[35m";
const char* kBlue = "\033[34m";
const char* kRed = "\033[31m";
const char* kReset = "\033[0m";
}  // namespace

void NsplugMessages::header(const char* code) {
  out_ << colour(code) << "Warning: The following line of " << input_ << "  (creating " << output_
       << ")\n";
}

void NsplugMessages::undefinedMacro(int line, const std::string& expanded) {
  header(kMagenta);
  out_ << "  may contain an undefined macro on Line: " << line << "\n"
       << "> " << expanded << colour(kReset) << "\n";
}

void NsplugMessages::mixedLogic(int line, const std::string& directive_line, bool strict) {
  header(kRed);
  out_ << "  contains a mixed-logic #ifdef on line: " << line << "\n"
       << "> " << directive_line << "\n"
       << (strict ? "Since strict==true, exiting now..."
                  : "Since strict==false, this line simply evaluates to false.")
       << colour(kReset) << "\n";
}

void NsplugMessages::redefined(const std::string& name, const std::string& old_value,
                               const std::string& new_value, int line, const std::string& file) {
  out_ << colour(kBlue) << "Warning: \"" << name << "\" redefined from \"" << old_value
       << "\" to \"" << new_value << "\". Line #" << line << " in file: " << file << colour(kReset)
       << "\n";
}

void NsplugMessages::directiveError(const std::string& file, int line, const std::string& reason,
                                    const std::vector<std::string>& includers) {
  out_ << "#  Error in file " << file << " line:" << line << "\n#  " << reason << "\n";
  for (const std::string& p : includers) out_ << "#  (Included from file " << p << ")\n";
  out_ << "#  Aborting without writing the new file.\n";
}

void NsplugMessages::macroFileError(int index, const std::string& line) {
  out_ << "Err in macro file around line " << index << "Line:[" << line << "]\n";
}
