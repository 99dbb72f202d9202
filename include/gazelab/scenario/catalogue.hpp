#pragma once
// What a user can run, for `gazelab list`: the heads and scenarios of the working tree and the installed data, and a
// head's joints. Each lookup starts from `near` (the working folder): its working tree first, then the installed data.

#include <filesystem>
#include <string>

namespace gazelab {

// Every head (models/heads/NAME/head.yaml) with its joints, cameras and folder; a name found in the working tree
// hides the installed one.
std::string describe_heads(const std::filesystem::path& near);

// Every scenario (scenarios/*.yaml) with its head, duration and the first line of its leading comment.
std::string describe_scenarios(const std::filesystem::path& near);

// One head's joints: part, axis, range, command modes, actuator model, and its cameras.
std::string describe_joints(const std::string& head, const std::filesystem::path& near);

}  // namespace gazelab
