#include "bipedgen/zero_divisor_guard.hpp"

#include <cctype>
#include <sstream>
#include <string_view>

namespace bipedgen {

namespace {

// The stand-ins' names in the lifted text: this prefix and the token's index.
constexpr std::string_view kTokenPrefix = "bipedgen_token_";

bool starts_name(char c) { return std::isalpha(static_cast<unsigned char>(c)) != 0 || c == '_'; }
bool in_name(char c) { return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_'; }
bool is_digit(char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; }

// A number as GiNaC's lexer reads one: digits, a point, an exponent.
std::size_t number_end(const std::string& text, std::size_t i) {
  while (i < text.size() && (is_digit(text[i]) || text[i] == '.')) ++i;
  if (i < text.size() && (text[i] == 'e' || text[i] == 'E')) {
    std::size_t j = i + 1;
    if (j < text.size() && (text[j] == '+' || text[j] == '-')) ++j;
    if (j < text.size() && is_digit(text[j])) {
      i = j;
      while (i < text.size() && is_digit(text[i])) ++i;
    }
  }
  return i;
}

bool followed_by_call(const std::string& text, std::size_t i) {
  while (i < text.size() && std::isspace(static_cast<unsigned char>(text[i])) != 0) ++i;
  return i < text.size() && text[i] == '(';
}

// The text with every name and number occurrence replaced by a fresh symbol
// (printed as the token), and what each stands for.
struct LiftedText {
  std::string text;
  GiNaC::symtab symbols;
  GiNaC::exmap values;
};

LiftedText lift(const std::string& text, const GiNaC::symtab& table) {
  LiftedText lifted;
  GiNaC::symtab unknown;
  std::size_t i = 0;
  while (i < text.size()) {
    const bool name = starts_name(text[i]);
    const bool number = is_digit(text[i]) || (text[i] == '.' && i + 1 < text.size() && is_digit(text[i + 1]));
    if (!name && !number) {
      lifted.text += text[i++];
      continue;
    }
    std::size_t end = i;
    if (name) {
      while (end < text.size() && in_name(text[end])) ++end;
    } else {
      end = number_end(text, i);
    }
    const std::string token = text.substr(i, end - i);
    if (name && followed_by_call(text, end)) {  // a function: kept as written
      lifted.text += token;
      i = end;
      continue;
    }
    const std::string key = std::string(kTokenPrefix) + std::to_string(lifted.symbols.size());
    const GiNaC::symbol stand_in(token);
    GiNaC::ex value;
    if (number) {
      value = GiNaC::numeric(token.c_str());
    } else if (const auto known = table.find(token); known != table.end()) {
      value = known->second;
    } else {
      value = unknown.try_emplace(token, GiNaC::symbol(token)).first->second;
    }
    lifted.symbols.emplace(key, stand_in);
    lifted.values.emplace(stand_in, value);
    lifted.text += key;
    i = end;
  }
  return lifted;
}

std::optional<std::string> first_zero_divisor(const GiNaC::ex& e, const GiNaC::exmap& values) {
  for (std::size_t k = 0; k < e.nops(); ++k) {
    if (auto inner = first_zero_divisor(e.op(k), values)) return inner;
  }
  if (!GiNaC::is_a<GiNaC::power>(e)) return std::nullopt;
  const GiNaC::ex exponent = e.op(1).subs(values);
  if (!GiNaC::is_a<GiNaC::numeric>(exponent) || exponent.info(GiNaC::info_flags::positive)) return std::nullopt;
  if (!e.op(0).subs(values).is_zero()) return std::nullopt;
  std::ostringstream problem;
  if (exponent.is_zero()) {
    problem << "0^0 is undefined ('" << e.op(0) << "' is 0)";
  } else {
    problem << "division by zero ('" << e.op(0) << "' is 0)";
  }
  return problem.str();
}

// GiNaC's message about the lifted text, with each stand-in's name put back as the token it replaced.
std::string in_original_tokens(std::string message, const LiftedText& lifted) {
  for (std::size_t at = message.find(kTokenPrefix); at != std::string::npos; at = message.find(kTokenPrefix, at)) {
    std::size_t end = at + kTokenPrefix.size();
    while (end < message.size() && is_digit(message[end])) ++end;
    const auto stand_in = lifted.symbols.find(message.substr(at, end - at));
    if (stand_in == lifted.symbols.end()) {
      at = end;
      continue;
    }
    std::ostringstream token;
    token << stand_in->second;
    message.replace(at, end - at, token.str());
    at += token.str().size();
  }
  return message;
}
}  // namespace

std::optional<std::string> find_zero_divisor(const std::string& text, const GiNaC::symtab& table) {
  if (text.find('/') == std::string::npos && text.find('^') == std::string::npos) return std::nullopt;
  const LiftedText lifted = lift(text, table);
  GiNaC::ex structure;
  try {
    GiNaC::parser reader(lifted.symbols, /*strict=*/false);
    structure = reader(lifted.text);
  } catch (const std::exception& e) {
    // Text that does not read: GiNaC's parser proper would evaluate as far as the error, and a
    // zero divisor before it would leak as above, so the error is reported from here.
    return in_original_tokens(e.what(), lifted);
  }
  return first_zero_divisor(structure, lifted.values);
}

}  // namespace bipedgen
