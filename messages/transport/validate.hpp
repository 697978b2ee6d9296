#pragma once
// Checks on received messages, in two stages (messages/PROTOCOL.md, "Validation"):
//  - check_encoding<T>() walks the raw bytes of a datagram before anything is decoded: size,
//    fingerprint, every count and string length against the bytes left and the WireLimits;
//  - validate() checks the decoded message: consistent sizes and finite numbers.
// Each returns an empty string when the message is acceptable, else the reason.
#include <cstddef>
#include <exception>
#include <string>

#include "porefrac/bonds_t.hpp"
#include "porefrac/done_t.hpp"
#include "porefrac/failure_t.hpp"
#include "porefrac/heartbeat_t.hpp"
#include "porefrac/hello_t.hpp"
#include "porefrac/hydro_t.hpp"
#include "porefrac/kinematics_t.hpp"
#include "porefrac/resend_t.hpp"
#include "porefrac/shapes_t.hpp"
#include "porefrac/step_t.hpp"
#include "transport/limits.hpp"

namespace porefrac::transport {

// The encoded layout of a T (LCM: 8-byte fingerprint, then the fields big-endian; a string is an
// int32 length that counts its trailing NUL, then the bytes; an array's length is an earlier
// int32 field) fits exactly in `size` bytes, with every count in 0..its limit and every string
// of length 1..max_string_bytes ending in its only NUL. Only then may T::decode() run.
template <class T>
std::string check_encoding(const void* data, std::size_t size, const WireLimits& limits = {});
template <>
std::string check_encoding<porefrac::hello_t>(const void*, std::size_t, const WireLimits&);
template <>
std::string check_encoding<porefrac::heartbeat_t>(const void*, std::size_t, const WireLimits&);
template <>
std::string check_encoding<porefrac::step_t>(const void*, std::size_t, const WireLimits&);
template <>
std::string check_encoding<porefrac::shapes_t>(const void*, std::size_t, const WireLimits&);
template <>
std::string check_encoding<porefrac::bonds_t>(const void*, std::size_t, const WireLimits&);
template <>
std::string check_encoding<porefrac::kinematics_t>(const void*, std::size_t, const WireLimits&);
template <>
std::string check_encoding<porefrac::hydro_t>(const void*, std::size_t, const WireLimits&);
template <>
std::string check_encoding<porefrac::done_t>(const void*, std::size_t, const WireLimits&);
template <>
std::string check_encoding<porefrac::failure_t>(const void*, std::size_t, const WireLimits&);
template <>
std::string check_encoding<porefrac::resend_t>(const void*, std::size_t, const WireLimits&);

// Decodes bytes that passed check_encoding<T>(); anything the generated decoder reports or
// throws becomes the reason (empty: decoded, every byte used).
template <class T>
std::string decode_checked(T& msg, const void* data, std::size_t size) {
  int used = -1;
  try {
    used = msg.decode(data, 0, static_cast<int>(size));
  } catch (const std::exception& e) {
    return std::string("decoder threw: ") + e.what();
  } catch (...) {
    return "decoder threw";
  }
  if (used < 0) return "failed to decode";
  if (static_cast<std::size_t>(used) != size) return "decoded size disagrees with the datagram";
  return "";
}

// Validation steps 1-4 of PROTOCOL.md for an untrusted datagram: its layout against its size
// and the limits, then decoding. Empty: msg holds it (its run id and contents still unchecked).
template <class T>
std::string decode_untrusted(T& msg, const void* data, std::size_t size,
                             const WireLimits& limits = {}) {
  if (auto why = check_encoding<T>(data, size, limits); !why.empty()) return why;
  return decode_checked(msg, data, size);
}

std::string validate(const porefrac::hello_t& m);
std::string validate(const porefrac::heartbeat_t& m);
std::string validate(const porefrac::step_t& m);
std::string validate(const porefrac::shapes_t& m);
std::string validate(const porefrac::bonds_t& m);
std::string validate(const porefrac::kinematics_t& m);
std::string validate(const porefrac::hydro_t& m);
std::string validate(const porefrac::done_t& m);
std::string validate(const porefrac::failure_t& m);
std::string validate(const porefrac::resend_t& m);

}  // namespace porefrac::transport
