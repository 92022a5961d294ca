// rastrum run-gl PROG [ARGS...]: runs an OpenGL 1.x program built against rastrum's GL,
// GLU and GLUT libraries, with the RASTRUM_GLUT_* variables set from the options and the
// loader pointed at the libraries beside this program, then lists the PNG frames it wrote.
// The exit status is the program's own.
#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <system_error>
#include <vector>

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include "commands.hpp"

namespace rastrum::cli {
namespace {

namespace fs = std::filesystem;

struct RunGlArgs {
  std::string program;
  std::vector<std::string> program_args;
  std::optional<int> frames;
  std::optional<std::string> write;
  std::string output = "frame-%04d.png";
  std::optional<double> step_ms;
  std::optional<std::string> events;
  std::optional<int> threads;
};

int fail(int status, const std::string& message) {
  std::fprintf(stderr, "rastrum run-gl: %s\n", message.c_str());
  return status;
}

// The library folder of this build or installation: build/bin/rastrum finds build/lib, an
// installed <prefix>/bin/rastrum finds <prefix>/lib or <prefix>/<libdir>.
std::optional<fs::path> library_dir() {
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  if (ec) return std::nullopt;
  const fs::path prefix = self.parent_path().parent_path();
  for (const fs::path& candidate : {prefix / "lib", prefix / RASTRUM_INSTALL_LIBDIR})
    if (fs::exists(candidate / "librastrum-gl.so.1", ec)) return candidate;
  return std::nullopt;
}

// A file the program may write: its size and time, to tell new or rewritten frames apart.
struct FileStamp {
  std::uintmax_t size = 0;
  fs::file_time_type time;
  friend bool operator==(const FileStamp&, const FileStamp&) = default;
};

// The PNG files in the output pattern's folder whose names start like the pattern's.
std::map<fs::path, FileStamp> frame_files(const fs::path& folder, const std::string& stem) {
  std::map<fs::path, FileStamp> files;
  std::error_code ec;
  for (const fs::directory_entry& entry : fs::directory_iterator(folder, ec)) {
    const std::string name = entry.path().filename().string();
    if (!entry.is_regular_file(ec) || name.rfind(stem, 0) != 0) continue;
    if (name.size() < 4 || name.compare(name.size() - 4, 4, ".png") != 0) continue;
    files[entry.path()] = {entry.file_size(ec), entry.last_write_time(ec)};
  }
  return files;
}

// The program name searched like execvp does, for a message that names what was missing.
bool runnable(const std::string& program) {
  if (program.find('/') != std::string::npos) return access(program.c_str(), X_OK) == 0;
  const char* path = std::getenv("PATH");
  std::string dirs = path != nullptr ? path : "/usr/bin:/bin";
  std::size_t start = 0;
  while (start <= dirs.size()) {
    const std::size_t end = std::min(dirs.find(':', start), dirs.size());
    const std::string dir = end > start ? dirs.substr(start, end - start) : ".";
    if (access((dir + "/" + program).c_str(), X_OK) == 0) return true;
    start = end + 1;
  }
  return false;
}

// Runs the program with `environment` added; the exit status, or an error message when it
// could not be started.
struct Outcome {
  int status = 0;
  std::string error;
};

Outcome run_program(const RunGlArgs& args,
                    const std::vector<std::pair<std::string, std::string>>& environment) {
  std::vector<std::string> words = {args.program};
  words.insert(words.end(), args.program_args.begin(), args.program_args.end());
  std::vector<char*> argv;
  for (std::string& word : words)
    argv.push_back(word.data());
  argv.push_back(nullptr);

  // The child reports a failed exec through a pipe that closes on a successful one.
  int report[2];
  if (pipe2(report, O_CLOEXEC) != 0) return {2, std::string("pipe: ") + std::strerror(errno)};
  std::fflush(nullptr);
  const pid_t child = fork();
  if (child < 0) {
    close(report[0]);
    close(report[1]);
    return {2, std::string("fork: ") + std::strerror(errno)};
  }
  if (child == 0) {
    close(report[0]);
    for (const auto& [name, value] : environment)
      setenv(name.c_str(), value.c_str(), 1);
    execvp(argv[0], argv.data());
    const int error = errno;
    ssize_t written = write(report[1], &error, sizeof error);
    (void)written;
    _exit(127);
  }
  close(report[1]);
  int exec_error = 0;
  const ssize_t got = read(report[0], &exec_error, sizeof exec_error);
  close(report[0]);
  int wait_status = 0;
  while (waitpid(child, &wait_status, 0) < 0 && errno == EINTR) {
  }
  if (got == static_cast<ssize_t>(sizeof exec_error))
    return {2, "cannot run '" + args.program + "': " + std::strerror(exec_error)};
  if (WIFEXITED(wait_status)) return {WEXITSTATUS(wait_status), ""};
  if (WIFSIGNALED(wait_status)) {
    std::fprintf(stderr, "rastrum run-gl: '%s' was killed by signal %d\n", args.program.c_str(),
                 WTERMSIG(wait_status));
    return {128 + WTERMSIG(wait_status), ""};
  }
  return {kExitFailure, ""};
}

std::string number_text(double value) {
  char text[64];
  std::snprintf(text, sizeof text, "%.17g", value);
  return text;
}

int run(const RunGlArgs& args) {
  if (!runnable(args.program)) return fail(kExitInvalid, "cannot run '" + args.program + "'");
  std::error_code ec;
  if (args.events && !fs::is_regular_file(*args.events, ec))
    return fail(kExitInvalid, "--events: '" + *args.events + "' is not a readable file");

  std::vector<std::pair<std::string, std::string>> environment;
  if (args.frames) environment.emplace_back("RASTRUM_GLUT_FRAMES", std::to_string(*args.frames));
  if (args.write) environment.emplace_back("RASTRUM_GLUT_WRITE", *args.write);
  environment.emplace_back("RASTRUM_GLUT_OUTPUT", args.output);
  if (args.step_ms) environment.emplace_back("RASTRUM_GLUT_STEP_MS", number_text(*args.step_ms));
  if (args.events) {
    environment.emplace_back("RASTRUM_GLUT_EVENTS_FILE", fs::absolute(*args.events, ec).string());
    unsetenv("RASTRUM_GLUT_EVENTS");  // the two may not both be set
  }
  if (args.threads) environment.emplace_back("RASTRUM_GLUT_THREADS", std::to_string(*args.threads));
  if (const auto libraries = library_dir()) {
    const char* existing = std::getenv("LD_LIBRARY_PATH");
    std::string value = libraries->string();
    if (existing != nullptr && *existing != '\0') value += std::string(":") + existing;
    environment.emplace_back("LD_LIBRARY_PATH", value);
  }

  // Frames are the PNG files named like the pattern's text before its number.
  const fs::path pattern(args.output);
  const fs::path folder = pattern.has_parent_path() ? pattern.parent_path() : fs::path(".");
  const std::string name = pattern.filename().string();
  const std::string stem = name.substr(0, name.find('%'));
  const auto before = frame_files(folder, stem);

  const Outcome outcome = run_program(args, environment);
  if (!outcome.error.empty()) return fail(kExitInvalid, outcome.error);

  for (const auto& [path, stamp] : frame_files(folder, stem)) {
    const auto old = before.find(path);
    if (old == before.end() || !(old->second == stamp))
      std::printf("%s\n", (pattern.has_parent_path() ? path : path.filename()).string().c_str());
  }
  return outcome.status;
}

}  // namespace

Command add_run_gl_command(CLI::App& program) {
  auto args = std::make_shared<RunGlArgs>();
  CLI::App* app = program.add_subcommand(
      "run-gl",
      "Run an OpenGL 1.x program built against rastrum's GL, GLU and GLUT libraries "
      "headless, and list the PNG frames it wrote. Arguments after PROG go to the program; "
      "put them after -- when they start with '-'.");
  app->add_option("program", args->program, "The program (a dynamically linked executable)")
      ->required();
  app->add_option("args", args->program_args, "Arguments for the program");
  app->add_option("--frames", args->frames, "Frames to run (RASTRUM_GLUT_FRAMES; default 1)")
      ->check(CLI::Range(1, 10'000'000));
  app->add_option("--write", args->write,
                  "Frames to write: all, last, none or a list like 0,10,20 "
                  "(RASTRUM_GLUT_WRITE; default all)");
  app->add_option("-o,--output", args->output,
                  "File name pattern with one integer conversion (RASTRUM_GLUT_OUTPUT)")
      ->capture_default_str();
  app->add_option("--step-ms", args->step_ms,
                  "Milliseconds the GLUT clock advances per frame (RASTRUM_GLUT_STEP_MS; "
                  "default 16.67)")
      ->check(CLI::PositiveNumber);
  app->add_option("--events", args->events,
                  "Script of input events, one 'frame N KIND ...' a line "
                  "(RASTRUM_GLUT_EVENTS_FILE)");
  app->add_option("--threads", args->threads,
                  "Rasterizer threads, 0 for one per core (RASTRUM_GLUT_THREADS; default 1)")
      ->check(CLI::Range(0, 1024));
  return {app, [args] { return run(*args); }};
}

}  // namespace rastrum::cli
