#pragma once
// When a loop runs in parallel. A parallel region costs a few microseconds to fork and join on
// an idle machine and far more when the cores are shared with the other processes of a run (one
// descheduled thread stalls the barrier for a time slice), so a loop goes parallel only when it
// holds enough serial work to pay for that: its item count times a measured cost per item (one
// thread, Release build, on the 2-core development machine) must reach kMinParallelWorkNs.
namespace porefrac::dem {

constexpr double kMinParallelWorkNs = 500e3;

// Serial cost per item of the parallel loops, ns (from callgrind counts and timings).
constexpr double kCoreUpdateNs = 60.0;       // world vertices, normals and boxes of one core
constexpr double kCandidateSearchNs = 70.0;  // one Verlet pair searched for candidate features
constexpr double kCandidateNs = 30.0;        // one candidate feature pair, per substep
constexpr double kBondNs = 40.0;             // one bond
constexpr double kIntegrateSphereNs = 30.0;  // one sphere
constexpr double kIntegrateCoreNs = 180.0;   // one spheropolyhedron
constexpr double kWallBodyNs = 30.0;         // one body against the walls

inline bool worth_parallel(double work_ns) {
  return work_ns >= kMinParallelWorkNs;
}
inline bool worth_parallel(long items, double ns_per_item) {
  return worth_parallel(static_cast<double>(items) * ns_per_item);
}

}  // namespace porefrac::dem
