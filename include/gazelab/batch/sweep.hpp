#pragma once
// `gazelab sweep`: a base scenario run over the product of axes (scenario keys with lists or ranges, and seeds),
// one run folder per point, run as local processes or as a Slurm job array, aggregated into sweep.csv and a sweep
// report (scripts/report/sweep.py).
//
//   OUT/points.json        the plan: every point's index, name, values and --set overrides, and the followed keys
//   OUT/points/pNNN/       each point's run folder (complete once it holds metrics.json)
//   OUT/points/pNNN.log    its output
//   OUT/sweep.csv, OUT/sweep.html, OUT/sweep_report/   the aggregate
//   OUT/slurm/             the job scripts and their output (--slurm)

#include <atomic>
#include <filesystem>
#include <iosfwd>
#include <string>
#include <utility>
#include <vector>

namespace gazelab {

struct SweepPoint {
  int index = 0;
  std::string name;                                         // pNNN
  std::vector<std::pair<std::string, std::string>> values;  // axis key, value (YAML text), in axis order
};

struct Sweep {
  std::filesystem::path file;
  std::string name;
  std::filesystem::path scenario;
  std::vector<std::string> sets;  // fixed overrides (key=value) for every point
  std::vector<std::string> axes;  // in order; "seed" last when the sweep has seeds
  // Keys that follow an axis (follow: key: axis): at every point each takes the value its axis takes there.
  std::vector<std::pair<std::string, std::string>> follows;
  std::vector<std::string> figures;
  std::vector<SweepPoint> points;

  // The point's overrides: the fixed ones, then its axis values, then the keys that follow an axis.
  std::vector<std::string> overrides(const SweepPoint& p) const;
};

// Reads and checks a sweep file: every point's scenario must load (an error names the sweep file, the line and the
// axis or followed key), every figure must be one the report writes. Throws ConfigError. every_point = false loads the
// first point's scenario only (for the figures' head): what a task running one point of a checked sweep needs, so that
// N tasks do not each load N scenarios.
Sweep load_sweep(const std::filesystem::path& file, bool every_point = true);

struct SweepOptions {
  std::filesystem::path out;  // empty: runs/NAME
  int jobs = 1;
  bool slurm = false;
  std::string partition;  // --partition for sbatch
  std::string time;       // --time for sbatch
};

// Runs the points not yet complete (locally, or submits them to Slurm), then aggregates. 0: all complete (or
// submitted); 1: some point failed; 130: interrupted (the interrupted points are left incomplete, to rerun).
int run_sweep(const Sweep& sweep, const SweepOptions& options, std::ostream& out, const std::atomic<bool>* interrupt);

// Runs one point in this process (what each local process and each Slurm array task does). 0 when complete.
int run_sweep_point(const Sweep& sweep, const std::filesystem::path& out_dir, int index,
                    const std::atomic<bool>* interrupt);

// Aggregates whatever points have finished into sweep.csv and the sweep report. Returns the script's status.
int collect_sweep(const std::filesystem::path& out_dir);

// The sweep's folder: options.out, else runs/NAME.
std::filesystem::path sweep_dir(const Sweep& sweep, const SweepOptions& options);

}  // namespace gazelab
