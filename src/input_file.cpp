// The one reader of input files (input_file.hpp): open(O_NONBLOCK), fstat of the descriptor,
// then read(2) up to the cap.
#include "input_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <string>

#include "flightsim/errors.hpp"

namespace flightsim::detail {
namespace {

// What a file that is not a regular file is, for the message.
std::string NotRegular(mode_t mode) {
  if (S_ISDIR(mode)) return "is a directory";
  const char* what = S_ISFIFO(mode)   ? "a FIFO"
                     : S_ISCHR(mode)  ? "a character device"
                     : S_ISBLK(mode)  ? "a block device"
                     : S_ISSOCK(mode) ? "a socket"
                                      : "neither a file nor a directory";
  return std::string("is not a regular file (") + what + ")";
}

class Descriptor {
 public:
  explicit Descriptor(int fd) : fd_(fd) {}
  Descriptor(const Descriptor&) = delete;
  Descriptor& operator=(const Descriptor&) = delete;
  ~Descriptor() {
    if (fd_ >= 0) ::close(fd_);
  }
  int get() const { return fd_; }

 private:
  int fd_;
};

}  // namespace

void ReadInputFileChunks(const std::string& path, const InputFileKind& kind,
                         const std::function<void(std::string_view)>& consume) {
  const std::string the = std::string(kind.name);
  auto cannot_read = [&](int err) {
    throw InputError(path + ": cannot read the " + the + ": " + std::strerror(err));
  };
  auto too_large = [&] {
    throw InputError(path + ": larger than " + std::to_string(kind.max_bytes >> 20) +
                     " MiB, the cap of " + kind.article + " " + the + " (" + kind.cap_note + ")");
  };
  // O_NONBLOCK: opening a FIFO for reading returns at once, writer or not (open(2)); it is then
  // refused below. A regular file ignores the flag.
  const Descriptor fd(::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY));
  if (fd.get() < 0) cannot_read(errno);
  struct stat st {};
  if (::fstat(fd.get(), &st) != 0) cannot_read(errno);
  if (!S_ISREG(st.st_mode))
    throw InputError(path + ": " + NotRegular(st.st_mode) + ", expected " + kind.article + " " +
                     the);
  if (static_cast<unsigned long long>(st.st_size) > kind.max_bytes) too_large();
  // The size may be unknown (0 in /proc) or grow while read: read no more than cap + 1 bytes.
  char buffer[65536];
  std::size_t total = 0;
  while (true) {
    const std::size_t want = std::min(sizeof buffer, kind.max_bytes + 1 - total);
    const ssize_t n = ::read(fd.get(), buffer, want);
    if (n < 0) {
      if (errno == EINTR) continue;
      cannot_read(errno);
    }
    if (n == 0) return;
    total += static_cast<std::size_t>(n);
    if (total > kind.max_bytes) too_large();
    consume({buffer, static_cast<std::size_t>(n)});
  }
}

std::string ReadInputFile(const std::string& path, const InputFileKind& kind) {
  std::string text;
  ReadInputFileChunks(path, kind, [&](std::string_view chunk) { text.append(chunk); });
  return text;
}

}  // namespace flightsim::detail
