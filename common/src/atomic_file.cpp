#include "bipedgen/common/atomic_file.hpp"

#include <unistd.h>

#include <fstream>
#include <stdexcept>
#include <system_error>

namespace bipedgen {

void write_files_atomically(const std::vector<FileContent>& files) {
  std::vector<std::filesystem::path> temporaries;
  const auto cleanup = [&] {
    std::error_code ignored;
    for (const auto& t : temporaries) std::filesystem::remove(t, ignored);
  };
  for (const FileContent& f : files) {
    const std::filesystem::path tmp = f.path.parent_path() / ("." + f.path.filename().string() + ".tmp" + std::to_string(::getpid()));
    temporaries.push_back(tmp);
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out << f.content;
    out.close();
    if (!out) {
      cleanup();
      throw std::runtime_error(f.path.string() + ": cannot write the file");
    }
  }
  for (size_t i = 0; i < files.size(); ++i) {
    std::error_code ec;
    std::filesystem::rename(temporaries[i], files[i].path, ec);
    if (ec) {
      cleanup();
      throw std::runtime_error(files[i].path.string() + ": cannot replace the file: " + ec.message());
    }
  }
}

}  // namespace bipedgen
