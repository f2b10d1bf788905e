#pragma once
// Writes a planned walk: gait.csv, summary.json and the plots (gnuplot, SVG
// and PNG), all to temporary files first and renamed into DIR only when
// every one is complete.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "biped/io/gait_columns.hpp"
#include "biped/planning/walk.hpp"

namespace biped {

nlohmann::ordered_json summary_json(const Walk& walk);
std::string gait_csv(const Walk& walk);
// The same writer for columns of equal length given by name (gait_columns' layout: a gait.csv read
// back by io/plan_file.hpp when they are gait.csv's columns).
std::string columns_csv(const std::vector<GaitColumn>& columns);
// Returns the files written. Plots need gnuplot; without it they are skipped
// with a warning on stderr.
std::vector<std::string> write_walk(const Walk& walk, const std::string& directory);

}  // namespace biped
