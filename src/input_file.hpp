// The one reader of the files the library loads (aircraft files, DAVE-ML models, loop specs,
// input histories): a regular file only, read up to its kind's cap. What is not a regular file
// (a directory, a FIFO, a device such as /dev/zero) is refused from the opened descriptor's
// fstat, before a byte is read: the file is opened with O_NONBLOCK, so a FIFO nobody writes
// cannot hang the open, and nothing endless is ever read. A file larger than the cap is refused
// from its size, or, where the size is not known in advance (/proc), once cap + 1 bytes are read.
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <string_view>

namespace flightsim::detail {

// What a file is read as, for its messages and its cap.
struct InputFileKind {
  const char* name;       // "aircraft file": "PATH: cannot read the aircraft file: why"
  const char* article;    // "an": "PATH: is a directory, expected an aircraft file"
  std::size_t max_bytes;  // the cap: "PATH: larger than 16 MiB, the cap of an aircraft file (NOTE)"
  const char* cap_note;   // what fits under the cap
};

// Passes the bytes of the regular file at `path` to `consume`, in order, in chunks of at most
// 64 KiB; at most kind.max_bytes in all. InputError (one line, starting with the path) when the
// file cannot be opened or read (the system's reason), is not a regular file ("is a directory",
// "is not a regular file (a FIFO)", "(a character device)", ...), or is larger than the cap.
void ReadInputFileChunks(const std::string& path, const InputFileKind& kind,
                         const std::function<void(std::string_view)>& consume);

// The bytes of the file at `path` (ReadInputFileChunks's checks).
std::string ReadInputFile(const std::string& path, const InputFileKind& kind);

}  // namespace flightsim::detail
