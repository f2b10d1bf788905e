#include "bipedgen/printed_formulas.hpp"

#include <yaml-cpp/yaml.h>

#include <cctype>
#include <set>

#include "bipedgen/common/input_error.hpp"
#include "bipedgen/common/yaml_reader.hpp"
#include "bipedgen/expression_parser.hpp"

namespace bipedgen {
namespace {

class PrintedReader : YamlReader {
 public:
  PrintedReader(std::string file, const RobotDescription& robot) : YamlReader(std::move(file)), robot_(robot) {}

  PrintedPaper read(const YAML::Node& root) {
    PrintedPaper paper{file(), root["source"] ? root["source"].as<std::string>() : "", {}};
    const YAML::Node groups = required(root, "groups", "");
    for (const auto& kv : groups) paper.groups.push_back(group(kv.first.as<std::string>(), kv.second));
    return paper;
  }

 private:
  PrintedGroup group(const std::string& name, const YAML::Node& n) {
    const std::string key = "groups." + name;
    PrintedGroup g;
    g.name = name;
    g.model = required(n, "model", key).as<std::string>();
    try {
      (void)robot_.model(g.model);  // only its existence is checked here
    } catch (const std::out_of_range&) {
      fail(key + ".model", n["model"], "the model file has no model '" + g.model + "'");
    }
    g.table = robot_.symbols();
    paper_only_.clear();
    if (n["paper_only_symbols"]) {  // names printed in the paper that are no model symbol (a misprint such as L1)
      for (const YAML::Node& s : n["paper_only_symbols"]) paper_only_.insert(s.as<std::string>());
    }
    if (n["symbols"]) {
      for (const auto& kv : n["symbols"]) {
        const auto paper = kv.first.as<std::string>(), model = kv.second.as<std::string>();
        const GiNaC::symtab all = robot_.symbols();
        if (!all.contains(model)) fail(join(join(key, "symbols"), paper), kv.second, "'" + model + "' is not a model symbol");
        g.table[paper] = all.at(model);
        if (all.contains(model + "_dot")) g.table[paper + "_dot"] = all.at(model + "_dot");
      }
    }
    if (n["coefficients"]) {
      for (const auto& kv : n["coefficients"]) {  // symbols first: formulas may use any of them
        const auto id = kv.first.as<std::string>();
        g.coefficients.push_back({id, kv.second.as<std::string>(), GiNaC::symbol(id), 0});
      }
      for (PrintedCoefficient& c : g.coefficients) {
        c.definition = parse(g, c.text, key + ".coefficients." + c.id, n["coefficients"][c.id]);
      }
      for (const PrintedCoefficient& c : g.coefficients) g.table[c.id] = c.symbol;
    }
    if (n["coefficients_judged_in"]) {
      for (const YAML::Node& id : n["coefficients_judged_in"]) g.judged_in.push_back(id.as<std::string>());
    }
    for (const auto& kv : required(n, "formulas", key)) {
      g.formulas.push_back(formula(g, kv.first.as<std::string>(), kv.second, key + ".formulas." + kv.first.as<std::string>()));
    }
    return g;
  }

  GiNaC::ex parse(PrintedGroup& g, const std::string& text, const std::string& key, const YAML::Node& n) {
    std::vector<std::string> unknown;
    GiNaC::ex e = parse_expression_lenient(text, g.table, {file(), key, n.Mark().line + 1}, unknown);
    for (const std::string& name : unknown) {
      if (!paper_only_.contains(name)) {
        fail(key, n,
             "unknown name '" + name +
                 "': neither a model symbol, a coefficient nor one of the group's paper_only_symbols "
                 "(a transcription error; a name the paper prints that the model lacks is declared there)");
      }
    }
    g.unknown_symbols.insert(g.unknown_symbols.end(), unknown.begin(), unknown.end());
    return e;
  }

  PrintedFormula formula(PrintedGroup& g, const std::string& id, const YAML::Node& n, const std::string& key) {
    PrintedFormula f;
    f.id = id;
    f.quantity = required(n, "quantity", key).as<std::string>();
    if (n["matrix"]) {
      const YAML::Node rows = n["matrix"];
      f.value = GiNaC::matrix(rows.size(), rows[0].size());
      for (size_t i = 0; i < rows.size(); ++i) {
        if (rows[i].size() != rows[0].size()) fail(key + ".matrix", rows[i], "rows of different lengths");
        for (size_t j = 0; j < rows[i].size(); ++j) {
          const auto t = rows[i][j].as<std::string>();
          f.text += (j == 0 ? (i == 0 ? "[[" : "], [") : ", ") + t;
          f.value(i, j) = parse(g, t, key + ".matrix", rows[i][j]);
        }
      }
      f.text += "]]";
    } else if (n["vector"]) {
      const YAML::Node items = n["vector"];
      f.value = GiNaC::matrix(items.size(), 1);
      for (size_t i = 0; i < items.size(); ++i) {
        const auto t = items[i].as<std::string>();
        f.text += (i == 0 ? "[" : ", ") + t;
        f.value(i, 0) = parse(g, t, key + ".vector", items[i]);
      }
      f.text += "]";
    } else {
      f.text = required(n, "expr", key).as<std::string>();
      f.value = GiNaC::matrix(1, 1);
      const std::string with_placeholders = replace_sums(f, key, n["expr"]);
      for (const BodySum& s : f.sums) g.table[s.placeholder.get_name()] = s.placeholder;
      f.value(0, 0) = parse(g, with_placeholders, key + ".expr", n["expr"]);
      for (const BodySum& s : f.sums) g.table.erase(s.placeholder.get_name());
    }
    if (n["per_body"]) {
      for (const auto& kv : n["per_body"]) f.per_body.emplace_back(kv.first.as<std::string>(), kv.second.as<std::string>());
    }
    return f;
  }

  // sum(<body expression>) -> placeholder symbol S<k>
  std::string replace_sums(PrintedFormula& f, const std::string& key, const YAML::Node& n) {
    std::string out;
    const std::string& t = f.text;
    for (size_t i = 0; i < t.size();) {
      if (t.compare(i, 4, "sum(") == 0 && (i == 0 || std::isalnum(static_cast<unsigned char>(t[i - 1])) == 0)) {
        size_t depth = 1, j = i + 4;
        for (; j < t.size() && depth > 0; ++j) depth += t[j] == '(' ? 1 : t[j] == ')' ? -1 : 0;
        if (depth != 0) fail(key + ".expr", n, "unbalanced parentheses in sum(...)");
        const std::string name = "S" + std::to_string(f.sums.size() + 1);
        f.sums.push_back({GiNaC::symbol(name), t.substr(i + 4, j - i - 5)});
        out += name;
        i = j;
      } else {
        out += t[i++];
      }
    }
    return out;
  }

  const RobotDescription& robot_;
  std::set<std::string> paper_only_;  // of the group being read
};

}  // namespace

PrintedPaper parse_printed_formulas(const std::string& yaml_text, const std::string& name, const RobotDescription& robot) {
  return read_yaml(yaml_text, name, [&](const YAML::Node& root) { return PrintedReader(name, robot).read(root); });
}

PrintedPaper load_printed_formulas(const std::string& path, const RobotDescription& robot) {
  return parse_printed_formulas(read_text_file(path, "printed-formulas file"), path, robot);
}

}  // namespace bipedgen
