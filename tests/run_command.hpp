#pragma once
// Test helper: runs a command line and returns its exit status, stdout and stderr.
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

namespace test {

struct CommandResult {
  int status;
  std::string out, err;
};

inline CommandResult run_command(const std::string& command) {
  static int serial = 0;
  const auto err_file = std::filesystem::temp_directory_path() /
                        ("bipedgen_test_err_" + std::to_string(::getpid()) + "_" + std::to_string(serial++));
  FILE* pipe = popen((command + " 2>" + err_file.string()).c_str(), "r");
  if (pipe == nullptr) return {-1, "", "popen failed"};
  std::string out;
  std::array<char, 4096> buf{};
  size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), pipe)) > 0) out.append(buf.data(), n);
  const int status = pclose(pipe);
  std::ifstream e(err_file);
  std::stringstream err;
  err << e.rdbuf();
  std::filesystem::remove(err_file);
  return {WEXITSTATUS(status), out, err.str()};
}

}  // namespace test
