// Running the rastrum program from a test, as a user would from a shell: each test gets a
// fresh working directory, commands run inside it, and their status, standard output and
// standard error come back. The program's path comes in as RASTRUM_CLI_PATH.
#pragma once

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

namespace rastrum_cli_test {

namespace fs = std::filesystem;

inline const std::string kBinary = RASTRUM_CLI_PATH;

inline std::string shell_quote(const std::string& s) {
  std::string out = "'";
  for (char c : s)
    out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

inline std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

inline void write_text(const fs::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

struct Outcome {
  int status = -1;
  std::string out, err;
};

// A test fixture with its own working directory.
class CliTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() / ("rastrum-cli-" + std::to_string(::getpid()) + "-" +
                                        info->test_suite_name() + "-" + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // Runs `rastrum ARGS` in the test directory; `redirect` is appended to the command line
  // (e.g. "< scene.json").
  Outcome run_program(const std::string& args, const std::string& redirect = "") {
    const std::string cmd = "cd " + shell_quote(dir_.string()) + " && " + shell_quote(kBinary) +
                            " " + args + " " + redirect + " >" +
                            shell_quote((dir_ / ".stdout").string()) + " 2>" +
                            shell_quote((dir_ / ".stderr").string());
    const int raw = std::system(cmd.c_str());
    Outcome r;
    r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
    r.out = read_text(dir_ / ".stdout");
    r.err = read_text(dir_ / ".stderr");
    fs::remove(dir_ / ".stdout");
    fs::remove(dir_ / ".stderr");
    return r;
  }

  fs::path path(const std::string& name) const { return dir_ / name; }

  // The files in the test directory (to check that nothing, not even a temporary, is left).
  std::vector<std::string> files() const {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir_))
      names.push_back(e.path().filename());
    std::sort(names.begin(), names.end());
    return names;
  }

  fs::path dir_;
};

}  // namespace rastrum_cli_test
