#include "gazelab/core/joint.hpp"

#include <array>
#include <utility>

namespace gazelab {
namespace {
constexpr std::array<std::pair<JointRole, std::string_view>, 9> kNames{{
    {JointRole::neck_pan, "neck_pan"},
    {JointRole::neck_tilt, "neck_tilt"},
    {JointRole::left_eye_pan, "left_eye_pan"},
    {JointRole::left_eye_tilt, "left_eye_tilt"},
    {JointRole::right_eye_pan, "right_eye_pan"},
    {JointRole::right_eye_tilt, "right_eye_tilt"},
    {JointRole::jaw, "jaw"},
    {JointRole::eyebrow, "eyebrow"},
    {JointRole::smile, "smile"},
}};
}  // namespace

std::string_view role_name(JointRole role) {
  for (const auto& [r, name] : kNames) {
    if (r == role) return name;
  }
  return "unknown";
}

std::optional<JointRole> parse_role(std::string_view name) {
  for (const auto& [r, n] : kNames) {
    if (n == name) return r;
  }
  return std::nullopt;
}

}  // namespace gazelab
