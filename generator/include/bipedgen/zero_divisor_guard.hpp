#pragma once
// Finds a division by zero in an expression's text before GiNaC's parser sees
// it. GiNaC throws from power::eval on 1/0 or 0^(-1) while the object being
// built has no owner yet, so the parser leaks it (LeakSanitizer, tests/fuzz);
// rejecting such a divisor first keeps the error path clean.
#include <ginac/ginac.h>

#include <optional>
#include <string>

namespace bipedgen {

// What is wrong with the first divisor (a base raised to a power <= 0) that is
// zero once the names of `table` and the numbers are put in, or nothing. Every name
// and number occurrence is parsed as its own symbol first, so nothing can
// cancel, and no pole be evaluated, before the divisors are checked one by one
// from the innermost out. Text that does not parse gets GiNaC's syntax error (its tokens as
// written) from here too: the parser proper evaluates as it reads, so a zero divisor ahead of
// the error would leak the same way.
std::optional<std::string> find_zero_divisor(const std::string& text, const GiNaC::symtab& table);

}  // namespace bipedgen
