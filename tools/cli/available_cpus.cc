#include "tools/cli/available_cpus.h"

#include <sched.h>

#include <algorithm>

namespace wmr {

int available_cpus() {
  cpu_set_t set;
  if (sched_getaffinity(0, sizeof set, &set) == 0) return std::max(1, CPU_COUNT(&set));
  return 1;
}

}  // namespace wmr
