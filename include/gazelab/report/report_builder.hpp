#pragma once
// Builds metrics.json, the pictures and report.html for run folders with scripts/report/report.py (matplotlib,
// Debian's /usr/bin/python3; $GAZELAB_PYTHON overrides).

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace gazelab {

// The Python that runs the report scripts: $GAZELAB_PYTHON, else Debian's /usr/bin/python3.
std::string report_python();

// One run: the report goes into the run folder. Several: overlaid into out. metrics_only: metrics.json alone, no
// pictures or page (what a sweep point needs). Throws std::runtime_error with the script's own message when it fails.
// Returns the script's warnings (what an incomplete run folder lacks), one a line.
std::vector<std::string> build_report(const std::filesystem::path& script,
                                      const std::vector<std::filesystem::path>& runs,
                                      const std::optional<std::filesystem::path>& out = std::nullopt,
                                      bool metrics_only = false);

}  // namespace gazelab
