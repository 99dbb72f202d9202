#include "gazelab/core/joint.hpp"

namespace gazelab {

const char* mode_name(CommandMode mode) {
  switch (mode) {
    case CommandMode::position:
      return "position";
    case CommandMode::velocity:
      return "velocity";
    case CommandMode::position_speed:
      return "position_speed";
  }
  return "unknown";
}

}  // namespace gazelab
