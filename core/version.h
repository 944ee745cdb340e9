#pragma once
// The ivrl version (CMake's project version), stamped into checkpoints.

namespace ivrl {

inline constexpr const char* kVersion = IVRL_VERSION;

}  // namespace ivrl
