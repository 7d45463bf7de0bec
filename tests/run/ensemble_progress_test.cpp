// The ensemble's ETA (ensemble_progress.hpp): work in expected steps over this session's rate,
// a resumed run counted from where its log stood when it started, a completed one by the steps it
// ran; a run's fraction read from its log.
#include "ensemble_progress.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <thread>

namespace unjam {
namespace {

TEST(EnsembleEta, FreshSessionDividesWhatIsLeftByItsRate) {
  // runs of 1000 steps; 100 s: one completed from scratch and one half done (1500 steps); of
  // the 3 runs not complete (3000 steps), 2500 steps left at 1500 per 100 s: 166.7 s
  EXPECT_NEAR(ensemble_eta_seconds(100.0, 3000.0, 1000.0, {{1000.0, 0.0, 0.5}}),
              2500.0 * 100.0 / 1500.0, 1e-9);
}

TEST(EnsembleEta, WorkIsCountedInSteps) {
  // a deposition of 20 000 steps done in 10 s, a 7.2 M-step cycling pending: 7.2 M steps at
  // 2000 a second, 3600 s (counting runs, 1 of 2 done in 10 s, would say 10 s)
  EXPECT_NEAR(ensemble_eta_seconds(10.0, 7.2e6, 2e4, {}), 3600.0, 1e-9);
}

TEST(EnsembleEta, ResumedRunCountsOnlyThisSessionsProgress) {
  // a run of 1000 steps resumed at 50 % and now at 60 % after 100 s, one more pending: 100
  // steps per 100 s, 1400 steps left: 1400 s (its earlier 50 % counted as this session's work
  // would say 233 s)
  EXPECT_NEAR(ensemble_eta_seconds(100.0, 2000.0, 0.0, {{1000.0, 0.5, 0.6}}), 1400.0, 1e-9);
  // a run completed in this session from 80 %: 200 steps' worth of work
  EXPECT_NEAR(ensemble_eta_seconds(100.0, 1000.0, 200.0, {}), 500.0, 1e-9);
}

TEST(EnsembleEta, UnknownUntilSomeWorkIsDone) {
  // resumed from a checkpoint behind its log's last line (45 % < 50 %): no work yet
  EXPECT_TRUE(std::isnan(ensemble_eta_seconds(100.0, 2000.0, 0.0, {{1000.0, 0.5, 0.45}})));
  EXPECT_TRUE(std::isnan(ensemble_eta_seconds(100.0, 2000.0, 0.0, {})));
}

TEST(RunFractionDone, TheLastProgressLineOfTheLog) {
  const auto dir = std::filesystem::temp_directory_path() / "unjam_ensemble_progress_test";
  std::filesystem::create_directories(dir);
  EXPECT_EQ(run_fraction_done(dir), 0.0);  // no log yet
  {
    std::ofstream log(dir / "log.txt");
    log << "2026-12-25 07:05:11.638 info progress c step 100/1000 (10.0%) θg +1.000° 1120 "
           "steps/s ETA 1 s sweeps/step 6.2 contacts 8549 unconverged 0\n"
        << "2026-12-25 07:05:16.638 info progress c step 250/1000 (25.0%) θg +2.500° 1168 "
           "steps/s ETA 1 s sweeps/step 6.2 contacts 8544 unconverged 0\n"
        << "2026-12-25 07:05:17.000 info segment 2/3 begins at step 260\n";
  }
  EXPECT_DOUBLE_EQ(run_fraction_done(dir), 0.25);
  std::filesystem::remove_all(dir);
}

// Seconds of an ETA as human_duration writes it ("1 h 05 min", "38 min 20 s", "7 s").
double eta_of(const std::string& line) {
  std::istringstream in(line.substr(line.find("ETA ") + 4));
  double a = 0, b = 0;
  std::string unit_a, unit_b;
  in >> a >> unit_a >> b >> unit_b;
  if (unit_a == "h") return 3600 * a + 60 * b;
  if (unit_a == "min") return 60 * a + b;
  return a;
}

std::string last_line_with(const std::filesystem::path& file, const std::string& text) {
  std::ifstream in(file);
  std::string line, last;
  while (std::getline(in, line))
    if (line.find(text) != std::string::npos) last = line;
  return last;
}

void write_settled_deposition_log(const std::filesystem::path& dir) {
  std::filesystem::create_directories(dir);
  std::ofstream log(dir / "log.txt");
  log << "2026-12-25 09:57:49.155 info progress deposit step 3130/20000 (15.7%) θg +0.000° 64 "
         "steps/s ETA 4 min 26 s sweeps/step 5.0 contacts 1981 unconverged 0\n"
      << "2026-12-25 09:57:49.183 info deposition settled at step 3131: C = 0.7970, Z = 3.210, "
         "thickness = 16.72 d\n"
      << "2026-12-25 09:57:56.855 info complete: 3131 steps, 0 unconverged, max overlap "
         "0.000116 d; this process 111.1 s wall, 1.6 s CPU\n";
}

TEST(EnsembleProgress, ACompletedRunCountsTheStepsItRanNotItsGuess) {
  // a deposition guessed at 20 000 steps settles at 3131 (its log's last progress line: 3130),
  // then a 7.2 M-step cycling starts: the rate is 3130 steps per elapsed second, so the ETA is
  // 7.2e6 / 3130 = 2300 times the session's age (the whole guess credited said 360 times)
  using Clock = std::chrono::steady_clock;
  const auto dir = std::filesystem::temp_directory_path() / "unjam_ensemble_progress_credit";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const auto before = Clock::now();
  auto progress = std::make_unique<EnsembleProgress>(
      dir / "log.txt", std::map<std::string, double>{{"deposit", 2e4}, {"cycle", 7.2e6}}, 0.05,
      true);
  const auto constructed = Clock::now();
  progress->started("deposit", dir / "deposit");
  write_settled_deposition_log(dir / "deposit");  // the run writes its log once started
  std::this_thread::sleep_for(std::chrono::milliseconds(600));
  const auto ending = Clock::now();
  progress->ended("deposit", "complete");
  progress->started("cycle", dir / "cycle");  // no log yet: 0 % done
  // the first status line after the deposition ended (a loaded machine may delay the monitor
  // thread: wait up to 30 s)
  std::string last;
  for (int i = 0; i < 600 && last.empty(); ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    last = last_line_with(dir / "log.txt", "ensemble 1/2 runs done, ETA");
  }
  progress.reset();
  const auto after = Clock::now();
  ASSERT_FALSE(last.empty()) << "no status line after the deposition ended";
  // the line's session age lies between the deposition's end and the test's end; the ETA is
  // rounded to the minute above an hour
  const auto seconds = [](auto d) { return std::chrono::duration<double>(d).count(); };
  const double rate_ratio = 7.2e6 / 3130.0;
  EXPECT_GE(eta_of(last), rate_ratio * seconds(ending - constructed) - 60) << last;
  EXPECT_LE(eta_of(last), rate_ratio * seconds(after - before) + 60) << last;
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace unjam
