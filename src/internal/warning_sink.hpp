// Where the library's warnings go (set_warning_handler in include/splash/errors.hpp): the one path
// every warning takes, so that hosts can route them.
#ifndef SPLASH_INTERNAL_WARNING_SINK_HPP
#define SPLASH_INTERNAL_WARNING_SINK_HPP

#include <string>

namespace splash::detail {

/// `message` to the host's handler, or one line on stderr ("splash: warning: MESSAGE").
void emit_warning(const std::string& message);

}  // namespace splash::detail

#endif
