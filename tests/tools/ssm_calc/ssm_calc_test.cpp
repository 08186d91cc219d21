// ssm_calc as a program: exit codes, printed values, JSON fields, error messages.
// Expected numbers: the worked example of docs/DESIGN.md#protective-separation-distance (S = 2.15 m), the PUMA
// 560 case study (39.1/30.0/7.6 kg; 0.044 m/s at 130 N, 0.22 m/s at 660 N;
// 0.65 m/s for 39.8 g), and stop positions generated from known t_r, a, t_d.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace {

struct CalcRun {
  int exit_code = -1;
  std::string out, err;
};

std::filesystem::path temp_dir() {
  static const std::filesystem::path dir = [] {
    auto d = std::filesystem::temp_directory_path() / ("ssm_calc_test_" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    return d;
  }();
  return dir;
}

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

CalcRun run(const std::string& args) {
  const auto out = temp_dir() / "out.txt", err = temp_dir() / "err.txt";
  const std::string cmd = std::string(SSM_CALC_BIN) + " " + args + " >" + out.string() + " 2>" + err.string();
  const int status = std::system(cmd.c_str());
  CalcRun r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = slurp(out);
  r.err = slurp(err);
  return r;
}

using Json = nlohmann::json;

// The whole output is one JSON value (a parse error is a test failure, not a crash).
Json parse(const std::string& text) {
  Json v = Json::parse(text, nullptr, /*allow_exceptions=*/false);
  EXPECT_FALSE(v.is_discarded()) << text;
  return v;
}

std::string write_csv(const std::string& name, const std::string& text) {
  const auto p = temp_dir() / name;
  std::ofstream(p) << text;
  return p.string();
}

TEST(SsmCalcSeparation, WorkedExample) {
  const CalcRun r = run("separation --kh 2.0 --kr 0.5 --tr 0.41 --a 5.0 --c 0.9");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("S = 2.1500 m"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("1.0200 m"), std::string::npos) << r.out;  // K_H (T_R + T_B) = 2 (0.41 + 0.1)
  EXPECT_NE(r.out.find("0.2050 m"), std::string::npos) << r.out;  // K_R T_R
  EXPECT_NE(r.out.find("0.0250 m"), std::string::npos) << r.out;  // B = 0.25 / 10
  const CalcRun j = run("separation --kh 2.0 --kr 0.5 --tr 0.41 --a 5.0 --c 0.9 --json");
  ASSERT_EQ(j.exit_code, 0) << j.err;
  Json v = parse(j.out);
  EXPECT_NEAR(v["separation_m"].get<double>(), 2.15, 1e-9);
  EXPECT_NEAR(v["t_b_s"].get<double>(), 0.1, 1e-12);
  EXPECT_NEAR(v["braking_m"].get<double>(), 0.025, 1e-12);
}

TEST(SsmCalcSeparation, UsageErrors) {
  EXPECT_NE(run("separation --kh 2.0 --kr 0.5 --tr 0.41 --c 0.9").exit_code, 0);  // --a missing
  EXPECT_NE(run("separation --kh 2.0 --kr 0.5 --tr 0.41 --a 0 --c 0.9").exit_code, 0);
  EXPECT_NE(run("separation --kh -1 --kr 0.5 --tr 0.41 --a 5 --c 0.9").exit_code, 0);
  EXPECT_NE(run("").exit_code, 0);
}

TEST(SsmCalcDanger, PumaPrincipalMasses) {
  const CalcRun r = run("danger --mass-matrix 7.7,-0.2,-1.8,-0.2,30,-0.3,-1.8,-0.3,39 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  Json v = parse(r.out);
  ASSERT_EQ(v["principal_masses_kg"].size(), 3u);
  EXPECT_NEAR(v["principal_masses_kg"][0].get<double>(), 39.1, 0.05);
  EXPECT_NEAR(v["principal_masses_kg"][1].get<double>(), 30.0, 0.05);
  EXPECT_NEAR(v["principal_masses_kg"][2].get<double>(), 7.6, 0.05);
  // Along x the effective mass lies between the smallest and largest principal mass.
  EXPECT_GT(v["effective_mass_kg"].get<double>(), 7.6);
  EXPECT_LT(v["effective_mass_kg"].get<double>(), 7.7);
}

TEST(SsmCalcDanger, PumaSpeedBoundsAndAdmissibleMasses) {
  const CalcRun r = run("danger --robot-mass 40 --human-mass 5 --stiffness 250000 --forces 130,660 "
                    "--speeds 0.044,0.2 --hic 250 --hic-duration 0.025 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  Json v = parse(r.out);
  EXPECT_NEAR(v["critical_accel_g"].get<double>(), 39.8, 0.05);
  EXPECT_NEAR(v["max_speed_m_s"]["accel"].get<double>(), 0.65, 0.01);
  EXPECT_NEAR(v["max_speed_m_s"]["force"].get<double>(), 0.044, 0.001);  // default F_c 130 N
  ASSERT_EQ(v["admissible"].size(), 2u);
  EXPECT_NEAR(v["admissible"][0]["max_speed_m_s"].get<double>(), 0.044, 0.001);
  EXPECT_NEAR(v["admissible"][1]["max_speed_m_s"].get<double>(), 0.22, 0.002);
  // At the speed the 130 N bound allows, the admissible mass is about the 40 kg used.
  const double v130 = 130.0 / (40.0 * std::sqrt(250000.0 / 40.0) * std::sqrt(40.0 / 45.0));
  EXPECT_NEAR(v130, 0.0436, 1e-4);
  EXPECT_NEAR(v["admissible"][0]["mass_kg"][0].get<double>(), 40.0 * std::pow(v130 / 0.044, 2), 1.0);
  // Faster means lighter.
  EXPECT_LT(v["admissible"][0]["mass_kg"][1].get<double>(), v["admissible"][0]["mass_kg"][0].get<double>());
  // ISO/TS 15066 two-body: v = F / sqrt(mu K), mu = 40 * 5 / 45.
  EXPECT_NEAR(v["admissible"][0]["iso_max_speed_m_s"].get<double>(), 130.0 / std::sqrt(40.0 * 5.0 / 45.0 * 250000.0),
              1e-6);
  // The text form prints the body-region table by default.
  const CalcRun t = run("danger --robot-mass 40");
  ASSERT_EQ(t.exit_code, 0) << t.err;
  for (const char* region : {"head", "hand", "arm", "back", "maxilla", "standard"})
    EXPECT_NE(t.out.find(region), std::string::npos) << region;
}

TEST(SsmCalcDanger, Errors) {
  const CalcRun both = run("danger --robot-mass 40 --mass-matrix 1,0,0,0,1,0,0,0,1");
  EXPECT_EQ(both.exit_code, 1);
  EXPECT_NE(both.err.find("exactly one"), std::string::npos) << both.err;
  const CalcRun indefinite = run("danger --mass-matrix 1,0,0,0,-1,0,0,0,1");
  EXPECT_EQ(indefinite.exit_code, 1);
  EXPECT_NE(indefinite.err.find("positive definite"), std::string::npos) << indefinite.err;
  const CalcRun region = run("danger --robot-mass 40 --body-region knee");
  EXPECT_EQ(region.exit_code, 1);
  EXPECT_NE(region.err.find("knee"), std::string::npos) << region.err;
}

// Stop positions from t_r = 0.12 s, a = 4 m/s^2, t_d = 0.08 s, e0 = 3 mm, the
// robot moving toward smaller coordinates (sign -1) or larger (+1), with a
// small deterministic noise; one run without a sensor stop, one without a beam stop.
std::string synthetic_csv(int sign) {
  const double t_r = 0.12, a = 4000.0, t_d = 0.08, e0 = 3.0, p0 = 1500.0;
  const double noise[] = {0.4, -0.3, 0.1, -0.5, 0.2, 0.35, -0.15, -0.25, 0.3, -0.05};
  std::ostringstream s;
  s << "speed,beam_stop,sensor_stop\n";
  for (int i = 1; i <= 10; ++i) {
    const double v = 100.0 * i;
    const double beam = p0 + sign * (t_r * v + v * v / (2 * a)) + noise[i - 1];
    const double sensor = beam + sign * (e0 + t_d * v) + noise[(i + 3) % 10];
    s << v << ",";
    if (i != 4) s << beam;
    s << ",";
    if (i != 7) s << sensor;
    s << "\n";
  }
  return s.str();
}

TEST(SsmCalcTiming, RecoversKnownParametersWithinTheIntervals) {
  for (int sign : {-1, 1}) {
    const CalcRun r = run("timing --csv " + write_csv("stops.csv", synthetic_csv(sign)));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    Json v = parse(r.out);
    for (const char* k : {"t_r_s", "t_r_ci_s", "a_m_s2", "a_ci_m_s2", "t_d_s", "t_d_ci_s", "coefficients"})
      EXPECT_TRUE(v.contains(k)) << k;
    const double t_r = v["t_r_s"].get<double>(), t_r_ci = v["t_r_ci_s"].get<double>();
    const double a = v["a_m_s2"].get<double>(), a_ci = v["a_ci_m_s2"].get<double>();
    const double t_d = v["t_d_s"].get<double>(), t_d_ci = v["t_d_ci_s"].get<double>();
    EXPECT_GT(t_r_ci, 0.0);
    EXPECT_LT(a_ci, 0.0);
    EXPECT_GT(t_d_ci, 0.0);
    // One-sided: the true value lies below the upper bound (t_r, t_d) / above the lower (a),
    // and the estimate is close.
    EXPECT_NEAR(t_r, 0.12, 0.01) << sign;
    EXPECT_LE(0.12, t_r + t_r_ci);
    EXPECT_NEAR(a, 4.0, 0.2) << sign;
    EXPECT_GE(4.0, a + a_ci);
    EXPECT_NEAR(t_d, 0.08, 0.005) << sign;
    EXPECT_LE(0.08, t_d + t_d_ci);
    EXPECT_EQ(v["beam_runs"].get<int>(), 9);
    EXPECT_EQ(v["paired_runs"].get<int>(), 8);
    EXPECT_EQ(v["travel_sign"].get<int>(), sign);
    // A positive slope is identified: no warning, the estimate is t_d and the bound t_d + t_d_ci.
    EXPECT_EQ(r.err, "");
    EXPECT_EQ(v["detection_identifiable"], true);
    EXPECT_EQ(v["detection_estimate_s"].get<double>(), t_d);
    EXPECT_DOUBLE_EQ(v["detection_upper_bound_s"].get<double>(), t_d + t_d_ci);
  }
  // A lower confidence gives narrower intervals.
  const std::string csv = write_csv("stops.csv", synthetic_csv(-1));
  Json hi = parse(run("timing --csv " + csv).out);
  Json lo = parse(run("timing --csv " + csv + " --confidence 0.9").out);
  EXPECT_LT(lo["t_r_ci_s"].get<double>(), hi["t_r_ci_s"].get<double>());
}

// Real stop positions (e.g. a testbed's published ones) whose sensor-minus-beam
// differences do not grow with speed: the detection-time slope comes out
// negative. Built by hand so that every number follows on paper, at
// --confidence 0.95 (t quantiles from a table: t(0.95, 2) = 2.919986,
// t(0.95, 3) = 2.353363). V_100 = 1000 mm/s, i = 0.2 .. 1.0 (k = 5 i = 1..5),
// travel toward smaller coordinates (s = -1), c0 = 1500 mm.
//   Beam: t_r = 0.1 s, a = 2.5 m/s^2 -> c1 = V t_r = 100 mm, c2 = V^2 / (2a) = 200 mm;
//   beam = 1500 - (100 i + 200 i^2) + r, r = 0.1 (-1, 2, 0, -2, 1) mm, which is
//   orthogonal to 1, k and k^2 (sums 0, 0, 0), so the fit returns c1, c2 exactly:
//   1472 - 0.1, 1428 + 0.2, 1368, 1292 - 0.2, 1200 + 0.1.
//   sigma^2 = RSS / (5 - 3) = 0.1 / 2 = 0.05. With the orthogonal polynomials
//   P1 = k - 3 (sum of squares 10), P2 = (k - 3)^2 - 2 (14): the k^2 coefficient is
//   that of P2 (var sigma^2/14), the k coefficient a1 - 6 a2 (var sigma^2 (1/10 + 36/14)
//   = sigma^2 187/70); per i (c1 = 5 b_k, c2 = 25 b_k2):
//   se_c1 = sqrt(0.05 * 25 * 187/70) = 1.827371 mm, se_c2 = sqrt(0.05 * 625/14) = 1.494036 mm.
//   t_r_ci = 2.919986 * 1.827371 / 1000 = 0.005335898 s;
//   a_ci = 1e6 / (2 (200 + 2.919986 * 1.494036)) - 2500 = 1e6 / 408.72513 - 2500
//        = -53.36793 mm/s^2 = -0.05336793 m/s^2.
//   Sensor: s (sensor - beam) = 20 - 0.0005 v + q, q = (2, -1, -2, -1, 2) mm (orthogonal
//   to 1 and v), i.e. 21.9, 18.8, 17.7, 18.6, 21.5 mm: shrinking slightly with speed.
//   sensor = beam - that = 1450.0, 1409.4, 1350.3, 1273.2, 1178.6.
//   t_d = -0.0005 s; sigma^2 = 14 / (5 - 2); sum (v - 600)^2 = 400000 mm^2/s^2;
//   se_t_d = sqrt(14/3 / 400000) = 0.003415650 s;
//   bound = -0.0005 + 2.353363 * 0.003415650 = -0.0005 + 0.008038266 = 0.007538266 s.
constexpr const char* kShrinkingDifferencesCsv =
    "speed,beam_stop,sensor_stop\n"
    "200,1471.9,1450.0\n"
    "400,1428.2,1409.4\n"
    "600,1368.0,1350.3\n"
    "800,1291.8,1273.2\n"
    "1000,1200.1,1178.6\n";

TEST(SsmCalcTiming, DetectionTimeNotIdentifiableStillPrintsReactionAndDeceleration) {
  const std::string csv = write_csv("shrinking.csv", kShrinkingDifferencesCsv);
  const CalcRun r = run("timing --confidence 0.95 --csv " + csv);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  Json v = parse(r.out);
  EXPECT_NEAR(v["t_r_s"].get<double>(), 0.1, 1e-9);
  EXPECT_NEAR(v["t_r_ci_s"].get<double>(), 0.005335898, 1e-8);
  EXPECT_NEAR(v["a_m_s2"].get<double>(), 2.5, 1e-9);
  EXPECT_NEAR(v["a_ci_m_s2"].get<double>(), -0.05336793, 1e-7);
  EXPECT_TRUE(v["t_d_s"].is_null()) << v["t_d_s"];
  EXPECT_TRUE(v["t_d_ci_s"].is_null()) << v["t_d_ci_s"];
  EXPECT_EQ(v["detection_identifiable"], false);
  EXPECT_NEAR(v["detection_estimate_s"].get<double>(), -0.0005, 1e-9);
  EXPECT_NEAR(v["detection_upper_bound_s"].get<double>(), 0.007538266, 1e-8);
  EXPECT_EQ(v["travel_sign"].get<int>(), -1);
  EXPECT_EQ(v["beam_runs"].get<int>(), 5);
  EXPECT_EQ(v["paired_runs"].get<int>(), 5);
  EXPECT_NEAR(v["coefficients"]["t_d_s"].get<double>(), -0.0005, 1e-9);  // the raw fit is kept
  EXPECT_NEAR(v["coefficients"]["e0_mm"].get<double>(), 20.0, 1e-6);
  // The warning names the file, says why, and gives the estimate and the bound.
  EXPECT_NE(r.err.find(csv), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("warning: detection time not identifiable"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("t_d = -0.0005 s"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("t_d <= 0.00753827 s"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("below 0"), std::string::npos) << r.err;
}

TEST(SsmCalcTiming, DetectionBoundBelowZeroIsFlagged) {
  // The same beam runs, the differences shrinking by 0.01 s * v with no scatter:
  // the bound is the estimate itself, -0.01 s, which no sensor chain can have.
  std::ostringstream s;
  s << "speed,beam_stop,sensor_stop\n";
  const double beam[] = {1471.9, 1428.2, 1368.0, 1291.8, 1200.1};
  for (int k = 1; k <= 5; ++k) {
    const double v = 200.0 * k;
    s << v << "," << beam[k - 1] << "," << beam[k - 1] - (20.0 - 0.01 * v) << "\n";
  }
  const CalcRun r = run("timing --csv " + write_csv("below.csv", s.str()));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  Json v = parse(r.out);
  EXPECT_EQ(v["detection_identifiable"], false);
  EXPECT_NEAR(v["detection_upper_bound_s"].get<double>(), -0.01, 1e-9);
  EXPECT_NEAR(v["t_r_s"].get<double>(), 0.1, 1e-9);
  EXPECT_NE(r.err.find("below 0: check the sensor_stop column"), std::string::npos) << r.err;
}

TEST(SsmCalcTiming, ClearErrors) {
  const CalcRun header = run("timing --csv " + write_csv("h.csv", "speed,beam,sensor\n100,1,2\n"));
  EXPECT_EQ(header.exit_code, 1);
  EXPECT_NE(header.err.find("line 1"), std::string::npos) << header.err;
  EXPECT_NE(header.err.find("speed,beam_stop,sensor_stop"), std::string::npos) << header.err;

  const CalcRun cell = run("timing --csv " + write_csv("c.csv", "speed,beam_stop,sensor_stop\n100,1500,1490\n200,abc,1480\n"));
  EXPECT_EQ(cell.exit_code, 1);
  EXPECT_NE(cell.err.find("line 3"), std::string::npos) << cell.err;
  EXPECT_NE(cell.err.find("abc"), std::string::npos) << cell.err;

  const CalcRun cells = run("timing --csv " + write_csv("n.csv", "speed,beam_stop,sensor_stop\n100,1500\n"));
  EXPECT_EQ(cells.exit_code, 1);
  EXPECT_NE(cells.err.find("line 2"), std::string::npos) << cells.err;

  const CalcRun few = run("timing --csv " +
                      write_csv("f.csv", "speed,beam_stop,sensor_stop\n100,1500,1490\n200,1480,1460\n300,1450,\n"));
  EXPECT_EQ(few.exit_code, 1);
  EXPECT_NE(few.err.find("too few"), std::string::npos) << few.err;

  // Stops that lie closer to the trigger at higher speed than a constant
  // deceleration allows: the quadratic term has the wrong sign.
  std::ostringstream s;
  s << "speed,beam_stop,sensor_stop\n";
  for (int i = 1; i <= 6; ++i) {
    const double v = 100.0 * i, beam = 1500.0 - (0.3 * v - v * v / 8000.0);
    s << v << "," << beam << "," << beam - 0.05 * v << "\n";
  }
  const CalcRun decel = run("timing --csv " + write_csv("d.csv", s.str()));
  EXPECT_EQ(decel.exit_code, 1);
  EXPECT_NE(decel.err.find("deceleration"), std::string::npos) << decel.err;

  const CalcRun missing = run("timing --csv /nonexistent/stops.csv");
  EXPECT_EQ(missing.exit_code, 1);
  EXPECT_NE(missing.err.find("/nonexistent/stops.csv"), std::string::npos) << missing.err;
}

}  // namespace
