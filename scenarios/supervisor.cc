#include "scenarios/supervisor.h"

namespace faultbench::scenarios {

Supervisor::~Supervisor() = default;

}  // namespace faultbench::scenarios
