// Replays a fuzz target's inputs without libFuzzer: what ctest runs (fuzz_regressions_<target>),
// so that a finding once fixed stays fixed and every input keeps its outcome. The arguments are
// folders of regression inputs, each with its expected_outcomes.txt (README.md: every input
// accepted, or rejected with a fragment of the message), and shipped files, which must be
// accepted. Each input has a time limit, the whole replay a memory limit (README.md).
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstdint>
#include <cstring>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <map>
#include <new>
#include <sstream>
#include <string>
#include <vector>

#include "fuzz_target.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size);

namespace {

namespace fsys = std::filesystem;

constexpr const char* kOutcomesFile = "expected_outcomes.txt";
constexpr unsigned kSecondsPerInput = 20;  // as make fuzz's libFuzzer -timeout
constexpr rlim_t kAddressSpaceGiB = 2;

// AddressSanitizer reserves terabytes of address space up front: no RLIMIT_AS under it.
#if defined(__SANITIZE_ADDRESS__)
constexpr bool kAddressSanitizer = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr bool kAddressSanitizer = true;
#else
constexpr bool kAddressSanitizer = false;
#endif
#else
constexpr bool kAddressSanitizer = false;
#endif

// What the alarm's handler prints: the input being replayed (a plain pointer: async-signal-safe to read).
// NOLINTNEXTLINE(cppcoreguidelines-avoid-non-const-global-variables): a signal handler reads only globals
const char* timeout_message = "";

void write_stderr(const char* text) {
  for (size_t left = std::strlen(text); left > 0;) {
    const ssize_t n = ::write(STDERR_FILENO, text, left);
    if (n <= 0) return;
    text += n;
    left -= static_cast<size_t>(n);
  }
}

extern "C" void on_alarm(int /*signal*/) {
  write_stderr(timeout_message);
  ::_exit(1);
}

struct Expected {
  bool rejected = false;
  std::string fragment;  // of the rejection's message
};

// A folder's expected_outcomes.txt: "<input> accepted" or "<input> rejected <message fragment>"
// a line, '#' comments and blank lines skipped. A malformed line is reported and counted.
std::map<std::string, Expected> read_outcomes(const fsys::path& file, int& failures) {
  std::map<std::string, Expected> out;
  std::ifstream in(file);
  if (!in) {
    std::cerr << "replay: FAIL " << file.string() << ": missing (every regression folder says what each input comes to)\n";
    ++failures;
    return out;
  }
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    std::istringstream words(line);
    std::string name, outcome, fragment;
    if (!(words >> name) || name.front() == '#') continue;
    words >> outcome;
    std::getline(words >> std::ws, fragment);
    const std::string where = file.string() + ":" + std::to_string(number) + ": ";
    if (outcome == "accepted" && fragment.empty() && !out.contains(name)) {
      out[name] = {false, ""};
    } else if (outcome == "rejected" && !fragment.empty() && !out.contains(name)) {
      out[name] = {true, fragment};
    } else {
      std::cerr << "replay: FAIL " << where << "expected '<input> accepted' or '<input> rejected <message fragment>', once per input\n";
      ++failures;
    }
  }
  return out;
}

// Runs one input; reports and counts an outcome other than the expected one (none expected: any
// outcome is reported, for the line to add).
void replay(const fsys::path& file, const Expected* expected, int& failures) {
  std::ifstream in(file, std::ios::binary);
  const std::vector<uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string name = file.string();
  const std::string on_timeout =
      "replay: FAIL " + name + ": still running after " + std::to_string(kSecondsPerInput) + " s, the time limit per input\n";
  timeout_message = on_timeout.c_str();
  ::alarm(kSecondsPerInput);
  try {
    LLVMFuzzerTestOneInput(bytes.data(), bytes.size());
  } catch (const std::exception& e) {  // a finding (libFuzzer would stop here)
    ::alarm(0);
    std::cerr << "replay: FAIL " << name << ": an exception escaped the target: " << e.what()
              << (dynamic_cast<const std::bad_alloc*>(&e) != nullptr && !kAddressSanitizer
                      ? " (the replay's address space is limited to " + std::to_string(kAddressSpaceGiB) + " GiB)"
                      : std::string())
              << "\n";
    ++failures;
    return;
  }
  ::alarm(0);
  const fuzz::Outcome& got = fuzz::last_outcome();
  const std::string outcome = got.rejected ? "rejected: " + got.message : "accepted";
  if (expected == nullptr) {
    std::cerr << "replay: FAIL " << name << ": no line in " << kOutcomesFile << " (add its expected outcome); it came to " << outcome
              << "\n";
    ++failures;
  } else if (got.rejected == expected->rejected && (!got.rejected || got.message.find(expected->fragment) != std::string::npos)) {
    std::cout << "ok " << name << ": " << outcome << "\n";
  } else {
    std::cerr << "replay: FAIL " << name << ": expected "
              << (expected->rejected ? "a rejection containing '" + expected->fragment + "'" : std::string("it to be accepted")) << ", got "
              << outcome << "\n";
    ++failures;
  }
}

// Every input of a regression folder against its expected_outcomes.txt, each listed exactly once.
int replay_folder(const fsys::path& folder, int& failures) {
  std::map<std::string, Expected> expected = read_outcomes(folder / kOutcomesFile, failures);
  std::vector<fsys::path> files;
  for (const auto& entry : fsys::directory_iterator(folder))
    if (entry.is_regular_file() && entry.path().filename() != kOutcomesFile) files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  for (const fsys::path& f : files) {
    const auto it = expected.find(f.filename().string());
    replay(f, it == expected.end() ? nullptr : &it->second, failures);
    if (it != expected.end()) expected.erase(it);
  }
  for (const auto& [name, unused] : expected) {
    std::cerr << "replay: FAIL " << (folder / kOutcomesFile).string() << ": names " << name << ", which is not in the folder\n";
    ++failures;
  }
  return static_cast<int>(files.size());
}

}  // namespace

int main(int argc, char** argv) {
  if (!kAddressSanitizer) {
    const rlimit limit{kAddressSpaceGiB << 30, kAddressSpaceGiB << 30};
    if (::setrlimit(RLIMIT_AS, &limit) != 0) std::cerr << "replay: could not limit the address space: " << std::strerror(errno) << "\n";
  }
  std::signal(SIGALRM, on_alarm);
  int replayed = 0, failures = 0;
  for (int i = 1; i < argc; ++i) {
    if (fsys::is_directory(argv[i])) {
      replayed += replay_folder(argv[i], failures);
    } else if (fsys::is_regular_file(argv[i])) {
      const Expected accepted;  // a shipped file
      replay(argv[i], &accepted, failures);
      ++replayed;
    } else {
      std::cerr << argv[i] << ": neither a file nor a folder of inputs\n";
      return 2;
    }
  }
  std::cout << "replayed " << replayed << " inputs, " << failures << " failures\n";
  return replayed > 0 && failures == 0 ? 0 : 1;
}
