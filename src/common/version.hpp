// The version every output that must tell builds apart carries (`zgear --version`, batch's
// done markers: a new version re-runs a finished item).
#pragma once

namespace zg {
inline constexpr const char* kVersion = "0.1.2";
}  // namespace zg
