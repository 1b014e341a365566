// Generated LogicalAgent and player_1 behaviors, run on the scripted base code (fake_base/): what they send
// goes out over say in the base code's slot without a runtime error, and a team mate's say comes in as
// the event of the same name.
#include <gtest/gtest.h>

#include <map>
#include <memory>
#include <string>

#include "fake_base_code.h"
#include "kse/runtime/error.h"
#include "kse_villa/statechart_nao_behavior.h"
#include "kse_villa/team_say.h"

namespace LogicalAgent {
NaoBehavior* NewVillaBehavior(const std::string& teamName, int uNum,
                              const std::map<std::string, std::string>& namedParams, const std::string& rsg);
}
namespace player_1 {
NaoBehavior* NewVillaBehavior(const std::string& teamName, int uNum,
                              const std::map<std::string, std::string>& namedParams, const std::string& rsg);
}

namespace {

using kse::villa::SaidMessage;

struct ErrorCount {
  int total = 0;
  int no_hub = 0;
};

void CountError(const kse::rt::Error& error, void* user) {
  auto* count = static_cast<ErrorCount*>(user);
  ++count->total;
  if (error.id == kse::rt::ErrorId::kNoHub) ++count->no_hub;
}

class SayHear : public ::testing::Test {
 protected:
  void SetUp() override {
    fake_base::TheWorld() = fake_base::World();
    kse::rt::SetDefaultErrorHandler(&CountError, &errors_);
  }
  void TearDown() override { kse::rt::SetDefaultErrorHandler(nullptr, nullptr); }

  // One server cycle at cycle `c`: the behavior's Think() on `message`.
  static std::string Cycle(NaoBehavior& agent, long c, const std::string& message = "(time (now 0))") {
    fake_base::TheWorld().time = static_cast<double>(c) * 0.02;
    fake_base::TheWorld().ball_seen = fake_base::TheWorld().time;
    return agent.Think(message);
  }

  ErrorCount errors_;
  std::map<std::string, std::string> params_;
};

// Before the bridge: 'kse runtime: E500 no message hub in LogicalAgent: inform' once per step.
TEST_F(SayHear, LogicalAgentSendsInformOverSayWithoutARuntimeError) {
  std::unique_ptr<NaoBehavior> agent(LogicalAgent::NewVillaBehavior("KSE", 1, params_, "rsg"));
  std::string said;
  int says = 0;
  for (long c = 0; c < 200; ++c) {
    const std::string action = Cycle(*agent, c);
    for (size_t at = action.find("(say "); at != std::string::npos; at = action.find("(say ", at + 1)) ++says;
    if (action.find("(say K") != std::string::npos) said = action.substr(action.find("(say K") + 5);
  }
  EXPECT_GT(fake_base::TheWorld().select_calls, 100);
  EXPECT_EQ(errors_.no_hub, 0);
  EXPECT_EQ(errors_.total, 0);
  // Uniform number 1 (role 1) broadcasts inform with the content mine (the ball is in sight).
  ASSERT_FALSE(said.empty());
  SaidMessage m;
  ASSERT_TRUE(kse::villa::DecodeSay(said.substr(0, said.find(')')), &m)) << said;
  EXPECT_EQ(m.sender, 1);
  EXPECT_EQ(m.receiver, kse::rt::kAnyRole);
  EXPECT_EQ(m.event, "inform");
  EXPECT_EQ(m.content, "mine");
  // One say per slot (cycles 0, 22, 44, ...: 10 in 200 cycles), never two in one cycle.
  EXPECT_EQ(says, 10);
}

TEST_F(SayHear, TheBaseCodesOwnMessageKeepsEveryOtherTurn) {
  std::unique_ptr<NaoBehavior> agent(LogicalAgent::NewVillaBehavior("KSE", 2, params_, "rsg"));
  fake_base::TheWorld().unum = 2;
  int base = 0;
  int kse = 0;
  for (long c = 0; c < 22 * 8; ++c) {
    const std::string action = Cycle(*agent, c);
    if (action.find("(say abcDEF012xyz)") != std::string::npos) {
      ++base;
      EXPECT_EQ(c % 22, 2);
    }
    if (action.find("(say K") != std::string::npos) {
      ++kse;
      EXPECT_EQ(c % 22, 2);
    }
  }
  EXPECT_EQ(base, 4);
  EXPECT_EQ(kse, 4);
}

TEST_F(SayHear, ATeamMatesInformIsPostedAsTheEventOfTheSameName) {
  auto* agent = dynamic_cast<kse::villa::StatechartNaoBehavior*>(player_1::NewVillaBehavior("KSE", 2, params_, "rsg"));
  ASSERT_NE(agent, nullptr);
  std::unique_ptr<NaoBehavior> owner(agent);
  fake_base::TheWorld().unum = 2;
  SaidMessage mine;
  mine.sender = 1;
  mine.event = "inform";
  mine.content = "mine";
  std::string wire;
  ASSERT_TRUE(kse::villa::EncodeSay(mine, &wire));
  Cycle(*agent, 1);
  Cycle(*agent, 2, "(time (now 0.04))(hear KSE 0.04 -30 " + wire + ")(hear OTHER 0.04 20 " + wire + ")");
  EXPECT_EQ(agent->teamSay().stats().heard, 1);       // the other team's is ignored
  EXPECT_EQ(agent->teamSay().stats().delivered, 1);   // player_1 listens for inform
  Cycle(*agent, 3, "(time (now 0.06))(hear KSE 0.06 self " + wire + ")");
  EXPECT_EQ(agent->teamSay().stats().heard, 1);       // its own, heard back: not a team mate's
  EXPECT_EQ(errors_.total, 0);
}

TEST(TeamSayWire, RoundTripsAndRejectsOtherFormats) {
  SaidMessage m;
  m.sender = 3;
  m.receiver = 2;
  m.event = "help";
  m.content = "x_1";
  std::string wire;
  ASSERT_TRUE(kse::villa::EncodeSay(m, &wire));
  SaidMessage back;
  ASSERT_TRUE(kse::villa::DecodeSay(wire, &back));
  EXPECT_EQ(back, m);
  std::string broken = wire;
  broken[4] = broken[4] == 'e' ? 'f' : 'e';
  EXPECT_FALSE(kse::villa::DecodeSay(broken, &back));
  EXPECT_FALSE(kse::villa::DecodeSay("abcDEF012xyz", &back));  // the base code's alphabet has no '.'
  m.content = "far too long for a say";
  EXPECT_FALSE(kse::villa::EncodeSay(m, &wire));
  m.content = "a b";
  EXPECT_FALSE(kse::villa::EncodeSay(m, &wire));
}

}  // namespace
