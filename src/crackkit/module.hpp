// crackkit's optional modules, in build/lib/crackkit/ (or PREFIX/lib/crackkit/
// once installed), each wrapping a heavy library so that no tool pays that
// library's start-up unless a file needs it: a shared library behind a small
// C ABI, loaded with dlopen() on first need (OpenImageIO), or a helper program
// run for each file (Assimp, whose importers must not crash the caller).
#pragma once
#include <functional>
#include <string>

namespace crackkit {

// The file to use for the module or helper `file_name` instead of searching
// for it ("" searches again). The tools set it from the environment
// (CRACKKIT_OIIO_MODULE, CRACKKIT_ASSIMP_IMPORTER: crackkit/cli.hpp); a
// program that links libcrackkit may set it itself. Thread-safe.
void set_module_path(const std::string& file_name, const std::string& path);

// dlopen()s the module `file_name`: the path set_module_path() gave, else
// beside the tool (<exe dir>/../lib/crackkit/), else beside libcrackkit.so,
// else the installed PREFIX/lib/crackkit/. `bind` looks up the module's
// symbols in the handle and checks its ABI version; false rejects that file
// ("PATH: not a crackkit WHAT module of this version"). Returns the handle,
// or nullptr with `error` saying why (one line).
void* open_module(const char* file_name, const char* what, const std::function<bool(void*)>& bind,
                  std::string& error);

// The path of the helper program `file_name`, searched as open_module()
// searches; "" with `error` ("PATH: not found") when none is executable.
std::string find_module_program(const char* file_name, std::string& error);

}  // namespace crackkit
