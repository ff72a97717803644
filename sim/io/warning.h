#pragma once

#include <functional>
#include <string>

namespace wmr {

/// Where the simulator's warnings go: one line each, naming the file, link or joint and
/// the value. By default "wmrsim: warning: TEXT" on stderr.
using WarningHandler = std::function<void(const std::string& text)>;

/// Reports `text` (one line, no trailing newline) to the current handler. Thread-safe.
void warn(const std::string& text);

/// Makes `handler` receive every warning from now on (null: back to stderr); returns the
/// one it replaces. Thread-safe.
WarningHandler set_warning_handler(WarningHandler handler);

}  // namespace wmr
