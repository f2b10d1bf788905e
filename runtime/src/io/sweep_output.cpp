#include "biped/io/sweep_output.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "biped/io/gnuplot_figures.hpp"
#include "biped/io/optimised_gait_output.hpp"
#include "biped/optimize/step_objective.hpp"
#include "bipedgen/common/atomic_file.hpp"
#include "bipedgen/common/number_format.hpp"

namespace biped {
namespace {

std::string speed_folder(double speed) { return fmt::format("speed_{:.2f}", speed); }

const SweepPoint* fastest(const std::vector<SweepPoint>& points) {
  const SweepPoint* best = nullptr;
  for (const SweepPoint& p : points)
    if (p.gait && (best == nullptr || p.speed > best->speed)) best = &p;
  return best;
}

// The figure's script: the sweep's cost against speed, the fastest feasible speed and the scripted gait marked.
std::string figure_script(const std::vector<SweepPoint>& points, const ScriptedPoint& scripted, const std::filesystem::path& stage) {
  {
    std::ofstream out(stage / "sweep.dat");
    for (const SweepPoint& p : points)
      if (p.gait) out << p.speed << ' ' << p.gait->cost << '\n';
  }
  std::ofstream(stage / "scripted.dat") << scripted.speed << ' ' << scripted.cost << '\n';
  const SweepPoint* best = fastest(points);
  const std::string mark = best == nullptr ? ""
                                           : fmt::format(
                                                 "set label 1 'fastest feasible of the sweep: {:.2f} m/s' at {},{} right offset -1.5,0.8 "
                                                 "point pt 6 ps 2.5 lc rgb 'black'\n",
                                                 best->speed, best->speed, best->gait->cost);
  std::string script;
  for (const char* format : {"svg", "png"}) {
    script += fmt::format(
        "set terminal {} size 720,420\nset output 'sweep_cost.{}'\nset logscale y\nset grid\nset key top center\n"
        "set xlabel 'speed (m/s)'\nset ylabel 'cost: {}'\n"
        "set title 'optimal periodic step against speed (biped optimize --sweep)'\n{}"
        "plot 'sweep.dat' using 1:2 with linespoints lw 2 pt 7 title 'optimised, {:.2f} m steps', "
        "'scripted.dat' using 1:2 with points pt 5 ps 1.8 lc rgb 'red' title 'scripted gait (biped gait), {:.2f} m steps'\n"
        "unset label\nunset output\n",
        std::string(format) == "png" ? "pngcairo" : "svg", format, objective_description(scripted.objective), mark,
        best != nullptr ? best->gait->problem.step_length : 0.0, scripted.step_length);
  }
  return script;
}

}  // namespace

std::string sweep_csv(const std::vector<SweepPoint>& points) {
  std::ostringstream out;
  out << "speed,feasible,warm_start,step_period,cost,cost_of_transport,cop_margin_min,max_constraint_violation,iterations,solve_time_s\n";
  for (const SweepPoint& p : points) {
    out << bipedgen::round_trip(p.speed) << ',' << (p.gait ? 1 : 0) << ',' << (p.warm ? 1 : 0);
    if (p.gait) {
      const OptimisedGait& g = *p.gait;
      for (double v : {g.problem.step_period(), g.cost, g.cost_of_transport, g.cop_margin_min, g.max_constraint_violation})
        out << ',' << bipedgen::round_trip(v);
      out << ',' << g.iterations << ',' << bipedgen::round_trip(g.solve_time_s);
    } else {
      out << ",,,,,,,";
    }
    out << '\n';
  }
  return out.str();
}

nlohmann::ordered_json sweep_summary_json(const std::vector<SweepPoint>& points, const ScriptedPoint& scripted) {
  nlohmann::ordered_json j;
  const SweepPoint* best = fastest(points);
  j["objective"] = objective_name(scripted.objective);
  j["fastest_feasible_speed"] = best != nullptr ? nlohmann::ordered_json(best->speed) : nlohmann::ordered_json(nullptr);
  j["scripted_gait"] = {{"speed", scripted.speed}, {"step_length", scripted.step_length}, {"cost", scripted.cost}};
  nlohmann::ordered_json rows = nlohmann::ordered_json::array();
  for (const SweepPoint& p : points) {
    nlohmann::ordered_json row;
    row["speed"] = p.speed;
    row["feasible"] = p.gait.has_value();
    row["warm_start"] = p.warm;
    if (p.gait) {
      row["cost"] = p.gait->cost;
      row["iterations"] = p.gait->iterations;
      row["solve_time_s"] = p.gait->solve_time_s;
      row["gait"] = speed_folder(p.speed);
    } else {
      row["failure"] = p.failure;
    }
    rows.push_back(row);
  }
  j["speeds"] = rows;
  return j;
}

std::vector<std::string> write_sweep(const std::vector<SweepPoint>& points, const ScriptedPoint& scripted, const std::string& directory) {
  const std::filesystem::path dir(directory);
  std::vector<bipedgen::FileContent> files = {{dir / "sweep.csv", sweep_csv(points)},
                                              {dir / "sweep_summary.json", sweep_summary_json(points, scripted).dump(2) + "\n"}};
  for (const SweepPoint& p : points) {
    if (!p.gait) continue;
    std::filesystem::create_directories(dir / speed_folder(p.speed));
    files.push_back({dir / speed_folder(p.speed) / "gait.csv", optimised_gait_csv(*p.gait)});
    files.push_back({dir / speed_folder(p.speed) / "summary.json", optimised_summary_json(*p.gait).dump(2) + "\n"});
  }
  bipedgen::write_files_atomically(files);
  std::vector<std::string> names;
  names.reserve(files.size() + 2);
  for (const auto& f : files) names.push_back(f.path.string());
  for (const std::string& f :
       render_figures(dir, {"sweep_cost"}, [&](const std::filesystem::path& stage) { return figure_script(points, scripted, stage); }))
    names.push_back(f);
  return names;
}

}  // namespace biped
