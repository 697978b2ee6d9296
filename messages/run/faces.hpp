#pragma once
// The six faces of the box [0, domain.size], as every table of a scene names them.
#include <array>
#include <optional>
#include <string>

namespace porefrac::scene {

inline constexpr int kFaces = 6;
// Index of a face: 2 * axis + (0 low, 1 high).
inline constexpr std::array<const char*, kFaces> kFaceNames = {"x_low",  "x_high", "y_low",
                                                               "y_high", "z_low",  "z_high"};
inline constexpr const char* kFaceList = "x_low, x_high, y_low, y_high, z_low, z_high";

inline std::optional<int> face_index(const std::string& name) {
  for (int i = 0; i < kFaces; ++i)
    if (name == kFaceNames[i]) return i;
  return std::nullopt;
}

}  // namespace porefrac::scene
