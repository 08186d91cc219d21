#include "ssm/core/occlusion.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace ssm::core {

namespace {

constexpr double kEps = 1e-9;

// Proper crossing of segments ab and cd: parameters strictly inside both.
bool crossing(Point2 a, Point2 b, Point2 c, Point2 d, double& t, double& u) {
  const Point2 r = b - a, s = d - c;
  const double den = cross(r, s);
  if (std::abs(den) < 1e-15) return false;
  const Point2 ac = c - a;
  t = cross(ac, s) / den;
  u = cross(ac, r) / den;
  return t > kEps && t < 1.0 - kEps && u > kEps && u < 1.0 - kEps;
}

bool segment_touches_polygon(Point2 a, Point2 b, const Polygon& poly) {
  if (contains(poly, a) || contains(poly, b)) return true;
  double t, u;
  for (std::size_t i = 0, n = poly.size(); i < n; ++i)
    if (crossing(a, b, poly[i], poly[(i + 1) % n], t, u)) return true;
  return false;
}

// Interior point: the mean of three consecutive vertices at a convex corner
// (SPEC 9), taken at the corner whose triangle is largest. Any corner would do
// for an exact graph, but the graph's edges are shrunk chords while the range
// test uses every beam: a tiny corner (two echoes on a leg) puts its mean in the
// centimetre between chord and echoes, and a whole face in front of a person
// would be called hidden. The largest corner's mean lies well inside the face.
Point2 interior_point(const Polygon& poly) {
  const std::size_t m = poly.size();
  std::vector<std::pair<double, std::size_t>> corners;   // (triangle area, corner)
  corners.reserve(m);
  for (std::size_t i = 0; i < m; ++i) {
    const Point2 a = poly[(i + m - 1) % m], b = poly[i], c = poly[(i + 1) % m];
    const double twice_area = cross(b - a, c - b);
    if (twice_area > 1e-12) corners.emplace_back(twice_area, i);
  }
  // Ties go to the first corner in the face's order: deterministic output.
  std::stable_sort(corners.begin(), corners.end(),
                   [](const auto& a, const auto& b) { return a.first > b.first; });
  for (const auto& [area, i] : corners) {
    const Point2 p = (1.0 / 3.0) * (poly[(i + m - 1) % m] + poly[i] + poly[(i + 1) % m]);
    if (contains(poly, p)) return p;   // a reflex vertex can reach into the triangle
  }
  Point2 c{};
  for (const auto& p : poly) c = c + p;
  return (1.0 / static_cast<double>(m)) * c;
}

double range_or_max(float r, const ScannerConfig& s) {
  return is_echo(r, s) ? static_cast<double>(r) : s.range_max_m;
}

}  // namespace

Graph scanner_graph(const ScannerView& view, const Polygon& area, const OcclusionParams& params) {
  const ScanProjector& proj = *view.projector;
  const ScannerConfig& sc = proj.scanner();
  const auto& ranges = *view.ranges_m;
  const int n = std::min<int>(proj.beam_count(), static_cast<int>(ranges.size()));
  Graph g;
  if (n == 0) return g;
  auto rng = [&](int i) { return range_or_max(ranges[i], sc); };
  auto pt = [&](int i) { return proj.point(i, rng(i)); };
  const bool has_area = area.size() >= 3;
  auto outside = [&](int i) { return has_area && !contains(area, pt(i)); };

  std::vector<int> kept{0};
  int s = 0;
  bool same_ok = true, out_ok = outside(0);
  for (int e = 1; e < n; ++e) {
    const bool span_ok = (e - s) * sc.resolution_rad <= params.max_merge_span_rad;
    const bool same = same_ok && span_ok && std::abs(rng(e) - rng(s)) <= params.same_range_m;
    const bool out = out_ok && outside(e) && !segment_touches_polygon(pt(s), pt(e), area);
    if (same || out || e == s + 1) {
      // e == s + 1: a two-point run drops nothing, so it is always fine.
      if (e == s + 1) {
        same_ok = span_ok && std::abs(rng(e) - rng(s)) <= params.same_range_m;
        out_ok = outside(s) && outside(e) && !segment_touches_polygon(pt(s), pt(e), area);
      } else {
        same_ok = same;
        out_ok = out;
      }
      continue;
    }
    // e cannot join: e - 1 ends the run and starts the next one.
    kept.push_back(e - 1);
    s = e - 1;
    same_ok = std::abs(rng(e) - rng(s)) <= params.same_range_m;
    out_ok = outside(s) && outside(e) && !segment_touches_polygon(pt(s), pt(e), area);
  }
  if (kept.back() != n - 1) kept.push_back(n - 1);

  for (int i : kept) g.nodes.push_back(pt(i));
  const int k = static_cast<int>(g.nodes.size());
  g.nodes.push_back(proj.origin());
  g.edges.emplace_back(k, 0);
  for (int i = 0; i + 1 < k; ++i) g.edges.emplace_back(i, i + 1);
  g.edges.emplace_back(k - 1, k);
  return g;
}

Graph polygon_graph(const Polygon& poly) {
  Graph g;
  g.nodes = poly;
  const int n = static_cast<int>(poly.size());
  for (int i = 0; i < n; ++i) g.edges.emplace_back(i, (i + 1) % n);
  return g;
}

Graph merge_graphs(const std::vector<Graph>& graphs) {
  Graph g;
  for (const auto& h : graphs) {
    const int off = static_cast<int>(g.nodes.size());
    g.nodes.insert(g.nodes.end(), h.nodes.begin(), h.nodes.end());
    for (auto [a, b] : h.edges) g.edges.emplace_back(a + off, b + off);
  }
  const int m = static_cast<int>(g.edges.size());
  std::vector<std::vector<std::pair<double, int>>> splits(m);
  // Bounding boxes first: most edge pairs are far apart.
  struct Box { double x0, y0, x1, y1; };
  std::vector<Box> box(m);
  for (int i = 0; i < m; ++i) {
    const Point2 a = g.nodes[g.edges[i].first], b = g.nodes[g.edges[i].second];
    box[i] = {std::min(a.x_m, b.x_m), std::min(a.y_m, b.y_m), std::max(a.x_m, b.x_m), std::max(a.y_m, b.y_m)};
  }
  for (int i = 0; i < m; ++i)
    for (int j = i + 1; j < m; ++j) {
      if (box[i].x1 < box[j].x0 || box[j].x1 < box[i].x0 || box[i].y1 < box[j].y0 || box[j].y1 < box[i].y0)
        continue;
      const auto [a, b] = g.edges[i];
      const auto [c, d] = g.edges[j];
      if (a == c || a == d || b == c || b == d) continue;
      double t, u;
      if (!crossing(g.nodes[a], g.nodes[b], g.nodes[c], g.nodes[d], t, u)) continue;
      const int node = static_cast<int>(g.nodes.size());
      g.nodes.push_back(g.nodes[a] + t * (g.nodes[b] - g.nodes[a]));
      splits[i].emplace_back(t, node);
      splits[j].emplace_back(u, node);
    }
  std::vector<std::pair<int, int>> edges;
  edges.reserve(m);
  for (int i = 0; i < m; ++i) {
    auto& sp = splits[i];
    std::sort(sp.begin(), sp.end());
    int prev = g.edges[i].first;
    for (const auto& [t, node] : sp) {
      edges.emplace_back(prev, node);
      prev = node;
    }
    edges.emplace_back(prev, g.edges[i].second);
  }
  g.edges = std::move(edges);
  return g;
}

std::vector<Face> find_faces(const Graph& g) {
  const int n = static_cast<int>(g.nodes.size());
  // Neighbours of each node sorted counter-clockwise by direction.
  std::vector<std::vector<int>> adj(n);
  for (auto [a, b] : g.edges) {
    if (a == b) continue;
    adj[a].push_back(b);
    adj[b].push_back(a);
  }
  for (int v = 0; v < n; ++v) {
    auto& nb = adj[v];
    std::sort(nb.begin(), nb.end());
    nb.erase(std::unique(nb.begin(), nb.end()), nb.end());
    const Point2 pv = g.nodes[v];
    std::sort(nb.begin(), nb.end(), [&](int a, int b) {
      const Point2 da = g.nodes[a] - pv, db = g.nodes[b] - pv;
      return std::atan2(da.y_m, da.x_m) < std::atan2(db.y_m, db.x_m);
    });
  }
  auto pos_of = [&](int v, int u) {
    const auto& nb = adj[v];
    return static_cast<int>(std::find(nb.begin(), nb.end(), u) - nb.begin());
  };
  std::vector<std::vector<char>> used(n);
  std::size_t half_edges = 0;
  for (int v = 0; v < n; ++v) {
    used[v].assign(adj[v].size(), 0);
    half_edges += adj[v].size();
  }
  std::vector<Face> faces;
  for (int u0 = 0; u0 < n; ++u0)
    for (std::size_t k0 = 0; k0 < adj[u0].size(); ++k0) {
      if (used[u0][k0]) continue;
      std::vector<int> cycle;
      int u = u0, k = static_cast<int>(k0);
      bool closed = false;
      for (std::size_t step = 0; step <= half_edges; ++step) {
        used[u][k] = 1;
        cycle.push_back(u);
        const int v = adj[u][k];
        // At v, the edge with the smallest clockwise angle from the way back to u.
        const int back = pos_of(v, u);
        const int deg = static_cast<int>(adj[v].size());
        const int next = (back - 1 + deg) % deg;
        u = v;
        k = next;
        if (u == u0 && k == static_cast<int>(k0)) {
          closed = true;
          break;
        }
        if (used[u][k]) break;
      }
      if (!closed || cycle.size() < 3) continue;
      Polygon poly;
      for (int i : cycle) poly.push_back(g.nodes[i]);
      if (signed_area(poly) <= 0.0) continue;   // outer face of a component (clockwise)
      const auto min_it = std::min_element(cycle.begin(), cycle.end());
      const long shift = min_it - cycle.begin();
      std::rotate(cycle.begin(), cycle.begin() + shift, cycle.end());
      std::rotate(poly.begin(), poly.begin() + shift, poly.end());
      Face f{cycle, poly, {}};
      f.interior = interior_point(poly);
      faces.push_back(std::move(f));
    }
  return faces;
}

// Range at the bearing of p: along the chord between the two beams around it,
// the same straight edge the scanner's graph has, so faces and test agree.
double range_towards(const ScannerView& v, Point2 p) {
  const ScanProjector& proj = *v.projector;
  const ScannerConfig& sc = proj.scanner();
  const Point2 local = inverse_transform(sc.pose, p);
  double rel = std::atan2(local.y_m, local.x_m) - sc.angle_min_rad();
  const double two_pi = 2.0 * std::numbers::pi;
  rel = std::fmod(rel, two_pi);
  if (rel < 0) rel += two_pi;
  const int n = std::min<int>(proj.beam_count(), static_cast<int>(v.ranges_m->size()));
  if (n == 0 || rel > sc.fov_rad + 1e-9) return -1.0;   // outside the FOV
  const int i = std::min(static_cast<int>(rel / sc.resolution_rad), n - 1);
  const double ri = range_or_max((*v.ranges_m)[i], sc);
  if (i + 1 >= n) return ri;
  const double rj = range_or_max((*v.ranges_m)[i + 1], sc);
  const Point2 o = proj.origin(), a = proj.point(i, ri), b = proj.point(i + 1, rj);
  const Point2 d = (1.0 / std::max(norm(p - o), 1e-12)) * (p - o);
  const double den = cross(d, b - a);
  if (std::abs(den) < 1e-12) return std::min(ri, rj);
  return cross(a - o, b - a) / den;
}

bool is_occluded(Point2 p, const std::vector<ScannerView>& views) {
  for (const auto& v : views) {
    const double r = range_towards(v, p);
    if (r > 0.0 && distance(p, v.projector->origin()) < r) return false;
  }
  return true;
}

std::vector<Polygon> occluded_regions(const std::vector<ScannerView>& views, const Polygon& area,
                                      const OcclusionParams& params,
                                      const std::vector<ScannerView>* unless_occluded_in) {
  std::vector<Graph> graphs;
  graphs.reserve(views.size() + 1);
  for (const auto& v : views) graphs.push_back(scanner_graph(v, area, params));
  if (area.size() >= 3) graphs.push_back(polygon_graph(area));
  const Graph g = merge_graphs(graphs);
  std::vector<Polygon> out;
  for (auto& f : find_faces(g)) {
    if (signed_area(f.polygon) < params.min_area_m2) continue;
    if (area.size() >= 3 && !contains(area, f.interior)) continue;
    if (!is_occluded(f.interior, views)) continue;
    if (unless_occluded_in && is_occluded(f.interior, *unless_occluded_in)) continue;
    out.push_back(std::move(f.polygon));
  }
  return out;
}

}  // namespace ssm::core
