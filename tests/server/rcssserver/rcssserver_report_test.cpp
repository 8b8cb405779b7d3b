// rcssserver's report lines, written as rcssserver 19.0.0 wrote them in a
// synchronous match whose right-5 was stopped (SIGSTOP) at cycle 324.
#include "server/rcssserver/rcssserver_report.hpp"

#include <gtest/gtest.h>

namespace hamr::server::rcssserver {
namespace {

using Kind = ReportLine::Kind;

TEST(RcssserverReportTest, ReadsTheLinesTheManagerActsOn) {
  const ReportLine missed = read_report_line("Someone missed a cycle at 325");
  EXPECT_EQ(missed.kind, Kind::MissedCycle);
  EXPECT_EQ(missed.cycle, 325);
  EXPECT_EQ(read_report_line("Waiting too long for clients! Exiting").kind, Kind::GaveUpWaiting);
  const ReportLine seed = read_report_line("Simulator Random Seed: 1798093572");
  EXPECT_EQ(seed.kind, Kind::RandomSeed);
  EXPECT_EQ(seed.seed, 1798093572);
}

TEST(RcssserverReportTest, ReadsItsComplaintAboutAnOption) {
  // What it wrote for server::synch_timeout_ms (a hamr-sim option) before
  // exiting with code 1; the line before names the option being parsed.
  const ReportLine refused =
      read_report_line("cmd line args: 1: error: 'server' has no parameter called 'synch_timeout_ms'");
  EXPECT_EQ(refused.kind, Kind::OptionError);
  EXPECT_EQ(refused.text, "'server' has no parameter called 'synch_timeout_ms'");
  EXPECT_EQ(read_report_line("cmd line args: 1: error: while parsing \"server::synch_timeout_ms\"").text,
            "while parsing \"server::synch_timeout_ms\"");
}

TEST(RcssserverReportTest, ReadsTheEndOfAMatchThatRanItsTime) {
  EXPECT_EQ(read_report_line("Game Over. Exiting...").kind, Kind::GameOver);
  // Its results block, tab-indented.
  const ReportLine score = read_report_line("\tScore: 12 - 0");
  EXPECT_EQ(score.kind, Kind::FinalScore);
  EXPECT_EQ(score.left, 12);
  EXPECT_EQ(score.right, 0);
  // A quit for silent clients is no game over.
  EXPECT_EQ(read_report_line("Quit Server. Exiting...").kind, Kind::Other);
  EXPECT_EQ(read_report_line("\tScore: 1 -").kind, Kind::Other);
}

TEST(RcssserverReportTest, OtherLinesAreOther) {
  for (const char* line :
       {"", "A player disconnected : (HAMR 7)", "Kick_off_left", "Someone missed a cycle at",
        "Someone missed a cycle at 12x", "Simulator Random Seed: ", "Quit Server. Exiting...",
        "Using given Simulator Random Seed: 5"}) {
    EXPECT_EQ(read_report_line(line).kind, Kind::Other) << line;
  }
}

TEST(RcssserverReportTest, ARunReachesItsLimitOnceInConsecutiveCycles) {
  MissedCycleRun run(3);
  EXPECT_FALSE(run.missed(325));
  EXPECT_FALSE(run.missed(326));
  EXPECT_TRUE(run.missed(327));
  EXPECT_EQ(run.first(), 325);
  EXPECT_EQ(run.last(), 327);
  // It goes on missing: already told.
  EXPECT_FALSE(run.missed(328));
  EXPECT_FALSE(run.missed(328));
}

TEST(RcssserverReportTest, AGapStartsANewRun) {
  MissedCycleRun run(3);
  EXPECT_FALSE(run.missed(10));
  EXPECT_FALSE(run.missed(11));
  // Cycle 12 was played in time: one slow cycle now and then is no silence.
  EXPECT_FALSE(run.missed(13));
  EXPECT_EQ(run.first(), 13);
  EXPECT_FALSE(run.missed(14));
  EXPECT_TRUE(run.missed(15));
}

}  // namespace
}  // namespace hamr::server::rcssserver
