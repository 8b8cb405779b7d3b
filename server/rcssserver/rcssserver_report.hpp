#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace hamr::server::rcssserver {

// What one line of rcssserver's output (stdout and stderr) tells the
// manager. rcssserver 19 in synch mode waits up to 1.25 s a cycle for every
// connected player's (done); when one is missing it writes "Someone missed
// a cycle at N" (stderr), and after 20 such cycles in a row "Waiting too
// long for clients! Exiting" and quits. At start-up it writes "Simulator
// Random Seed: N" (it takes no seed; this is the one it chose from the
// clock). An option it does not take ends it at once (exit code 1) after
// "cmd line args: 1: error: 'server' has no parameter called 'x'". A
// match that ran its time ends with "Game Over. Exiting..." (a quit for
// another reason says "Quit Server. Exiting...") and, in its results,
// "\tScore: L - R".
struct ReportLine {
  enum class Kind {
    Other,
    MissedCycle,    // `cycle` is the cycle it waited in
    GaveUpWaiting,  // it is quitting because clients were silent
    RandomSeed,     // `seed` is the seed it chose
    OptionError,    // `text` is its complaint about the command line
    GameOver,       // the match ran its time
    FinalScore,     // `left`, `right`: the score of its results
  };
  Kind kind = Kind::Other;
  int cycle = 0;
  long long seed = 0;
  std::string text;
  int left = 0;
  int right = 0;
};

// Reads one line (without its newline); anything it does not know is Other.
ReportLine read_report_line(std::string_view line);

// Follows the "missed a cycle" reports and tells when the cycles missed in
// a row (N, N+1, N+2, ...) reach `limit`: a client has been silent for
// `limit` cycles, not merely slow in one. Once per run of missed cycles; a
// cycle that is not the next one starts a new run.
class MissedCycleRun {
 public:
  explicit MissedCycleRun(int limit) : limit_(limit) {}

  // Takes one missed cycle; true when the run it belongs to just reached
  // the limit.
  bool missed(int cycle);
  // The first and last cycle of the current run (0 before any).
  int first() const { return first_; }
  int last() const { return last_; }

 private:
  int limit_;
  int first_ = 0;
  int last_ = 0;
  int length_ = 0;
};

}  // namespace hamr::server::rcssserver
