#pragma once
// Test helpers for the command-line tests: run a command line (its exit status, stdout and
// stderr), a fresh, empty temporary folder for its output, and the files a folder holds.
#include <sys/wait.h>
#include <unistd.h>
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace test {

// A folder name under the temporary directory, unique per test process, removed if it exists.
inline std::filesystem::path fresh_dir(const std::string& name) {
  auto d = std::filesystem::temp_directory_path() / (name + std::to_string(::getpid()));
  std::filesystem::remove_all(d);
  return d;
}

struct CommandResult {
  int status;
  std::string out, err;
};

inline CommandResult run_command(const std::string& command) {
  static int serial = 0;
  const auto err_file =
      std::filesystem::temp_directory_path() / ("bipedgen_test_err_" + std::to_string(::getpid()) + "_" + std::to_string(serial++));
  FILE* pipe = popen((command + " 2>" + err_file.string()).c_str(), "r");
  if (pipe == nullptr) return {-1, "", "popen failed"};
  std::string out;
  std::array<char, 4096> buf{};
  size_t n = 0;
  while ((n = fread(buf.data(), 1, buf.size(), pipe)) > 0) out.append(buf.data(), n);
  const int status = pclose(pipe);
  std::ifstream e(err_file);
  std::stringstream err;
  err << e.rdbuf();
  std::filesystem::remove(err_file);
  // a command killed by a signal is 128 + the signal, as the shell reports it (WEXITSTATUS would read 0)
  return {WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status), out, err.str()};
}

// Every file under `dir` (none if it does not exist): what a rejected command must not have written.
inline std::vector<std::string> files_under(const std::filesystem::path& dir) {
  std::vector<std::string> files;
  if (!std::filesystem::exists(dir)) return files;
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir))
    if (!e.is_directory()) files.push_back(e.path().string());
  return files;
}

}  // namespace test
