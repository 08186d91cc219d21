#include "ssm/core/cell/cell_config.hpp"

#include <algorithm>
#include <cmath>
#include <set>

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

ScannerConfig read_scanner(const config::Reader& r) {
  r.reject_unknown({"id", "x", "y", "yaw_deg", "fov_deg", "resolution_deg", "rate_hz",
                    "range_max_m", "range_min_m", "noise_m", "port", "latency_s", "dropout_prob", "protocol"});
  ScannerConfig s;
  s.id = r.text("id");
  s.pose = {r.number("x"), r.number("y"), deg_to_rad(r.number("yaw_deg"))};
  const double fov_deg = r.number("fov_deg");
  r.require_range("fov_deg", fov_deg, 1.0, 360.0);
  const double res_deg = r.number("resolution_deg");
  r.require_range("resolution_deg", res_deg, 0.01, 10.0);
  s.fov_rad = deg_to_rad(fov_deg);
  s.resolution_rad = deg_to_rad(res_deg);
  s.rate_hz = r.number("rate_hz");
  r.require_range("rate_hz", s.rate_hz, 0.1, 1000.0);
  s.range_max_m = r.number("range_max_m");
  r.require_positive("range_max_m", s.range_max_m);
  s.range_min_m = r.number_or("range_min_m", 0.05);
  r.require_non_negative("range_min_m", s.range_min_m);
  s.noise_m = r.number("noise_m");
  r.require_non_negative("noise_m", s.noise_m);
  const long long port = r.integer("port");
  if (port < 1 || port > 65535) r.problem("port", "must be a TCP port in 1..65535");
  s.port = static_cast<int>(port);
  s.latency_s = r.number_or("latency_s", 0.0);
  r.require_range("latency_s", s.latency_s, 0.0, 10.0);
  s.dropout_prob = r.number_or("dropout_prob", 0.0);
  r.require_range("dropout_prob", s.dropout_prob, 0.0, 1.0);
  const std::string protocol = r.text_or("protocol", "cola-a");
  if (const auto p = kScanProtocolNames.parse(protocol)) s.protocol = *p;
  else r.problem("protocol", "'" + protocol + "': want one of " + kScanProtocolNames.joined(", "));
  if (std::isfinite(fov_deg) && std::isfinite(res_deg) && res_deg > 0) {
    const double beams = fov_deg / res_deg;
    if (std::abs(beams - std::round(beams)) > 1e-6)
      r.problem("resolution_deg", "must divide fov_deg into a whole number of steps");
  }
  return s;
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

CellConfig read_cell(const config::Reader& r) {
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
    cell.scanners.push_back(read_scanner(s));
    const auto& sc = cell.scanners.back();
    if (!sc.id.empty() && !ids.insert(sc.id).second) s.problem("id", "duplicate scanner id '" + sc.id + "'");
    if (sc.port > 0 && !ports.insert(sc.port).second) s.problem("port", "duplicate port");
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
    return read_cell(top.child("cell"));
  }
  return read_cell(parent.child("cell"));
}

CellConfig load_cell_file(const std::filesystem::path& file) {
  config::Errors errors;
  const auto root = config::load_yaml_file(file, errors);
  CellConfig cell;
  if (root) {
    config::Reader top(*root, "", errors);
    cell = read_cell(top.child("cell"));
  }
  if (!errors.empty()) throw config::ConfigError(file.string(), std::move(errors));
  return cell;
}

}  // namespace ssm::core::cell
