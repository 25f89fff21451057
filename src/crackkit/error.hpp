// Errors that carry an exit code and the file they are about (README.md, "Exit codes").
#pragma once
#include <functional>
#include <stdexcept>
#include <string>

namespace crackkit {

// The same codes in every tool, listed in every --help.
enum class Exit : int { Ok = 0, BadInput = 1, Usage = 2, CannotWrite = 4 };

class Error : public std::runtime_error {
 public:
  Error(Exit code, std::string file, const std::string& what)
      : std::runtime_error(what), code_(code), file_(std::move(file)) {}
  Exit code() const { return code_; }
  const std::string& file() const { return file_; }
  // "FILE: what", or "what" when no file is involved.
  std::string message() const { return file_.empty() ? what() : file_ + ": " + what(); }

 private:
  Exit code_;
  std::string file_;
};

[[noreturn]] inline void fail_input(const std::string& file, const std::string& what) {
  throw Error(Exit::BadInput, file, what);
}
[[noreturn]] inline void fail_usage(const std::string& what) { throw Error(Exit::Usage, "", what); }
[[noreturn]] inline void fail_write(const std::string& file, const std::string& what) {
  throw Error(Exit::CannotWrite, file, what);
}

// Where a stage's warnings go: the one sink every run_* driver takes (a tool
// passes its Tool::warn, which prints "TOOL: warning: ..." unless --quiet);
// an empty sink drops them.
using WarningSink = std::function<void(const std::string&)>;

}  // namespace crackkit
