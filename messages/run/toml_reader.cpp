#include "run/toml_reader.hpp"

#include <cmath>
#include <cstdio>

namespace porefrac::scene {

namespace {

template <class Parse>
toml::table parse_or_fail(const std::string& name, Parse parse) {
  try {
    return parse();
  } catch (const toml::parse_error& e) {
    const auto& where = e.source().begin;
    throw SceneError(name + ":" + std::to_string(where.line) + ": " + std::string(e.description()));
  }
}

}  // namespace

toml::table parse_scene_file(const std::string& file) {
  return parse_or_fail(file, [&] { return toml::parse_file(file); });
}

toml::table parse_scene_text(const std::string& text, const std::string& name) {
  return parse_or_fail(name, [&] { return toml::parse(text, name); });
}

TableReader::TableReader(const toml::table& table, std::string path, std::string file)
    : table_(table), path_(std::move(path)), file_(std::move(file)) {}

void TableReader::fail(const std::string& key, const std::string& what) const {
  throw SceneError(file_ + ": key '" + full(key) + "': " + what);
}

const toml::node& TableReader::require(const std::string& key) const {
  used_.insert(key);
  const toml::node* node = table_.get(key);
  if (!node) fail(key, "missing");
  return *node;
}

double TableReader::number(const std::string& key) const {
  const toml::node& n = require(key);
  if (!n.is_number()) fail(key, "expected a number");
  const double v =
      n.is_integer() ? static_cast<double>(n.as_integer()->get()) : n.as_floating_point()->get();
  if (!std::isfinite(v)) fail(key, "must be finite");
  return v;
}

double TableReader::positive(const std::string& key) const {
  const double v = number(key);
  if (v <= 0.0) fail(key, "must be > 0");
  return v;
}

std::int64_t TableReader::steps(const std::string& key, double seconds, double dt) const {
  const double n = seconds / dt;
  if (n < 0.5) fail(key, "shorter than one time step (run.dt)");
  if (!(n <= static_cast<double>(kMaxSteps))) {
    char what[96];
    std::snprintf(what, sizeof what, "is %.3g time steps (run.dt), more than the limit of %.0e", n,
                  static_cast<double>(kMaxSteps));
    fail(key, what);
  }
  return static_cast<std::int64_t>(std::llround(n));
}

double TableReader::number(const std::string& key, double fallback) const {
  used_.insert(key);
  return has(key) ? number(key) : fallback;
}

std::int64_t TableReader::integer(const std::string& key) const {
  const toml::node& n = require(key);
  if (!n.is_integer()) fail(key, "expected an integer");
  return n.as_integer()->get();
}

std::int64_t TableReader::integer(const std::string& key, std::int64_t fallback) const {
  used_.insert(key);
  return has(key) ? integer(key) : fallback;
}

bool TableReader::boolean(const std::string& key, bool fallback) const {
  used_.insert(key);
  if (!has(key)) return fallback;
  const toml::node& n = require(key);
  if (!n.is_boolean()) fail(key, "expected true or false");
  return n.as_boolean()->get();
}

std::string TableReader::string(const std::string& key) const {
  const toml::node& n = require(key);
  if (!n.is_string()) fail(key, "expected a string");
  return n.as_string()->get();
}

std::string TableReader::string(const std::string& key, const std::string& fallback) const {
  used_.insert(key);
  return has(key) ? string(key) : fallback;
}

template <std::size_t N>
std::array<double, N> TableReader::numbers(const std::string& key) const {
  const toml::node& n = require(key);
  const toml::array* a = n.as_array();
  const std::string what = "expected an array of " + std::to_string(N) + " numbers";
  if (!a || a->size() != N) fail(key, what);
  std::array<double, N> v{};
  for (std::size_t i = 0; i < N; ++i) {
    const toml::node& e = *a->get(i);
    if (!e.is_number()) fail(key, what);
    v[i] =
        e.is_integer() ? static_cast<double>(e.as_integer()->get()) : e.as_floating_point()->get();
    if (!std::isfinite(v[i])) fail(key, "must be finite");
  }
  return v;
}

std::array<double, 3> TableReader::vec3(const std::string& key) const {
  return numbers<3>(key);
}
std::array<double, 2> TableReader::vec2(const std::string& key) const {
  return numbers<2>(key);
}

std::array<double, 3> TableReader::vec3(const std::string& key,
                                        std::array<double, 3> fallback) const {
  used_.insert(key);
  return has(key) ? vec3(key) : fallback;
}

std::set<std::string> TableReader::string_set(const std::string& key) const {
  const toml::array* a = require(key).as_array();
  if (!a) fail(key, "expected an array of strings");
  std::set<std::string> out;
  for (const toml::node& e : *a) {
    if (!e.is_string()) fail(key, "expected an array of strings");
    if (!out.insert(e.as_string()->get()).second)
      fail(key, "'" + e.as_string()->get() + "' listed twice");
  }
  return out;
}

TableReader TableReader::table(const std::string& key) const {
  const toml::table* t = require(key).as_table();
  if (!t) fail(key, "expected a table");
  return TableReader(*t, full(key), file_);
}

std::size_t TableReader::array_size(const std::string& key) const {
  const toml::array* a = require(key).as_array();
  if (!a || !a->is_array_of_tables())
    fail(key, "expected an array of tables ([[" + full(key) + "]])");
  return a->size();
}

TableReader TableReader::element(const std::string& key, std::size_t i) const {
  const toml::table* t = require(key).as_array()->get(i)->as_table();
  return TableReader(*t, full(key) + "[" + std::to_string(i) + "]", file_);
}

void TableReader::reject_unknown() const {
  for (const auto& [k, v] : table_) {
    const std::string key(k.str());
    if (!used_.count(key)) fail(key, "unknown key");
  }
}

}  // namespace porefrac::scene
