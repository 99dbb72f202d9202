#pragma once
// Reads a head's folder (models/heads/<name>/head.yaml with its MJCF and URDF) into a validated HeadSpec.

#include <filesystem>
#include <string>

#include "gazelab/core/head.hpp"

namespace gazelab {

// value: a head's name (models/heads/<name>/ in the data folder), a head folder, or its head.yaml. Refuses, with
// ConfigError naming file, line and key: a description naming a joint, camera or site the MJCF lacks, a joint
// without a position actuator, an unknown actuator model or a bad option of one, and MJCF and URDF limits that
// disagree.
HeadSpec load_head(const std::string& value, const std::filesystem::path& relative_to = {});

// Where load_head looks for a value's head.yaml.
std::filesystem::path head_description(const std::string& value, const std::filesystem::path& relative_to = {});

// The head as the run folder carries it (head.json): joints, cameras at their rendered size, fields of view.
std::string head_json(const HeadSpec& head, int width, int height, double fps);

}  // namespace gazelab
