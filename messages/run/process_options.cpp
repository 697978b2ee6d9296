#include "run/process_options.hpp"

#include <signal.h>
#include <sys/prctl.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <iostream>
#include <string_view>

namespace porefrac::process {
namespace {

[[noreturn]] void usage_error(const std::string& program, const std::string& what) {
  std::cerr << program << ": " << what << "\n"
            << "usage: " << program
            << " --scene FILE [--out DIR] [--run-id N] [--lcm-url URL] [--fault-drop P]"
               " [--threads N] [--stall-timeout S] [--resume CHECKPOINT] [--check]\n";
  std::exit(2);
}

double to_double(const std::string& program, const std::string& flag, const std::string& v) {
  try {
    std::size_t used = 0;
    const double d = std::stod(v, &used);
    if (used == v.size() && std::isfinite(d)) return d;
  } catch (const std::exception&) {
  }
  usage_error(program, "option " + flag + ": '" + v + "' is not a finite number");
}

// A whole number in [lo, hi].
std::int64_t to_integer(const std::string& program, const std::string& flag, const std::string& v,
                        double lo, double hi) {
  const double d = to_double(program, flag, v);
  if (d != std::floor(d) || d < lo || d > hi)
    usage_error(program, "option " + flag + " must be a whole number in [" +
                             std::to_string(static_cast<long long>(lo)) + ", " +
                             std::to_string(static_cast<long long>(hi)) + "]");
  return static_cast<std::int64_t>(d);
}

}  // namespace

ProcessOptions parse_process_options(int argc, char** argv, const std::string& program) {
  ProcessOptions o;
  for (int i = 1; i < argc; ++i) {
    const std::string flag = argv[i];
    if (flag == "--check") {
      o.check_only = true;
      continue;
    }
    if (i + 1 >= argc) usage_error(program, "option " + flag + " needs a value");
    const std::string value = argv[++i];
    if (flag == "--scene") {
      o.scene = value;
    } else if (flag == "--out") {
      o.out = value;
    } else if (flag == "--run-id") {
      o.run_id = to_integer(program, flag, value, 0.0, 9007199254740992.0);  // 2^53
    } else if (flag == "--resume") {
      o.resume = value;
    } else if (flag == "--lcm-url") {
      o.lcm_url = value;
    } else if (flag == "--fault-drop") {
      o.fault_drop = to_double(program, flag, value);
      if (o.fault_drop < 0.0 || o.fault_drop >= 1.0)
        usage_error(program, "option --fault-drop must be in [0, 1)");
    } else if (flag == "--threads") {
      o.threads = static_cast<int>(to_integer(program, flag, value, 1, kMaxThreads));
    } else if (flag == "--stall-timeout") {
      o.stall_timeout = to_double(program, flag, value);
      if (o.stall_timeout <= 0.0) usage_error(program, "option --stall-timeout must be > 0");
    } else {
      usage_error(program, "unknown option " + flag);
    }
  }
  if (o.scene.empty()) usage_error(program, "--scene is required");
  if (!o.check_only && o.out.empty()) usage_error(program, "--out is required");
  return o;
}

void die_with_parent() {
  prctl(PR_SET_PDEATHSIG, SIGTERM);
  if (getppid() == 1) std::exit(1);
}

}  // namespace porefrac::process
