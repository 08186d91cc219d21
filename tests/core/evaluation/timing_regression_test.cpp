#include "ssm/core/evaluation/timing_regression.hpp"

#include <gtest/gtest.h>

#include <random>
#include <sstream>

namespace ssm::core {

namespace {
// Synthetic stop positions from known t_r = 0.12 s, a = 2.5 m/s^2 = 2500 mm/s^2,
// t_d = 0.06 s, V_100 = 1000 mm/s, three runs at each of ten speeds, noise 0.5 mm.
// c1 = V t_r = 120 mm, c2 = V^2/(2a) = 200 mm.
constexpr double kTr = 0.12, kA = 2500.0, kTd = 0.06, kV = 1000.0;

std::vector<StopRun> synthetic(int sign, unsigned seed = 42) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, 0.5);
  std::vector<StopRun> runs;
  for (int k = 1; k <= 10; ++k) {
    const double v = 100.0 * k, i = v / kV;
    for (int rep = 0; rep < 3; ++rep) {
      const double travel = kV * kTr * i + kV * kV / (2 * kA) * i * i;
      const double beam = 800.0 + sign * travel + noise(rng);
      const double sensor = beam + sign * (5.0 + kTd * v) + noise(rng);
      StopRun r{v, beam, sensor};
      if (k == 4 && rep == 1) r.sensor_stop_mm.reset();  // a missing cell
      runs.push_back(r);
    }
  }
  return runs;
}
}  // namespace

class TimingBothSigns : public ::testing::TestWithParam<int> {};

TEST_P(TimingBothSigns, RecoversKnownParametersWithinTheirIntervals) {
  const auto res = fit_stop_positions(synthetic(GetParam()), {});
  ASSERT_TRUE(res.fit) << res.error;
  const auto& f = *res.fit;
  EXPECT_EQ(f.travel_sign, GetParam());
  EXPECT_EQ(f.v100_mm_s, 1000.0);
  EXPECT_EQ(f.beam_runs, 30);
  EXPECT_EQ(f.paired_runs, 29);
  // One-sided: the bound lies on the safe side of the truth...
  EXPECT_GT(f.t_r_ci_s, 0.0);
  EXPECT_LE(kTr, f.t_r_s + f.t_r_ci_s);
  EXPECT_LT(f.a_ci_mm_s2, 0.0);
  EXPECT_GE(kA, f.a_mm_s2 + f.a_ci_mm_s2);
  EXPECT_LE(kTd, f.t_d_s + f.t_d_ci_s);
  // ...and the estimate is within the interval width of the truth.
  EXPECT_LT(std::abs(f.t_r_s - kTr), f.t_r_ci_s);
  EXPECT_LT(std::abs(f.a_mm_s2 - kA), -f.a_ci_mm_s2 * 1.05);
  EXPECT_LT(std::abs(f.t_d_s - kTd), f.t_d_ci_s);
  EXPECT_NEAR(f.t_r_s, kTr, 0.01);
  EXPECT_NEAR(f.a_mm_s2, kA, 100.0);
  EXPECT_NEAR(f.t_d_s, kTd, 0.002);
  EXPECT_NEAR(f.k_beam, 3.4210, 1e-3);  // t(0.999, 27)
}

INSTANTIATE_TEST_SUITE_P(Sign, TimingBothSigns, ::testing::Values(-1, 1));

TEST(TimingRegression, BothSignsGiveTheSameAnswer) {
  const auto a = fit_stop_positions(synthetic(-1, 7), {});
  // Mirror the same noisy data: positions -> 1600 - positions.
  auto runs = synthetic(-1, 7);
  for (auto& r : runs) {
    r.beam_stop_mm = 1600.0 - *r.beam_stop_mm;
    if (r.sensor_stop_mm) r.sensor_stop_mm = 1600.0 - *r.sensor_stop_mm;
  }
  const auto b = fit_stop_positions(runs, {});
  ASSERT_TRUE(a.fit && b.fit);
  EXPECT_NEAR(a.fit->t_r_s, b.fit->t_r_s, 1e-9);
  EXPECT_NEAR(a.fit->a_mm_s2, b.fit->a_mm_s2, 1e-6);
  EXPECT_NEAR(a.fit->t_d_s, b.fit->t_d_s, 1e-9);
  EXPECT_NEAR(a.fit->t_r_ci_s, b.fit->t_r_ci_s, 1e-9);
}

TEST(TimingRegression, ExactDataAndExplicitV100) {
  // Noise-free, V_100 given as 2000 mm/s (the data only goes to 1000):
  // i = v / 2000, c1 = 2000 * 0.1 = 200, c2 = 2000^2 / (2 * 4000) = 500.
  std::vector<StopRun> runs;
  for (double v : {200.0, 400.0, 600.0, 800.0, 1000.0}) {
    const double i = v / 2000.0;
    const double beam = 100.0 - 200.0 * i - 500.0 * i * i;
    runs.push_back({v, beam, beam - 0.05 * v});
  }
  TimingOptions opt;
  opt.v100_mm_s = 2000.0;
  const auto res = fit_stop_positions(runs, opt);
  ASSERT_TRUE(res.fit) << res.error;
  EXPECT_NEAR(res.fit->t_r_s, 0.1, 1e-9);
  EXPECT_NEAR(res.fit->a_mm_s2, 4000.0, 1e-6);
  EXPECT_NEAR(res.fit->t_d_s, 0.05, 1e-9);
  EXPECT_NEAR(res.fit->c0_mm, 100.0, 1e-6);
}

TEST(TimingRegression, Errors) {
  EXPECT_NE(fit_stop_positions({}, {}).error.find("no runs"), std::string::npos);
  std::vector<StopRun> three = {{100, 1.0, 2.0}, {200, 2.0, 3.0}, {300, 3.0, 4.0}};
  EXPECT_NE(fit_stop_positions(three, {}).error.find("too few beam_stop runs"), std::string::npos);
  // Stops that get closer with speed at a growing rate: negative deceleration.
  std::vector<StopRun> bad;
  for (double v : {100.0, 200.0, 300.0, 400.0, 500.0}) {
    const double i = v / 500.0;
    bad.push_back({v, -100.0 * i + 30.0 * i * i, -100.0 * i + 30.0 * i * i - 0.05 * v});
  }
  EXPECT_NE(fit_stop_positions(bad, {}).error.find("deceleration"), std::string::npos);
  // Negative reaction time.
  std::vector<StopRun> neg;
  for (double v : {100.0, 200.0, 300.0, 400.0, 500.0}) {
    const double i = v / 500.0;
    neg.push_back({v, 50.0 * i - 200.0 * i * i, 50.0 * i - 200.0 * i * i - 0.05 * v});
  }
  EXPECT_NE(fit_stop_positions(neg, {}).error.find("negative reaction time"), std::string::npos);
  TimingOptions o;
  o.confidence = 1.0;
  EXPECT_NE(fit_stop_positions(synthetic(1), o).error.find("confidence"), std::string::npos);
}

TEST(TimingRegression, NegativeDetectionSlopeIsNotIdentifiableButTheBeamFitStands) {
  // Sensor chain stopping earlier than the beam by 0.05 s * v (exact): slope -0.05 s.
  auto runs = synthetic(1);
  for (auto& r : runs)
    if (r.sensor_stop_mm) r.sensor_stop_mm = *r.beam_stop_mm - 0.05 * r.speed_mm_s;
  const auto res = fit_stop_positions(runs, {});
  ASSERT_TRUE(res.fit) << res.error;
  EXPECT_FALSE(res.fit->t_d_identifiable);
  EXPECT_NEAR(res.fit->t_d_s, -0.05, 1e-9);
  // The beam runs are those of the identifiable case, so t_r and a are too.
  const auto ref = fit_stop_positions(synthetic(1), {});
  ASSERT_TRUE(ref.fit && ref.fit->t_d_identifiable);
  EXPECT_EQ(res.fit->t_r_s, ref.fit->t_r_s);
  EXPECT_EQ(res.fit->a_mm_s2, ref.fit->a_mm_s2);
  EXPECT_EQ(res.fit->t_r_ci_s, ref.fit->t_r_ci_s);
}

TEST(TimingCsv, ParsesWithEmptyCells) {
  const auto r = parse_stop_csv("speed,beam_stop,sensor_stop\n100,10.5,\n200,,20\r\n\n300, 30 ,31\n");
  ASSERT_TRUE(r.error.empty()) << r.error;
  ASSERT_EQ(r.runs.size(), 3u);
  EXPECT_EQ(*r.runs[0].beam_stop_mm, 10.5);
  EXPECT_FALSE(r.runs[0].sensor_stop_mm);
  EXPECT_FALSE(r.runs[1].beam_stop_mm);
  EXPECT_EQ(*r.runs[2].sensor_stop_mm, 31.0);
}

TEST(TimingCsv, MalformedInputNamesTheLine) {
  EXPECT_NE(parse_stop_csv("v,b,s\n1,2,3\n").error.find("line 1: header"), std::string::npos);
  EXPECT_NE(parse_stop_csv("speed,beam_stop,sensor_stop\n100,abc,3\n").error.find("line 2: beam_stop"),
            std::string::npos);
  EXPECT_NE(parse_stop_csv("speed,beam_stop,sensor_stop\n100,1\n").error.find("line 2: expected 3 cells"),
            std::string::npos);
  EXPECT_NE(parse_stop_csv("speed,beam_stop,sensor_stop\n-5,1,2\n").error.find("speed must be"),
            std::string::npos);
  EXPECT_NE(parse_stop_csv("").error.find("empty CSV"), std::string::npos);
}

}  // namespace ssm::core
