#pragma once
// The command line this process was started with, for the provenance of what it writes: each
// word as a shell reads it back, quoted where it needs to be.

#include <string>

namespace faultbench::app {

void set_command_line(int argc, const char* const* argv);
const std::string& command_line();

// One word quoted for a POSIX shell: as it is when it holds nothing the shell would read
// otherwise, else in single quotes ("it's" becomes 'it'\''s').
std::string shell_word(const std::string& word);

}  // namespace faultbench::app
