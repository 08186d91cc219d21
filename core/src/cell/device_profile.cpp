#include "ssm/core/cell/device_profile.hpp"

#include <algorithm>
#include <cmath>
#include <system_error>

namespace ssm::core::inline cell {

namespace fs = std::filesystem;

AngularRange read_angular_range(const config::Reader& r) {
  AngularRange a;
  const bool fov = r.has("fov_deg"), start = r.has("start_deg"), end = r.has("end_deg");
  if (fov && (start || end)) {
    r.problem(start ? "start_deg" : "end_deg", "give either fov_deg or start_deg + end_deg, not both");
    return a;
  }
  if (fov) {
    const double fov_deg = r.number("fov_deg");
    r.require_range("fov_deg", fov_deg, 1.0, 360.0);
    a = {-0.5 * fov_deg, 0.5 * fov_deg};
  } else if (start || end) {
    a.start_deg = r.number("start_deg");
    a.end_deg = r.number("end_deg");
    r.require_range("start_deg", a.start_deg, -360.0, 360.0);
    const double extent = a.end_deg - a.start_deg;
    if (start && end && std::isfinite(extent) && (extent < 1.0 || extent > 360.0))
      r.problem("end_deg", "must be 1..360 deg after start_deg (" + std::to_string(a.start_deg) + "), got " +
                               std::to_string(a.end_deg));
  } else {
    r.problem("fov_deg", "missing (give fov_deg, or start_deg and end_deg)");
  }
  a.resolution_deg = r.number("resolution_deg");
  r.require_range("resolution_deg", a.resolution_deg, 0.01, 10.0);
  const double steps = (a.end_deg - a.start_deg) / a.resolution_deg;
  if (std::isfinite(steps) && a.resolution_deg > 0 && std::abs(steps - std::round(steps)) > 1e-6)
    r.problem("resolution_deg", std::string("must divide ") + (fov ? "fov_deg" : "end_deg - start_deg") +
                                    " into a whole number of steps");
  return a;
}

ScanProtocol read_scan_protocol(const config::Reader& r, ScanProtocol fallback) {
  const std::string name = r.text_or("protocol", std::string(to_string(fallback)));
  if (const auto p = kScanProtocolNames.parse(name)) return *p;
  r.problem("protocol", "'" + name + "': want one of " + kScanProtocolNames.joined(", "));
  return fallback;
}

int read_port(const config::Reader& r) {
  const long long port = r.integer("port");
  if (port < 1 || port > 65535) r.problem("port", "must be a TCP port in 1..65535");
  return static_cast<int>(port);
}

DeviceProfile read_device_profile(const config::Reader& r, std::string name) {
  DeviceProfile d;
  d.name = std::move(name);
  if (!r.valid()) {
    r.errors().add(r.path(), "missing or not a mapping");
    return d;
  }
  r.reject_unknown({"protocol", "port", "fov_deg", "start_deg", "end_deg", "resolution_deg", "rate_hz",
                    "range_min_m", "range_max_m", "noise_m", "latency_s"});
  if (!r.has("protocol")) r.problem("protocol", "missing");
  d.protocol = read_scan_protocol(r, ScanProtocol::kColaA);
  d.port = read_port(r);
  const AngularRange a = read_angular_range(r);
  d.start_deg = a.start_deg;
  d.end_deg = a.end_deg;
  d.resolution_deg = a.resolution_deg;
  d.rate_hz = r.number("rate_hz");
  r.require_range("rate_hz", d.rate_hz, 0.1, 1000.0);
  d.range_min_m = r.number("range_min_m");
  r.require_non_negative("range_min_m", d.range_min_m);
  d.range_max_m = r.number("range_max_m");
  r.require_positive("range_max_m", d.range_max_m);
  if (r.has("noise_m")) {
    d.noise_m = r.number("noise_m");
    r.require_non_negative("noise_m", *d.noise_m);
  }
  if (r.has("latency_s")) {
    d.latency_s = r.number("latency_s");
    r.require_range("latency_s", *d.latency_s, 0.0, 10.0);
  }
  return d;
}

DeviceProfile load_device_profile(const fs::path& file) {
  config::Errors errors;
  const auto root = config::load_yaml_file(file, errors);
  DeviceProfile d;
  if (root) {
    const YAML::Node& top = *root;
    d = read_device_profile(config::Reader(top["device"], "device", errors), file.stem().string());
  }
  if (!errors.empty()) throw config::ConfigError(file.string(), std::move(errors));
  return d;
}

std::vector<fs::path> device_profile_candidates(const fs::path& referring_file, const std::string& value) {
  if (value.size() > 5 && value.ends_with(".yaml")) return {config::resolve_path(referring_file, value)};
  // A bare name only: no directories climbing out of devices/.
  if (value.empty() || value.find_first_of("/\\") != std::string::npos || value.front() == '.') return {};
  std::error_code ec;
  fs::path dir = referring_file.empty() ? fs::current_path(ec) : fs::absolute(referring_file, ec).lexically_normal().parent_path();
  std::vector<fs::path> out;
  for (;;) {
    out.push_back(dir / "devices" / (value + ".yaml"));
    out.push_back(dir / "config" / "devices" / (value + ".yaml"));
    if (!dir.has_relative_path()) break;  // the root
    dir = dir.parent_path();
  }
  return out;
}

std::optional<fs::path> find_device_profile(const fs::path& referring_file, const std::string& value) {
  std::error_code ec;
  for (const auto& p : device_profile_candidates(referring_file, value))
    if (fs::is_regular_file(p, ec)) return p;
  return std::nullopt;
}

std::vector<std::string> device_profile_names(const fs::path& dir) {
  std::vector<std::string> out;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec))
    if (e.path().extension() == ".yaml" && e.is_regular_file(ec)) out.push_back(e.path().stem().string());
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace ssm::core::cell
