// Whole agents against the stand-in server on 127.0.0.1: options, skills, the ball chaser.
#include "simspark/agent.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <thread>

#include "simspark/ball_chaser.h"
#include "standin/standin_server.h"

namespace kse::simspark {
namespace {

// A behavior that asks for one motion, possibly changing with the cycle.
class Scripted : public AgentBehavior {
 public:
  explicit Scripted(std::function<void(AgentContext&)> step) : step_(std::move(step)) {}
  void Step(AgentContext& context) override { step_(context); }

 private:
  std::function<void(AgentContext&)> step_;
};

struct Match {
  std::string server_reason;
  std::vector<AgentStats> stats;
  std::vector<int> exit_codes;
  std::vector<StandinAgentState> agents;
  double ball_x = 0, ball_y = 0;
};

// Runs the server and one agent per behavior until the server's cycle limit.
Match Play(StandinConfig config, std::vector<AgentOptions> options,
           std::vector<AgentBehavior*> behaviors) {
  Match match;
  StandinServer server(config);
  std::string error;
  EXPECT_TRUE(server.Listen(&error)) << error;
  std::thread serve([&] { match.server_reason = server.Run(); });
  match.stats.resize(behaviors.size());
  match.exit_codes.resize(behaviors.size());
  std::vector<std::thread> agents;
  for (std::size_t k = 0; k < behaviors.size(); ++k) {
    options[k].port = server.agent_port();
    // Agents join one after the other, as the real server needs (recorded/README).
    while (server.initialised_agents() < static_cast<int>(k) && !server.stopped()) {
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    agents.emplace_back([&, k] {
      match.exit_codes[k] = RunAgent(options[k], *behaviors[k], &match.stats[k]);
    });
  }
  for (std::thread& t : agents) t.join();
  serve.join();
  match.agents = server.agents();
  match.ball_x = server.ball_x();
  match.ball_y = server.ball_y();
  return match;
}

AgentOptions Beamed(double x, double y, double deg, int unum = 1) {
  AgentOptions o;
  o.unum = unum;
  o.beam = true;
  o.beam_x = x;
  o.beam_y = y;
  o.beam_deg = deg;
  return o;
}

StandinConfig Game(long cycles) {
  StandinConfig c;
  c.max_cycles = cycles;
  c.kickoff_after = 20;
  c.wall_timeout_s = 60;
  return c;
}

TEST(AgentOptions, ParsesTheDocumentedOptions) {
  const char* argv[] = {"agent", "--host", "localhost", "--port", "3101", "--team", "Kouretes",
                        "--unum", "3", "--beam", "-2.5,1,90", "--cycles", "100"};
  AgentOptions o;
  bool help = false;
  std::string error;
  ASSERT_TRUE(ParseAgentOptions(13, argv, &o, &help, &error)) << error;
  EXPECT_EQ(o.host, "localhost");
  EXPECT_EQ(o.port, 3101);
  EXPECT_EQ(o.team, "Kouretes");
  EXPECT_EQ(o.unum, 3);
  EXPECT_TRUE(o.beam);
  EXPECT_EQ(o.beam_x, -2.5);
  EXPECT_EQ(o.beam_y, 1);
  EXPECT_EQ(o.beam_deg, 90);
  EXPECT_EQ(o.max_cycles, 100);
}

TEST(AgentOptions, RejectsBadValuesWithAMessage) {
  AgentOptions o;
  bool help = false;
  std::string error;
  const char* bad_beam[] = {"agent", "--beam", "1,2"};
  EXPECT_FALSE(ParseAgentOptions(3, bad_beam, &o, &help, &error));
  EXPECT_EQ(error, "bad --beam '1,2': expected x,y,deg");
  const char* bad_port[] = {"agent", "--port", "70000"};
  EXPECT_FALSE(ParseAgentOptions(3, bad_port, &o, &help, &error));
  EXPECT_EQ(error, "bad --port '70000': expected 1..65535");
  const char* bad_team[] = {"agent", "--team", "a b"};
  EXPECT_FALSE(ParseAgentOptions(3, bad_team, &o, &help, &error));
  const char* missing[] = {"agent", "--unum"};
  EXPECT_FALSE(ParseAgentOptions(2, missing, &o, &help, &error));
  EXPECT_EQ(error, "missing value for --unum");
  const char* unknown[] = {"agent", "--speed", "3"};
  EXPECT_FALSE(ParseAgentOptions(3, unknown, &o, &help, &error));
  EXPECT_EQ(error, "unknown option '--speed'");
}

TEST(AgentOptions, TakesWalkParametersAndATimeout) {
  AgentOptions o;
  bool help = false;
  std::string error;
  const char* good[] = {"agent", "--walk", "frequency=2,step_length=0.05", "--timeout", "90"};
  ASSERT_TRUE(ParseAgentOptions(5, good, &o, &help, &error)) << error;
  EXPECT_EQ(o.walk_params, "frequency=2,step_length=0.05");
  EXPECT_EQ(o.receive_timeout_ms, 90000);
  const char* bad_walk[] = {"agent", "--walk", "stride=3"};
  EXPECT_FALSE(ParseAgentOptions(3, bad_walk, &o, &help, &error));
  EXPECT_EQ(error.rfind("bad walk parameter 'stride=3': expected name=value, the name one of "
                        "frequency step_length ", 0),
            0u)
      << error;
  const char* bad_timeout[] = {"agent", "--timeout", "0"};
  EXPECT_FALSE(ParseAgentOptions(3, bad_timeout, &o, &help, &error));
  EXPECT_EQ(error, "bad --timeout '0': expected 1..3600 seconds");
}

TEST(Agent, FailsCleanlyWhenNoServerListens) {
  AgentOptions o;
  o.port = 1;  // nothing listens on port 1 of the loopback
  Scripted stand([](AgentContext&) {});
  AgentStats stats;
  EXPECT_EQ(RunAgent(o, stand, &stats), 1);
  EXPECT_FALSE(stats.handshake_done);
}

TEST(Agent, EndsCleanlyWhenTheServerCloses) {
  Scripted stand([](AgentContext& c) { c.motion = MotionRequest::Stand(); });
  Match m = Play(Game(60), {Beamed(-3, 0, 0)}, {&stand});
  EXPECT_EQ(m.exit_codes[0], 0);
  EXPECT_TRUE(m.stats[0].server_closed);
  EXPECT_TRUE(m.stats[0].handshake_done);
  EXPECT_EQ(m.stats[0].cycles, 60);
  EXPECT_EQ(m.stats[0].parse_errors, 0);
  ASSERT_EQ(m.agents.size(), 1u);
  EXPECT_NEAR(m.agents[0].x, -3, 1e-6);  // beamed, and standing still
}

TEST(Agent, WalksForwardAtAPlausibleSpeed) {
  MotionRequest walk = MotionRequest::Walk(1, 0);
  Scripted walker([&](AgentContext& c) { c.motion = walk; });
  Match m = Play(Game(520), {Beamed(-5, 0, 0)}, {&walker});
  ASSERT_EQ(m.agents.size(), 1u);
  double metres = m.agents[0].x + 5;
  // 500 cycles = 10 s. The stand-in's walk speed comes from the gait's stride; the same gait
  // walked 0.1-0.2 m/s on rcssserver3d (docs/frameworks/simspark.md).
  EXPECT_GT(metres, 0.8);
  EXPECT_LT(metres, 5.0);
  EXPECT_NEAR(m.agents[0].y, 0, 0.05);
  EXPECT_NEAR(m.agents[0].heading_deg, 0, 1);
  // The agent's own estimate agrees with the stand-in's truth.
  EXPECT_NEAR(m.stats[0].last_pose.x, m.agents[0].x, 0.3);
}

TEST(Agent, TurnsInPlaceBothWays) {
  for (double dir : {1.0, -1.0}) {
    MotionRequest turn = MotionRequest::Turn(dir);
    Scripted turner([&](AgentContext& c) { c.motion = turn; });
    Match m = Play(Game(200), {Beamed(-3, 0, 0)}, {&turner});
    ASSERT_EQ(m.agents.size(), 1u);
    EXPECT_GT(dir * m.agents[0].heading_deg, 20) << dir;
    EXPECT_NEAR(m.agents[0].x, -3, 0.05);
    EXPECT_NEAR(m.agents[0].y, 0, 0.05);
  }
}

TEST(Agent, WalksToARelativeTarget) {
  // Asked once the beam has been seen, so "relative" means relative to the beam spot.
  MotionRequest go = MotionRequest::WalkTo(1.5, 1.0);
  Scripted walker([&](AgentContext& c) {
    c.motion = c.cycle < 40 ? MotionRequest::Stand() : go;
  });
  Match m = Play(Game(1200), {Beamed(-6, -2, 0)}, {&walker});
  ASSERT_EQ(m.agents.size(), 1u);
  EXPECT_NEAR(m.agents[0].x, -4.5, 0.4);
  EXPECT_NEAR(m.agents[0].y, -1.0, 0.4);
}

TEST(Agent, GetsUpFromTheFrontAndFromTheBack) {
  for (bool front : {true, false}) {
    StandinConfig config = Game(400);
    config.knock_downs.push_back({1, 60, front});
    BallChaser chaser;
    Match m = Play(config, {Beamed(-3, 0, 0)}, {&chaser});
    ASSERT_EQ(m.agents.size(), 1u);
    EXPECT_EQ(m.stats[0].falls, 1) << front;
    EXPECT_EQ(m.agents[0].get_ups, 1) << front;
    EXPECT_FALSE(m.agents[0].fallen) << front;
  }
}

TEST(Agent, GetsUpByReflexWhenTheBehaviorKeepsAskingToWalk) {
  // Seen on rcssserver3d: a behavior stuck in a state that does not check for falls.
  StandinConfig config = Game(400);
  config.knock_downs.push_back({1, 60, true});
  MotionRequest walk = MotionRequest::Walk(1, 0);
  Scripted walker([&](AgentContext& c) { c.motion = walk; });
  Match m = Play(config, {Beamed(-3, 0, 0)}, {&walker});
  ASSERT_EQ(m.agents.size(), 1u);
  EXPECT_EQ(m.stats[0].falls, 1);
  EXPECT_EQ(m.agents[0].get_ups, 1);
  EXPECT_FALSE(m.agents[0].fallen);
}

TEST(Agent, BallChaserFindsTurnsToAndReachesTheBall) {
  BallChaser chaser;
  // Facing away from the ball: it has to search, turn and walk.
  Match m = Play(Game(2500), {Beamed(-2.5, 1.0, 120)}, {&chaser});
  ASSERT_EQ(m.agents.size(), 1u);
  const AgentStats& s = m.stats[0];
  EXPECT_GT(s.first_ball_seen_cycle, 0);
  ASSERT_GT(s.reached_ball_cycle, 0);
  EXPECT_LT(s.reached_ball_cycle, 2000);
  double distance = std::hypot(m.agents[0].x - m.ball_x, m.agents[0].y - m.ball_y);
  EXPECT_LT(distance, 0.35);
  EXPECT_EQ(s.falls, 0);
  EXPECT_EQ(chaser.state(), BallChaser::State::kPossess);
}

TEST(Agent, SupportKeepsTwoMetresBehindTheBallAndGuardStaysBeforeTheGoal) {
  MotionRequest support = MotionRequest::SupportBall(2.0).Saying("sup", 1.0);
  MotionRequest guard = MotionRequest::GuardGoal();
  Scripted supporter([&](AgentContext& c) { c.motion = support; });
  Scripted goalie([&](AgentContext& c) { c.motion = guard; });
  StandinConfig config = Game(2500);
  config.kickoff_agents = 2;  // both beamed before the kick-off, however late the second joins
  Match m = Play(config, {Beamed(-6, 3, 0, 1), Beamed(-9, -3, 0, 2)}, {&supporter, &goalie});
  ASSERT_EQ(m.agents.size(), 2u);
  // Supporter: on the ball-to-own-goal line, 2 m from the ball at the origin.
  EXPECT_NEAR(m.agents[0].x, -2.0, 0.45);
  EXPECT_NEAR(m.agents[0].y, 0.0, 0.45);
  // Guard: 1 m before the own goal's centre.
  EXPECT_NEAR(m.agents[1].x, -14.0, 0.5);
  EXPECT_NEAR(m.agents[1].y, 0.0, 0.6);
  // The supporter repeated its message about once a second (50 s of play would be 50).
  EXPECT_GE(m.agents[0].said.size(), 40u);
  EXPECT_LE(m.agents[0].said.size(), 52u);
}

TEST(Agent, BallChaserPausesWhenTheGameIsOver) {
  StandinConfig config = Game(400);
  config.half_time = 2;  // game over 2 s after kick-off
  BallChaser chaser;
  Match m = Play(config, {Beamed(-5, 0, 0)}, {&chaser});
  EXPECT_EQ(m.stats[0].last_game.playMode, "GameOver");
  EXPECT_EQ(chaser.state(), BallChaser::State::kPause);
}

TEST(Agent, TwoAgentsPlayTogether) {
  BallChaser one, two;
  // Agent 2 may join some hundred cycles late on a loaded machine: the kick-off waits for it
  // (joined after the kick-off, it could not beam and started 16 m from the ball).
  StandinConfig config = Game(3000);
  config.kickoff_agents = 2;
  Match m = Play(config, {Beamed(-3, 2, 0, 1), Beamed(-3, -2, 0, 2)}, {&one, &two});
  ASSERT_EQ(m.agents.size(), 2u);
  EXPECT_EQ(m.agents[0].unum, 1);
  EXPECT_EQ(m.agents[1].unum, 2);
  for (const AgentStats& s : m.stats) {
    EXPECT_GT(s.reached_ball_cycle, 0) << "after " << s.cycles << " cycles, the ball at "
                                       << s.last_ball.distance << " m";
  }
}

}  // namespace
}  // namespace kse::simspark
