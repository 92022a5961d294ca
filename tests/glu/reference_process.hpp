// Runs one of the Mesa reference programs with the given standard input and returns its
// standard output; the tests compare it with what rastrum's GLU does for the same input.
#pragma once

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

namespace glu_test {

// Empty on failure, with `error` set.
inline std::string run_reference(const std::string& program, const std::string& input,
                                 std::string& error) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("rastrum-glu-" + std::to_string(::getpid()) +
                                                    "-" + fs::path(program).filename().string());
  fs::create_directories(dir);
  const fs::path in = dir / "input.txt";
  const fs::path out = dir / "output.bin";
  std::ofstream(in, std::ios::binary) << input;
  const std::string command = "'" + program + "' < '" + in.string() + "' > '" + out.string() + "'";
  const int status = std::system(command.c_str());
  std::string output;
  if (status != 0) {
    error = "reference program failed: " + command;
  } else {
    std::ifstream stream(out, std::ios::binary);
    output.assign(std::istreambuf_iterator<char>(stream), std::istreambuf_iterator<char>());
  }
  std::error_code ignored;
  fs::remove_all(dir, ignored);
  return output;
}

}  // namespace glu_test
