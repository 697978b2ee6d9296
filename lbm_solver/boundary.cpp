#include "boundary.hpp"

#include <tuple>
#include <type_traits>

namespace porefrac::lbm {
namespace {

const FaceCondition& condition_at(const BoundarySetup& s, int face, const int cell[3]) {
  const int axis = face / 2;
  int t[2], n = 0;
  for (int a = 0; a < 3; ++a)
    if (a != axis) t[n++] = cell[a];
  for (const FaceRegion& r : s.regions)
    if (r.face == face && t[0] >= r.lo[0] && t[0] < r.hi[0] && t[1] >= r.lo[1] && t[1] < r.hi[1])
      return r.condition;
  return s.faces[face];
}

}  // namespace

// Every population a ghost cell sends into the box is one link. Each face the link crosses
// adjusts where it reads from (periodic wraps, free slip mirrors); the strongest condition
// among those faces (kRank) builds it.
template <class T>
Boundaries::Boundaries(const Grid<T>& g, const BoundarySetup& setup) {
  const int n[3] = {g.nx, g.ny, g.nz};
  for (int k = -1; k <= g.nz; ++k)
    for (int j = -1; j <= g.ny; ++j)
      for (int i = -1; i <= g.nx; ++i) {
        if (g.interior(i, j, k)) continue;
        for (int q = 1; q < kQ; ++q) {
          LinkGeometry l{{i, j, k},
                         {i + kE[q][0], j + kE[q][1], k + kE[q][2]},
                         {n[0], n[1], n[2]},
                         q,
                         {i, j, k},
                         {i, j, k},
                         {kE[q][0], kE[q][1], kE[q][2]}};
          if (!g.interior(l.x[0], l.x[1], l.x[2])) continue;
          const FaceCondition* strongest = nullptr;
          for (int a = 0; a < 3; ++a) {
            if (l.ghost[a] >= 0 && l.ghost[a] < n[a]) continue;
            const FaceCondition& c = condition_at(setup, 2 * a + (l.ghost[a] >= n[a]), l.x);
            std::visit([&](const auto& cond) { cond.cross(a, l); }, c);
            if (!strongest || rank(c) > rank(*strongest)) strongest = &c;
          }
          std::visit(
              [&](const auto& cond) { links_[strongest->index()].push_back(cond.link(g, l)); },
              *strongest);
        }
      }
  const bool small = kQ * g.cells <= UINT32_MAX;
  registry::for_each<Conditions>([&]<class C, std::size_t I>() {
    if constexpr (requires { C::kCopy; }) {
      if (!small) return;
      for (const GhostLink& l : links_[I])
        copies_[I].push_back(
            {static_cast<std::uint32_t>(l.dst), static_cast<std::uint32_t>(l.src)});
      links_[I] = {};
    }
  });
}

// Links are independent (see boundary/condition.hpp), so threads share them; below kSerial
// links the threads would cost more than they save.
template <class T>
void Boundaries::apply(Grid<T>& g, double ramp) const {
  constexpr std::size_t kSerial = 4096;
  registry::for_each<Conditions>([&]<class C, std::size_t I>() {
    if (const std::vector<CopyLink>& copies = copies_[I]; !copies.empty()) {
      T* f = g.f.data();
      const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(copies.size());
#pragma omp parallel for schedule(static) if (copies.size() > kSerial)
      for (std::ptrdiff_t i = 0; i < n; ++i) f[copies[i].dst] = f[copies[i].src];
      return;
    }
    const std::vector<GhostLink>& links = links_[I];
    const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(links.size());
    bool ramps = false;
    if constexpr (requires { C::ramped(0.0, 0.0); }) ramps = ramp < 1.0;
    // Link i, its value ramped where the condition ramps (a copy only then).
    auto one = [&](std::ptrdiff_t i, auto&... cache) {
      if constexpr (requires { C::ramped(0.0, 0.0); })
        if (ramps) {
          GhostLink l = links[i];
          l.value = C::ramped(l.value, ramp);
          C::apply(g, l, cache...);
          return;
        }
      C::apply(g, links[i], cache...);
    };
    if constexpr (requires { typename C::Cache; }) {
      // A ghost cell's links come one after another and read the same interior cell: each
      // thread keeps that cell's moments over its run of links (reset for every fill).
#pragma omp parallel if (links.size() > kSerial)
      {
        typename C::Cache cache;
#pragma omp for schedule(static)
        for (std::ptrdiff_t i = 0; i < n; ++i) one(i, cache);
      }
    } else {
#pragma omp parallel for schedule(static) if (links.size() > kSerial)
      for (std::ptrdiff_t i = 0; i < n; ++i) one(i);
    }
  });
}

static_assert(std::is_same_v<std::tuple_element_t<0, Conditions>, Wall>,
              "wall_links() reads links_[0]");

std::size_t Boundaries::links() const {
  std::size_t n = 0;
  for (const auto& l : links_) n += l.size();
  for (const auto& l : copies_) n += l.size();
  return n;
}

template Boundaries::Boundaries(const Grid<float>&, const BoundarySetup&);
template Boundaries::Boundaries(const Grid<double>&, const BoundarySetup&);
template void Boundaries::apply(Grid<float>&, double) const;
template void Boundaries::apply(Grid<double>&, double) const;

}  // namespace porefrac::lbm
