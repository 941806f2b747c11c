#include "fahv/recording/source_check.hpp"

#include <gtest/gtest.h>

namespace fahv::recording {
namespace {

WriterFacts writer(const std::string& guid, const std::string& name,
                   const std::string& flight = "f1",
                   std::vector<std::string> partitions = {"", "fahv.f1"}) {
  WriterFacts w;
  w.guid = guid;
  w.discovered = true;
  w.participant = name;
  w.flight = flight;
  w.host = "h";
  w.pid = 42;
  w.participant_guid = "p." + guid;
  w.partitions_known = true;
  w.partitions = std::move(partitions);
  return w;
}

struct Fixture {
  // Horizon 100 steps, look-ahead slack 10, a survivor keeps 4 samples.
  SourceCheck check{"f1", SourceLimits{100, 10, 4}};
  std::size_t state =
      check.add_feed({"/fahv/_batch/plant/state", "plant_node", "controller_node", true});
  std::size_t control =
      check.add_feed({"/fahv/_batch/control", "controller_node", "plant_node", true});
  std::size_t clock = check.add_feed({"/clock", "plant_node", "", false});
};

TEST(SourceCheck, ThePublishersStepsAreRecordedOnceInOrder) {
  Fixture f;
  const auto p = f.check.admit(f.state, writer("w1", "plant_node"));
  EXPECT_EQ(f.check.sources()[p].role, Role::publisher);
  for (std::uint64_t k = 0; k <= 5; ++k) EXPECT_EQ(f.check.check(p, k), Verdict::record) << k;
  EXPECT_EQ(f.check.sources()[p].recorded, 6u);
  EXPECT_TRUE(f.check.take_notes().empty());
  EXPECT_EQ(f.check.refused_total(), 0u);
}

TEST(SourceCheck, AStepBeyondTheHorizonIsRefusedAndTheRealStepsStillPass) {
  Fixture f;
  const auto p = f.check.admit(f.state, writer("w1", "plant_node"));
  EXPECT_EQ(f.check.check(p, 0), Verdict::record);
  EXPECT_EQ(f.check.check(p, 1'000'000'000), Verdict::refused);
  EXPECT_EQ(f.check.check(p, 1), Verdict::record) << "the forged step poisons nothing";
  const auto notes = f.check.take_notes();
  ASSERT_EQ(notes.size(), 1u);
  EXPECT_NE(notes[0].find("step 1000000000 is beyond the flight's last step 100"),
            std::string::npos)
      << notes[0];
  EXPECT_NE(notes[0].find("writer w1 of plant_node (host h, pid 42)"), std::string::npos);
  EXPECT_EQ(f.check.sources()[p].refused, 1u);
}

TEST(SourceCheck, StepsThatDoNotIncreaseOrRunFarAheadAreRefused) {
  Fixture f;
  const auto p = f.check.admit(f.state, writer("w1", "plant_node"));
  const auto c = f.check.admit(f.control, writer("w2", "controller_node"));
  EXPECT_EQ(f.check.check(p, 3), Verdict::record);
  EXPECT_EQ(f.check.check(p, 3), Verdict::refused);
  EXPECT_EQ(f.check.check(p, 2), Verdict::refused);
  EXPECT_NE(f.check.sources()[p].reason.find("step 3 after step 3 from the same writer"),
            std::string::npos)
      << f.check.sources()[p].reason;
  // The other feed is at step 3: 13 is the furthest a feed may be ahead.
  EXPECT_EQ(f.check.check(c, 13), Verdict::record);
  EXPECT_EQ(f.check.check(c, 14 + 10), Verdict::refused);
  EXPECT_NE(f.check.sources()[c].reason.find("more than 10 steps ahead of the flight"),
            std::string::npos)
      << f.check.sources()[c].reason;
}

TEST(SourceCheck, WritersOfAnotherFlightAnotherNodeOrAWildcardPartitionAreRefused) {
  Fixture f;
  struct Case {
    WriterFacts w;
    std::string why;
  };
  WriterFacts undiscovered = writer("u", "plant_node");
  undiscovered.discovered = false;
  WriterFacts untrusted = writer("t", "plant_node");
  untrusted.trusted = false;
  const std::vector<Case> cases = {
      {writer("a", "plant_node", "f2"), "announces flight 'f2', not this flight's 'f1'"},
      {writer("b", "plant_node", ""), "not a fahvsim node"},
      {writer("c", "reference_node"), "participant 'reference_node' does not publish"},
      {writer("d", "plant_node", "f1", {"fahv.*"}), "its partition 'fahv.*' is not this flight's"},
      {writer("e", "plant_node", "f1", {"", "fahv.f2"}), "its partition 'fahv.f2'"},
      {undiscovered, "never discovered"},
      {untrusted, "has not authenticated"},
  };
  for (const Case& c : cases) {
    const auto s = f.check.admit(f.state, c.w);
    EXPECT_EQ(f.check.sources()[s].role, Role::refused) << c.w.guid;
    EXPECT_EQ(f.check.check(s, 0), Verdict::refused);
    EXPECT_EQ(f.check.check(s, 1), Verdict::refused);
    EXPECT_NE(f.check.sources()[s].reason.find(c.why), std::string::npos)
        << c.w.guid << ": " << f.check.sources()[s].reason;
    EXPECT_EQ(f.check.sources()[s].refused, 2u);
  }
  EXPECT_EQ(f.check.take_notes().size(), cases.size()) << "one note per source";
  // The real publisher still comes first on its role.
  const auto p = f.check.admit(f.state, writer("w1", "plant_node"));
  EXPECT_EQ(f.check.sources()[p].role, Role::publisher);
  EXPECT_EQ(f.check.refused_total(), 2 * cases.size());
}

// Under DDS-Security a participant's authentication may be reported just
// after its writer matched: the writer is decided again once it is known.
TEST(SourceCheck, AWriterOfAParticipantNotYetAuthenticatedIsDecidedAgainLater) {
  Fixture f;
  WriterFacts w = writer("w1", "plant_node");
  w.trusted = false;
  const auto s = f.check.admit(f.state, w);
  EXPECT_TRUE(f.check.sources()[s].provisional);
  EXPECT_TRUE(f.check.take_notes().empty()) << "no verdict yet";
  w.trusted = true;
  EXPECT_EQ(f.check.admit(f.state, w), s);
  EXPECT_EQ(f.check.sources()[s].role, Role::publisher);
  EXPECT_FALSE(f.check.sources()[s].provisional);
  EXPECT_EQ(f.check.check(s, 0), Verdict::record);
  EXPECT_TRUE(f.check.take_notes().empty());
}

TEST(SourceCheck, ASecondWriterOfTheSameRoleIsAnIntruderReportedOnce) {
  Fixture f;
  const auto p = f.check.admit(f.state, writer("w1", "plant_node"));
  const auto x = f.check.admit(f.state, writer("w9", "plant_node"));
  EXPECT_EQ(f.check.admit(f.state, writer("w9", "plant_node")), x) << "one source per writer";
  EXPECT_EQ(f.check.sources()[x].role, Role::refused);
  EXPECT_NE(f.check.sources()[x].reason.find("intruder: a second publisher of "
                                             "/fahv/_batch/plant/state in flight f1; the "
                                             "flight's is writer w1 of plant_node"),
            std::string::npos)
      << f.check.sources()[x].reason;
  for (int i = 0; i < 5; ++i) EXPECT_EQ(f.check.check(x, 1'000'000'000), Verdict::refused);
  EXPECT_EQ(f.check.check(p, 0), Verdict::record);
  EXPECT_EQ(f.check.take_notes().size(), 1u);
  EXPECT_EQ(f.check.sources()[x].refused, 5u);
  const std::string line = f.check.sources()[x].summary_line();
  EXPECT_NE(line.find("topic=/fahv/_batch/plant/state; writer=w9; participant=plant_node; "
                      "host=h; pid=42; flight=f1; role=refused; recorded=0; repeated=0; "
                      "refused=5; reason=intruder"),
            std::string::npos)
      << line;
}

TEST(SourceCheck, ARescuersSamplesWaitForThePublishersLossThenFillTheGap) {
  Fixture f;
  const auto p = f.check.admit(f.state, writer("w1", "plant_node"));
  const auto r = f.check.admit(f.state, writer("w2", "controller_node"));
  EXPECT_EQ(f.check.sources()[r].role, Role::rescuer);
  for (std::uint64_t k = 0; k <= 3; ++k) EXPECT_EQ(f.check.check(p, k), Verdict::record);
  // The survivor re-sends steps 2..5 (it got them, the publisher sent 0..3).
  for (std::uint64_t k = 2; k <= 5; ++k) EXPECT_EQ(f.check.check(r, k), Verdict::held);
  EXPECT_EQ(f.check.check(r, 6), Verdict::refused) << "more than a survivor keeps";
  f.check.publisher_lost(f.state);
  EXPECT_EQ(f.check.check(r, 2), Verdict::repeated);
  EXPECT_EQ(f.check.check(r, 3), Verdict::repeated);
  EXPECT_EQ(f.check.check(r, 4), Verdict::record);
  EXPECT_EQ(f.check.check(r, 5), Verdict::record);
  EXPECT_EQ(f.check.sources()[r].held, 0u);
  EXPECT_EQ(f.check.repeated(f.state), 2u);
  EXPECT_EQ(f.check.sources()[r].refused, 1u);
}

TEST(SourceCheck, HeldSamplesOfALivePublishersFeedAreRefusedAtTheEnd) {
  Fixture f;
  f.check.admit(f.state, writer("w1", "plant_node"));
  const auto r = f.check.admit(f.state, writer("w2", "controller_node"));
  EXPECT_EQ(f.check.check(r, 50), Verdict::held);
  EXPECT_EQ(f.check.check(r, 51), Verdict::held);
  f.check.refuse_held(r, 2);
  EXPECT_EQ(f.check.sources()[r].refused, 2u);
  EXPECT_NE(f.check.sources()[r].reason.find("while the feed's publisher was alive"),
            std::string::npos);
}

TEST(SourceCheck, ClockSamplesNeedOnlyTheRightWriter) {
  Fixture f;
  const auto p = f.check.admit(f.clock, writer("w1", "plant_node"));
  const auto x = f.check.admit(f.clock, writer("w3", "controller_node"));
  EXPECT_EQ(f.check.check(p, std::nullopt), Verdict::record);
  EXPECT_EQ(f.check.check(p, std::nullopt), Verdict::record);
  EXPECT_EQ(f.check.check(x, std::nullopt), Verdict::refused);
}

TEST(SourceCheck, AnEmptyFlightIdIsRefusedNamingTheValue) {
  EXPECT_THROW(
      {
        try {
          SourceCheck("", SourceLimits{});
        } catch (const std::invalid_argument& e) {
          EXPECT_NE(std::string(e.what()).find("flight id ''"), std::string::npos);
          throw;
        }
      },
      std::invalid_argument);
}

}  // namespace
}  // namespace fahv::recording
