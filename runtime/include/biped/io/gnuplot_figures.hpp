#pragma once
// Figures rendered by gnuplot, each as SVG and PNG, without partial output:
// the data files and the script are written into a staging folder inside
// the output directory, gnuplot runs there, and only then are the figures
// moved into place (the staging folder is removed in every case).
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace biped {

// prepare writes the data files into the staging folder it is given and returns the gnuplot
// script, which must write <figure>.svg and <figure>.png for every name in `figures`.
// Returns the files written; none (and a warning on stderr) without gnuplot; throws with
// gnuplot's first line of output when it fails.
std::vector<std::string> render_figures(const std::filesystem::path& out, const std::vector<std::string>& figures,
                                        const std::function<std::string(const std::filesystem::path& stage)>& prepare);

}  // namespace biped
