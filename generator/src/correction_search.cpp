#include "bipedgen/correction_search.hpp"

#include <algorithm>
#include <stdexcept>

#include "bipedgen/expression_text.hpp"

namespace bipedgen {
using namespace GiNaC;

namespace {
// Operand indices in text order: GiNaC's own order is not stable across runs.
std::vector<size_t> operands_in_text_order(const ex& e) {
  std::vector<std::pair<std::string, size_t>> keyed;
  for (size_t i = 0; i < e.nops(); ++i) keyed.emplace_back(to_text(e.op(i)), i);
  std::sort(keyed.begin(), keyed.end());
  std::vector<size_t> order;
  order.reserve(keyed.size());
  for (const auto& k : keyed) order.push_back(k.second);
  return order;
}

void collect_paths(const ex& e, std::vector<size_t>& path, std::vector<std::vector<size_t>>& out) {
  for (size_t i : operands_in_text_order(e)) {
    path.push_back(i);
    if (is_a<add>(e)) out.push_back(path);
    collect_paths(e.op(i), path, out);
    path.pop_back();
  }
}

ex rebuild(const ex& e, size_t index, const ex& child) {
  exvector ops;
  for (size_t i = 0; i < e.nops(); ++i) ops.push_back(i == index ? child : e.op(i));
  if (is_a<add>(e)) return add(ops);
  if (is_a<mul>(e)) return mul(ops);
  if (is_a<power>(e)) return pow(ops[0], ops[1]);
  if (is_a<function>(e)) return function(ex_to<function>(e).get_serial(), ops);
  return e.subs(e.op(index) == child);  // other containers: let GiNaC substitute the child
}
}  // namespace

std::vector<std::vector<size_t>> term_paths(const ex& e) {
  std::vector<std::vector<size_t>> out;
  std::vector<size_t> path;
  if (!is_a<add>(e)) out.emplace_back();  // a single term is itself a term
  collect_paths(e, path, out);
  return out;
}

ex term_at(const ex& e, const std::vector<size_t>& path) {
  ex t = e;
  for (size_t i : path) t = t.op(i);
  return t;
}

ex replace_at(const ex& e, const std::vector<size_t>& path, const ex& with) {
  if (path.empty()) return with;
  const std::vector<size_t> rest(path.begin() + 1, path.end());
  return rebuild(e, path[0], replace_at(e.op(path[0]), rest, with));
}

size_t term_count(const ex& e) {
  const ex x = expand(e);
  return is_a<add>(x) ? x.nops() : (x.is_zero() ? 0 : 1);
}

namespace {
// A candidate the judge cannot even evaluate (say, a term edit that put a
// non-angle into a trigonometric argument) does not match.
bool judged_match(const std::function<bool(const ex&)>& matches, const ex& candidate) {
  try {
    return matches(candidate);
  } catch (const std::invalid_argument&) {
    return false;
  }
}
}  // namespace

namespace {
void functions_to_symbols(const ex& e, exmap& to_symbol, exmap& back) {
  if (is_a<function>(e)) {
    if (!to_symbol.contains(e)) {
      const symbol s("f" + std::to_string(to_symbol.size()));
      to_symbol[e] = s;
      back[s] = e;
    }
    return;
  }
  for (size_t i = 0; i < e.nops(); ++i) functions_to_symbols(e.op(i), to_symbol, back);
}
}  // namespace

ex factor_over_functions(const ex& e) {
  exmap to_symbol, back;
  functions_to_symbols(e, to_symbol, back);
  return factor(e.subs(to_symbol)).subs(back);
}

std::optional<Correction> CorrectionSearch::symbol_fix(const ex& printed) const {
  for (const auto& [from, to] : symbol_candidates) {
    const ex candidate = printed.subs(from == to);
    if (judged_match(matches, candidate)) {
      return Correction{"misprinted symbol: " + shown(from) + " should be " + shown(to), candidate};
    }
  }
  return std::nullopt;
}

std::string CorrectionSearch::shown(const ex& e) const { return to_text(display ? display(e) : e); }

// For an edit deep inside a term: " in <term as printed>, which should read <term edited>".
std::string CorrectionSearch::in_context(const ex& printed, const std::vector<size_t>& path, const ex& replacement) const {
  const size_t depth = is_a<add>(printed) ? 1 : 0;
  if (path.size() <= depth) return "";
  const auto split = path.begin() + static_cast<std::ptrdiff_t>(depth);
  const std::vector<size_t> top(path.begin(), split);
  const std::vector<size_t> rest(split, path.end());
  const ex before = term_at(printed, top);
  return " in " + shown(before) + ", which should read " + shown(replace_at(before, rest, replacement));
}

std::optional<Correction> CorrectionSearch::term_edit(const ex& printed) const {
  const auto paths = term_paths(printed);
  const symbol z("z_term");
  // cheapest edits first: over all terms, a sign, then a deletion, then a replacement
  for (const auto& path : paths) {
    const ex t = term_at(printed, path);
    const ex candidate = replace_at(printed, path, -t);
    if (judged_match(matches, candidate))
      return Correction{"wrong sign: " + shown(t) + " should be " + shown(-t) + in_context(printed, path, -t), candidate};
  }
  for (const auto& path : paths) {
    const ex t = term_at(printed, path);
    const ex candidate = replace_at(printed, path, 0);
    if (judged_match(matches, candidate))
      return Correction{"extra term: " + shown(t) + " should not be there" + in_context(printed, path, 0), candidate};
  }
  if (!solve_term) return std::nullopt;
  for (const auto& path : paths) {
    const ex t = term_at(printed, path);
    std::optional<ex> value;
    try {
      value = solve_term(replace_at(printed, path, z), z);
    } catch (const std::invalid_argument&) {
      continue;  // the term sits inside a trigonometric argument
    }
    if (!value || value->is_zero() || (*value - t).expand().is_zero() || (*value + t).expand().is_zero()) continue;
    if (term_count(*value) > term_count(t)) continue;  // a correction is no longer than what it fixes
    const ex candidate = replace_at(printed, path, *value);
    if (judged_match(matches, candidate))
      return Correction{"wrong term: " + shown(t) + " should be " + shown(*value) + in_context(printed, path, *value), candidate};
  }
  return std::nullopt;
}

std::optional<Correction> CorrectionSearch::run(const ex& printed) const {
  if (auto c = symbol_fix(printed)) return c;
  if (auto c = term_edit(printed)) return c;
  if (missing_term) {
    if (const std::optional<ex> m = missing_term(printed)) {
      const ex candidate = printed + *m;
      if (judged_match(matches, candidate)) return Correction{"missing term: " + shown(*m), candidate};
    }
  }
  return std::nullopt;
}

}  // namespace bipedgen
