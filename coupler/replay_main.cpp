// porefrac_replay: plays a recorded solid side to a fluid process in lock step (replay.hpp).
//   porefrac_replay LOG --run-id N [--lcm-url URL] [--timeout S]
// Exit status: 0 played, 1 the fluid failed or fell silent, 2 bad arguments or a bad log.
#include <cstdlib>
#include <iostream>
#include <string>

#include "replay.hpp"

namespace {

[[noreturn]] void usage(const std::string& why) {
  std::cerr << "porefrac_replay: " << why
            << " (usage: porefrac_replay LOG --run-id N [--lcm-url URL] [--timeout S])\n";
  std::exit(2);
}

double positive(const std::string& key, const std::string& text) {
  std::size_t used = 0;
  double v = 0.0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || !(v > 0.0) || v > 1e6) usage(key + " needs a number in (0, 1e6]");
  return v;
}

}  // namespace

int main(int argc, char** argv) {
  porefrac::coupler::ReplayOptions o;
  bool have_id = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const auto value = [&]() -> std::string {
      if (i + 1 >= argc) usage(a + " needs a value");
      return argv[++i];
    };
    if (a == "--run-id") {
      const std::string v = value();
      std::size_t used = 0;
      try {
        o.run_id = std::stoll(v, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used != v.size() || o.run_id < 0) usage("--run-id needs a non-negative integer");
      have_id = true;
    } else if (a == "--lcm-url") {
      o.lcm_url = value();
    } else if (a == "--timeout") {
      o.timeout_s = positive(a, value());
    } else if (!a.empty() && a[0] == '-') {
      usage("unknown option " + a);
    } else if (o.log.empty()) {
      o.log = a;
    } else {
      usage("more than one log given");
    }
  }
  if (o.log.empty()) usage("no log given");
  if (!have_id) usage("--run-id is required");
  try {
    return porefrac::coupler::replay_solid_side(o);
  } catch (const porefrac::coupler::ReplayInputError& e) {
    std::cerr << "porefrac_replay: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "porefrac_replay: runtime failure: " << e.what() << "\n";
    return 1;
  }
}
