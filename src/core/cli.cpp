#include "crackkit/cli.hpp"

#include <malloc.h>

#include <unistd.h>

#include <clocale>
#include <cstdlib>
#include <cmath>
#include <iostream>
#include <new>

#include "crackkit/error.hpp"
#include "crackkit/image.hpp"
#include "crackkit/module.hpp"
#include "crackkit/version.hpp"

namespace crackkit {

namespace {
const char* kExitCodes =
    "\nExit codes:\n"
    "  0  success\n"
    "  1  bad input data or geometry\n"
    "  2  usage error (bad option, out-of-range value)\n"
    "  4  cannot write output\n";

std::string shell_quote(const std::string& s) {
  if (!s.empty() && s.find_first_of(" \t\n'\"\\$`*?[]{}()<>|&;!#~") == std::string::npos) return s;
  std::string out = "'";
  for (char c : s) {
    if (c == '\'') out += "'\\''";
    else out += c;
  }
  return out + "'";
}

Json typed_value(const std::string& s) {
  if (s == "true") return true;
  if (s == "false") return false;
  if (!s.empty()) {
    char* end = nullptr;
    long long i = std::strtoll(s.c_str(), &end, 10);
    if (*end == '\0') return i;
    double d = std::strtod(s.c_str(), &end);
    if (*end == '\0' && std::isfinite(d)) return d;
  }
  return s;
}
}  // namespace

Tool::Tool(std::string name, std::string description) : name_(std::move(name)), app_(std::move(description), name_) {
  app_.option_defaults()->always_capture_default();
  app_.footer(kExitCodes);
  app_.set_version_flag("--version", std::string(name_) + " " + kVersion);
  app_.add_flag("-q,--quiet", quiet_, "No progress or warnings on stderr");
  app_.add_flag("-v,--verbose", verbose_, "More diagnostics on stderr");
  app_.add_flag("--print-config", print_config_, "Print the resolved options as JSON and exit");
}

Json Tool::config() const {
  Json j = Json::object();
  for (const CLI::Option* opt : app_.get_options()) {
    std::string key = opt->get_single_name();
    if (key == "help" || key == "version" || key == "print-config") continue;
    if (opt->get_type_size_max() == 0 || opt->get_items_expected_max() == 0) {  // a flag
      j[key] = opt->count() > 0;
      continue;
    }
    std::vector<std::string> vals = opt->results();
    if (vals.empty()) {
      std::string d = opt->get_default_str();
      if (d.empty()) {
        j[key] = nullptr;
        continue;
      }
      vals = {d};
    }
    if (vals.size() == 1) {
      j[key] = typed_value(vals[0]);
    } else {
      Json arr = Json::array();
      for (const auto& v : vals) arr.push_back(typed_value(v));
      j[key] = arr;
    }
  }
  return j;
}

namespace {
// The environment a tool honours, read here and nowhere in the library:
// where the optional modules are (tests and unusual installs), and which
// image reader `automatic` means (tests and benchmarks compare the two).
void apply_environment() {
  if (const char* e = std::getenv("CRACKKIT_OIIO_MODULE"); e && *e) set_module_path("libcrackkit_oiio.so", e);
  if (const char* e = std::getenv("CRACKKIT_ASSIMP_IMPORTER"); e && *e) set_module_path("crackkit-assimp-import", e);
  if (const char* e = std::getenv("CRACKKIT_IMAGE_READER"); e && *e) {
    if (std::string(e) == "oiio") set_default_image_reader(ImageReader::oiio);
    if (std::string(e) == "light") set_default_image_reader(ImageReader::light);
  }
}
}  // namespace

int Tool::run(int argc, char** argv, const std::function<void()>& body) {
  std::setlocale(LC_ALL, "C");
  // A tool runs once and exits: keep freed memory for the next allocation
  // instead of giving big blocks back to the kernel and faulting fresh pages
  // in again (glibc maps blocks over 128 KB on their own; a 75k-triangle
  // fracture took ~24k page faults, a third of its time).
  mallopt(M_MMAP_THRESHOLD, 1 << 30);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
  mallopt(M_TOP_PAD, 64 << 20);
  std::ios::sync_with_stdio(true);
  apply_environment();
  for (int i = 0; i < argc; ++i) command_line_ += (i ? " " : "") + shell_quote(argv[i]);
  auto report = [&](const std::string& what) {
    std::cerr << name_ << ": error: " << what << "\n" << name_ << ": command: " << command_line_ << "\n";
  };
  // --print-config reports the resolved options even when required inputs are
  // left out (a user checks a rule's options before wiring the files).
  for (int i = 1; i < argc; ++i)
    if (std::string(argv[i]) == "--print-config") {
      for (CLI::Option* opt : app_.get_options()) opt->required(false);
      break;
    }
  try {
    app_.parse(argc, argv);
  } catch (const CLI::CallForHelp&) {
    std::cout << app_.help();
    return 0;
  } catch (const CLI::CallForAllHelp&) {
    std::cout << app_.help("", CLI::AppFormatMode::All);
    return 0;
  } catch (const CLI::CallForVersion&) {
    std::cout << name_ << " " << kVersion << "\n";
    return 0;
  } catch (const CLI::ParseError& e) {
    report(std::string("usage: ") + e.what() + " (see " + name_ + " --help)");
    return static_cast<int>(Exit::Usage);
  }
  try {
    if (print_config_) {
      std::cout << dump_canonical(config());
      return 0;
    }
    body();
    std::cout.flush();
    if (!std::cout) {
      report("<stdout>: write failed");
      return static_cast<int>(Exit::CannotWrite);
    }
    return 0;
  } catch (const Error& e) {
    report(e.code() == Exit::Usage ? "usage: " + e.message() : e.message());
    return static_cast<int>(e.code());
  } catch (const std::bad_alloc&) {
    report("out of memory");
    return static_cast<int>(Exit::BadInput);
  } catch (const std::exception& e) {
    report(std::string("internal error: ") + e.what());
    return static_cast<int>(Exit::BadInput);
  }
}

void Tool::warn(const std::string& msg) const {
  if (!quiet_) std::cerr << name_ << ": warning: " << msg << "\n";
}

void Tool::info(const std::string& msg) const {
  if (verbose()) std::cerr << name_ << ": " << msg << "\n";
}

Progress::Progress(const Tool& tool, std::string what, long total)
    : on_(!tool.quiet() && ::isatty(2)), what_(tool.name() + ": " + std::move(what)), total_(total) {}

Progress::~Progress() {
  if (on_ && last_percent_ >= 0) std::cerr << "\r" << std::string(what_.size() + 8, ' ') << "\r" << std::flush;
}

void Progress::update(long done) {
  if (!on_ || total_ <= 0) return;
  int p = static_cast<int>(100.0 * static_cast<double>(done) / static_cast<double>(total_));
  if (p == last_percent_) return;
  last_percent_ = p;
  std::cerr << "\r" << what_ << " " << p << "%" << std::flush;
}

std::vector<double> parse_number_list(const std::string& text, size_t count, const std::string& option) {
  std::vector<double> out;
  size_t pos = 0;
  while (pos <= text.size()) {
    size_t comma = text.find(',', pos);
    std::string part = text.substr(pos, comma == std::string::npos ? std::string::npos : comma - pos);
    char* end = nullptr;
    double d = std::strtod(part.c_str(), &end);
    if (part.empty() || *end != '\0' || !std::isfinite(d))
      fail_usage(option + ": '" + text + "' is not a list of " + std::to_string(count) + " finite numbers");
    out.push_back(d);
    if (comma == std::string::npos) break;
    pos = comma + 1;
  }
  if (out.size() != count)
    fail_usage(option + ": expected " + std::to_string(count) + " comma-separated numbers, got '" + text + "'");
  return out;
}

}  // namespace crackkit
