#include "tools/cli/command_guard.h"

#include <cstdio>
#include <exception>

#include "sim/io/atomic_file.h"
#include "sim/io/input_error.h"
#include "sim/io/message_text.h"
#include "sim/run/run_status.h"
#include "sim/run/simulation.h"

namespace wmr {

void print_error(std::string_view message) {
  std::fprintf(stderr, "wmrsim: error: %s\n", message_line(message).c_str());
}

int guarded_exit_code(const std::function<int()>& body) {
  try {
    return body();
  } catch (const InputError& e) {
    for (const std::string& message : e.messages()) print_error(message);
    return kExitBadInput;
  } catch (const OutputError& e) {
    print_error(e.what());
    return kExitOutputFailed;
  } catch (const ControllerError& e) {
    print_error(e.what());
    return kExitInternalError;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "wmrsim: internal error: %s\n", message_line(e.what()).c_str());
    return kExitInternalError;
  }
}

}  // namespace wmr
