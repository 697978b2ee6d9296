#include "contact/contact_law.hpp"

#include <algorithm>

namespace porefrac::dem {

Vec3 find_spring(const std::vector<Spring>& old, std::uint32_t key) {
  const auto it = std::lower_bound(old.begin(), old.end(), key,
                                   [](const Spring& s, std::uint32_t k) { return s.key < k; });
  return it != old.end() && it->key == key ? it->xi : Vec3::Zero();
}

void save_springs(io::StateWriter& out, const std::vector<std::vector<Spring>>& springs) {
  out.put(static_cast<std::uint64_t>(springs.size()));
  std::vector<std::uint32_t> keys;
  std::vector<Vec3> xi;
  for (const auto& list : springs) {
    keys.clear();
    xi.clear();
    for (const Spring& s : list) keys.push_back(s.key), xi.push_back(s.xi);
    out.put(keys);
    out.put(xi);
  }
}

void load_springs(io::StateReader& in, std::vector<std::vector<Spring>>& springs) {
  const std::uint64_t n = in.count(2 * sizeof(std::uint64_t));  // two counts per list at least
  std::vector<std::uint32_t> keys;
  std::vector<Vec3> xi;
  springs.clear();
  for (std::uint64_t p = 0; p < n; ++p) {
    in.get(keys);
    in.get(xi);
    if (keys.size() != xi.size())
      in.corrupt("its springs' keys and displacements differ in number");
    auto& list = springs.emplace_back();
    for (std::size_t k = 0; k < keys.size(); ++k) list.push_back({keys[k], xi[k]});
  }
}

}  // namespace porefrac::dem
