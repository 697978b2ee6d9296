#pragma once
// What the style tables (collision/registry.hpp, boundary/registry.hpp) are built from: a
// std::tuple of unit types, each naming itself with kName, gives the variant that holds one
// chosen unit with its parameters, the list of names for messages, and a visit per unit type.
#include <cstddef>
#include <string>
#include <tuple>
#include <utility>
#include <variant>

namespace porefrac::lbm::registry {

template <class Tuple>
struct VariantOf;
template <class... U>
struct VariantOf<std::tuple<U...>> {
  using type = std::variant<U...>;
};
// One unit of the table and its parameters; default-constructs the first row.
template <class Tuple>
using variant_of = typename VariantOf<Tuple>::type;

// Calls f.template operator()<U, I>() for each row U (at index I), in table order.
template <class Tuple, class F>
void for_each(F&& f) {
  [&]<std::size_t... I>(std::index_sequence<I...>) {
    (f.template operator()<std::tuple_element_t<I, Tuple>, I>(), ...);
  }
  (std::make_index_sequence<std::tuple_size_v<Tuple>>{});
}

// The names of the rows for which keep<U>() holds, e.g. "a, b, c" or, with last = " or ",
// "a, b or c"; each wrapped in quote.
template <class Tuple, class Keep>
std::string names(Keep keep, const std::string& last = ", ", const std::string& quote = "") {
  std::string list, pending;
  for_each<Tuple>([&]<class U, std::size_t>() {
    if (!keep.template operator()<U>()) return;
    if (!pending.empty()) list += (list.empty() ? "" : ", ") + pending;
    pending = quote + U::kName + quote;
  });
  return list.empty() ? pending : list + last + pending;
}
template <class Tuple>
std::string names() {
  return names<Tuple>([]<class>() { return true; });
}

template <class... U>
const char* name_of(const std::variant<U...>& v) {
  return std::visit([](const auto& u) { return std::decay_t<decltype(u)>::kName; }, v);
}

}  // namespace porefrac::lbm::registry
