#pragma once
// Counts a solid scene may ask for: checked before anything is sized from them.
namespace porefrac::dem {

inline constexpr double kMaxParticles = 1e6;  // particles of all tables, sample elements included

}  // namespace porefrac::dem
