#include "runner/radio_transport.hpp"

#include <gtest/gtest.h>

#include <memory>

#include "sim/static_geometry.hpp"
#include "sim/thesis_map1_fixture.hpp"
#include "team/team_link.hpp"

namespace swarmmap::runner {
namespace {

// Three robots on a line, 0.5 m apart, over the simulated radio with a 0.7 m range: robot 0
// and robot 2 cannot hear each other, robot 1 hears both.
struct RadioTeam {
  sim::RadioMedium radio;
  std::vector<Vec2> at{{0.0, 0.0}, {0.5, 0.0}, {1.0, 0.0}};
  std::vector<std::unique_ptr<RadioTransport>> ends;
  std::vector<std::unique_ptr<team::TeamLink>> links;
  std::vector<std::vector<Message>> inboxes;
  explicit RadioTeam(sim::RadioConfig cfg) : radio(cfg, Rng(1)) {
    for (int i = 0; i < 3; ++i) {
      ends.push_back(std::make_unique<RadioTransport>(radio, i, team::kEspNowPacketBytes));
      links.push_back(std::make_unique<team::TeamLink>(*ends.back(), i, team::DsctConfig{}, 0.0));
    }
  }
  void run_until(double t_end) {
    for (int k = 0; k * 0.1 <= t_end + 1e-9; ++k) {
      const double t = k * 0.1;
      for (auto& in : inboxes) in.clear();
      radio.deliver(t, at, inboxes);
      inboxes.resize(3);
      for (int i = 0; i < 3; ++i) {
        ends[i]->accept(inboxes[i]);
        ends[i]->set_now(at[i], t);
        links[i]->step(t);
      }
    }
  }
};

TEST(RadioTransport, AStarFormsOverTheSimulatedRadio) {
  RadioTeam team({});
  team.run_until(3.0);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(team.links[i]->node().master(), 0);
    EXPECT_EQ(team.links[i]->node().member_ids(), (std::vector<int>{0, 1, 2}));
    EXPECT_EQ(team.links[i]->decode_stats().bad(), 0);
  }
  EXPECT_EQ(team.radio.stats().lost + team.radio.stats().out_of_range, 0);
  EXPECT_GT(team.radio.stats().bytes_sent, 0);
}

TEST(RadioTransport, OutOfRangeRobotsMakeTheirOwnStars) {
  sim::RadioConfig cfg;
  cfg.range_m = 0.7;
  RadioTeam team(cfg);
  team.run_until(5.0);
  // Robot 2 hears robot 1 only, which follows master 0; robot 0's heartbeats never reach it,
  // so it makes its own star: a star is one hop, the radio decides who is in it.
  EXPECT_EQ(team.links[0]->node().member_ids(), (std::vector<int>{0, 1}));
  EXPECT_EQ(team.links[1]->node().master(), 0);
  EXPECT_EQ(team.links[2]->node().master(), 2);
  EXPECT_EQ(team.links[2]->node().role(), team::Role::Master);
  EXPECT_GT(team.radio.stats().out_of_range, 0);
}

TEST(RadioTransport, AWallBetweenRoomsSplitsTheTeamWhenLinksCannotCrossWalls) {
  // Thesis map 1: robots 0 and 1 in the corridor west of wall(1) (x = -2.13), robot 2 east of
  // it, 0.6 to 0.9 m away. With no wall allowed on a link, robot 2 is alone; with path loss
  // (5 dB a wall) the links still close and one star forms.
  const sim::StaticGeometry geometry(sim::thesis_map1_world());
  for (const bool walls_block : {true, false}) {
    SCOPED_TRACE(walls_block ? "max_walls 0" : "path loss");
    sim::RadioConfig cfg;
    if (walls_block) {
      cfg.max_walls = 0;
    } else {
      cfg.path_loss.enabled = true;
    }
    RadioTeam team(cfg);
    team.radio.set_walls(geometry);
    team.at = {{-2.4, 0.3}, {-2.4, 0.6}, {-1.5, 0.3}};
    team.run_until(5.0);
    EXPECT_EQ(team.links[1]->node().master(), 0);
    if (walls_block) {
      EXPECT_EQ(team.links[0]->node().member_ids(), (std::vector<int>{0, 1}));
      EXPECT_EQ(team.links[2]->node().master(), 2);
      EXPECT_GT(team.radio.stats().blocked, 0);
    } else {
      EXPECT_EQ(team.links[0]->node().member_ids(), (std::vector<int>{0, 1, 2}));
      EXPECT_EQ(team.links[2]->node().master(), 0);
      EXPECT_EQ(team.radio.stats().blocked, 0);
    }
  }
}

TEST(RadioTransport, OtherTopicsAndOversizedPacketsStayOut) {
  sim::RadioMedium radio({}, Rng(1));
  RadioTransport t(radio, 1, 100);
  t.accept({Message{0, 1, "map_points", {1, 2}}, Message{0, -1, kTopicTeam, {3}},
            Message{0, 2, kTopicTeam, {4}}});
  std::vector<team::Datagram> got;
  t.receive(got);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0].bytes, std::vector<std::uint8_t>{3});
  EXPECT_FALSE(t.send(0, std::vector<std::uint8_t>(101, 0)));
  EXPECT_TRUE(t.send(0, std::vector<std::uint8_t>(100, 0)));
  EXPECT_EQ(t.refused(), 1);
  EXPECT_EQ(radio.in_flight(), 1u);
}

}  // namespace
}  // namespace swarmmap::runner
