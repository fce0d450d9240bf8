#pragma once
#include <string_view>

namespace coflume {
// The CoFlume version recorded in every run manifest and in the controller FMU.
std::string_view version();
// The git commit the build came from: a short hash, with "-dirty" when the working tree differed
// from it at build time; "unknown" when built outside a git checkout.
std::string_view commit();
}  // namespace coflume
