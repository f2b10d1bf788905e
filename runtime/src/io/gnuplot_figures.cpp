#include "biped/io/gnuplot_figures.hpp"

#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <iostream>
#include <stdexcept>

namespace biped {

std::vector<std::string> render_figures(const std::filesystem::path& out, const std::vector<std::string>& figures,
                                        const std::function<std::string(const std::filesystem::path& stage)>& prepare) {
  namespace fsys = std::filesystem;
  if (std::system("command -v gnuplot > /dev/null 2>&1") != 0) {
    std::cerr << "biped: gnuplot not found: figures skipped (apt-get install gnuplot-nox)\n";
    return {};
  }
  const fsys::path stage = out / (".figures.tmp" + std::to_string(::getpid()));
  fsys::remove_all(stage);
  fsys::create_directories(stage);
  std::ofstream(stage / "figures.gp") << prepare(stage);
  if (std::system(("cd '" + stage.string() + "' && gnuplot figures.gp > gnuplot.log 2>&1").c_str()) != 0) {
    std::ifstream log(stage / "gnuplot.log");
    std::string first;
    std::getline(log, first);
    fsys::remove_all(stage);
    throw std::runtime_error("gnuplot failed: " + first);
  }
  std::vector<std::string> written;
  for (const std::string& name : figures)
    for (const char* ext : {".svg", ".png"}) {
      const std::string file = name + ext;
      fsys::rename(stage / file, out / file);
      written.push_back((out / file).string());
    }
  fsys::remove_all(stage);
  return written;
}

}  // namespace biped
