#include "contact/law_registry.hpp"

#include "contact/linear_spring.hpp"

namespace porefrac::dem {

const std::vector<ContactLawRow>& contact_law_registry() {
  static const std::vector<ContactLawRow> rows{
      {"linear_spring", &LinearSpring::read},
  };
  return rows;
}

std::unique_ptr<ContactLaw> read_contact_law(const scene::TableReader& t, const LawKeys& keys) {
  const std::string name = t.string(keys.law, contact_law_registry().front().name);
  std::string names;
  for (const auto& row : contact_law_registry()) {
    if (name == row.name) return row.read(t, keys);
    names += std::string(names.empty() ? "" : ", ") + row.name;
  }
  t.fail(keys.law, "'" + name + "' is not a contact law (" + names + ")");
}

}  // namespace porefrac::dem
