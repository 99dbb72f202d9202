// Head descriptions: any bytes as a head.yaml in a folder that holds every shipped head's MJCF and URDF either load
// or are refused with a ConfigError naming file, line and key.

#include "fuzz_support.hpp"
#include "gazelab/scenario/head_file.hpp"
#include "gazelab/scenario/scenario.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size) {
  using namespace gazelab;
  namespace fs = std::filesystem;
  static const bool linked = [] {
    for (const auto& head : fs::directory_iterator(data_dir() / "models/heads"))
      for (const auto& f : fs::directory_iterator(head.path()))
        if (f.path().extension() == ".xml" || f.path().extension() == ".urdf")
          fuzz::link(fs::path("heads/fuzz") / f.path().filename(), f.path());
    return true;
  }();
  (void)linked;
  const auto file = fuzz::write_input("heads/fuzz/head.yaml", data, size);
  fuzz::only_config_errors([&] { load_head(file.parent_path().string()); }, "load_head");
  return 0;
}
