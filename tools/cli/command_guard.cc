#include "tools/cli/command_guard.h"

#include <cstdio>
#include <exception>

#include "sim/io/atomic_file.h"
#include "sim/io/input_error.h"
#include "sim/run/run_status.h"
#include "sim/run/simulation.h"

namespace wmr {

int guarded_exit_code(const std::function<int()>& body) {
  try {
    return body();
  } catch (const InputError& e) {
    std::fprintf(stderr, "wmrsim: error: %s\n", e.what());
    return kExitBadInput;
  } catch (const OutputError& e) {
    std::fprintf(stderr, "wmrsim: error: %s\n", e.what());
    return kExitOutputFailed;
  } catch (const ControllerError& e) {
    std::fprintf(stderr, "wmrsim: error: %s\n", e.what());
    return kExitInternalError;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "wmrsim: internal error: %s\n", e.what());
    return kExitInternalError;
  }
}

}  // namespace wmr
