#include "diagnosis/diagnoser.h"

namespace faultbench::diagnosis {

Diagnoser::~Diagnoser() = default;

}  // namespace faultbench::diagnosis
