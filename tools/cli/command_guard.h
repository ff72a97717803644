#pragma once

#include <functional>
#include <string_view>

namespace wmr {

/// Runs a subcommand's body and turns an exception escaping it into the one-line
/// message and exit code of the interface contract: bad input (InputError) or an
/// unwritable output (OutputError) print "wmrsim: error: ..." and give 2; anything
/// else prints "wmrsim: internal error: ..." and gives 4. Otherwise returns the
/// body's exit code.
int guarded_exit_code(const std::function<int()>& body);

/// Prints "wmrsim: error: MESSAGE" on stderr as one bounded line (message_line: control
/// characters escaped), whatever bytes of a file the message quotes.
void print_error(std::string_view message);

}  // namespace wmr
