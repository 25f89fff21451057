// Finding and loading crackkit's optional modules (crackkit/module.hpp).
#include "crackkit/module.hpp"

#include <dlfcn.h>
#include <unistd.h>

#include <map>
#include <mutex>
#include <vector>

#ifndef CRACKKIT_MODULE_DIR_INSTALLED
#define CRACKKIT_MODULE_DIR_INSTALLED ""
#endif

namespace crackkit {

namespace {
std::mutex g_paths_mutex;
std::map<std::string, std::string>& module_paths() {
  static std::map<std::string, std::string> paths;
  return paths;
}

std::string exe_dir() {
  char buf[4096];
  ssize_t n = ::readlink("/proc/self/exe", buf, sizeof buf - 1);
  if (n <= 0) return "";
  std::string p(buf, static_cast<size_t>(n));
  size_t slash = p.rfind('/');
  return slash == std::string::npos ? "" : p.substr(0, slash);
}

// A tool's error is one line; dlerror() may hold several.
std::string one_line(std::string e) {
  while (!e.empty() && (e.back() == '\n' || e.back() == ' ')) e.pop_back();
  for (size_t p; (p = e.find('\n')) != std::string::npos;) e.replace(p, 1, "; ");
  return e;
}

// The folder of the shared object this code is in, when it is a shared
// library (libcrackkit.so in PREFIX/lib: its modules are in
// PREFIX/lib/crackkit/, wherever the program that links it lives); "" in a
// tool, which links crackkit statically.
std::string library_dir() {
  Dl_info info{};
  if (!::dladdr(reinterpret_cast<void*>(&library_dir), &info) || !info.dli_fname || !info.dli_fbase) return "";
  const std::string self = info.dli_fname, exe = exe_dir();
  const size_t slash = self.rfind('/');
  if (slash == std::string::npos) return "";
  const std::string dir = self.substr(0, slash);
  return dir == exe ? "" : dir;
}

// Where a module or helper program `file_name` may be: the path set for it,
// else build/bin/tool -> build/lib/crackkit/, PREFIX/bin/tool -> PREFIX/lib/crackkit/,
// PREFIX/lib/libcrackkit.so -> PREFIX/lib/crackkit/, then the PREFIX/lib/crackkit/
// the build was configured for.
std::vector<std::string> module_candidates(const char* file_name) {
  std::vector<std::string> tries;
  std::string set;
  {
    std::lock_guard<std::mutex> lock(g_paths_mutex);
    auto it = module_paths().find(file_name);
    if (it != module_paths().end()) set = it->second;
  }
  if (!set.empty()) {
    tries.push_back(set);
  } else {
    std::string dir = exe_dir();
    if (!dir.empty()) tries.push_back(dir + "/../lib/crackkit/" + file_name);
    if (std::string lib = library_dir(); !lib.empty()) tries.push_back(lib + "/crackkit/" + file_name);
    if (*CRACKKIT_MODULE_DIR_INSTALLED) tries.push_back(std::string(CRACKKIT_MODULE_DIR_INSTALLED) + "/" + file_name);
  }
  return tries;
}
}  // namespace

void set_module_path(const std::string& file_name, const std::string& path) {
  std::lock_guard<std::mutex> lock(g_paths_mutex);
  if (path.empty()) module_paths().erase(file_name);
  else module_paths()[file_name] = path;
}

void* open_module(const char* file_name, const char* what, const std::function<bool(void*)>& bind,
                  std::string& error) {
  std::string first_error;
  for (const std::string& path : module_candidates(file_name)) {
    if (::access(path.c_str(), F_OK) != 0 && !first_error.empty()) continue;
    void* h = ::dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!h) {
      if (first_error.empty()) first_error = one_line(::dlerror());
      continue;
    }
    if (!bind(h)) {
      first_error = path + ": not a crackkit " + what + " module of this version";
      continue;
    }
    error.clear();
    return h;
  }
  error = first_error.empty() ? std::string(file_name) + " not found" : first_error;
  return nullptr;
}

std::string find_module_program(const char* file_name, std::string& error) {
  const std::vector<std::string> tries = module_candidates(file_name);
  for (const std::string& path : tries)
    if (::access(path.c_str(), X_OK) == 0) {
      error.clear();
      return path;
    }
  if (tries.empty())
    error = std::string(file_name) + " not found";
  else
    error = tries.front() + (::access(tries.front().c_str(), F_OK) == 0 ? ": not executable" : ": not found");
  return "";
}

}  // namespace crackkit
