#include "contact/contact_law.hpp"

#include <algorithm>

namespace porefrac::dem {

Vec3 find_spring(const std::vector<Spring>& old, std::uint32_t key) {
  const auto it = std::lower_bound(old.begin(), old.end(), key,
                                   [](const Spring& s, std::uint32_t k) { return s.key < k; });
  return it != old.end() && it->key == key ? it->xi : Vec3::Zero();
}

}  // namespace porefrac::dem
