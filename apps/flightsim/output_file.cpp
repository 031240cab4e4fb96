// The output transaction (output_file.hpp). Staging does every check and every write that can
// fail: the target is resolved (symbolic links followed), refused if it is an input, a
// directory or write-protected, and the content goes to a unique temporary in the target's
// directory (mkostemp: two processes writing the same path never share one), flushed to the
// disk (fsync). Committing only writes the direct outputs and standard output and renames the
// temporaries, with the cleanup signals blocked, so a reader sees each old file or the whole
// new one. SIGINT, SIGTERM and SIGHUP remove the temporaries (temporary_files.hpp).
#include "output_file.hpp"

#include <fcntl.h>
#include <limits.h>
#include <stdlib.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <iostream>
#include <optional>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

#include "flightsim/errors.hpp"
#include "temporary_files.hpp"

namespace flightsim::cli {
namespace {

struct FileId {
  dev_t device;
  ino_t inode;
  bool operator==(const FileId& o) const { return device == o.device && inode == o.inode; }
};

struct Input {
  FileId id;
  std::string path;
};

// An output written directly at commit (a device, a FIFO).
struct DirectOutput {
  std::string path;
  int fd;
  std::string content;
  FileId id;
};

// An output renamed into place at commit.
struct RenamedOutput {
  std::string path;    // as given, for messages
  std::string target;  // what the rename replaces (symbolic links resolved)
  std::string key;     // the target's canonical name: two outputs onto one file are refused
  TemporaryFile temporary;
  std::optional<FileId> id;  // of the file replaced; none for a new file
};

std::vector<Input> g_inputs;
std::vector<DirectOutput> g_direct;
std::vector<RenamedOutput> g_renamed;
bool g_stdout_closed = false;

std::string Describe(int err) {
  if (err == EFBIG) return "file size limit exceeded (File too large)";
  return std::strerror(err);
}

[[noreturn]] void Fail(const std::string& path, const std::string& why) {
  throw InputError("cannot write '" + path + "': " + why);
}
[[noreturn]] void Fail(const std::string& path, int err) { Fail(path, Describe(err)); }

bool WriteAll(int fd, const std::string& content) {
  const char* p = content.data();
  std::size_t left = content.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, p, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    p += n;
    left -= static_cast<std::size_t>(n);
  }
  return true;
}

std::string DirectoryOf(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? "." : slash == 0 ? "/" : path.substr(0, slash);
}

// `path` with the symbolic links of its last component followed (as open() would, up to 40),
// so that a rename replaces the link's target and keeps the link. The result need not exist.
std::string FollowLinks(const std::string& path) {
  std::string p = path;
  for (int hops = 0; hops < 40; ++hops) {
    struct stat st;
    if (::lstat(p.c_str(), &st) != 0 || !S_ISLNK(st.st_mode)) return p;
    std::vector<char> buf(static_cast<std::size_t>(st.st_size > 0 ? st.st_size : PATH_MAX) + 1);
    const ssize_t n = ::readlink(p.c_str(), buf.data(), buf.size());
    if (n < 0 || static_cast<std::size_t>(n) >= buf.size()) Fail(path, n < 0 ? errno : EOVERFLOW);
    const std::string link(buf.data(), static_cast<std::size_t>(n));
    p = link[0] == '/' ? link : DirectoryOf(p) + "/" + link;
  }
  Fail(path, ELOOP);
}

// The target's directory made canonical, then its name: one key per file however it is spelled.
std::string CanonicalKey(const std::string& target) {
  char resolved[PATH_MAX];
  const std::string dir = DirectoryOf(target);
  const std::string dir_name = ::realpath(dir.c_str(), resolved) ? resolved : dir;
  return dir_name + "/" + target.substr(target.find_last_of('/') + 1);
}

mode_t NewFileMode() {
  // umask can only be read by setting it: set it back at once.
  const mode_t mask = ::umask(022);
  ::umask(mask);
  return 0666 & ~mask;
}

[[noreturn]] void FailAsInput(const std::string& path, const Input& input) {
  Fail(path, input.path == path ? "it is an input of this command (choose another output name)"
                                : "it is the input '" + input.path +
                                      "' of this command (choose another output name)");
}

void CheckNotAnInput(const std::string& path, const FileId& id) {
  for (const Input& input : g_inputs)
    if (input.id == id) FailAsInput(path, input);
}

void StageDirect(const std::string& path, std::string&& content, const FileId& id) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CLOEXEC | O_NOCTTY);
  if (fd < 0) Fail(path, errno);
  g_direct.push_back({path, fd, std::move(content), id});
}

// `mode`: the replaced file's, or none for a new file (0666 less the umask).
void StageRenamed(const std::string& path, const std::string& content, std::optional<mode_t> mode,
                  std::optional<FileId> id) {
  const std::string target = FollowLinks(path);
  std::optional<TemporaryFile> temporary;
  try {
    temporary.emplace(target + ".tmp-", "");
  } catch (const std::system_error& e) {
    Fail(path, e.code().value());
  }
  const std::string key = CanonicalKey(target);
  for (const RenamedOutput& other : g_renamed)
    if (other.key == key) Fail(path, "another output of this command writes the same file");
  int err = 0;
  if (::fchmod(temporary->fd(), mode.value_or(NewFileMode())) != 0 ||
      !WriteAll(temporary->fd(), content) || ::fsync(temporary->fd()) != 0)
    err = errno;
  const int close_err = temporary->Close();
  if (err == 0) err = close_err;
  if (err != 0) Fail(path, err);  // the temporary's destructor removes it
  g_renamed.push_back({path, target, key, std::move(*temporary), id});
}

// Makes the renames durable; best effort (some file systems refuse fsync on a directory).
void SyncDirectoryOf(const std::string& path) {
  const int fd = ::open(DirectoryOf(path).c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;
  ::fsync(fd);
  ::close(fd);
}

}  // namespace

void RegisterInput(const std::string& path) {
  struct stat st;
  if (::stat(path.c_str(), &st) != 0) return;
  const Input input{{st.st_dev, st.st_ino}, path};
  // An output staged before its command read this file: refused all the same.
  for (const DirectOutput& d : g_direct)
    if (d.id == input.id) FailAsInput(d.path, input);
  for (const RenamedOutput& r : g_renamed)
    if (r.id == input.id) FailAsInput(r.path, input);
  g_inputs.push_back(input);
}

void RegisterInputs(const std::vector<std::string>& paths) {
  for (const std::string& path : paths) RegisterInput(path);
}

void StandardOutputBuffer::Append(std::string&& content) {
  if (text_.empty())
    text_ = std::move(content);
  else
    text_ += content;
}

StandardOutputBuffer::int_type StandardOutputBuffer::overflow(int_type c) {
  if (!traits_type::eq_int_type(c, traits_type::eof())) text_ += traits_type::to_char_type(c);
  return traits_type::not_eof(c);
}

std::streamsize StandardOutputBuffer::xsputn(const char* s, std::streamsize n) {
  text_.append(s, static_cast<std::size_t>(n));
  return n;
}

void WriteFileAtomically(const std::string& path, std::string content) {
  if (path == "-") {
    if (auto* buffer = dynamic_cast<StandardOutputBuffer*>(std::cout.rdbuf()))
      buffer->Append(std::move(content));
    else
      std::cout << content;
    return;
  }
  if (path.empty()) Fail(path, "empty file name");
  if (path.back() == '/') Fail(path, "the name ends in '/', which makes it a directory");
  struct stat st;
  if (::stat(path.c_str(), &st) != 0) {
    if (errno != ENOENT) Fail(path, errno);
    StageRenamed(path, content, std::nullopt, std::nullopt);  // a new file (or a dangling link's)
    return;
  }
  const FileId id{st.st_dev, st.st_ino};
  CheckNotAnInput(path, id);
  if (S_ISDIR(st.st_mode)) Fail(path, EISDIR);
  if (!S_ISREG(st.st_mode)) return StageDirect(path, std::move(content), id);
  // rename() needs only the directory's permission: honour the file's own, as a shell's `>`
  // would.
  if (::access(path.c_str(), W_OK) != 0) Fail(path, errno);
  StageRenamed(path, content, st.st_mode & 07777, id);
}

void CommitOutputs(const std::string& standard_output) {
  try {
    for (DirectOutput& d : g_direct) {
      const bool written = WriteAll(d.fd, d.content);
      const int err = written ? 0 : errno;
      const bool closed = ::close(d.fd) == 0;
      d.fd = -1;
      if (!written || !closed) Fail(d.path, written ? errno : err);
    }
    g_direct.clear();
    if (!standard_output.empty() && (g_stdout_closed || !WriteAll(STDOUT_FILENO, standard_output)))
      throw InputError(std::string("cannot write standard output: ") +
                       Describe(g_stdout_closed ? EBADF : errno));
    const CleanupSignalsBlocked blocked;  // all renames, or (on a failure) a clean discard
    for (RenamedOutput& r : g_renamed) {
      if (std::rename(r.temporary.path().c_str(), r.target.c_str()) != 0) Fail(r.path, errno);
      r.temporary.Release();
      SyncDirectoryOf(r.target);
    }
    g_renamed.clear();
  } catch (...) {
    DiscardOutputs();
    throw;
  }
}

void DiscardOutputs() {
  for (const DirectOutput& d : g_direct)
    if (d.fd >= 0) ::close(d.fd);
  g_direct.clear();
  g_renamed.clear();  // each TemporaryFile removes its file
}

void ReserveStandardDescriptors() {
  for (int fd = 0; fd <= 2; ++fd) {
    if (::fcntl(fd, F_GETFD) != -1 || errno != EBADF) continue;
    if (fd == STDOUT_FILENO) g_stdout_closed = true;
    const int opened = ::open("/dev/null", fd == 0 ? O_RDONLY : O_WRONLY);
    if (opened >= 0 && opened != fd) {  // the lowest free descriptor is `fd` itself
      ::dup2(opened, fd);
      ::close(opened);
    }
  }
}

}  // namespace flightsim::cli
