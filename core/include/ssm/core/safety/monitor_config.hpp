#pragma once
// Configuration of the SSM monitor's decision. Each section is one table
// (monitor_config_table()): the reading with every problem by key path, the
// unknown-key check, validate() and the schema in ssm_monitor/README.md all
// come from it. Only the decision keys live here; the process adds its own
// (channels, key file, rates) in ssm_monitor/.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "ssm/core/base/enum_names.hpp"
#include "ssm/core/base/geometry.hpp"
#include "ssm/core/safety/danger_index.hpp"

namespace ssm::config {
template <class T>
class Table;
}  // namespace ssm::config

namespace ssm::core::inline safety {

enum class SeparationMode { kStatic = 0, kDynamic = 1, kDirectional = 2 };  // = ssm_status_t.MODE_*
enum class OcclusionPolicy { kIgnore, kSlow, kStop };

// The one place the names are spelled (config, --mode, logs, schema).
inline constexpr EnumNames<SeparationMode, 3> kSeparationModeNames{{{{SeparationMode::kStatic, "static"},
                                                                    {SeparationMode::kDynamic, "dynamic"},
                                                                    {SeparationMode::kDirectional, "directional"}}}};
inline constexpr EnumNames<OcclusionPolicy, 3> kOcclusionPolicyNames{{{{OcclusionPolicy::kIgnore, "ignore"},
                                                                      {OcclusionPolicy::kSlow, "slow"},
                                                                      {OcclusionPolicy::kStop, "stop"}}}};

inline const char* to_string(SeparationMode m) { return kSeparationModeNames.name(m).data(); }
inline std::optional<SeparationMode> parse_mode(const std::string& s) { return kSeparationModeNames.parse(s); }
inline const char* to_string(OcclusionPolicy p) { return kOcclusionPolicyNames.name(p).data(); }

struct DangerIndexConfig {
  bool enabled = false;
  bool use_as_slow_cap = false;       // cap speed at the largest DI-safe speed
  DangerParams params;                // impact.robot_mass_kg unused when a mass matrix is set
  std::optional<MassMatrix3> mass_matrix_kg;  // M_v in the robot frame; else robot_mass_kg
};

struct MonitorConfig {
  SeparationMode mode = SeparationMode::kStatic;
  double t_r_s = 0.0;              // T_R, reaction time (detection plus command)
  double a_m_s2 = 0.0;             // A, worst-case deceleration
  double c_h_m = 0.0;              // C_H, at least the track radius is used
  double c_r_m = 0.0;              // C_R, at least the circle radius is used
  double k_h_static_m_s = 2.0;     // static K_H (ISO 13855), also for unseen people
  double human_speed_floor_m_s = 0.0;  // K_H never below this in dynamic/directional
  double k_sigma = 0.0;            // uncertainty multiplier on the covariance
  double hysteresis_m = 0.0;       // release only when D - S >= this
  double hold_time_s = 0.0;        // ... continuously for this long
  double max_future_skew_s = 0.0;  // an input newer than now + this is contradictory
  double tracks_timeout_s = 0.0;
  double robot_timeout_s = 0.0;
  double occlusion_timeout_s = 0.0;
  // Slow band: caps tried before a stop. Empty list: the closed-form cap itself.
  bool slow_enabled = true;
  std::vector<double> slow_caps_m_s;  // descending after reading
  double slow_min_cap_m_s = 0.0;
  // Tracker DEGRADED: keep deciding, with an extra margin and a speed cap.
  double degraded_extra_margin_m = 0.0;
  double degraded_max_speed_m_s = 0.0;
  OcclusionPolicy occlusion_policy = OcclusionPolicy::kSlow;
  double occlusion_min_area_m2 = 0.0;  // smaller regions cannot hide a person
  Polygon protected_area;              // empty: every occluded region counts
  DangerIndexConfig danger;
};

// The decision keys (ssm/core/base/config_table.hpp). The process reads them
// with its own keys in one mapping (Table::inline_keys).
const std::shared_ptr<const config::Table<MonitorConfig>>& monitor_config_table();

// The table's rules on a config in hand (the decision runs this on every call,
// so that an invalid config that reached it still yields STOP): every problem
// as "key: what", "; "-joined; empty when valid.
std::string validate(const MonitorConfig& c);

}  // namespace ssm::core::safety
