#pragma once
// The program's version (CMake's project version) and the git commit it was built from.

namespace gazelab {

const char* version();  // e.g. "0.1.0"
const char*
git_commit();  // the source tree's commit at build time (12 hex digits, "-dirty" with changes), or "unknown"

}  // namespace gazelab
