#include "biped/io/plan_file.hpp"

// The CSV is read by Debian's libfccp (Ben Strasser's fast-cpp-csv-parser), on this thread.
#define CSV_IO_NO_THREAD
#include <libfccp/csv.h>

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <tuple>

#include "biped/io/gait_columns.hpp"
#include "biped/planning/plan_limits.hpp"
#include "biped/planning/work_limits.hpp"
#include "bipedgen/common/input_error.hpp"
#include "bipedgen/common/yaml_reader.hpp"

namespace biped {
namespace {

constexpr size_t kColumns = 33;  // gait.csv's: gait_columns()
using Row = std::array<std::string, kColumns>;
using Reader = io::CSVReader<kColumns, io::trim_chars<' ', '\t', '\r'>, io::no_quote_escape<','>>;

// The column names, in gait.csv's order.
std::array<std::string, kColumns> column_names() {
  const std::vector<GaitColumn> columns = gait_columns(Walk{});
  if (columns.size() != kColumns) throw bipedgen::InternalError("plan_file: gait.csv has a new column count");
  std::array<std::string, kColumns> names;
  std::transform(columns.begin(), columns.end(), names.begin(), [](const GaitColumn& c) { return c.name; });
  return names;
}

// One row's fields as a sample (the time, the step, the phase, the joint vectors, ...).
class RowReader {
 public:
  RowReader(const std::string& file, const std::array<std::string, kColumns>& names) : file_(file), names_(names) {}

  [[nodiscard]] WalkSample sample(const Row& row, int line) const {
    size_t c = 0;
    WalkSample s{};
    s.t = number(row, line, c++);
    const double step = number(row, line, c++);
    if (step != std::floor(step) || step < 0 || step > 1e6) fail(line, 1, "expected a step number (0, 1, ...)");
    s.step = static_cast<int>(step);
    if (row[c] != "SS" && row[c] != "DS") fail(line, c, "expected the phase SS or DS, got '" + row[c] + "'");
    s.phase = row[c++] == "DS" ? Phase::double_support : Phase::single_support;
    for (Q* v : {&s.q, &s.qd, &s.qdd})
      for (int i = 0; i < 5; ++i) (*v)(i) = number(row, line, c++);
    s.x_zmp = number(row, line, c++);
    s.zmp_reference = number(row, line, c++);
    s.kappa = number(row, line, c++);
    for (Q* v : {&s.tau_decoupled, &s.tau_coupled})
      for (int i = 0; i < 5; ++i) (*v)(i) = number(row, line, c++);
    s.swing_x = number(row, line, c++);
    s.swing_y = number(row, line, c++);
    return s;
  }

  [[noreturn]] void fail(int line, size_t column, const std::string& problem) const {
    throw bipedgen::InputError(file_, names_[column], line, problem);
  }
  [[noreturn]] void fail(int line, const std::string& problem) const { throw bipedgen::InputError(file_, "", line, problem); }

 private:
  [[nodiscard]] double number(const Row& row, int line, size_t column) const {
    const bipedgen::NumberReading r = bipedgen::read_number(row[column]);
    if (!r.value) fail(line, column, r.problem);
    return *r.value;
  }
  const std::string& file_;
  const std::array<std::string, kColumns>& names_;
};

// fccp's errors as InputErrors naming the file, the line and the column.
[[noreturn]] void rethrow(const std::string& file, const io::error::base& e) {
  const auto* at_line = dynamic_cast<const io::error::with_file_line*>(&e);
  const auto* at_column = dynamic_cast<const io::error::with_column_name*>(&e);
  const int line = at_line != nullptr && at_line->file_line > 0 ? at_line->file_line : 0;
  const std::string column = at_column != nullptr ? at_column->column_name : "";
  std::string problem = "not a gait.csv of biped gait or biped optimize";
  if (dynamic_cast<const io::error::missing_column_in_header*>(&e) != nullptr) problem = "missing from the header";
  if (dynamic_cast<const io::error::extra_column_in_header*>(&e) != nullptr) problem = "not a gait.csv column";
  if (dynamic_cast<const io::error::duplicated_column_in_header*>(&e) != nullptr) problem = "named twice in the header";
  if (dynamic_cast<const io::error::header_missing*>(&e) != nullptr) problem = "empty: no header line";
  if (dynamic_cast<const io::error::too_few_columns*>(&e) != nullptr) problem = fmt::format("too few columns (gait.csv has {})", kColumns);
  if (dynamic_cast<const io::error::too_many_columns*>(&e) != nullptr)
    problem = fmt::format("too many columns (gait.csv has {})", kColumns);
  if (dynamic_cast<const io::error::line_length_limit_exceeded*>(&e) != nullptr) problem = "a line longer than 16 MB";
  throw bipedgen::InputError(file, column, line, problem);
}

// Step 0's rows, and the first row of step 1 if there is one (the rest of the file is not read).
std::vector<std::pair<int, WalkSample>> step_rows(const std::string& text, const std::string& file) {
  const std::array<std::string, kColumns> names = column_names();
  const RowReader rows(file, names);
  std::vector<std::pair<int, WalkSample>> read;
  try {
    Reader in(file, text.data(), text.data() + text.size());
    std::apply([&](const auto&... n) { in.read_header(io::ignore_no_column, n...); }, names);
    Row row;
    while (std::apply([&](auto&... f) { return in.read_row(f...); }, row)) {
      const int line = static_cast<int>(in.get_file_line());
      read.emplace_back(line, rows.sample(row, line));
      if (read.back().second.step != 0) break;
      if (static_cast<double>(read.size()) > kMaxSamplesPerStep)
        rows.fail(line, fmt::format("step 0 has more than {:g} rows (the most samples of one step)", kMaxSamplesPerStep));
    }
  } catch (const io::error::base& e) {
    rethrow(file, e);
  }
  return read;
}

// Every row within the robot's limits, and the motion between each two (PlanLimits), before anything is replayed.
void check_limits(const std::vector<std::pair<int, WalkSample>>& rows, const PlanLimits& limits, const std::string& file) {
  for (size_t r = 0; r < rows.size(); ++r) {
    const auto& [line, s] = rows[r];
    if (const auto broken = limits.at_row(s, s.step == 0)) throw bipedgen::InputError(file, broken->column, line, broken->problem);
    if (r == 0) continue;
    const int previous = rows[r - 1].first;
    if (const auto broken = limits.between_rows(rows[r - 1].second, s))
      throw bipedgen::InputError(file, broken->column, broken->at_next_row ? line : previous,
                                 fmt::format("{} (the motion between lines {} and {})", broken->problem, previous, line));
  }
}

// The step from its rows: the closing state, the step length and period, the double support.
PlannedStep step_of(const std::vector<std::pair<int, WalkSample>>& rows, const std::string& file, const PlanLimits& limits) {
  if (rows.size() < 2 || rows[1].second.step != 0) throw bipedgen::InputError(file, "step", 0, "step 0 needs at least two rows");
  PlannedStep p;
  p.file = file;
  const bool next_step = rows.back().second.step != 0;
  if (next_step && rows.back().second.step != 1)
    throw bipedgen::InputError(file, "step", rows.back().first, "step 0 must be followed by step 1");
  p.nodes.reserve(rows.size());
  for (const auto& [line, s] : rows) {
    if (!p.nodes.empty() && !(s.t > p.nodes.back().t))
      throw bipedgen::InputError(file, "time", line, "the times must increase from row to row");
    p.nodes.push_back(s);
  }
  const WalkSample& first = p.nodes.front();
  if (first.t != 0) throw bipedgen::InputError(file, "time", rows.front().first, "step 0 must start at time 0");
  if (!next_step) {
    const double gap = (p.nodes.back().q - swap_legs(first.q)).cwiseAbs().maxCoeff();
    if (gap > 1e-6)
      throw bipedgen::InputError(file, "q", rows.back().first,
                                 fmt::format("a file of one step must end in the state the next step starts in (its first row with the "
                                             "legs swapped): the joint positions differ by {:.3g}",
                                             gap));
  }
  p.step_period = p.nodes.back().t;
  p.step_length = -first.swing_x;
  if (!(p.step_length > 0))
    throw bipedgen::InputError(file, "swing_x", rows.front().first, "the rear sole must start behind the stance sole (swing_x < 0)");
  check_limits(rows, limits, file);
  const auto single = std::find_if(p.nodes.begin(), p.nodes.end(), [](const WalkSample& s) { return s.phase == Phase::single_support; });
  p.double_support_time = single == p.nodes.end() ? p.step_period : single->t;
  for (const WalkSample& s : p.nodes) p.swing_clearance = std::max(p.swing_clearance, s.swing_y);
  // the closing state as the end of step 0 (the world frame is step 0's): the sole that
  // swung has landed where the last row of step 0 has it, not where step 1's swing leg is
  if (next_step) {
    WalkSample& close = p.nodes.back();
    const WalkSample& landed = p.nodes[p.nodes.size() - 2];
    close.step = 0;
    close.swing_x = landed.swing_x;
    close.swing_y = landed.swing_y;
  }
  return p;
}

}  // namespace

PlannedStep parse_planned_step(const std::string& text, const std::string& file, const PlanLimits& limits) {
  return step_of(step_rows(text, file), file, limits);
}

PlannedStep read_planned_step(const std::string& csv_file, const PlanLimits& limits) {
  return parse_planned_step(bipedgen::read_text_file(csv_file, "plan"), csv_file, limits);
}

}  // namespace biped
