#pragma once
// Dataset names of the output files, in one place: the writers and their XDMF companions read
// them from here (the output reference is the README's "Output" table).
namespace porefrac::io {

namespace particles {                         // particles.h5: T x P x 3 unless noted
inline constexpr const char* kTime = "time";  // T
inline constexpr const char* kPosition = "position";
inline constexpr const char* kVelocity = "velocity";
inline constexpr const char* kOmega = "omega";
inline constexpr const char* kHydroForce = "hydro_force";
inline constexpr const char* kHydroTorque = "hydro_torque";
inline constexpr const char* kOrientation = "orientation";  // T x P x 4 (w, x, y, z)
}  // namespace particles

namespace fluid {  // fluid_NNNNNN.h5: nz x ny x nx (x 3 for vectors)
inline constexpr const char* kPressure = "pressure";
inline constexpr const char* kVelocity = "velocity";
inline constexpr const char* kSolidFraction = "solid_fraction";
}  // namespace fluid

}  // namespace porefrac::io
