// Rig files: any bytes as rigs/fuzz.yaml either load or are refused with a ConfigError; a rig that loads writes
// back (the run folder's rig.yaml) to YAML that loads again and writes the same text.

#include "fuzz_support.hpp"
#include "gazelab/scenario/rig.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size) {
  using namespace gazelab;
  const auto file = fuzz::write_input("rigs/fuzz.yaml", data, size);
  Rig rig;
  if (!fuzz::only_config_errors([&] { rig = load_rig(file); }, "load_rig")) return 0;
  const std::string text = to_yaml(rig);
  const auto back =
      fuzz::write_input("rigs/back.yaml", reinterpret_cast<const std::uint8_t*>(text.data()), text.size());
  try {
    fuzz::check(to_yaml(load_rig(back)) == text, "a loaded rig does not write back to itself:\n" + text);
  } catch (const std::exception& e) {
    fuzz::finding(std::string("a loaded rig, written back, does not load: ") + e.what() + "\n" + text);
  }
  return 0;
}
