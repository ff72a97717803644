#pragma once

namespace wmr {

/// The CPUs this process may run on (its affinity mask; at least 1): the default number of
/// parallel workers of sweep and check.
int available_cpus();

}  // namespace wmr
