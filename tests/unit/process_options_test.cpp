// The command line every process shares: bad values exit 2 with one line naming the option.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "run/process_options.hpp"

namespace {

porefrac::process::ProcessOptions parse(std::vector<std::string> args) {
  args.insert(args.begin(), "prog");
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  return porefrac::process::parse_process_options(static_cast<int>(argv.size()), argv.data(),
                                                  "prog");
}

}  // namespace

TEST(ProcessOptions, GoodValuesAreTaken) {
  const auto o = parse({"--scene", "s.toml", "--check", "--threads", "2", "--fault-drop", "0.1",
                        "--stall-timeout", "3", "--run-id", "42"});
  EXPECT_EQ(o.threads, 2);
  EXPECT_EQ(o.fault_drop, 0.1);
  EXPECT_EQ(o.stall_timeout, 3.0);
  EXPECT_EQ(o.run_id, 42);
}

TEST(ProcessOptions, NonFiniteOrOutOfRangeValuesExitTwo) {
  const auto bad = [](std::vector<std::string> extra, const char* what) {
    std::vector<std::string> args{"--scene", "s.toml", "--check"};
    args.insert(args.end(), extra.begin(), extra.end());
    EXPECT_EXIT(parse(args), ::testing::ExitedWithCode(2), what) << extra[0] << " " << extra[1];
  };
  bad({"--threads", "100000"}, "--threads must be a whole number in \\[1, 256\\]");
  bad({"--threads", "1.5"}, "--threads must be a whole number");
  bad({"--fault-drop", "nan"}, "'nan' is not a finite number");
  bad({"--fault-drop", "1"}, "--fault-drop must be in \\[0, 1\\)");
  bad({"--stall-timeout", "inf"}, "'inf' is not a finite number");
  bad({"--stall-timeout", "-1"}, "--stall-timeout must be > 0");
  bad({"--run-id", "1e300"}, "--run-id must be a whole number");
}
