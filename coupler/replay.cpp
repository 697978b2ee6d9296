#include "replay.hpp"

#include <lcm/lcm-cpp.hpp>

#include <chrono>
#include <iostream>
#include <map>

#include "transport/channels.hpp"
#include "transport/endpoint.hpp"
#include "transport/heartbeat.hpp"

namespace porefrac::coupler {
namespace ch = transport::channel;
namespace {

constexpr std::int64_t kNothing = -2;  // below every step and below ch::kOnce

struct FluidFailed {
  std::string why;
};

class Replayer {
 public:
  explicit Replayer(const ReplayOptions& o)
      : options_(o),
        ep_({o.lcm_url, o.run_id, "replay", 0.0, 1}),
        heartbeat_(ep_.url(), o.run_id, "coupler", {"fluid"}) {
    ep_.listen<porefrac::hello_t>(ch::hello("fluid"));
    ep_.listen<porefrac::done_t>(ch::done("fluid"));
  }

  // Publishes one recorded event, if it is the first copy of a solid- or coupler-side message.
  void play(const lcm::LogEvent& ev) {
    const std::string& c = ev.channel;
    if (c == ch::kShapes)
      forward<porefrac::shapes_t>(ev);
    else if (c == ch::kBonds)
      forward<porefrac::bonds_t>(ev);
    else if (c == ch::kKinematics)
      forward<porefrac::kinematics_t>(ev);
    else if (c == ch::kStep || c == ch::kAbort)
      forward<porefrac::step_t>(ev);
  }

  // Answers resends until the fluid has had time to ask for the last messages again.
  void linger() {
    const auto t0 = std::chrono::steady_clock::now();
    while (std::chrono::steady_clock::now() - t0 < std::chrono::duration<double>(options_.linger_s))
      ep_.poll(50);
  }

  std::int64_t released() const { return released_; }
  bool aborted() const { return aborted_; }
  const porefrac::done_t& last_done() const { return last_done_; }

 private:
  template <class T>
  void forward(const lcm::LogEvent& ev) {
    const std::size_t size = ev.datalen > 0 ? static_cast<std::size_t>(ev.datalen) : 0;
    T msg{};
    std::string why = transport::decode_untrusted(msg, ev.data, size);
    if (why.empty()) why = transport::validate(msg);
    if (!why.empty())
      throw ReplayInputError("event " + std::to_string(ev.eventnum) + " of " + options_.log +
                             " on " + ev.channel + ": " + why);
    if (msg.run_id != options_.run_id) return;
    const std::int64_t step = transport::step_of(msg);
    auto [last, fresh] = last_.try_emplace(ev.channel, kNothing);
    if (!fresh && step <= last->second) return;  // a resent copy, or a second once-message
    last->second = step;
    if constexpr (std::is_same_v<T, porefrac::step_t>) {
      // The recorded ABORT, too, follows the fluid's end of the step it was released for.
      if (released_ != kNothing || ev.channel == ch::kStep) wait_for_fluid();
      if (ev.channel == ch::kAbort) aborted_ = true;
      if (ev.channel == ch::kStep) released_ = step;
      // A replay is not a run to resume: the recorded checkpoints are not taken again.
      if (msg.command == porefrac::step_t::CHECKPOINT) msg.command = porefrac::step_t::RUN;
    }
    ep_.publish(ev.channel, msg);
  }

  // STEP 0 goes out when the fluid is listening to KINEMATICS (its HELLO), a later STEP when
  // the fluid has finished the step before. The wait ends when the fluid stops beating.
  void wait_for_fluid() {
    const auto t0 = std::chrono::steady_clock::now();
    std::string trouble;
    const auto give_up = [&] {
      const std::chrono::duration<double> waited = std::chrono::steady_clock::now() - t0;
      trouble = transport::peer_silence(heartbeat_, "fluid",
                                        transport::Liveness{}.heartbeat_timeout, waited.count());
      return !trouble.empty();
    };
    try {
      if (released_ == kNothing) {
        ep_.await<porefrac::hello_t>(ch::hello("fluid"), ch::kOnce, options_.timeout_s, give_up);
        return;
      }
      const auto d =
          ep_.await<porefrac::done_t>(ch::done("fluid"), released_, options_.timeout_s, give_up);
      if (d.health != porefrac::done_t::OK) throw FluidFailed{d.detail};
      last_done_ = d;
    } catch (const transport::AwaitFailed& f) {
      if (!f.timed_out) throw FluidFailed{"the fluid " + trouble};
      throw FluidFailed{"no " + f.channel + " for step " + std::to_string(f.step) + " within " +
                        std::to_string(options_.timeout_s) + " s"};
    }
  }

  ReplayOptions options_;
  transport::Endpoint ep_;
  transport::Heartbeat heartbeat_;  // the fluid watches the coupler's: the replay beats for it
  std::map<std::string, std::int64_t> last_;
  std::int64_t released_ = kNothing;
  bool aborted_ = false;
  porefrac::done_t last_done_{};
};

// The run's first STEP must follow its SHAPES where it has a solid (KINEMATICS): a recording
// that began after the shapes went out (a logger slow to subscribe) would leave the fluid
// waiting for them for ever.
void check_start(const ReplayOptions& options) {
  lcm::LogFile log(options.log, "r");
  if (!log.good()) throw ReplayInputError("cannot read " + options.log);
  bool shapes = false, step_first = false;
  auto of_run = [&](const lcm::LogEvent& ev, auto msg) {
    const std::size_t size = ev.datalen > 0 ? static_cast<std::size_t>(ev.datalen) : 0;
    return transport::decode_untrusted(msg, ev.data, size).empty() && msg.run_id == options.run_id;
  };
  while (const lcm::LogEvent* ev = log.readNextEvent()) {
    if (ev->channel == ch::kShapes && of_run(*ev, porefrac::shapes_t{})) shapes = true;
    if (ev->channel == ch::kStep && !shapes && of_run(*ev, porefrac::step_t{})) step_first = true;
    if (ev->channel == ch::kKinematics && of_run(*ev, porefrac::kinematics_t{})) {
      if (shapes && !step_first) return;
      throw ReplayInputError(options.log + " holds KINEMATICS of run " +
                             std::to_string(options.run_id) +
                             " but not its SHAPES before its first step (the recording began "
                             "late)");
    }
  }
}

}  // namespace

int replay_solid_side(const ReplayOptions& options) {
  check_start(options);
  lcm::LogFile log(options.log, "r");
  if (!log.good()) throw ReplayInputError("cannot read " + options.log);
  Replayer replayer(options);
  try {
    while (const lcm::LogEvent* ev = log.readNextEvent()) {
      replayer.play(*ev);
      if (replayer.aborted()) break;
    }
  } catch (const FluidFailed& f) {
    std::cerr << "replay: stopped after step " << replayer.released() << ": " << f.why << "\n";
    return 1;
  }
  if (replayer.released() < 0 && !replayer.aborted())
    throw ReplayInputError(options.log + " holds no PF_STEP of run " +
                           std::to_string(options.run_id));
  std::cout << "replay: released steps 0 to " << replayer.released()
            << (replayer.aborted() ? ", then the recorded ABORT" : "") << "; the fluid dropped "
            << replayer.last_done().dropped << " datagrams and asked for "
            << replayer.last_done().resends << " resends" << std::endl;
  replayer.linger();
  return 0;
}

}  // namespace porefrac::coupler
