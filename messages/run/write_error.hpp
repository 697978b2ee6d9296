#pragma once
// The error of an output that could not be written (a full disk, say), one line naming the
// file and the system's reason: "cannot write PATH: No space left on device".
#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <string>

namespace porefrac::io {

// err: the errno the failure left (0: no system reason known).
inline std::runtime_error write_error(const std::string& what, int err = errno) {
  return std::runtime_error("cannot write " + what +
                            (err != 0 ? std::string(": ") + std::strerror(err) : std::string()));
}

}  // namespace porefrac::io
