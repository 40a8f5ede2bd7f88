#include "common/publish_effort.hpp"

namespace ganglion::components {

UpdateStatus publish_effort(Component& owner, Output<JointEffort>& effort) noexcept {
  if (!effort.value().tau.allFinite()) return owner.fail("computed effort is not finite");
  effort.commit();
  return UpdateStatus::kOk;
}

}  // namespace ganglion::components
