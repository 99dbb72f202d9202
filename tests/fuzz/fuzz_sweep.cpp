// Sweep files: any bytes as sweeps/fuzz.yaml (beside the shipped scenarios and rigs) either load or are refused with
// a ConfigError naming file, line and key. Only the first point's scenario is loaded (as a task does): a sweep of
// many points would spend the budget loading the same scenario again.

#include "fuzz_support.hpp"
#include "gazelab/batch/sweep.hpp"
#include "gazelab/scenario/scenario.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size) {
  using namespace gazelab;
  fuzz::link("rigs", data_dir() / "rigs");
  fuzz::link("scenarios", data_dir() / "scenarios");
  const auto file = fuzz::write_input("sweeps/fuzz.yaml", data, size);
  fuzz::only_config_errors([&] { load_sweep(file, false); }, "load_sweep");
  return 0;
}
