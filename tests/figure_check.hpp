#pragma once
// The figures a command writes with gnuplot: each as SVG and PNG of some size, when gnuplot is
// installed (without it the commands warn and draw nothing).
#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>
#include <initializer_list>
#include <string>

namespace test {

inline void check_figures(const std::filesystem::path& dir, std::initializer_list<const char*> names) {
  if (std::system("command -v gnuplot > /dev/null 2>&1") != 0) return;
  for (const char* f : names) {
    INFO(f);
    CHECK(std::filesystem::file_size(dir / (std::string(f) + ".svg")) > 1000);
    CHECK(std::filesystem::file_size(dir / (std::string(f) + ".png")) > 1000);
  }
}

}  // namespace test
