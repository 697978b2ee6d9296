#pragma once
// What a receiver accepts from the bus (messages/PROTOCOL.md, "Validation"). Every datagram is
// untrusted: its encoded layout is checked against these limits and against its own size
// before it is decoded, so no allocation is ever made from a count that has not been checked.
#include <cstdint>

namespace porefrac::transport {

struct WireLimits {
  // A whole encoded message, fingerprint included (liblcm itself drops messages above 256 MiB).
  std::int64_t max_message_bytes = std::int64_t{64} << 20;
  // Particles in one message: shapes_t, kinematics_t, hydro_t `n`.
  std::int32_t max_particles = 1 << 20;
  // Polyhedral core vertices of all particles together: shapes_t `total_vertices`.
  std::int32_t max_vertices = 1 << 22;
  // Face list of all particles together: shapes_t `face_data_size`.
  std::int32_t max_face_data = 1 << 24;
  // Bonds in one message: bonds_t `n`, kinematics_t `n_broken`, failure_t `n` (events).
  std::int32_t max_bonds = 1 << 22;
  // Flow-channel pieces: bonds_t `n_pieces`.
  std::int32_t max_channel_pieces = 1 << 23;
  // Effects a solver announces: hello_t `n_effects`.
  std::int32_t max_effects = 64;
  // Any string, its trailing NUL included (LCM's encoded length).
  std::int32_t max_string_bytes = 4096;
};

}  // namespace porefrac::transport
