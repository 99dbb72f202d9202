// Rig files: any bytes as rigs/fuzz.yaml either load or are refused with a ConfigError; a rig that loads writes
// back (the run folder's rig.yaml) to YAML that loads again and writes the same text.

#include "fuzz_support.hpp"
#include "gazelab/scenario/rig.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size) {
  using namespace gazelab;
  const auto file = fuzz::write_input("rigs/fuzz.yaml", data, size);
  Rig rig;
  if (!fuzz::only_config_errors([&] { rig = load_rig(file); }, "load_rig")) return 0;
  fuzz::writes_back(
      to_yaml(rig), "rigs/back.yaml", [](const auto& f) { return load_rig(f); },
      [](const Rig& x) { return to_yaml(x); }, "rig");
  return 0;
}
