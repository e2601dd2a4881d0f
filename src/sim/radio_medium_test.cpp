#include "sim/radio_medium.hpp"

#include <gtest/gtest.h>

namespace swarmmap::sim {
namespace {

Message msg(int from, int to, std::string topic) {
  return {from, to, std::move(topic), {1, 2, 3}};
}

TEST(RadioMedium, DefaultReachesEveryoneAtOnce) {
  RadioMedium radio({}, Rng(1));
  radio.send(msg(0, -1, "hello"), {0, 0}, 1.0);
  std::vector<std::vector<Message>> in;
  radio.deliver(1.0, {{0, 0}, {100, 0}, {0, 1e4}}, in);
  ASSERT_EQ(in.size(), 3u);
  EXPECT_TRUE(in[0].empty());  // not to the sender
  ASSERT_EQ(in[1].size(), 1u);
  EXPECT_EQ(in[1][0].topic, "hello");
  EXPECT_EQ(in[2].size(), 1u);
}

TEST(RadioMedium, RangeAndLatency) {
  RadioConfig cfg;
  cfg.range_m = 2.0;
  cfg.latency_s = 0.5;
  RadioMedium radio(cfg, Rng(1));
  radio.send(msg(0, -1, "a"), {0, 0}, 0.0);
  std::vector<std::vector<Message>> in;
  radio.deliver(0.49, {{0, 0}, {1.5, 0}, {2.5, 0}}, in);
  EXPECT_TRUE(in[1].empty());
  radio.deliver(0.5, {{0, 0}, {1.5, 0}, {2.5, 0}}, in);
  EXPECT_EQ(in[1].size(), 1u);
  EXPECT_TRUE(in[2].empty());
  EXPECT_EQ(radio.stats().out_of_range, 1);
  EXPECT_EQ(radio.in_flight(), 0u);
}

TEST(RadioMedium, LossRateMatchesProbability) {
  RadioConfig cfg;
  cfg.loss_probability = 0.3;
  RadioMedium radio(cfg, Rng(7));
  std::vector<std::vector<Message>> in;
  for (int i = 0; i < 10000; ++i) radio.send(msg(0, 1, "x"), {0, 0}, 0.0);
  radio.deliver(0.0, {{0, 0}, {1, 0}}, in);
  // Binomial(10000, 0.7): sd = 45.8; 5 sigma bound.
  EXPECT_NEAR(static_cast<double>(in[1].size()), 7000.0, 230.0);
  EXPECT_EQ(radio.stats().lost + radio.stats().delivered, 10000);
}

}  // namespace
}  // namespace swarmmap::sim
