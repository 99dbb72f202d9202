// Scenario files: any bytes as scenarios/fuzz.yaml (beside the shipped rigs, so that `rig: ../rigs/sim.yaml`
// resolves) either load or are refused with a ConfigError naming file, line and key. A scenario that loads writes
// back (the run folder's scenario.yaml) to YAML that loads again and writes the same text.

#include "fuzz_support.hpp"
#include "gazelab/scenario/scenario.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size) {
  using namespace gazelab;
  fuzz::link("rigs", data_dir() / "rigs");
  const auto file = fuzz::write_input("scenarios/fuzz.yaml", data, size);
  Scenario s;
  if (!fuzz::only_config_errors([&] { s = load_scenario(file); }, "load_scenario")) return 0;
  fuzz::writes_back(
      to_yaml(s), "scenarios/back.yaml", [](const auto& f) { return load_scenario(f); },
      [](const Scenario& x) { return to_yaml(x); }, "scenario");
  return 0;
}
