#include "gazelab/scenario/expectations.hpp"

#include <yaml-cpp/yaml.h>

#include <charconv>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "gazelab/scenario/scenario.hpp"
#include "gazelab/scenario/yaml_reader.hpp"

namespace gazelab {
namespace {

std::optional<double> number(const std::string& token) {
  double v = 0.0;
  const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), v);
  if (ec != std::errc() || end != token.data() + token.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

std::string shown(double v) {
  std::ostringstream s;
  s.precision(6);
  s << v;
  return s.str();
}

bool figure_like(const std::string& token) {
  return !token.empty() && !number(token) && token.find('=') == std::string::npos;
}

}  // namespace

std::string Expectation::bound() const {
  using enum Op;
  if (flag) return std::string("== ") + (*flag ? "true" : "false");
  switch (op) {
    case ge:
      return ">= " + shown(low);
    case gt:
      return "> " + shown(low);
    case le:
      return "<= " + shown(high);
    case lt:
      return "< " + shown(high);
    case eq:
      return "== " + shown(low);
    case between:
      return "between " + shown(low) + " and " + shown(high);
  }
  return "";
}

Expectation parse_expectation(const std::string& text) {
  std::istringstream in(text);
  std::vector<std::string> t;
  for (std::string w; in >> w;) t.push_back(w);
  Expectation e;
  e.text = text;
  const auto bound = [&](const std::string& token) {
    const auto v = number(token);
    if (!v) throw std::invalid_argument("'" + token + "' is not a number");
    return *v;
  };
  using enum Expectation::Op;
  if (t.size() == 3 && figure_like(t[0])) {
    e.figure = t[0];
    const std::string& op = t[1];
    if (op == "==" && (t[2] == "true" || t[2] == "false")) {
      e.op = eq;
      e.flag = t[2] == "true";
    } else if (op == ">=" || op == ">" || op == "==") {
      e.op = op == ">=" ? ge : op == ">" ? gt : eq;
      e.low = bound(t[2]);
    } else if (op == "<=" || op == "<") {
      e.op = op == "<=" ? le : lt;
      e.high = bound(t[2]);
    } else {
      throw std::invalid_argument("unknown comparison '" + op + "' (>=, >, <=, <, ==)");
    }
  } else if (t.size() == 5 && t[1] == "between" && t[3] == "and") {
    e.figure = t[0];
    e.op = between;
    e.low = bound(t[2]);
    e.high = bound(t[4]);
  } else if (t.size() == 5 && t[1] == "<=" && t[3] == "<=") {
    e.figure = t[2];
    e.op = between;
    e.low = bound(t[0]);
    e.high = bound(t[4]);
  } else {
    throw std::invalid_argument(
        "expected 'FIGURE >= NUMBER' (or >, <=, <, ==), 'FIGURE between A and B' or 'A <= FIGURE <= B'");
  }
  if (e.op == between && e.low > e.high) throw std::invalid_argument("the lower bound is above the upper");
  return e;
}

FigureCatalogue::FigureCatalogue(const std::filesystem::path& file) : file_(file) {
  const detail::YamlReader r(file);
  const YAML::Node root = r.load();
  r.allow(root, "", {"placeholders", "figures"});
  if (const YAML::Node p = root["placeholders"]) {
    if (!p.IsMap()) r.fail(p, "placeholders", "expected a mapping of name: [values]");
    for (auto it = p.begin(); it != p.end(); ++it) {
      const std::string name = r.key(it->first, "placeholders");
      if (!it->second.IsSequence()) r.fail(it->second, "placeholders." + name, "expected a list");
      std::vector<std::string> values;
      // A copy: it->second is a proxy's member, gone before a range-for over it would end (yaml-cpp 0.7).
      const YAML::Node list = it->second;
      for (const auto& v : list) values.push_back(r.scalar<std::string>(v, "placeholders." + name, "a word"));
      placeholders_.emplace_back("<" + name + ">", values);
    }
  }
  const YAML::Node f = root["figures"];
  if (!f || !f.IsMap()) r.fail(root, "figures", "expected a mapping of figure: meaning");
  for (auto it = f.begin(); it != f.end(); ++it) patterns_.push_back(r.key(it->first, "figures"));
}

const FigureCatalogue& FigureCatalogue::shipped() {
  static const FigureCatalogue c(data_dir() / "scripts/report/figures.yaml");
  return c;
}

std::vector<std::string> FigureCatalogue::expand(const HeadSpec& head) const {
  auto places = placeholders_;
  std::vector<std::string> cameras;
  for (const auto& cam : head.cameras) cameras.push_back(cam.log_prefix);
  places.emplace_back("<camera>", cameras);
  std::vector<std::string> out;
  for (const auto& pattern : patterns_) {
    std::vector<std::string> done{pattern};
    for (const auto& [word, values] : places) {
      std::vector<std::string> next;
      for (const auto& d : done) {
        const auto at = d.find(word);
        if (at == std::string::npos) {
          next.push_back(d);
          continue;
        }
        for (const auto& v : values) next.push_back(d.substr(0, at) + v + d.substr(at + word.size()));
      }
      done = std::move(next);
    }
    out.insert(out.end(), done.begin(), done.end());
  }
  return out;
}

bool FigureCatalogue::provides(const std::string& figure, const HeadSpec& head) const {
  for (const auto& f : expand(head))
    if (f == figure) return true;
  return false;
}

std::string FigureCatalogue::near(const std::string& figure, const HeadSpec& head) const {
  const std::string section = figure.substr(0, figure.find('.'));
  std::string list;
  int n = 0;
  for (const auto& f : expand(head))
    if (f.substr(0, f.find('.')) == section && n++ < 6) list += (list.empty() ? "" : ", ") + f;
  return list;
}

std::vector<Verdict> evaluate(const std::vector<Expectation>& expectations, const std::filesystem::path& metrics_json) {
  std::ifstream f(metrics_json);
  if (!f) throw std::runtime_error("cannot read " + metrics_json.string());
  nlohmann::json m;
  try {
    m = nlohmann::json::parse(f);
  } catch (const nlohmann::json::parse_error& e) {
    throw std::runtime_error(metrics_json.string() + " is not valid JSON: " + e.what());
  }
  std::vector<Verdict> out;
  for (const auto& e : expectations) {
    Verdict v{.expectation = &e, .value = "missing"};
    nlohmann::json count;  // a list's length (saccades.count)
    const nlohmann::json* node = &m;
    std::istringstream parts(e.figure);
    bool found = true;
    for (std::string part; std::getline(parts, part, '.');) {
      if (node->is_array() && part == "count" && parts.peek() == EOF) {
        count = node->size();
        node = &count;
      } else if (node->is_object() && node->contains(part)) {
        node = &(*node)[part];
      } else {
        found = false;
        break;
      }
    }
    if (found && node->is_null()) v.value = "null";
    if (found && node->is_boolean()) {
      v.value = node->get<bool>() ? "true" : "false";
      v.pass = e.flag && *e.flag == node->get<bool>();
    } else if (found && node->is_number()) {
      const double x = node->get<double>();
      v.value = shown(x);
      using enum Expectation::Op;
      if (!e.flag) {
        switch (e.op) {
          case ge:
            v.pass = x >= e.low;
            break;
          case gt:
            v.pass = x > e.low;
            break;
          case le:
            v.pass = x <= e.high;
            break;
          case lt:
            v.pass = x < e.high;
            break;
          case eq:
            v.pass = x == e.low;
            break;
          case between:
            v.pass = x >= e.low && x <= e.high;
            break;
        }
      }
    }
    out.push_back(v);
  }
  return out;
}

}  // namespace gazelab
