#include "app/command_line.h"

namespace faultbench::app {

namespace {

std::string& stored_command_line() {
  static std::string text;
  return text;
}

}  // namespace

std::string shell_word(const std::string& word) {
  const bool plain = !word.empty() && word.find_first_not_of(
                                          "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                          "0123456789@%+=:,./_-") == std::string::npos;
  if (plain) return word;
  std::string quoted = "'";
  for (const char c : word) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

void set_command_line(int argc, const char* const* argv) {
  std::string text;
  for (int i = 0; i < argc; ++i) text.append(i ? " " : "").append(shell_word(argv[i]));
  stored_command_line() = text;
}

const std::string& command_line() { return stored_command_line(); }

}  // namespace faultbench::app
