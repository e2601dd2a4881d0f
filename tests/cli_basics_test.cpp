#include <gtest/gtest.h>

#include "cli_harness.hpp"

namespace swarmmap::test {
namespace {

TEST(Cli, VersionPrintsAndExitsZero) {
  const auto r = run_cli({"--version"});
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("swarmmap"), std::string::npos);
}

TEST(Cli, UnknownCommandIsBadInput) {
  const auto r = run_cli({"no-such-command"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("error"), std::string::npos);
}

TEST(Cli, NoCommandIsBadInput) {
  const auto r = run_cli({});
  EXPECT_EQ(r.exit_code, 2);
}

}  // namespace
}  // namespace swarmmap::test
