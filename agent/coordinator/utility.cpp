#include "agent/coordinator/utility.hpp"

namespace hamr::agent::coordinator {

double task_utility(double fitness, double cost) {
  // Written so that NaN on either side gives 0.
  return fitness > cost ? fitness - cost : 0.0;
}

}  // namespace hamr::agent::coordinator
