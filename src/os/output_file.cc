#include "snav/os/output_file.h"

#include <fcntl.h>
#include <pthread.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <climits>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>
#include <mutex>
#include <random>

#include "snav/os/input_file.h"

namespace snav::os {

namespace fs = std::filesystem;

namespace {

// Temporary files that have a name now (between naming one and renaming it into place, or
// all along where the file system has no unnamed files): a command stopped by SIGINT,
// SIGTERM or SIGHUP removes them before it dies. A fixed table, so the handler needs no
// allocation; a slot is filled before it is marked used.
constexpr int kSlots = 64;
constexpr std::size_t kNameMax = 4096;
char g_names[kSlots][kNameMax];
std::atomic<bool> g_used[kSlots];

extern "C" void remove_temporaries_and_die(int sig) {
  for (int k = 0; k < kSlots; ++k)
    if (g_used[k].load(std::memory_order_acquire)) ::unlink(g_names[k]);
  std::signal(sig, SIG_DFL);
  std::raise(sig);
}

void install_handlers() {
  static std::once_flag once;
  std::call_once(once, [] {
    for (int sig : {SIGINT, SIGTERM, SIGHUP}) {
      struct sigaction old {};
      // A host program's own handler (Python's for SIGINT) is left in place.
      if (sigaction(sig, nullptr, &old) != 0 || old.sa_handler != SIG_DFL) continue;
      struct sigaction sa {};
      sa.sa_handler = remove_temporaries_and_die;
      sigemptyset(&sa.sa_mask);
      sigaction(sig, &sa, nullptr);
    }
  });
}

int register_name(const std::string& name) {
  install_handlers();
  static std::mutex mu;
  std::lock_guard<std::mutex> lock(mu);
  if (name.size() >= kNameMax) return -1;
  for (int k = 0; k < kSlots; ++k) {
    if (g_used[k].load(std::memory_order_acquire)) continue;
    std::memcpy(g_names[k], name.c_str(), name.size() + 1);
    g_used[k].store(true, std::memory_order_release);
    return k;
  }
  return -1;  // more than kSlots at once: still removed on every exit but a signal
}

void unregister_name(int slot) {
  if (slot >= 0) g_used[slot].store(false, std::memory_order_release);
}

std::string unique_suffix() {
  static std::atomic<unsigned long> counter{0};
  static const unsigned long seed = std::random_device{}();
  char b[64];
  std::snprintf(b, sizeof b, "%lx.%lx.%lx", static_cast<unsigned long>(::getpid()), seed,
                counter.fetch_add(1));
  return b;
}

bool write_all(int fd, const std::string& s) {
  std::size_t done = 0;
  while (done < s.size()) {
    const ssize_t n = ::write(fd, s.data() + done, s.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    done += static_cast<std::size_t>(n);
  }
  return true;
}

[[noreturn]] void cannot_write(const std::string& path, int err) {
  if (err == ENOSPC || err == EDQUOT || err == EFBIG || err == EIO)
    throw OutputError(path + ": write failed: " + std::strerror(err) +
                      " (fix: free disk space, or write elsewhere)");
  throw OutputError(path + ": cannot be written: " + std::strerror(err) +
                    " (fix: give a path in a folder you can write)");
}

std::string temporary_beside(const std::string& target) {
  const fs::path t(target);
  const std::string dir = t.has_parent_path() ? t.parent_path().string() : ".";
  return (fs::path(dir) / ("." + t.filename().string() + "." + unique_suffix() + ".tmp")).string();
}

}  // namespace

/// One output on its way: a temporary file in the target's folder, unnamed where the file
/// system allows (O_TMPFILE: a killed command leaves nothing), written here or by another
/// program (program_path()), then given a unique name and renamed over the target. Until
/// commit() a destroyed TempFile leaves nothing behind.
class TempFile {
 public:
  explicit TempFile(std::string target) : target_(std::move(target)) {
    const fs::path t(target_);
    dir_ = t.has_parent_path() ? t.parent_path().string() : ".";
  }
  TempFile(const TempFile&) = delete;
  TempFile& operator=(const TempFile&) = delete;
  ~TempFile() {
    if (fd_ >= 0) ::close(fd_);
    if (!tmp_.empty() && !committed_) ::unlink(tmp_.c_str());
    unregister_name(slot_);
  }

  /// Creates the file (a throw leaves the destructor to clean up).
  void open() {
    fd_ = ::open(dir_.c_str(), O_TMPFILE | O_RDWR | O_CLOEXEC, 0666);
    if (fd_ < 0) create_named();
  }
  void write(const std::string& contents) {
    if (!write_all(fd_, contents)) fail(errno);
  }
  /// Where another program may open the file to write it.
  std::string program_path() const {
    return tmp_.empty() ? "/proc/" + std::to_string(::getpid()) + "/fd/" + std::to_string(fd_)
                        : tmp_;
  }

  /// Gives an unnamed file a unique name beside the target.
  void name() {
    if (!tmp_.empty()) return;
    const std::string proc = "/proc/self/fd/" + std::to_string(fd_);
    for (int attempt = 0; attempt < 100; ++attempt) {
      take_name();
      if (::linkat(AT_FDCWD, proc.c_str(), AT_FDCWD, tmp_.c_str(), AT_SYMLINK_FOLLOW) == 0) return;
      const int err = errno;
      drop_name();
      if (err != EEXIST) break;
    }
    // No /proc, or a file system that cannot link an unnamed file: copy it to a named one.
    const int unnamed = fd_;
    fd_ = -1;
    try {
      create_named();
      char buf[1 << 16];
      for (off_t at = 0;;) {
        const ssize_t n = ::pread(unnamed, buf, sizeof buf, at);
        if (n < 0 && errno == EINTR) continue;
        if (n < 0) fail(errno);
        if (n == 0) break;
        if (!write_all(fd_, std::string(buf, static_cast<std::size_t>(n)))) fail(errno);
        at += n;
      }
    } catch (...) {
      ::close(unnamed);
      throw;
    }
    ::close(unnamed);
  }

  void commit() {
    const int fd = fd_;
    fd_ = -1;
    if (fd >= 0 && ::close(fd) != 0) fail(errno);
    if (std::rename(tmp_.c_str(), target_.c_str()) != 0) fail(errno);
    committed_ = true;
  }

 private:
  void take_name() {
    tmp_ = temporary_beside(target_);
    slot_ = register_name(tmp_);
  }
  void drop_name() {
    unregister_name(slot_);
    slot_ = -1;
    tmp_.clear();
  }
  // Created exclusively, never through a link that someone planted at the name.
  void create_named() {
    for (int attempt = 0; attempt < 100; ++attempt) {
      take_name();
      fd_ = ::open(tmp_.c_str(), O_RDWR | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666);
      if (fd_ >= 0) return;
      const int err = errno;
      drop_name();
      if (err != EEXIST) cannot_write(target_, err);
    }
    cannot_write(target_, EEXIST);
  }
  [[noreturn]] void fail(int err) { cannot_write(target_, err); }

  std::string target_, dir_, tmp_;
  int fd_ = -1, slot_ = -1;
  bool committed_ = false;
};

namespace {

/// SIGINT, SIGTERM and SIGHUP wait while it lives: renaming a command's outputs into place
/// is not cut in the middle by them (SIGKILL still can).
class SignalsHeld {
 public:
  SignalsHeld() {
    sigset_t set;
    sigemptyset(&set);
    for (int sig : {SIGINT, SIGTERM, SIGHUP}) sigaddset(&set, sig);
    pthread_sigmask(SIG_BLOCK, &set, &old_);
  }
  ~SignalsHeld() { pthread_sigmask(SIG_SETMASK, &old_, nullptr); }
  SignalsHeld(const SignalsHeld&) = delete;
  SignalsHeld& operator=(const SignalsHeld&) = delete;

 private:
  sigset_t old_;
};

/// Whether two paths name one file: the same inode (a hard link, a symbolic link resolved)
/// where both exist, else the same path once resolved.
bool same_file(const std::string& a, const std::string& b) {
  std::error_code ec;
  if (fs::exists(a, ec) && fs::exists(b, ec)) return fs::equivalent(a, b, ec);
  return fs::weakly_canonical(a, ec) == fs::weakly_canonical(b, ec);
}

}  // namespace

namespace {

/// A name the file system cannot hold: a part longer than NAME_MAX, or the whole longer
/// than PATH_MAX. Refused before anything is made (creating the folders above it first
/// would leave them behind).
void check_name_length(const std::string& path) {
  if (path.size() >= PATH_MAX)
    throw OutputError(path.substr(0, 60) + "...: the path is " + std::to_string(path.size()) +
                      " bytes, longer than the system's limit of " + std::to_string(PATH_MAX) +
                      " (fix: give a shorter path)");
  for (const fs::path& part : fs::path(path))
    if (part.native().size() > NAME_MAX)
      throw OutputError(path.substr(0, 60) + "...: a name in the path is " +
                        std::to_string(part.native().size()) +
                        " bytes, longer than the file system's limit of " +
                        std::to_string(NAME_MAX) + " (fix: give a shorter name)");
}

/// The nearest folder on the path that exists: it must be a folder (a file there means the
/// output can never be made) that this process may write into.
void check_nearest_folder(const std::string& path, const fs::path& from) {
  std::error_code ec;
  for (fs::path p = from.empty() ? fs::path(".") : from;; p = p.parent_path()) {
    const fs::file_status ps = fs::status(p, ec);
    if (fs::exists(ps)) {
      if (!fs::is_directory(ps))
        throw OutputError(path + ": " + p.string() +
                          " is a file, not a folder (fix: give a path in a folder you can write)");
      if (::access(p.c_str(), W_OK | X_OK) != 0)
        throw OutputError(path + ": the folder " + p.string() + " cannot be written: " +
                          std::strerror(errno) + " (fix: give a path in a folder you can write)");
      return;
    }
    if (p == p.parent_path() || p.parent_path().empty()) return;
  }
}

/// Whether `rel` (a path relative to an output folder) is one `pattern` names: the same
/// path, or for a pattern ending in "/*" anything below its folder.
bool names(const std::string& pattern, const std::string& rel) {
  if (pattern.size() >= 2 && pattern.compare(pattern.size() - 2, 2, "/*") == 0)
    return rel.compare(0, pattern.size() - 1, pattern, 0, pattern.size() - 1) == 0 &&
           rel.size() > pattern.size() - 1;
  return rel == pattern;
}

/// `p` relative to `dir`, both resolved, when it lies below `dir`; nullopt otherwise.
std::optional<std::string> below(const std::string& dir, const std::string& p) {
  std::error_code ec;
  const fs::path d = fs::weakly_canonical(fs::absolute(dir, ec), ec);
  const fs::path q = fs::weakly_canonical(fs::absolute(p, ec), ec);
  const fs::path rel = q.lexically_relative(d);
  if (rel.empty() || *rel.begin() == "..") return std::nullopt;
  return rel.generic_string();
}

}  // namespace

void check_output_file(const std::string& path) {
  if (path.empty()) throw OutputError("an output path is empty (fix: give a file name)");
  check_name_length(path);
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (fs::exists(st) && !fs::is_regular_file(st))
    throw OutputError(path + ": is " +
                      (fs::is_directory(st) ? std::string("a folder") : "a device or FIFO") +
                      ", not a file (fix: give a file name for the output)");
  check_nearest_folder(path, fs::path(path).parent_path());
}

void check_output_folder(const std::string& dir) {
  if (dir.empty()) throw OutputError("an output folder is empty (fix: give a folder name)");
  check_name_length(dir);
  std::error_code ec;
  const fs::file_status st = fs::status(dir, ec);
  if (fs::exists(st) && !fs::is_directory(st))
    throw OutputError(dir + ": is a file, not a folder (fix: give a folder for the output)");
  check_nearest_folder(dir, dir);
}

void check_outputs(const CommandFiles& f) {
  for (const std::string& o : f.outputs) check_output_file(o);
  std::vector<std::string> all = f.outputs;
  for (const OutputFolder& d : f.output_folders) {
    check_output_folder(d.dir);
    all.push_back(d.dir);
    // What the command writes in the folder: files where they are named, folders of its
    // own (never a link planted there: it would carry the writes elsewhere).
    for (const std::string& w : d.writes) {
      const bool folder = w.size() >= 2 && w.compare(w.size() - 2, 2, "/*") == 0;
      const fs::path at = fs::path(d.dir) / (folder ? w.substr(0, w.size() - 2) : w);
      std::error_code ec;
      if (fs::is_symlink(fs::symlink_status(at, ec)))
        throw OutputError(at.string() + ": is a symbolic link; " +
                          "snav writes there itself and never through a link (fix: remove the "
                          "link, or give another folder)");
      if (folder) {
        check_output_folder(at.string());
      } else {
        check_output_file(at.string());
      }
    }
  }
  for (std::size_t i = 0; i < all.size(); ++i) {
    for (std::size_t j = i + 1; j < all.size(); ++j)
      if (same_file(all[i], all[j]))
        throw OutputError(all[i] + ": two outputs would be written to this one file (" + all[j] +
                          ") (fix: give each output a file of its own)");
    if (const std::optional<std::string> read = input_read_as(all[i]))
      throw OutputError(all[i] + ": is an input of this command too (read as " + *read +
                        "); it would be overwritten (fix: write the output elsewhere)");
    for (const std::string& in : f.inputs)
      if (!in.empty() && same_file(all[i], in))
        throw OutputError(all[i] + ": is an input of this command too (" + in +
                          "); it would be overwritten (fix: write the output elsewhere)");
  }
  // A file that lies in an output folder where the command writes one: an input there
  // would be overwritten, another output would be written twice.
  for (const OutputFolder& d : f.output_folders)
    for (const std::string& w : d.writes) {
      const auto clash = [&](const std::string& p, const char* what) {
        const std::optional<std::string> rel = below(d.dir, p);
        if (rel && names(w, *rel))
          throw OutputError(p + ": " + what + ", and " + d.dir + "/" + w +
                            " is written by this command (fix: " +
                            "give another --out folder, or move the file)");
      };
      for (const std::string& in : f.inputs)
        if (!in.empty()) clash(in, "is an input of this command");
      for (const std::string& o : f.outputs) clash(o, "is an output of this command");
    }
}

void make_folder(const std::string& dir) {
  if (dir.empty()) return;
  check_output_folder(dir);
  std::error_code ec;
  if (fs::is_directory(dir, ec)) return;
  // The first folder on the path that is missing: what a failure must remove again.
  fs::path missing;
  for (fs::path p = dir; !p.empty() && !fs::exists(p, ec); p = p.parent_path()) {
    missing = p;
    if (p == p.parent_path()) break;
  }
  fs::create_directories(dir, ec);
  if (ec) {
    std::error_code ignored;
    if (!missing.empty()) fs::remove_all(missing, ignored);
    throw OutputError(dir + ": cannot create the folder: " + ec.message() +
                      " (fix: give a folder you can write)");
  }
}

void write_files_atomic(const std::vector<std::pair<std::string, std::string>>& files,
                        InPlace in_place) {
  std::vector<std::string> paths;
  for (const auto& [path, contents] : files) {
    (void)contents;
    check_output_file(path);
    if (in_place == InPlace::Refused)
      if (const std::optional<std::string> read = input_read_as(path))
        throw OutputError(path + ": is an input of this command too (read as " + *read +
                          "); it would be overwritten (fix: write the output elsewhere)");
    for (const std::string& p : paths)
      if (same_file(p, path))
        throw OutputError(path + ": two outputs would be written to this one file (" + p +
                          ") (fix: give each output a file of its own)");
    paths.push_back(path);
  }
  // Folders made for the outputs go again if the outputs cannot all be written.
  std::vector<fs::path> made;
  try {
    for (const auto& [path, contents] : files) {
      (void)contents;
      const fs::path target(path);
      if (!target.has_parent_path()) continue;
      fs::path missing;
      std::error_code ec;
      for (fs::path p = target.parent_path(); !p.empty() && !fs::exists(p, ec);
           p = p.parent_path()) {
        missing = p;
        if (p == p.parent_path()) break;
      }
      make_folder(target.parent_path().string());
      if (!missing.empty()) made.push_back(missing);
    }
    std::vector<std::unique_ptr<TempFile>> staged;
    for (const auto& [path, contents] : files) {
      staged.push_back(std::make_unique<TempFile>(path));
      staged.back()->open();
      staged.back()->write(contents);
    }
    const SignalsHeld held;
    for (auto& s : staged) s->name();
    for (auto& s : staged) s->commit();
  } catch (...) {
    std::error_code ec;
    for (const fs::path& p : made) fs::remove_all(p, ec);
    throw;
  }
}

PendingFile::PendingFile(const std::string& path) {
  check_output_file(path);
  if (const std::optional<std::string> read = input_read_as(path))
    throw OutputError(path + ": is an input of this command too (read as " + *read +
                      "); it would be overwritten (fix: write the output elsewhere)");
  const fs::path t(path);
  if (t.has_parent_path()) make_folder(t.parent_path().string());
  file_ = std::make_unique<TempFile>(path);
  file_->open();
}

PendingFile::~PendingFile() = default;

std::string PendingFile::temporary() const { return file_->program_path(); }

void PendingFile::commit() {
  const SignalsHeld held;
  file_->name();
  file_->commit();
}

LineAppender::LineAppender(const std::string& path, Start start, bool sync)
    : path_(path), sync_(sync) {
  check_output_file(path);
  fd_ = ::open(path.c_str(),
               O_WRONLY | O_APPEND | O_CREAT | O_CLOEXEC | O_NOFOLLOW |
                   (start == Start::Empty ? O_TRUNC : 0),
               0644);
  if (fd_ < 0) {
    if (errno == ELOOP)
      throw OutputError(path +
                        ": is a symbolic link; an output is never written through one "
                        "(fix: remove the link, or write elsewhere)");
    cannot_write(path, errno);
  }
}

LineAppender::~LineAppender() {
  if (fd_ >= 0) ::close(fd_);
}

void LineAppender::append(const std::string& line) {
  // One write of the whole line: O_APPEND makes it land at the end in one piece.
  const ssize_t n = ::write(fd_, line.data(), line.size());
  if (n != static_cast<ssize_t>(line.size())) cannot_write(path_, n < 0 ? errno : ENOSPC);
  if (sync_ && ::fsync(fd_) != 0) cannot_write(path_, errno);
}

void write_file_atomic(const std::string& path, const std::string& contents, InPlace in_place) {
  write_files_atomic({{path, contents}}, in_place);
}

}  // namespace snav::os
