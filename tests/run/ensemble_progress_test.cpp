// The ensemble's ETA (ensemble_progress.hpp): work in expected steps over this session's rate,
// a resumed run counted from where its log stood when it started; a run's fraction read from its
// log.
#include "ensemble_progress.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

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

}  // namespace
}  // namespace unjam
