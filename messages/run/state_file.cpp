#include "run/state_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "run/write_error.hpp"

namespace porefrac::io {
namespace {

constexpr char kMagic[8] = {'P', 'F', 'S', 'T', 'A', 'T', 'E', '1'};

std::uint64_t fnv(const char* p, std::size_t n, std::uint64_t h) {
  for (std::size_t i = 0; i < n; ++i) h = (h ^ static_cast<unsigned char>(p[i])) * 1099511628211u;
  return h;
}

std::uint64_t hash_file(const std::string& path, bool& ok) {
  std::ifstream in(path, std::ios::binary);
  ok = static_cast<bool>(in);
  std::uint64_t h = 1469598103934665603u;
  char buf[1 << 16];
  while (in) {
    in.read(buf, sizeof buf);
    h = fnv(buf, static_cast<std::size_t>(in.gcount()), h);
  }
  return h;
}

}  // namespace

std::uint64_t executable_id() {
  static const std::uint64_t id = [] {
    bool ok = false;
    return hash_file("/proc/self/exe", ok);
  }();
  return id;
}

std::uint64_t file_id(const std::string& path) {
  bool ok = false;
  const std::uint64_t h = hash_file(path, ok);
  if (!ok) throw CheckpointError("cannot read " + path);
  return h;
}

std::string checkpoint_folder(const std::string& out, std::int64_t step) {
  return out + "/checkpoint/step_" + std::to_string(step);
}

std::string state_path(const std::string& folder, const std::string& role) {
  return folder + "/" + role + ".state";
}

StateWriter::StateWriter(std::string path, const std::string& role, std::int64_t step,
                         std::uint64_t scene)
    : path_(std::move(path)), part_(path_ + ".part") {
  errno = 0;
  std::error_code ec;
  std::filesystem::create_directories(std::filesystem::path(path_).parent_path(), ec);
  file_ = std::fopen(part_.c_str(), "wb");
  if (!file_) throw write_error(part_);
  bytes(kMagic, sizeof kMagic);
  put(role);
  put(step);
  put(executable_id());
  put(scene);
}

StateWriter::~StateWriter() {
  if (!file_) return;
  std::fclose(file_);
  std::remove(part_.c_str());
}

void StateWriter::bytes(const void* data, std::size_t n) {
  if (n > 0 && !failed_ && std::fwrite(data, 1, n, file_) != n) failed_ = true;
}

void sync_path(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY);
  if (fd < 0) throw write_error(path);
  const bool ok = ::fsync(fd) == 0;
  const int err = errno;
  ::close(fd);
  if (!ok) throw write_error(path, err);
}

void StateWriter::commit() {
  errno = 0;
  // On disk, not only in the page cache: a checkpoint must outlive a power cut or a reboot.
  failed_ = failed_ || std::fflush(file_) != 0 || ::fsync(fileno(file_)) != 0;
  const int err = errno;
  const bool closed = std::fclose(file_) == 0;
  file_ = nullptr;
  if (failed_ || !closed) {
    std::remove(part_.c_str());
    throw write_error(path_, err != 0 ? err : errno);
  }
  if (std::rename(part_.c_str(), path_.c_str()) != 0) {
    const auto e = write_error(path_ + " (renaming " + part_ + ")");
    std::remove(part_.c_str());
    throw e;
  }
  sync_path(std::filesystem::path(path_).parent_path().string());  // the rename itself
}

StateReader::StateReader(const std::string& folder, const std::string& role, std::uint64_t scene)
    : path_(state_path(folder, role)) {
  std::error_code ec;
  const auto size = std::filesystem::file_size(path_, ec);
  file_ = ec ? nullptr : std::fopen(path_.c_str(), "rb");
  if (!file_) throw CheckpointError("checkpoint " + path_ + " cannot be read (no such file?)");
  left_ = size;
  char magic[sizeof kMagic] = {};
  if (left_ < sizeof magic) corrupt("not a porefrac state file");
  bytes(magic, sizeof magic);
  if (std::memcmp(magic, kMagic, sizeof magic) != 0) corrupt("not a porefrac state file");
  std::string saved_role;
  get(saved_role);
  if (saved_role != role) corrupt("holds the " + saved_role + " state, not the " + role + "'s");
  std::uint64_t build = 0, saved_scene = 0;
  get(step_);
  get(build);
  get(saved_scene);
  if (build != executable_id())
    throw CheckpointError("checkpoint " + path_ + " was written by another build of the " + role +
                          " solver; resume with the build that wrote it, or start afresh");
  if (saved_scene != scene)
    throw CheckpointError("checkpoint " + path_ +
                          " was written for another scene (the scene file has changed since); "
                          "resume with the scene that wrote it, or start afresh");
}

StateReader::~StateReader() {
  if (file_) std::fclose(file_);
}

void StateReader::corrupt(const std::string& what) const {
  throw CheckpointError("checkpoint " + path_ + ": " + what);
}

void StateReader::bytes(void* data, std::size_t n) {
  if (n > left_) corrupt("ends early (truncated or damaged)");
  if (n > 0 && std::fread(data, 1, n, file_) != n) corrupt("cannot be read");
  left_ -= n;
}

std::uint64_t StateReader::count(std::size_t size) {
  std::uint64_t n = 0;
  get(n);
  if (n > left_ / std::max<std::size_t>(size, 1)) corrupt("a count exceeds the file (damaged)");
  return n;
}

void StateReader::tag(const std::string& section) {
  std::string saved;
  get(saved);
  if (saved != section) corrupt("expected section '" + section + "', found '" + saved + "'");
}

void StateReader::expect(std::uint64_t expected, const std::string& what) {
  std::uint64_t saved = 0;
  get(saved);
  if (saved != expected)
    corrupt("holds " + std::to_string(saved) + " " + what + ", the scene has " +
            std::to_string(expected));
}

void StateReader::finish() {
  if (left_ != 0) corrupt(std::to_string(left_) + " bytes left unread (damaged)");
}

std::uint64_t scene_for_checkpoints(const std::string& scene, const std::string& resume,
                                    const std::string& role) {
  const std::uint64_t id = file_id(scene);
  if (!resume.empty()) StateReader(resume, role, id);
  return id;
}

}  // namespace porefrac::io
