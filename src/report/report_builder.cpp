#include "gazelab/report/report_builder.hpp"

#include <cstdlib>
#include <stdexcept>

#include "gazelab/core/process.hpp"

namespace gazelab {

std::string report_python() {
  const char* env = std::getenv("GAZELAB_PYTHON");
  return env && *env ? env : "/usr/bin/python3";
}

std::vector<std::string> build_report(const std::filesystem::path& script,
                                      const std::vector<std::filesystem::path>& runs,
                                      const std::optional<std::filesystem::path>& out, bool metrics_only) {
  if (!std::filesystem::is_regular_file(script))
    throw std::runtime_error("report script not found: " + script.string());
  const std::string python = report_python();
  ProcessSpec spec;
  spec.argv = {python, script.string()};
  if (out) {
    spec.argv.push_back("--out");
    spec.argv.push_back(out->string());
  }
  if (metrics_only) spec.argv.push_back("--metrics-only");
  for (const auto& r : runs) spec.argv.push_back(r.string());

  // The script's output (the report's path, or its error) is captured, not mixed into gazelab's own.
  std::string output;
  int status = 0;
  try {
    status = run_process(spec, &output);
  } catch (const std::runtime_error&) {
    throw std::runtime_error("cannot run " + python + " for the report");
  }
  if (status != 0) {
    while (!output.empty() && output.back() == '\n') output.pop_back();
    const auto last = output.rfind('\n');
    throw std::runtime_error("report failed: " + (last == std::string::npos ? output : output.substr(last + 1)));
  }
  // The last line is the report's path; the lines before it are warnings.
  std::vector<std::string> warnings;
  for (size_t at = 0, end; (end = output.find('\n', at)) != std::string::npos; at = end + 1)
    if (output.find('\n', end + 1) != std::string::npos) warnings.push_back(output.substr(at, end - at));
  return warnings;
}

}  // namespace gazelab
