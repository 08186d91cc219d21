#include "ssm/core/tracking/occlusion.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace ssm::core::inline tracking {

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

// Whether ab crosses the polygon's boundary; with both ends outside, the same as
// whether it touches the polygon (the callers know the ends are outside).
bool segment_crosses_boundary(Point2 a, Point2 b, const Polygon& poly) {
  double t, u;
  for (std::size_t i = 0, n = poly.size(); i < n; ++i)
    if (crossing(a, b, poly[i], poly[(i + 1) % n], t, u)) return true;
  return false;
}

// Interior point: the mean of three consecutive vertices at a convex corner
// (docs/DESIGN.md#occlusion-polygons), taken at the corner whose triangle is largest. Any corner would do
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
  // Every beam's range, point and side of the area, once (the runs below look
  // at each many times).
  std::vector<double> range_m(n);
  std::vector<Point2> point(n);
  std::vector<char> is_outside(n, 0);
  const bool has_area = area.size() >= 3;
  for (int i = 0; i < n; ++i) {
    range_m[i] = range_or_max(ranges[i], sc);
    point[i] = proj.point(i, range_m[i]);
    is_outside[i] = has_area && !contains(area, point[i]);
  }
  auto rng = [&](int i) { return range_m[i]; };
  auto outside = [&](int i) { return is_outside[i] != 0; };
  // Only asked when both ends are outside (outside() is checked first). Ends
  // beyond the same side of the area's bounding box cannot cross it: most
  // chords (echoes on the walls) are settled without the edge tests.
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  if (has_area) {
    x0 = x1 = area[0].x_m;
    y0 = y1 = area[0].y_m;
    for (const Point2 v : area) {
      x0 = std::min(x0, v.x_m), x1 = std::max(x1, v.x_m);
      y0 = std::min(y0, v.y_m), y1 = std::max(y1, v.y_m);
    }
  }
  auto chord_outside = [&](int a, int b) {
    const Point2 p = point[a], q = point[b];
    if ((p.x_m > x1 && q.x_m > x1) || (p.x_m < x0 && q.x_m < x0) || (p.y_m > y1 && q.y_m > y1) ||
        (p.y_m < y0 && q.y_m < y0))
      return true;
    return !segment_crosses_boundary(p, q, area);
  };

  std::vector<int> kept{0};
  int s = 0;
  bool same_ok = true, out_ok = outside(0);
  for (int e = 1; e < n; ++e) {
    const bool span_ok = (e - s) * sc.resolution_rad <= params.max_merge_span_rad;
    const bool same = same_ok && span_ok && std::abs(rng(e) - rng(s)) <= params.same_range_m;
    const bool out = out_ok && outside(e) && chord_outside(s, e);
    if (same || out || e == s + 1) {
      // e == s + 1: a two-point run drops nothing, so it is always fine.
      if (e == s + 1) {
        same_ok = span_ok && std::abs(rng(e) - rng(s)) <= params.same_range_m;
        out_ok = outside(s) && outside(e) && chord_outside(s, e);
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
    out_ok = outside(s) && outside(e) && chord_outside(s, e);
  }
  if (kept.back() != n - 1) kept.push_back(n - 1);

  for (int i : kept) g.nodes.push_back(point[i]);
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
  // Sweep in x: only pairs whose x-extents overlap are tested. The crossings
  // are then numbered in (i, j) order, as a test of every pair would number them.
  std::vector<int> by_x0(m);
  for (int i = 0; i < m; ++i) by_x0[i] = i;
  std::sort(by_x0.begin(), by_x0.end(), [&](int a, int b) { return box[a].x0 < box[b].x0; });
  struct Crossing { int i, j; double t, u; };
  std::vector<Crossing> found;
  for (int p = 0; p < m; ++p) {
    const int e = by_x0[p];
    for (int q = p + 1; q < m && box[by_x0[q]].x0 <= box[e].x1; ++q) {
      const int i = std::min(e, by_x0[q]), j = std::max(e, by_x0[q]);
      if (box[i].y1 < box[j].y0 || box[j].y1 < box[i].y0) continue;
      const auto [a, b] = g.edges[i];
      const auto [c, d] = g.edges[j];
      if (a == c || a == d || b == c || b == d) continue;
      double t, u;
      if (crossing(g.nodes[a], g.nodes[b], g.nodes[c], g.nodes[d], t, u)) found.push_back({i, j, t, u});
    }
  }
  std::sort(found.begin(), found.end(), [](const Crossing& x, const Crossing& y) {
    return x.i != y.i ? x.i < y.i : x.j < y.j;
  });
  for (const auto& [i, j, t, u] : found) {
    const int node = static_cast<int>(g.nodes.size());
    const auto [a, b] = g.edges[i];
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
  // Neighbours of each node, counter-clockwise by direction, in one array:
  // node v's are nb[first[v] .. first[v + 1]). Ties in direction go to the
  // smaller node number.
  std::vector<int> first(n + 1, 0);
  for (auto [a, b] : g.edges)
    if (a != b) {
      ++first[a + 1];
      ++first[b + 1];
    }
  for (int v = 0; v < n; ++v) first[v + 1] += first[v];
  std::vector<int> nb(first[n]);
  {
    std::vector<int> fill(first.begin(), first.end() - 1);
    for (auto [a, b] : g.edges)
      if (a != b) {
        nb[fill[a]++] = b;
        nb[fill[b]++] = a;
      }
  }
  std::vector<std::pair<double, int>> around;   // (direction, neighbour) of one node
  int write = 0;
  for (int v = 0; v < n; ++v) {
    const int begin = first[v], end = first[v + 1];
    first[v] = write;
    around.clear();
    const Point2 pv = g.nodes[v];
    for (int k = begin; k < end; ++k) {
      const Point2 d = g.nodes[nb[k]] - pv;
      around.emplace_back(std::atan2(d.y_m, d.x_m), nb[k]);
    }
    std::sort(around.begin(), around.end());
    for (std::size_t k = 0; k < around.size(); ++k)
      if (k == 0 || around[k].second != around[k - 1].second || around[k].first != around[k - 1].first)
        nb[write++] = around[k].second;   // a duplicate edge once
  }
  first[n] = write;
  auto degree = [&](int v) { return first[v + 1] - first[v]; };
  auto pos_of = [&](int v, int u) {
    return static_cast<int>(std::find(nb.begin() + first[v], nb.begin() + first[v + 1], u) - nb.begin()) -
           first[v];
  };
  std::vector<char> used(static_cast<std::size_t>(write), 0);   // per directed edge first[u] + k
  const auto half_edges = static_cast<std::size_t>(write);
  std::vector<Face> faces;
  std::vector<int> cycle;
  for (int u0 = 0; u0 < n; ++u0)
    for (int k0 = 0; k0 < degree(u0); ++k0) {
      if (used[first[u0] + k0]) continue;
      cycle.clear();
      int u = u0, k = k0;
      bool closed = false;
      for (std::size_t step = 0; step <= half_edges; ++step) {
        used[first[u] + k] = 1;
        cycle.push_back(u);
        const int v = nb[first[u] + k];
        // At v, the edge with the smallest clockwise angle from the way back to u.
        const int back = pos_of(v, u);
        const int deg = degree(v);
        const int next = (back - 1 + deg) % deg;
        u = v;
        k = next;
        if (u == u0 && k == k0) {
          closed = true;
          break;
        }
        if (used[first[u] + k]) break;
      }
      if (!closed || cycle.size() < 3) continue;
      Polygon poly;
      poly.reserve(cycle.size());
      for (int i : cycle) poly.push_back(g.nodes[i]);
      if (signed_area(poly) <= 0.0) continue;   // outer face of a component (clockwise)
      const auto min_it = std::min_element(cycle.begin(), cycle.end());
      const long shift = min_it - cycle.begin();
      std::vector<int> face_nodes(cycle.begin() + shift, cycle.end());
      face_nodes.insert(face_nodes.end(), cycle.begin(), cycle.begin() + shift);
      std::rotate(poly.begin(), poly.begin() + shift, poly.end());
      Face f{std::move(face_nodes), std::move(poly), {}};
      f.interior = interior_point(f.polygon);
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

}  // namespace ssm::core::tracking
