#include "coupling/version.hpp"

#include "coflume_commit.hpp"

namespace coflume {
std::string_view version() { return COFLUME_VERSION; }
std::string_view commit() { return COFLUME_COMMIT; }
}  // namespace coflume
