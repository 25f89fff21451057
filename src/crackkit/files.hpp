// File input and atomic output (README.md, "Exit codes"): "-" is stdin/stdout, named
// "<stdin>"/"<stdout>" in messages; a target is never left half-written.
#pragma once
#include <string>
#include <string_view>

namespace crackkit {

// "-" -> "<stdin>", anything else unchanged.
std::string display_name(const std::string& path);

// Whole file (or stdin for "-"); throws Error(BadInput) naming the file.
std::string read_file(const std::string& path);

// A whole file's bytes, as read_file gives them, mapped into memory when it
// is a regular file (no copy and no zero-filled buffer: a 10 MB mesh is there
// 10 ms sooner), else read (stdin, pipes, an empty file). The same errors as
// read_file. The file must not shrink while it is mapped.
class MappedFile {
 public:
  explicit MappedFile(const std::string& path);
  ~MappedFile();
  MappedFile(const MappedFile&) = delete;
  MappedFile& operator=(const MappedFile&) = delete;
  std::string_view bytes() const { return view_; }

 private:
  void* map_ = nullptr;
  size_t size_ = 0;
  std::string owned_;
  std::string_view view_;
};

// Writes bytes to a temporary file beside `path`, checks every write and the
// close, fsyncs, renames over `path`; on any failure removes the temporary and
// throws Error(CannotWrite). "-" writes stdout.
void write_file_atomic(const std::string& path, std::string_view bytes);

// What AtomicOutput checks first (not a directory, its folder exists), for
// a tool that should fail before long work rather than at the end.
// Throws Error(CannotWrite).
void check_output_path(const std::string& path);

// For libraries that insist on writing a path themselves (OIIO, tinygltf):
// hand them temp_path(), then commit(). The destructor removes the temporary
// unless commit() succeeded.
class AtomicOutput {
 public:
  explicit AtomicOutput(std::string path);
  ~AtomicOutput();
  AtomicOutput(const AtomicOutput&) = delete;
  AtomicOutput& operator=(const AtomicOutput&) = delete;
  const std::string& temp_path() const { return temp_; }
  const std::string& path() const { return path_; }
  void commit();  // rename temp -> path; throws Error(CannotWrite)

 private:
  std::string path_, temp_;
  bool committed_ = false;
};

// Refuses (Error(Usage)) writing `output` when it is the same file as `input`.
void check_not_same_file(const std::string& input, const std::string& output);

// Extension of a path, lower-cased, without the dot ("obj", "glb"); "" if none.
std::string extension_lower(const std::string& path);

}  // namespace crackkit
