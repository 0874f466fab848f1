// --web / -w (guide ch. 65-69 usage blocks): where an app's documentation lives. We print the
// address rather than start a browser, since these apps run headless.
#pragma once

#include <iosfwd>
#include <string>

// True (after printing the address) when argv holds --web or -w.
bool answerWebOption(int argc, char* argv[], const std::string& app, std::ostream& out);
// The --help entry for it.
void printWebOptionHelp(std::ostream& out);
