#include "ssm/core/cell/cell_config.hpp"

#include <algorithm>
#include <cmath>
#include <set>

#include "ssm/core/cell/device_profile.hpp"

namespace ssm::core::inline cell {

int ScannerConfig::beam_count() const {
  if (!(resolution_rad > 0.0)) return 0;
  return static_cast<int>(std::lround(fov_rad / resolution_rad)) + 1;
}

const ScannerConfig* CellConfig::find_scanner(const std::string& id) const {
  for (const auto& s : scanners)
    if (s.id == id) return &s;
  return nullptr;
}

namespace {

// The entry's own keys (after any device profile was merged in).
ScannerConfig read_scanner_keys(const config::Reader& r) {
  r.reject_unknown({"id", "x", "y", "yaw_deg", "fov_deg", "start_deg", "end_deg", "resolution_deg", "rate_hz",
                    "range_max_m", "range_min_m", "noise_m", "port", "latency_s", "dropout_prob", "protocol"});
  ScannerConfig s;
  s.id = r.text("id");
  s.pose = {r.number("x"), r.number("y"), deg_to_rad(r.number("yaw_deg"))};
  const AngularRange a = read_angular_range(r);
  s.start_rad = deg_to_rad(a.start_deg);
  s.fov_rad = deg_to_rad(a.end_deg - a.start_deg);
  s.resolution_rad = deg_to_rad(a.resolution_deg);
  s.rate_hz = r.number("rate_hz");
  r.require_range("rate_hz", s.rate_hz, 0.1, 1000.0);
  s.range_max_m = r.number("range_max_m");
  r.require_positive("range_max_m", s.range_max_m);
  s.range_min_m = r.number_or("range_min_m", 0.05);
  r.require_non_negative("range_min_m", s.range_min_m);
  s.noise_m = r.number("noise_m");
  r.require_non_negative("noise_m", s.noise_m);
  s.port = read_port(r);
  s.latency_s = r.number_or("latency_s", 0.0);
  r.require_range("latency_s", s.latency_s, 0.0, 10.0);
  s.dropout_prob = r.number_or("dropout_prob", 0.0);
  r.require_range("dropout_prob", s.dropout_prob, 0.0, 1.0);
  s.protocol = read_scan_protocol(r, ScanProtocol::kColaA);
  return s;
}

// The profile's keys under the entry's: the entry overrides. The profile's
// range counts as start/end (whichever form its file uses), so an entry may
// crop one end, or replace both with its own fov_deg.
YAML::Node merge_profile(const YAML::Node& profile, const DeviceProfile& d, const config::Reader& entry) {
  const bool own_fov = entry.has("fov_deg");
  YAML::Node merged(YAML::NodeType::Map);
  for (const auto& kv : profile) {
    const std::string k = kv.first.as<std::string>("");
    if (k != "fov_deg" && k != "start_deg" && k != "end_deg" && !entry.has(k)) merged[k] = kv.second;
  }
  if (!own_fov && !entry.has("start_deg")) merged["start_deg"] = d.start_deg;
  if (!own_fov && !entry.has("end_deg")) merged["end_deg"] = d.end_deg;
  for (const auto& kv : entry.node())
    if (kv.first.as<std::string>("") != "device") merged[kv.first] = kv.second;
  return merged;
}

ScannerConfig read_scanner(const config::Reader& r, const std::filesystem::path& file) {
  if (!r.has("device")) return read_scanner_keys(r);
  const std::string device = r.text("device");
  const auto path = find_device_profile(file, device);
  if (!path) {
    std::string where;
    for (const auto& p : device_profile_candidates(file, device)) where += (where.empty() ? "" : ", ") + p.string();
    r.problem("device", "'" + device + "': no device profile" +
                            (where.empty() ? std::string(" (want a name or a .yaml path)") : " (looked for " + where + ")"));
    return {};
  }
  config::Errors& errors = r.errors();
  const std::size_t before = errors.size();
  const auto root = config::load_yaml_file(*path, errors);
  if (!root) return {};
  const YAML::Node& top = *root;
  const config::Reader profile(top["device"], path->string() + ": device", errors);
  const DeviceProfile d = read_device_profile(profile, path->stem().string());  // problems by the profile's keys
  if (errors.size() > before) return {};
  return read_scanner_keys(config::Reader(merge_profile(profile.node(), d, r), r.path(), errors));
}

Polygon bounding_square(const std::vector<ScannerConfig>& scanners) {
  double lo_x = INFINITY, lo_y = INFINITY, hi_x = -INFINITY, hi_y = -INFINITY;
  for (const auto& s : scanners) {
    lo_x = std::min(lo_x, s.pose.x_m - s.range_max_m);
    hi_x = std::max(hi_x, s.pose.x_m + s.range_max_m);
    lo_y = std::min(lo_y, s.pose.y_m - s.range_max_m);
    hi_y = std::max(hi_y, s.pose.y_m + s.range_max_m);
  }
  if (scanners.empty()) return {};
  return {{lo_x, lo_y}, {hi_x, lo_y}, {hi_x, hi_y}, {lo_x, hi_y}};
}

}  // namespace

CellConfig read_cell(const config::Reader& r, const std::filesystem::path& file) {
  CellConfig cell;
  if (!r.valid()) return cell;
  r.reject_unknown({"name", "objects", "scanners", "protected_area"});
  cell.name = r.text_or("name", "");
  for (const auto& o : r.list_or_empty("objects")) {
    const std::string type = o.text("type");
    if (type == "circle") {
      o.reject_unknown({"type", "x", "y", "r"});
      Circle c{{o.number("x"), o.number("y")}, o.number("r")};
      o.require_positive("r", c.radius_m);
      cell.circles.push_back(c);
    } else if (type == "segment") {
      o.reject_unknown({"type", "x1", "y1", "x2", "y2"});
      cell.segments.push_back({{o.number("x1"), o.number("y1")}, {o.number("x2"), o.number("y2")}});
    } else if (!type.empty()) {
      o.require_one_of("type", type, {"circle", "segment"});
    }
  }
  const auto scanners = r.list("scanners");
  if (r.has("scanners") && scanners.empty()) r.problem("scanners", "needs at least one scanner");
  std::set<std::string> ids;
  std::set<int> ports;
  for (const auto& s : scanners) {
    cell.scanners.push_back(read_scanner(s, file));
    const auto& sc = cell.scanners.back();
    if (!sc.id.empty() && !ids.insert(sc.id).second) s.problem("id", "duplicate scanner id '" + sc.id + "'");
    if (sc.port > 0 && !ports.insert(sc.port).second) s.problem("port", "duplicate port " + std::to_string(sc.port) + " (each scanner needs its own; a device profile's port is only a default)");
  }
  if (r.has("protected_area")) {
    const YAML::Node& pa = r.node()["protected_area"];
    if (!pa.IsSequence() || pa.size() < 3) {
      r.problem("protected_area", "must be a list of at least 3 [x, y] vertices");
    } else {
      for (std::size_t i = 0; i < pa.size(); ++i) {
        const YAML::Node v = pa[i];
        try {
          if (!v.IsSequence() || v.size() != 2) throw YAML::Exception(YAML::Mark(), "");
          cell.protected_area.push_back({v[0].as<double>(), v[1].as<double>()});
        } catch (const YAML::Exception&) {
          r.problem("protected_area[" + std::to_string(i) + "]", "must be [x, y]");
        }
      }
      if (cell.protected_area.size() >= 3 && std::abs(signed_area(cell.protected_area)) < 1e-9)
        r.problem("protected_area", "has zero area");
    }
  } else {
    cell.protected_area = bounding_square(cell.scanners);
  }
  return cell;
}

CellConfig read_cell_section(const config::Reader& parent, const std::filesystem::path& file) {
  if (!parent.has("cell")) {
    parent.problem("cell", "missing (required section or cell file path)");
    return {};
  }
  const YAML::Node n = parent.node()["cell"];
  if (n.IsScalar()) {
    const auto cell_file = config::resolve_path(file, n.Scalar());
    config::Errors& errors = parent.errors();
    const auto root = config::load_yaml_file(cell_file, errors);
    if (!root) {
      parent.problem("cell", "cannot load cell file '" + cell_file.string() + "'");
      return {};
    }
    config::Reader top(*root, "", errors);
    return read_cell(top.child("cell"), cell_file);
  }
  return read_cell(parent.child("cell"), file);
}

CellConfig load_cell_file(const std::filesystem::path& file) {
  config::Errors errors;
  const auto root = config::load_yaml_file(file, errors);
  CellConfig cell;
  if (root) {
    config::Reader top(*root, "", errors);
    cell = read_cell(top.child("cell"), file);
  }
  if (!errors.empty()) throw config::ConfigError(file.string(), std::move(errors));
  return cell;
}

}  // namespace ssm::core::cell
