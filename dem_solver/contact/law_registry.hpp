#pragma once
// Every contact law a scene can name, one row each. Adding a law is one new file (a
// ContactLaw with a read function) plus one row in law_registry.cpp.
#include <memory>
#include <vector>

#include "contact/contact_law.hpp"
#include "contact/law_keys.hpp"

namespace porefrac::dem {

struct ContactLawRow {
  const char* name;
  // Reads and validates the law's parameters (under the names `keys` gives them).
  std::unique_ptr<ContactLaw> (*read)(const scene::TableReader& t, const LawKeys& keys);
};

const std::vector<ContactLawRow>& contact_law_registry();

// The law that t's `keys.law` names (default linear_spring), read from t.
std::unique_ptr<ContactLaw> read_contact_law(const scene::TableReader& t, const LawKeys& keys);

}  // namespace porefrac::dem
