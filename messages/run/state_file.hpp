#pragma once
// Checkpoint state files: one binary file per process and checkpoint, written whole or not at
// all (PATH.part, renamed when complete), so a kill at any moment leaves the previous
// checkpoint as it was. The header names the role, the step, the build (a hash of the running
// executable) and the scene (a hash of the scene file); a file of another build, scene or role
// is refused with CheckpointError. The body is a sequence of tagged sections; every count read
// back is checked against the bytes left before it sizes anything.
#include <cstdint>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace porefrac::io {

// A checkpoint that cannot be resumed from (bad input: exit status 2).
struct CheckpointError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Hash (FNV-1a) of this process's executable file, computed once.
std::uint64_t executable_id();
// Hash of a file's bytes; throws CheckpointError when it cannot be read.
std::uint64_t file_id(const std::string& path);

// The hash of the scene file as it is now, which every checkpoint of the run names; when resume
// (a checkpoint folder) is given, its state file for role is checked first: CheckpointError
// when it is another build's, scene's or role's. Called once, right after the scene is read.
std::uint64_t scene_for_checkpoints(const std::string& scene, const std::string& resume,
                                    const std::string& role);

// OUT/checkpoint/step_<n>: the folder of the checkpoint taken at the start of step n.
std::string checkpoint_folder(const std::string& out, std::int64_t step);
// The file of one role in a checkpoint folder: FOLDER/<role>.state.
std::string state_path(const std::string& folder, const std::string& role);

// Elements saved as their bytes: everything but strings and vectors (saved element-wise).
template <class T>
struct is_flat : std::bool_constant<!std::is_same_v<T, std::string>> {};
template <class T, class A>
struct is_flat<std::vector<T, A>> : std::false_type {};

// fsync of a file or folder (a folder: the names in it); throws write_error naming it.
void sync_path(const std::string& path);

class StateWriter {
 public:
  // Starts PATH.part; throws write_error when it cannot be created.
  StateWriter(std::string path, const std::string& role, std::int64_t step, std::uint64_t scene);
  ~StateWriter();  // an uncommitted file is removed
  StateWriter(const StateWriter&) = delete;
  StateWriter& operator=(const StateWriter&) = delete;

  void tag(const std::string& section) { put(section); }
  void bytes(const void* data, std::size_t n);
  template <class T>
  void put(const T& v) {
    static_assert(std::is_trivially_copyable_v<T> || std::is_standard_layout_v<T>);
    bytes(&v, sizeof v);
  }
  void put(const std::string& s) {
    put(static_cast<std::uint64_t>(s.size()));
    bytes(s.data(), s.size());
  }
  template <class T, class A>
  void put(const std::vector<T, A>& v) {
    put(static_cast<std::uint64_t>(v.size()));
    if constexpr (is_flat<T>::value)
      bytes(v.data(), v.size() * sizeof(T));
    else
      for (const T& e : v) put(e);
  }
  // Several values in order. A class lists its members once, in a template that calls all() on
  // either a StateWriter or a StateReader, so that saving and loading cannot disagree.
  template <class... T>
  void all(const T&... v) {
    (put(v), ...);
  }
  // Flushes, syncs, closes and renames PATH.part to PATH, then syncs its folder; throws
  // write_error naming PATH.
  void commit();

 private:
  std::string path_, part_;
  std::FILE* file_ = nullptr;
  bool failed_ = false;
};

class StateReader {
 public:
  // Opens FOLDER/<role>.state; throws CheckpointError naming the file when it is missing, not
  // a state file, of another role, build or scene.
  StateReader(const std::string& folder, const std::string& role, std::uint64_t scene);
  ~StateReader();
  StateReader(const StateReader&) = delete;
  StateReader& operator=(const StateReader&) = delete;

  std::int64_t step() const { return step_; }
  // Reads a section tag and checks that it is the expected one.
  void tag(const std::string& section);
  void bytes(void* data, std::size_t n);
  template <class T>
  void get(T& v) {
    bytes(&v, sizeof v);
  }
  void get(bool& v) {
    std::uint8_t byte = 0;
    get(byte);
    if (byte > 1) corrupt("a flag is neither 0 nor 1 (damaged)");
    v = byte != 0;
  }
  void get(std::string& s) {
    s.resize(count(1));
    bytes(s.data(), s.size());
  }
  template <class T, class A>
  void get(std::vector<T, A>& v) {
    if constexpr (is_flat<T>::value) {
      v.resize(count(sizeof(T)));
      bytes(v.data(), v.size() * sizeof(T));
    } else {
      v.resize(count(sizeof(std::uint64_t)));
      for (T& e : v) get(e);
    }
  }
  template <class... T>
  void all(T&... v) {
    (get(v), ...);
  }
  // A saved element count, checked against the bytes left (each element at least `size`).
  std::uint64_t count(std::size_t size);
  // Reads a count and checks that `expected` (the size the scene gives) is what was saved.
  void expect(std::uint64_t expected, const std::string& what);
  // Throws unless every byte has been read.
  void finish();
  // Throws CheckpointError "checkpoint FILE: what" (a saved state that does not fit the scene).
  [[noreturn]] void corrupt(const std::string& what) const;

 private:
  std::string path_;
  std::FILE* file_ = nullptr;
  std::uint64_t left_ = 0;
  std::int64_t step_ = 0;
};

}  // namespace porefrac::io
