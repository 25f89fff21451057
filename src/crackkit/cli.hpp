// The common command line of every tool (README.md, "The tools" and "Exit codes"), on CLI11.
//
//   int main(int argc, char** argv) {
//     crackkit::Tool tool("crackgrow", "Grows a crack pattern on a grid.");
//     std::string in; tool.app().add_option("TEXTURE", in)->required();
//     return tool.run(argc, argv, [&] { crackkit::grow(...); });
//   }
//
// run() adds --version, --quiet, --verbose and --print-config, lists the exit
// codes in --help, maps CLI11 parse errors to exit 2 and crackkit::Error to its
// code, and prints "TOOL: error: FILE: what" plus the command line on stderr.
#pragma once
#include <CLI/CLI.hpp>
#include <functional>
#include <string>

#include "crackkit/json.hpp"

namespace crackkit {

class Tool {
 public:
  Tool(std::string name, std::string description);
  CLI::App& app() { return app_; }
  const std::string& name() const { return name_; }
  bool quiet() const { return quiet_; }
  bool verbose() const { return verbose_ && !quiet_; }

  // Parses argv, then calls body() unless --help/--version/--print-config
  // answered already. Returns the process exit code. Before anything it
  // applies the environment a tool honours: CRACKKIT_OIIO_MODULE and
  // CRACKKIT_ASSIMP_IMPORTER (set_module_path), CRACKKIT_IMAGE_READER=oiio|light
  // (set_default_image_reader).
  int run(int argc, char** argv, const std::function<void()>& body);

  // The resolved options as JSON (what --print-config prints).
  Json config() const;

  // "TOOL: warning: msg" on stderr unless --quiet.
  void warn(const std::string& msg) const;
  // "TOOL: msg" on stderr with --verbose only.
  void info(const std::string& msg) const;
  // The command line as given, shell-quoted where needed.
  const std::string& command_line() const { return command_line_; }

 private:
  std::string name_;
  CLI::App app_;
  bool quiet_ = false, verbose_ = false, print_config_ = false;
  std::string command_line_;
};

// Progress on stderr, only when stderr is a terminal and not --quiet (§3.9).
class Progress {
 public:
  Progress(const Tool& tool, std::string what, long total);
  ~Progress();
  void update(long done);

 private:
  bool on_;
  std::string what_;
  long total_;
  int last_percent_ = -1;
};

// Parses "A,B" / "A,B,C" lists of numbers for options such as --impact 0.5,0.5.
// Throws CLI::ValidationError-compatible messages via fail_usage.
std::vector<double> parse_number_list(const std::string& text, size_t count, const std::string& option);

}  // namespace crackkit
