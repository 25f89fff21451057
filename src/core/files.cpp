#include "crackkit/files.hpp"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <iterator>
#include <fstream>
#include <sstream>

#include "crackkit/error.hpp"

namespace fs = std::filesystem;

namespace crackkit {

std::string display_name(const std::string& path) { return path == "-" ? "<stdin>" : path; }

std::string read_file(const std::string& path) {
  if (path == "-") {
    std::ostringstream ss;
    ss << std::cin.rdbuf();
    return ss.str();
  }
  std::error_code ec;
  if (fs::is_directory(path, ec)) fail_input(path, "is a directory");
  int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) fail_input(path, std::string("cannot open: ") + std::strerror(errno));
  // Straight into the string (a character iterator reads 10 MB in tens of
  // milliseconds), grown as needed: a pipe or /proc file has no size up front.
  std::string bytes;
  size_t used = 0;
  struct stat st;
  bytes.resize(::fstat(fd, &st) == 0 && st.st_size > 0 ? static_cast<size_t>(st.st_size) + 1 : size_t{1} << 16);
  for (;;) {
    if (used == bytes.size()) bytes.resize(bytes.size() * 2);
    ssize_t n = ::read(fd, bytes.data() + used, bytes.size() - used);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      int e = errno;
      ::close(fd);
      fail_input(path, std::string("read error: ") + std::strerror(e));
    }
    if (n == 0) break;
    used += static_cast<size_t>(n);
  }
  ::close(fd);
  bytes.resize(used);
  return bytes;
}

MappedFile::MappedFile(const std::string& path) {
  if (path != "-") {
    std::error_code ec;
    if (fs::is_directory(path, ec)) fail_input(path, "is a directory");
    int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) fail_input(path, std::string("cannot open: ") + std::strerror(errno));
    struct stat st;
    if (::fstat(fd, &st) == 0 && S_ISREG(st.st_mode) && st.st_size > 0) {
      void* m = ::mmap(nullptr, static_cast<size_t>(st.st_size), PROT_READ, MAP_PRIVATE | MAP_POPULATE, fd, 0);
      if (m != MAP_FAILED) {
        map_ = m;
        size_ = static_cast<size_t>(st.st_size);
        view_ = std::string_view(static_cast<const char*>(m), size_);
        ::close(fd);
        return;
      }
    }
    ::close(fd);
  }
  owned_ = read_file(path);
  view_ = owned_;
}

MappedFile::~MappedFile() {
  if (map_) ::munmap(map_, size_);
}

namespace {
std::string make_temp_name(const std::string& path) {
  static std::atomic<unsigned> counter{0};
  fs::path p(path);
  std::string dir = p.has_parent_path() ? p.parent_path().string() + "/" : std::string();
  // Keep the extension last: OIIO and tinygltf pick the format from it.
  return dir + "." + p.stem().string() + ".tmp" + std::to_string(::getpid()) + "-" +
         std::to_string(counter++) + p.extension().string();
}

void write_all(int fd, std::string_view bytes, const std::string& name) {
  const char* data = bytes.data();
  size_t left = bytes.size();
  while (left > 0) {
    ssize_t n = ::write(fd, data, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      fail_write(name, std::string("write failed: ") + std::strerror(errno));
    }
    data += n;
    left -= static_cast<size_t>(n);
  }
}
}  // namespace

void write_file_atomic(const std::string& path, std::string_view bytes) {
  if (path == "-") {
    write_all(1, bytes, "<stdout>");
    return;
  }
  AtomicOutput out(path);
  int fd = ::open(out.temp_path().c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) fail_write(path, std::string("cannot create: ") + std::strerror(errno));
  try {
    write_all(fd, bytes, path);
  } catch (...) {
    ::close(fd);
    throw;
  }
  if (::close(fd) != 0) fail_write(path, std::string("close failed: ") + std::strerror(errno));
  out.commit();
}

void check_output_path(const std::string& path) {
  std::error_code ec;
  if (fs::is_directory(path, ec)) fail_write(path, "is a directory");
  fs::path parent = fs::path(path).parent_path();
  if (!parent.empty() && !fs::is_directory(parent, ec))
    fail_write(path, "directory does not exist: " + parent.string());
}

AtomicOutput::AtomicOutput(std::string path) : path_(std::move(path)), temp_(make_temp_name(path_)) {
  check_output_path(path_);
}

AtomicOutput::~AtomicOutput() {
  if (!committed_) ::unlink(temp_.c_str());
}

void AtomicOutput::commit() {
  std::error_code ec;
  if (!fs::exists(temp_, ec)) fail_write(path_, "nothing was written");
  // Match what open(..., 0644) under the user's umask would give a new file.
  if (::rename(temp_.c_str(), path_.c_str()) != 0) {
    int e = errno;
    ::unlink(temp_.c_str());
    committed_ = true;
    fail_write(path_, std::string("cannot rename into place: ") + std::strerror(e));
  }
  committed_ = true;
}

void check_not_same_file(const std::string& input, const std::string& output) {
  if (input == "-" || output == "-") return;
  std::error_code ec;
  if (input == output || (fs::exists(output, ec) && fs::equivalent(input, output, ec)))
    fail_usage("output " + output + " is the input file; refusing to overwrite it");
}

std::string extension_lower(const std::string& path) {
  std::string e = fs::path(path).extension().string();
  if (!e.empty() && e[0] == '.') e.erase(0, 1);
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return std::tolower(c); });
  return e;
}

}  // namespace crackkit
