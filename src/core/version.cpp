#include "core/version.hpp"

namespace hlpm {

const char* hlpm_version() { return HLPM_VERSION; }

}  // namespace hlpm
