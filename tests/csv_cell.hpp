#pragma once
// Test helper: a CSV text with one cell changed, for the tests that break a gait.csv one value at a time.
#include <cstddef>
#include <sstream>
#include <string>
#include <vector>

namespace test {

// `csv` with the cell at line `line` (1: the header) and column `column` (from 0) set to `value`.
inline std::string with_cell(const std::string& csv, size_t line, size_t column, const std::string& value) {
  std::istringstream in(csv);
  std::string out, row;
  for (size_t n = 1; std::getline(in, row); ++n) {
    if (n == line) {
      std::vector<std::string> cells;
      std::stringstream r(row);
      for (std::string c; std::getline(r, c, ',');) cells.push_back(c);
      cells.at(column) = value;
      row.clear();
      for (size_t c = 0; c < cells.size(); ++c) row += (c == 0 ? "" : ",") + cells[c];
    }
    out += row + "\n";
  }
  return out;
}

}  // namespace test
