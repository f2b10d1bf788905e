#pragma once
// Writes files so that a reader never sees a partial one: each file goes to a
// temporary beside its target and is renamed over it only when complete.
#include <filesystem>
#include <string>
#include <vector>

namespace bipedgen {

struct FileContent {
  std::filesystem::path path;
  std::string content;
};

// All temporaries are written first; if any write fails, none is renamed and
// the temporaries are removed. Throws std::runtime_error naming the file.
void write_files_atomically(const std::vector<FileContent>& files);

}  // namespace bipedgen
