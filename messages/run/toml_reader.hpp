#pragma once
// Strict reading of TOML tables: every key read is recorded so that unknown keys can be
// reported, and every error names the file and the full key.
#include <array>
#include <cstdint>
#include <set>
#include <stdexcept>
#include <string>

#include <toml++/toml.h>

namespace porefrac::scene {

// Bad input: the process prints it on one line and exits with status 2.
struct SceneError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Parses a scene file; a syntax error is a SceneError naming the file and line.
toml::table parse_scene_file(const std::string& file);
// The same for a scene given as text (tests, benchmarks); `name` stands for the file.
toml::table parse_scene_text(const std::string& text, const std::string& name);

// Most time steps a duration may span: far beyond any run, well inside int64.
inline constexpr std::int64_t kMaxSteps = 1'000'000'000'000;

class TableReader {
 public:
  TableReader(const toml::table& table, std::string path, std::string file);

  bool has(const std::string& key) const { return table_.contains(key); }
  // Marks a key as read by another process (a table it owns), so reject_unknown passes it.
  void skip(const std::string& key) const { used_.insert(key); }
  bool is_table(const std::string& key) const { return has(key) && table_.get(key)->is_table(); }
  bool is_string(const std::string& key) const { return has(key) && table_.get(key)->is_string(); }
  double number(const std::string& key) const;
  double positive(const std::string& key) const;  // a number > 0
  // A duration in seconds (already read) as a whole number of steps of dt, at least one.
  std::int64_t steps(const std::string& key, double seconds, double dt) const;
  double number(const std::string& key, double fallback) const;
  std::int64_t integer(const std::string& key) const;
  std::int64_t integer(const std::string& key, std::int64_t fallback) const;
  bool boolean(const std::string& key, bool fallback) const;
  std::string string(const std::string& key) const;
  std::string string(const std::string& key, const std::string& fallback) const;
  std::array<double, 2> vec2(const std::string& key) const;
  std::array<double, 3> vec3(const std::string& key) const;
  std::array<double, 3> vec3(const std::string& key, std::array<double, 3> fallback) const;
  std::set<std::string> string_set(const std::string& key) const;
  TableReader table(const std::string& key) const;
  std::size_t array_size(const std::string& key) const;  // array of tables
  TableReader element(const std::string& key, std::size_t i) const;

  // Throws for the first key in this table that was never read.
  void reject_unknown() const;
  [[noreturn]] void fail(const std::string& key, const std::string& what) const;
  std::string full(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }

 private:
  const toml::node& require(const std::string& key) const;
  template <std::size_t N>
  std::array<double, N> numbers(const std::string& key) const;
  const toml::table& table_;
  std::string path_;
  std::string file_;
  mutable std::set<std::string> used_;
};

}  // namespace porefrac::scene
