#include "snav/os/child_process.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/mman.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <stdexcept>

extern char** environ;

namespace snav::os {

namespace {

void close_fd(int& fd) {
  if (fd >= 0) ::close(fd);
  fd = -1;
}

// Spawns argv with `stdin_fd` (or /dev/null when -1) as its input and `out_fd` as its
// stdout and stderr. Returns the errno of a failed start (glibc reports exec failures).
int spawn(const std::vector<std::string>& argv, int stdin_fd, int out_fd, pid_t* pid) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  if (stdin_fd >= 0)
    posix_spawn_file_actions_adddup2(&actions, stdin_fd, STDIN_FILENO);
  else
    posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_adddup2(&actions, out_fd, STDOUT_FILENO);
  posix_spawn_file_actions_adddup2(&actions, out_fd, STDERR_FILENO);
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  sigset_t defaults;
  sigemptyset(&defaults);
  sigaddset(&defaults, SIGPIPE);
  posix_spawnattr_setsigdefault(&attr, &defaults);
  sigset_t none;
  sigemptyset(&none);
  posix_spawnattr_setsigmask(&attr, &none);
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETSIGDEF | POSIX_SPAWN_SETSIGMASK);
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  const int err = posix_spawnp(pid, args[0], &actions, &attr, args.data(), environ);
  posix_spawnattr_destroy(&attr);
  posix_spawn_file_actions_destroy(&actions);
  return err;
}

int wait_for(pid_t pid) {
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

std::string read_tail(int fd, std::size_t max_bytes) {
  const off_t size = ::lseek(fd, 0, SEEK_END);
  if (size <= 0) return {};
  const off_t from = std::max<off_t>(0, size - static_cast<off_t>(max_bytes));
  std::string s(static_cast<std::size_t>(size - from), '\0');
  const ssize_t n = ::pread(fd, s.data(), s.size(), from);
  s.resize(n > 0 ? static_cast<std::size_t>(n) : 0);
  return s;
}

int anonymous_file() {
  const int fd = ::memfd_create("snav-child-output", MFD_CLOEXEC);
  if (fd < 0) throw std::runtime_error(std::string("memfd_create: ") + std::strerror(errno));
  return fd;
}

}  // namespace

ChildProcess::ChildProcess(const std::vector<std::string>& argv) {
  if (argv.empty() || argv[0].empty()) throw std::invalid_argument("ChildProcess: no program");
  program_ = argv[0];
  out_fd_ = anonymous_file();
  int fd[2];
  if (::pipe2(fd, O_CLOEXEC) != 0) {
    close_fd(out_fd_);
    throw std::runtime_error(program_ + ": pipe2: " + std::strerror(errno));
  }
  const int err = spawn(argv, fd[0], out_fd_, &pid_);
  ::close(fd[0]);
  in_fd_ = fd[1];
  if (err != 0) {
    close_fd(in_fd_);
    close_fd(out_fd_);
    pid_ = -1;
    throw std::runtime_error(program_ + " cannot be started: " + std::strerror(err) +
                             " (fix: install it, or put it on PATH)");
  }
}

ChildProcess::~ChildProcess() {
  if (pid_ > 0) finish();
  close_fd(out_fd_);
}

bool ChildProcess::write(const void* data, std::size_t n) {
  if (in_fd_ < 0) return false;
  // SIGPIPE blocked in this thread for the write; one raised by it is taken off the queue
  // before the mask is restored, so it never reaches the process (the idiom of git and
  // libcurl: a library must not change the process's signal dispositions).
  sigset_t pipe_set, old;
  sigemptyset(&pipe_set);
  sigaddset(&pipe_set, SIGPIPE);
  pthread_sigmask(SIG_BLOCK, &pipe_set, &old);
  const char* p = static_cast<const char*>(data);
  bool ok = true;
  while (n > 0) {
    const ssize_t w = ::write(in_fd_, p, n);
    if (w < 0) {
      if (errno == EINTR) continue;
      ok = false;
      break;
    }
    p += w;
    n -= static_cast<std::size_t>(w);
  }
  if (!ok && errno == EPIPE) {
    const timespec zero{0, 0};
    sigset_t pending;
    sigpending(&pending);
    if (sigismember(&pending, SIGPIPE) && !sigismember(&old, SIGPIPE))
      sigtimedwait(&pipe_set, nullptr, &zero);
  }
  pthread_sigmask(SIG_SETMASK, &old, nullptr);
  if (!ok) close_fd(in_fd_);
  return ok;
}

int ChildProcess::finish() {
  close_fd(in_fd_);
  if (pid_ > 0) {
    status_ = wait_for(pid_);
    pid_ = -1;
  }
  return status_;
}

std::string ChildProcess::output(std::size_t max_bytes) const {
  return out_fd_ >= 0 ? read_tail(out_fd_, max_bytes) : std::string();
}

ProcessResult run_process(const std::vector<std::string>& argv) {
  if (argv.empty() || argv[0].empty()) throw std::invalid_argument("run_process: no program");
  int out = anonymous_file();
  pid_t pid = -1;
  const int err = spawn(argv, -1, out, &pid);
  ProcessResult r;
  if (err != 0) {
    ::close(out);
    r.status = 127;
    r.output = argv[0] + ": cannot be started: " + std::strerror(err);
    return r;
  }
  r.status = wait_for(pid);
  r.output = read_tail(out, std::size_t{1} << 20);
  ::close(out);
  return r;
}

}  // namespace snav::os
