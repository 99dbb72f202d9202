#pragma once
// The reference of the scenario format, generated from the registries' one description of each key: `gazelab
// schema` prints it, and docs/scenario-reference.md is the same text as Markdown (scripts/gen_reference.sh).

#include <string>
#include <vector>

namespace gazelab {

// `what`: empty (the scenario's keys and every component's), "scenario", or a component's name (democratic,
// partitioned, pendulum, hobby_servo, ...). Throws std::invalid_argument naming the choices for anything else.
std::string schema_reference(const std::string& what = {}, bool markdown = false);

// The keys of the reference that have no meaning written beside them ("scenario: key", "tracker democratic: key").
std::vector<std::string> undocumented_keys();

}  // namespace gazelab
