#pragma once
// dfsi::Error: every failure the user can act on carries what was wrong, where, and what to do.
#include <stdexcept>
#include <string>
#include <utility>

#include <fmt/format.h>

namespace dfsi {

class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Formats the message with fmt and throws dfsi::Error.
template <class... Args>
[[noreturn]] void fail(fmt::format_string<Args...> format, Args&&... args) {
  throw Error(fmt::format(format, std::forward<Args>(args)...));
}

}  // namespace dfsi
