#include "sim/io/warning.h"

#include <cstdio>
#include <mutex>
#include <utility>

namespace wmr {
namespace {

std::mutex& handler_mutex() {
  static std::mutex mutex;
  return mutex;
}

WarningHandler& current_handler() {
  static WarningHandler handler;
  return handler;
}

}  // namespace

void warn(const std::string& text) {
  const std::lock_guard<std::mutex> lock(handler_mutex());
  if (const WarningHandler& handler = current_handler()) {
    handler(text);
  } else {
    std::fprintf(stderr, "wmrsim: warning: %s\n", text.c_str());
  }
}

WarningHandler set_warning_handler(WarningHandler handler) {
  const std::lock_guard<std::mutex> lock(handler_mutex());
  return std::exchange(current_handler(), std::move(handler));
}

}  // namespace wmr
