// crackkit's optional modules: shared libraries in build/lib/crackkit/ (or
// PREFIX/lib/crackkit/ once installed) that wrap a heavy library
// (OpenImageIO, Assimp) behind a small C ABI, loaded with dlopen() on first
// need so that no tool pays that library's start-up otherwise.
#pragma once
#include <functional>
#include <string>

namespace crackkit {

// dlopen()s the module `file_name`: $env_var when set, else beside the tool
// (<exe dir>/../lib/crackkit/), else the installed PREFIX/lib/crackkit/.
// `bind` looks up the module's symbols in the handle and checks its ABI
// version; false rejects that file ("PATH: not a crackkit WHAT module of this
// version"). Returns the handle, or nullptr with `error` saying why (one line).
void* open_module(const char* file_name, const char* env_var, const char* what,
                  const std::function<bool(void*)>& bind, std::string& error);

}  // namespace crackkit
