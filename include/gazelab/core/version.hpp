#pragma once
// The program's version (CMake's project version) and the git commit it was built from.

namespace gazelab {

const char* version();     // e.g. "0.1.0"
const char* git_commit();  // `git describe --always --dirty` of the source tree at build time, or "unknown"

}  // namespace gazelab
