// The command's outputs as one transaction. Every output file is staged while the command runs
// (its checks made and its content written in full to a temporary next to it) and installed
// only when the command has succeeded, all together, standard output included: a failure at
// any point leaves no output at all and every existing file untouched. An output never
// replaces a file the command reads. Single-threaded: stage from the main thread.
#pragma once

#include <stdexcept>
#include <streambuf>
#include <string>
#include <vector>

namespace flightsim::cli {

// Records a file the command reads (the aircraft, every model it names, a loop spec, an input
// history; cli.hpp's loaders register each file the library read): an output that is the same
// file (device and inode, whatever the path: a symbolic or a hard link) is refused, whether it
// is staged after the input is recorded or before (then RegisterInput throws the InputError
// naming the output). A path that cannot be stat()ed is not recorded (it was not read).
void RegisterInput(const std::string& path);
void RegisterInputs(const std::vector<std::string>& paths);

// Stages `content` as the output `path` ("-" is standard output, which main buffers):
// - a regular file, or a new one: written to `TARGET.tmp-XXXXXX` now, renamed over TARGET by
//   CommitOutputs (an existing file keeps its mode; a symbolic link is followed and its target
//   replaced, the link kept);
// - anything else that exists (a device such as /dev/null, a FIFO): opened now and written
//   directly by CommitOutputs (no rename can replace a device node);
// and refused (InputError naming the path, nothing staged) when the path is empty or ends in
// '/', is a directory, is a file the command reads, is an existing file the user may not write
// (access(W_OK)), is staged already, or cannot be created or written (ENOSPC, EFBIG, ...).
// The name is kept from when outputs were written at once: they are still atomic, together.
// `content` is taken by value: a temporary (a whole CSV) is moved, not copied, into the stage.
void WriteFileAtomically(const std::string& path, std::string content);

// What the command writes on standard output, kept until CommitOutputs: main puts it under
// std::cout (std::cout.rdbuf), and WriteFileAtomically("-", ...) appends to it directly (the
// content moved in whole when nothing was written before it), without a stream's copies.
class StandardOutputBuffer : public std::streambuf {
 public:
  const std::string& text() const { return text_; }
  void Append(std::string&& content);

 protected:
  int_type overflow(int_type c) override;
  std::streamsize xsputn(const char* s, std::streamsize n) override;

 private:
  std::string text_;
};

// Installs what was staged: writes the direct outputs, then `standard_output` on descriptor 1,
// then renames every temporary into place. Throws InputError naming the path (or "standard
// output") when a write fails; what was not installed yet is discarded.
void CommitOutputs(const std::string& standard_output);

// Removes every staged temporary and closes every direct output: the command failed.
void DiscardOutputs();

// Thrown by a command that ran to the end with a failing verdict (`check`: a shot outside its
// tolerance): unlike an error, its outputs are the result, so main commits them, then prints
// the message and exits 1.
class FailedVerdict : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Descriptors 0, 1 and 2 are opened on /dev/null where the process was started without them,
// so no file the command opens takes their place; standard output is then remembered as
// closed, and CommitOutputs reports non-empty standard output as a write error. Call first.
void ReserveStandardDescriptors();

}  // namespace flightsim::cli
