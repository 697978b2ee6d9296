#include "dormant.hpp"

#include <array>

namespace porefrac::lbm {
namespace {

// Whether slot s's cell is wholly inside one static solid.
bool solid_core(const Coverage& cov, std::int32_t s) {
  if (s < 0) return false;
  int positive = 0;
  bool core = false;
  for (std::uint32_t l = cov.begin[s]; l < cov.begin[s + 1]; ++l) {
    const Link& link = cov.links[l];
    if (link.gamma == 0.0) continue;
    ++positive;
    core = link.gamma == 1.0 && link.particle < 0;
  }
  return positive == 1 && core;
}

// The cell one step along e_q from (i, j, k), across periodic faces; false if it lies beyond
// another face.
template <class T>
bool neighbour(const Grid<T>& g, const Dormancy& d, std::array<int, 3> c, int q, std::size_t& out) {
  const int n[3] = {g.nx, g.ny, g.nz};
  for (int a = 0; a < 3; ++a) {
    c[a] += kE[q][a];
    if (c[a] >= 0 && c[a] < n[a]) continue;
    if (!d.wrap[a]) return false;
    c[a] = (c[a] + n[a]) % n[a];
  }
  out = g.index(c[0], c[1], c[2]);
  return true;
}

// Whether the cell may sleep: it and its 14 neighbours are solid cores.
template <class T>
bool may_sleep(const Grid<T>& g, const Dormancy& d, const Coverage& cov, std::size_t cell) {
  if (!cov.solid_core[cell]) return false;
  const std::array<int, 3> c = g.coords(cell);
  for (int q = 1; q < kQ; ++q) {
    std::size_t m;
    if (!neighbour(g, d, c, q, m) || !cov.solid_core[m]) return false;
  }
  return true;
}

// A cell falls asleep: symmetric populations in both copies, its moving links' loads 0.
template <class T>
void fall_asleep(Grid<T>& g, const Coverage& cov, std::vector<LinkLoad>& loads, std::size_t cell) {
  for (int q = 1; q < kQ; ++q) {
    const int o = kOpp[q];
    if (o < q) continue;
    const T mean = (g.f[q * g.cells + cell] + g.f[o * g.cells + cell]) / T(2);
    g.f[q * g.cells + cell] = g.f[o * g.cells + cell] = mean;
  }
  for (int q = 0; q < kQ; ++q) g.next[q * g.cells + cell] = g.f[q * g.cells + cell];
  const std::int32_t s = cov.slot[cell];
  for (std::uint32_t l = cov.begin[s]; l < cov.begin[s + 1]; ++l)
    if (cov.links[l].particle >= 0) loads[cov.load_of[l]] = LinkLoad{};
}

// Whether the cache line of cells from `line` (a multiple of Grid::kLead) sleeps: all its cells
// may. Whole lines sleep, so that every instruction set skips the same cells and a vector is
// either updated or not.
template <class T>
bool line_may_sleep(const Grid<T>& g, const Dormancy& d, const Coverage& cov, std::size_t line) {
  for (std::size_t c = line; c < line + Grid<T>::kLead; ++c)
    if (!may_sleep(g, d, cov, c)) return false;
  return true;
}

// Sets a line's cells to sleep or wake.
template <class T>
void set_line(Grid<T>& g, Coverage& cov, std::vector<LinkLoad>& loads, std::size_t line,
              bool sleep) {
  for (std::size_t c = line; c < line + Grid<T>::kLead; ++c) {
    if (sleep && !cov.asleep[c]) fall_asleep(g, cov, loads, c);
    cov.asleep[c] = sleep;
  }
}

}  // namespace

template <class T>
std::size_t update_asleep(Grid<T>& g, const Dormancy& d, Coverage& cov,
                          std::vector<LinkLoad>& loads, bool anew) {
  if (d.which == SolidInteriors::kUpdate || !cov.static_cores) {  // nothing can sleep
    cov.asleep.clear();
    cov.solid_core.clear();
    return cov.asleep_count = 0;
  }
  constexpr std::size_t kLead = Grid<T>::kLead;
  loads.resize(cov.load_begin.empty() ? 0 : cov.load_begin.back());
  if (anew || cov.merged || cov.asleep.size() != g.cells || cov.solid_core.size() != g.cells) {
    cov.solid_core.assign(g.cells, 0);
    cov.asleep.assign(g.cells, 0);
    const long n = static_cast<long>(cov.slot_cells.size());
#pragma omp parallel for schedule(static)
    for (long s = 0; s < n; ++s)
      cov.solid_core[cov.slot_cells[s]] = solid_core(cov, static_cast<std::int32_t>(s));
    const long lines = static_cast<long>(g.cells / kLead);
    std::size_t count = 0;
#pragma omp parallel for schedule(static) reduction(+ : count)
    for (long l = 0; l < lines; ++l) {
      const std::size_t line = static_cast<std::size_t>(l) * kLead;
      if (!cov.solid_core[line] || !line_may_sleep(g, d, cov, line)) continue;
      set_line(g, cov, loads, line, true);
      count += kLead;
    }
    return cov.asleep_count = count;
  }
  // Only the cells whose gammas changed class can change from or to a core, and only the lines
  // of the cores that did and of their neighbours can change from or to sleeping.
  thread_local std::vector<std::size_t> near;
  near.clear();
  for (const auto& changes : cov.gamma_class_changes)
    for (const std::size_t cell : changes) {
      const std::uint8_t core = solid_core(cov, cov.slot[cell]);
      if (core == cov.solid_core[cell]) continue;
      cov.solid_core[cell] = core;
      near.push_back(cell / kLead * kLead);
      const std::array<int, 3> c = g.coords(cell);
      for (int q = 1; q < kQ; ++q)
        if (std::size_t m; neighbour(g, d, c, q, m)) near.push_back(m / kLead * kLead);
    }
  for (const std::size_t line : near) {
    const bool sleep = line_may_sleep(g, d, cov, line);
    if (sleep == (cov.asleep[line] != 0)) continue;
    set_line(g, cov, loads, line, sleep);
    cov.asleep_count = sleep ? cov.asleep_count + kLead : cov.asleep_count - kLead;
  }
  return cov.asleep_count;
}

template std::size_t update_asleep(Grid<float>&, const Dormancy&, Coverage&, std::vector<LinkLoad>&,
                                   bool);
template std::size_t update_asleep(Grid<double>&, const Dormancy&, Coverage&,
                                   std::vector<LinkLoad>&, bool);

}  // namespace porefrac::lbm
