// The ensemble's ETA (ensemble_progress.hpp): work in runs over this session's rate, a resumed
// run counted from where its log stood when it started; and a run's fraction read from its log.
#include "ensemble_progress.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

namespace unjam {
namespace {

TEST(EnsembleEta, FreshSessionDividesWhatIsLeftByItsRate) {
  // 100 s: one run completed from scratch and one half done (1.5 runs' worth); of the 3 runs
  // not complete, 2.5 runs' worth left at 1.5 runs per 100 s: 166.7 s
  EXPECT_NEAR(ensemble_eta_seconds(100.0, 3, 1.0, {{0.0, 0.5}}), 2.5 * 100.0 / 1.5, 1e-9);
}

TEST(EnsembleEta, ResumedRunCountsOnlyThisSessionsProgress) {
  // a run resumed at 50 % and now at 60 % after 100 s, one more run pending: 0.1 run per
  // 100 s, 1.4 runs left: 1400 s (counting its earlier 50 % as this session's work would say
  // 233 s)
  EXPECT_NEAR(ensemble_eta_seconds(100.0, 2, 0.0, {{0.5, 0.6}}), 1400.0, 1e-9);
  // a run completed in this session from 80 %: 0.2 run's worth of work
  EXPECT_NEAR(ensemble_eta_seconds(100.0, 1, 0.2, {}), 500.0, 1e-9);
}

TEST(EnsembleEta, UnknownUntilSomeWorkIsDone) {
  // resumed from a checkpoint behind its log's last line (45 % < 50 %): no work yet
  EXPECT_TRUE(std::isnan(ensemble_eta_seconds(100.0, 2, 0.0, {{0.5, 0.45}})));
  EXPECT_TRUE(std::isnan(ensemble_eta_seconds(100.0, 2, 0.0, {})));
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
