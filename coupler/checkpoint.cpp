#include "checkpoint.hpp"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "run/state_file.hpp"
#include "run/write_error.hpp"

namespace porefrac::coupler {
namespace fs = std::filesystem;

CheckpointPlan::CheckpointPlan(const scene::RunSpec& run, std::int64_t first)
    : wall_s_(run.checkpoint_wall), first_(first), last_wall_(Clock::now()) {
  if (run.checkpoint_simulated > 0.0)
    every_steps_ = std::max<std::int64_t>(
        1, static_cast<std::int64_t>(std::llround(run.checkpoint_simulated / run.dt)));
}

bool CheckpointPlan::due(std::int64_t n) {
  if (n <= first_) return false;
  if (every_steps_ > 0 && n % every_steps_ == 0) return true;
  if (wall_s_ > 0.0 &&
      std::chrono::duration<double>(Clock::now() - last_wall_).count() >= wall_s_) {
    last_wall_ = Clock::now();
    return true;
  }
  return false;
}

bool commit_checkpoint(const std::string& out, std::int64_t n,
                       const std::vector<std::string>& roles, const std::string& scene_file,
                       std::string& missing) {
  const std::string folder = io::checkpoint_folder(out, n);
  std::error_code ec;
  for (const auto& role : roles)
    if (!fs::exists(io::state_path(folder, role), ec)) {
      missing = role;
      fs::remove_all(folder, ec);
      return false;
    }
  const std::string latest = out + "/checkpoint/latest", part = latest + ".part";
  errno = 0;
  std::ofstream f(part);
  f << "step " << n << "\nscene " << fs::absolute(scene_file).string() << "\n";
  f.close();
  if (!f) {
    const auto e = io::write_error(latest);
    std::remove(part.c_str());
    throw e;
  }
  // The step's files, then `latest`, then its rename reach the disk before anything older goes.
  io::sync_path(folder);
  io::sync_path(part);
  if (std::rename(part.c_str(), latest.c_str()) != 0) {
    const auto e = io::write_error(latest);
    std::remove(part.c_str());
    throw e;
  }
  io::sync_path(out + "/checkpoint");
  // Older checkpoints, and any left half-made by a kill, are no longer needed.
  for (const auto& entry : fs::directory_iterator(out + "/checkpoint", ec))
    if (entry.is_directory() && entry.path().filename().string().rfind("step_", 0) == 0 &&
        entry.path() != fs::path(folder))
      fs::remove_all(entry.path(), ec);
  return true;
}

}  // namespace porefrac::coupler
