#include "child_process.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstring>

extern char** environ;

namespace rastrum_bench {

bool write_all(int fd, const void* data, std::size_t n) {
  const char* p = static_cast<const char*>(data);
  while (n > 0) {
    const ssize_t k = ::write(fd, p, n);
    if (k < 0 && errno == EINTR) continue;
    if (k <= 0) return false;
    p += k;
    n -= std::size_t(k);
  }
  return true;
}

bool read_all(int fd, void* data, std::size_t n) {
  char* p = static_cast<char*>(data);
  while (n > 0) {
    const ssize_t k = ::read(fd, p, n);
    if (k < 0 && errno == EINTR) continue;
    if (k <= 0) return false;
    p += k;
    n -= std::size_t(k);
  }
  return true;
}

bool write_string(int fd, const std::string& s) {
  const std::uint32_t n = static_cast<std::uint32_t>(s.size());
  return write_all(fd, &n, sizeof n) && write_all(fd, s.data(), s.size());
}

bool read_string(int fd, std::string& s) {
  std::uint32_t n = 0;
  if (!read_all(fd, &n, sizeof n) || n > (1u << 20)) return false;
  s.resize(n);
  return read_all(fd, s.data(), n);
}

namespace {

// A pipe whose ends are above the standard descriptors and the child's 3 and 4, closed on
// exec unless duplicated onto those.
bool make_pipe(int fds[2]) {
  int raw[2];
  if (::pipe(raw) != 0) return false;
  for (int k = 0; k < 2; ++k) {
    fds[k] = ::fcntl(raw[k], F_DUPFD_CLOEXEC, 10);
    ::close(raw[k]);
  }
  return fds[0] >= 0 && fds[1] >= 0;
}

}  // namespace

FrameChild::FrameChild(std::vector<std::string> argv, const std::vector<std::string>& unset,
                       const std::vector<std::string>& extra_env, int width, int height)
    : width_(width), height_(height) {
  std::signal(SIGPIPE, SIG_IGN);  // a child that died is reported, not fatal
  int to_child[2], from_child[2];
  if (!make_pipe(to_child) || !make_pipe(from_child)) {
    error_ = "cannot make pipes";
    return;
  }
  std::vector<std::string> env;
  for (char** e = environ; *e; ++e) {
    bool keep = true;
    for (const std::string& name : unset) {
      if (std::strncmp(*e, name.c_str(), name.size()) == 0 && (*e)[name.size()] == '=') {
        keep = false;
      }
    }
    if (keep) env.emplace_back(*e);
  }
  env.insert(env.end(), extra_env.begin(), extra_env.end());
  std::vector<char*> envp;
  for (std::string& s : env)
    envp.push_back(s.data());
  envp.push_back(nullptr);
  std::vector<char*> args;
  for (std::string& a : argv)
    args.push_back(a.data());
  args.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, to_child[0], kChildIn);
  posix_spawn_file_actions_adddup2(&actions, from_child[1], kChildOut);
  const int rc = posix_spawn(&pid_, argv[0].c_str(), &actions, nullptr, args.data(), envp.data());
  posix_spawn_file_actions_destroy(&actions);
  ::close(to_child[0]);
  ::close(from_child[1]);
  to_ = to_child[1];
  from_ = from_child[0];
  if (rc != 0) {
    pid_ = -1;
    error_ = "cannot start " + argv[0];
    return;
  }
  char status = 0;
  std::string text;
  if (!read_all(from_, &status, 1) || !read_string(from_, text)) {
    error_ = "the child process ended during set-up";
  } else if (status != 'k') {
    error_ = text;
  } else {
    renderer_ = text;
  }
}

FrameChild::~FrameChild() {
  if (to_ >= 0) {
    write_all(to_, "q", 1);
    ::close(to_);
  }
  if (from_ >= 0) ::close(from_);
  if (pid_ > 0) {
    int status = 0;
    ::waitpid(pid_, &status, 0);
  }
}

bool FrameChild::frame() {
  if (!error_.empty()) return false;
  char reply = 0;
  std::string text;
  if (!write_all(to_, "r", 1) || !read_all(from_, &reply, 1)) {
    error_ = "the child process died";
    return false;
  }
  if (reply != 'd') {
    error_ = read_string(from_, text) ? text : "the child process failed";
    return false;
  }
  return true;
}

std::optional<rastrum::Image> FrameChild::image() {
  if (!error_.empty()) return std::nullopt;
  auto img = rastrum::Image::create(width_, height_);
  if (!img || !write_all(to_, "i", 1) ||
      !read_all(from_, img->pixels().data(), img->pixels().size_bytes())) {
    error_ = "the child process did not send its image";
    return std::nullopt;
  }
  return std::move(img).value();
}

}  // namespace rastrum_bench
