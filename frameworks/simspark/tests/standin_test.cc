// Tests that the stand-in server speaks the protocol seen on the real server (recorded/README).
#include "standin/standin_server.h"

#include <gtest/gtest.h>

#include <atomic>
#include <string>
#include <thread>

#include "recorded.h"
#include "simspark/connection.h"
#include "simspark/perception.h"

namespace kse::simspark {
namespace {

// A server on ephemeral ports, running in a thread for the life of the fixture.
class Standin {
 public:
  explicit Standin(StandinConfig config) : server_(std::move(config)) {
    std::string error;
    EXPECT_TRUE(server_.Listen(&error)) << error;
    thread_ = std::thread([this] { reason_ = server_.Run(); });
  }
  ~Standin() {
    server_.RequestStop();
    if (thread_.joinable()) thread_.join();
  }
  int port() const { return server_.agent_port(); }
  int trainer_port() const { return server_.trainer_port(); }
  StandinServer& server() { return server_; }
  void Join() { thread_.join(); }

 private:
  StandinServer server_;
  std::thread thread_;
  std::string reason_;
};

StandinConfig Quick() {
  StandinConfig c;
  c.max_cycles = 400;
  c.wall_timeout_s = 20;
  return c;
}

// The top-level heads of a message, with each HJ's and FRP's name: its "shape".
std::string Shape(const std::string& message) {
  SexpDocument doc;
  if (!doc.Parse(message)) return "unparsable: " + doc.error();
  std::string shape;
  for (std::int32_t n = doc.First(SexpDocument::kRoot); n >= 0; n = doc.Next(n)) {
    shape += doc.Head(n);
    std::int32_t name = doc.FindChild(n, "n");
    if (name >= 0 && (doc.Head(n) == "HJ" || doc.Head(n) == "FRP")) {
      shape += ":";
      shape += doc.Text(doc.At(name, 1));
    }
    shape += " ";
  }
  return shape;
}

class Client {
 public:
  explicit Client(int port) {
    std::string error;
    EXPECT_TRUE(connection_.Connect("127.0.0.1", port, &error)) << error;
  }
  std::string Receive() {
    std::string message;
    EXPECT_EQ(connection_.Receive(&message, 5000), Connection::Result::kOk);
    std::string error;
    EXPECT_TRUE(parser_.Parse(message, &last_, &error)) << error << "\n" << message;
    return message;
  }
  void Send(const std::string& text) { EXPECT_EQ(connection_.Send(text), Connection::Result::kOk); }
  // Scene, first message, init, then `cycles` lock-step cycles.
  void Join(const std::string& team, int unum, int cycles) {
    Send("(scene rsg/agent/nao/nao.rsg)");
    Receive();
    Send("(init (unum " + std::to_string(unum) + ")(teamname " + team + "))");
    for (int k = 0; k < cycles; ++k) {
      Receive();
      Send("(syn)");
    }
  }
  const Perception& last() const { return last_; }
  Connection& connection() { return connection_; }

 private:
  Connection connection_;
  PerceptionParser parser_;
  Perception last_;
};

TEST(Standin, HandshakeAnnouncesUnumAndSideInExactlyOneMessage) {
  Standin standin(Quick());
  Client client(standin.port());
  client.Send("(scene rsg/agent/nao/nao.rsg)");
  client.Receive();  // the first perception comes before init
  EXPECT_TRUE(client.last().has_time);
  EXPECT_EQ(client.last().game_state.unum, 0);
  EXPECT_TRUE(client.last().vision.present);
  client.Send("(init (unum 0)(teamname KSE))");
  int announcing = -1;
  for (int k = 0; k < 10; ++k) {
    client.Receive();
    if (client.last().game_state.unum != 0) {
      EXPECT_EQ(announcing, -1) << "announced twice";
      announcing = k;
      EXPECT_EQ(client.last().game_state.unum, 1);
      EXPECT_EQ(client.last().game_state.side, Side::kLeft);
    }
    client.Send("(syn)");
  }
  // Not on the message right after init (it waits a cycle, as recorded); how much later depends
  // on timing, since the first five cycles do not wait for (syn).
  EXPECT_GE(announcing, 1);
  EXPECT_LE(announcing, 6);
}

TEST(Standin, MessagesHaveTheRecordedShapeAndSeeEveryThirdCycle) {
  auto recorded = testing::LoadRecorded("cycles.txt");
  Standin standin(Quick());
  Client client(standin.port());
  client.Join("KSE", 1, 20);
  int sees = 0;
  std::string with_see, without_see;
  for (int k = 0; k < 30; ++k) {
    std::string message = client.Receive();
    if (client.last().vision.present) {
      ++sees;
      with_see = message;
    } else {
      without_see = message;
    }
    client.Send("(syn)");
  }
  EXPECT_EQ(sees, 10);
  EXPECT_EQ(Shape(without_see), Shape(recorded[0]));
  // The recorded See sits after hj2 and before raj1, as the stand-in's does.
  std::string recorded_shape = Shape(recorded[2]), shape = Shape(with_see);
  EXPECT_EQ(shape, recorded_shape);
  EXPECT_TRUE(client.last().left_foot.contact);
  EXPECT_NEAR(client.last().acc.z, 9.81, 0.01);
}

TEST(Standin, WaitsForSynAfterTheFirstCycles) {
  Standin standin(Quick());
  Client client(standin.port());
  client.Join("KSE", 1, 8);
  // The first five cycles run ahead without (syn), so drain what is still in flight.
  std::string message;
  while (client.connection().Receive(&message, 300) == Connection::Result::kOk) {
  }
  // No (syn) any more: the server must not advance.
  EXPECT_EQ(client.connection().Receive(&message, 300), Connection::Result::kTimeout);
  client.Send("(syn)");
  EXPECT_EQ(client.connection().Receive(&message, 2000), Connection::Result::kOk);
  EXPECT_EQ(client.connection().Receive(&message, 300), Connection::Result::kTimeout);
}

TEST(Standin, JointSpeedsShowTwoMessagesLaterAndPersist) {
  Standin standin(Quick());
  Client client(standin.port());
  client.Join("KSE", 1, 10);
  // The first five cycles do not wait for (syn): on a loaded machine the server has sent several
  // perceptions before the client answers the first, and stays that far ahead, so "two messages
  // later" would count stale ones. Drain them; then every (syn) buys exactly one cycle.
  std::string stale;
  while (client.connection().Receive(&stale, 1000) == Connection::Result::kOk) {
  }
  client.Send("(syn)");
  std::vector<double> hj1;
  for (int k = 0; k < 8; ++k) {
    client.Receive();
    hj1.push_back(client.last().joint_deg[0]);
    client.Send(k < 4 ? "(he1 1.0)(syn)" : "(syn)");
  }
  // As in recorded/joints.txt: 0, 0, 1.15, 2.29, ... and still rising after the last command.
  EXPECT_NEAR(hj1[0], 0, 1e-9);
  EXPECT_NEAR(hj1[1], 0, 1e-9);
  EXPECT_NEAR(hj1[2], 1.15, 0.011);
  EXPECT_NEAR(hj1[3], 2.29, 0.011);
  EXPECT_GT(hj1[7], hj1[6]);
}

TEST(Standin, BeamPlacesTheRobotAsTheRealServerDid) {
  Standin standin(Quick());
  Client client(standin.port());
  client.Join("KSE", 1, 5);
  client.Receive();
  client.Send("(beam -3 0 0)(syn)");
  Polar g2r, ball;
  bool seen = false;
  for (int k = 0; k < 8; ++k) {
    client.Receive();
    const VisionPercept& v = client.last().vision;
    if (k >= 2 && v.present && v.landmark_seen[static_cast<int>(Landmark::kG2R)] && v.ball_seen) {
      g2r = v.landmark[static_cast<int>(Landmark::kG2R)];
      ball = v.ball;
      seen = true;
    }
    client.Send("(syn)");
  }
  ASSERT_TRUE(seen);
  EXPECT_NEAR(g2r.distance, 18.0, 0.2);  // recorded: about 18.0 m
  EXPECT_NEAR(ball.distance, 3.06, 0.1); // recorded: about 3.06 m
}

TEST(Standin, TrainerKickOffStartsTheClock) {
  Standin standin(Quick());
  Client client(standin.port());
  client.Join("KSE", 1, 5);
  client.Receive();
  EXPECT_EQ(client.last().game_state.play_mode, PlayMode::kBeforeKickOff);
  Connection trainer;
  std::string error;
  ASSERT_TRUE(trainer.Connect("127.0.0.1", standin.trainer_port(), &error)) << error;
  ASSERT_EQ(trainer.Send("(kickOff Left)"), Connection::Result::kOk);
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  client.Send("(syn)");
  int kicked_off_at = -1;
  double first_t = -1;
  for (int k = 0; k < 8; ++k) {
    client.Receive();
    if (client.last().game_state.play_mode == PlayMode::kKickOffLeft && kicked_off_at < 0) {
      kicked_off_at = k;
      first_t = client.last().game_state.game_time;
    }
    client.Send("(syn)");
  }
  ASSERT_GE(kicked_off_at, 0);
  EXPECT_LE(kicked_off_at, 5);  // the first cycles free-run, so a loaded machine shifts it
  EXPECT_NEAR(first_t, 0.02, 1e-9);
  EXPECT_GT(client.last().game_state.game_time, first_t);
}

TEST(Standin, TwoAgentsHearASayWithDirectionAndSelf) {
  Standin standin(Quick());
  Client one(standin.port());
  one.Join("KSE", 1, 10);
  Client two(standin.port());
  // Agent 1 keeps cycling while agent 2 joins: both must sync for the server to advance.
  std::atomic<bool> say{false}, stop{false};
  std::vector<HearPercept> heard_by_one;
  std::thread keep([&] {
    PerceptionParser parser;
    Perception p;
    std::string message, error;
    bool said = false;
    while (!stop.load()) {
      if (one.connection().Receive(&message, 50) != Connection::Result::kOk) continue;
      EXPECT_TRUE(parser.Parse(message, &p, &error)) << error;
      for (const HearPercept& h : p.hear) heard_by_one.push_back(h);
      bool now = say.load() && !said;
      said |= now;
      one.connection().Send(now ? "(say hello)(syn)" : "(syn)");
    }
  });
  two.Join("KSE", 2, 3);
  say.store(true);
  std::vector<HearPercept> heard;
  for (int k = 0; k < 8; ++k) {
    two.Receive();
    for (const HearPercept& h : two.last().hear) heard.push_back(h);
    two.Send("(syn)");
  }
  stop.store(true);
  keep.join();
  ASSERT_EQ(heard.size(), 1u);
  EXPECT_EQ(heard[0].message, "hello");
  EXPECT_EQ(heard[0].team, "KSE");
  EXPECT_FALSE(heard[0].self);
  ASSERT_EQ(heard_by_one.size(), 1u);
  EXPECT_TRUE(heard_by_one[0].self);
}

TEST(Standin, ClosesEveryConnectionAtTheCycleLimit) {
  StandinConfig config = Quick();
  config.max_cycles = 30;
  Standin standin(config);
  Client client(standin.port());
  client.Send("(scene rsg/agent/nao/nao.rsg)");
  std::string message;
  int received = 0;
  Connection::Result r;
  while ((r = client.connection().Receive(&message, 3000)) == Connection::Result::kOk) {
    ++received;
    client.connection().Send("(syn)");  // may fail once the server has gone
  }
  EXPECT_EQ(r, Connection::Result::kClosed);
  EXPECT_EQ(received, 30);
}

// --play-cycles and --knock-down U:+C count from the kick-off, so a team whose join took longer
// (on a loaded machine the server steps while a launcher waits for the next agent) still plays a
// game of the same length, and the knock-down still comes at the same moment of it. A limit
// counted from the server's start shortened the team test's game by the join's length.
TEST(Standin, PlayCyclesAndKnockDownsCountFromTheKickOffHoweverLongTheJoinTook) {
  for (int join : {6, 90}) {
    StandinConfig config = Quick();
    config.max_cycles = 1000;
    config.play_cycles = 40;
    config.knock_downs.push_back({1, 15, true, true});
    Standin standin(config);
    Client client(standin.port());
    client.Join("KSE", 1, join);
    Connection trainer;
    std::string error;
    ASSERT_TRUE(trainer.Connect("127.0.0.1", standin.trainer_port(), &error)) << error;
    ASSERT_EQ(trainer.Send("(kickOff Left)"), Connection::Result::kOk);
    int played = 0, fallen_at = -1;
    std::string message;
    PerceptionParser parser;
    Perception p;
    while (client.connection().Receive(&message, 3000) == Connection::Result::kOk) {
      ASSERT_TRUE(parser.Parse(message, &p, &error)) << error;
      if (p.game_state.play_mode != PlayMode::kBeforeKickOff) {
        if (fallen_at < 0 && p.has_acc && p.acc.y < -5) fallen_at = played;
        ++played;
      }
      client.connection().Send("(syn)");  // may fail once the server has gone
    }
    standin.Join();
    EXPECT_EQ(played, 40) << "join of " << join << " cycles";
    EXPECT_EQ(fallen_at, 15) << "join of " << join << " cycles";
    EXPECT_EQ(standin.server().cycle(), standin.server().kickoff_cycle() + 39);
    EXPECT_GT(standin.server().kickoff_cycle(), join);
  }
}

}  // namespace
}  // namespace kse::simspark
