#pragma once
// Channel names of the porefrac protocol (see messages/PROTOCOL.md).
#include <string>

namespace porefrac::transport::channel {
inline const std::string kStep = "PF_STEP";
inline const std::string kAbort = "PF_ABORT";
inline const std::string kShapes = "PF_SHAPES";
inline const std::string kBonds = "PF_BONDS";
inline const std::string kKinematics = "PF_KINEMATICS";
inline const std::string kHydro = "PF_HYDRO";
inline const std::string kFailure = "PF_FAILURE";
inline const std::string kResend = "PF_RESEND";
inline std::string hello(const std::string& role) {
  return "PF_HELLO_" + role;
}
inline std::string done(const std::string& role) {
  return "PF_DONE_" + role;
}
inline std::string heartbeat(const std::string& role) {
  return "PF_HEARTBEAT_" + role;
}
// Key used for messages sent once per run (hello, shapes) instead of a step.
constexpr long long kOnce = -1;
}  // namespace porefrac::transport::channel
