#pragma once
// What a scenario must show: `expect:` conditions on the figures of its run's metrics.json, checked against the
// catalogue of figures the report can write (scripts/report/figures.yaml) and evaluated after the run.
//
//   expect:
//     - tracking.precision_5px >= 0.95
//     - oscillation.gain between 0.9 and 1.1
//     - that: step_response.visual_error_px.settling_time <= 1.5
//       why: the paper's Fig. 6 settles in about 1 s

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "gazelab/core/head.hpp"

namespace gazelab {

struct Expectation {
  enum class Op { ge, le, gt, lt, eq, between };
  std::string text;    // the condition as written
  std::string figure;  // dotted path into metrics.json
  Op op = Op::ge;
  double low = 0.0;          // the bound (ge, gt, eq, between's lower)
  double high = 0.0;         // le, lt and between's upper
  std::optional<bool> flag;  // == true / == false
  std::string why;           // the bound's reason, when given
  int line = 0;              // in the scenario file

  // "between 0.9 and 1.1", ">= 0.95": the bound alone, for tables.
  std::string bound() const;
};

// Reads one condition ("FIGURE OP NUMBER", "FIGURE between A and B", "A <= FIGURE <= B", "FIGURE == true").
// Throws std::invalid_argument saying what is wrong with the text.
Expectation parse_expectation(const std::string& text);

// The figures a run's metrics.json can hold, with their meanings: scripts/report/figures.yaml.
class FigureCatalogue {
 public:
  static const FigureCatalogue& shipped();  // the data folder's
  explicit FigureCatalogue(const std::filesystem::path& file);
  // Whether a run of this head can hold the figure (<camera> stands for the head's cameras' log prefixes).
  bool provides(const std::string& figure, const HeadSpec& head) const;
  // Up to a few catalogued figures that share the figure's first part, for messages.
  std::string near(const std::string& figure, const HeadSpec& head) const;
  const std::filesystem::path& file() const { return file_; }

 private:
  std::vector<std::string> expand(const HeadSpec& head) const;
  std::filesystem::path file_;
  std::vector<std::pair<std::string, std::vector<std::string>>> placeholders_;
  std::vector<std::string> patterns_;
};

struct Verdict {
  const Expectation* expectation = nullptr;
  std::string value;  // as shown: the number, true/false, "missing" or "null"
  bool pass = false;
};

// Evaluates every expectation on a run's metrics.json. Throws std::runtime_error when the file cannot be read.
std::vector<Verdict> evaluate(const std::vector<Expectation>& expectations, const std::filesystem::path& metrics_json);

}  // namespace gazelab
