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
  const std::string text = to_yaml(s);
  const auto back =
      fuzz::write_input("scenarios/back.yaml", reinterpret_cast<const std::uint8_t*>(text.data()), text.size());
  try {
    fuzz::check(to_yaml(load_scenario(back)) == text, "a loaded scenario does not write back to itself:\n" + text);
  } catch (const std::exception& e) {
    fuzz::finding(std::string("a loaded scenario, written back, does not load: ") + e.what() + "\n" + text);
  }
  return 0;
}
