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
  }
  // A lower confidence gives narrower intervals.
  const std::string csv = write_csv("stops.csv", synthetic_csv(-1));
  Json hi = parse(run("timing --csv " + csv).out);
  Json lo = parse(run("timing --csv " + csv + " --confidence 0.9").out);
  EXPECT_LT(lo["t_r_ci_s"].get<double>(), hi["t_r_ci_s"].get<double>());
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
