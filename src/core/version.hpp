#pragma once

namespace hlpm {

// The version of hlpm (the project's version in CMakeLists.txt), as written in summary.json,
// the snapshots and `hlpm --version`.
const char* hlpm_version();

}  // namespace hlpm
