#include "scene_svg.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>

namespace siglab::cli {
namespace {

using Point = std::array<double, 2>;
using Vec3 = std::array<double, 3>;

// Rotates v by the unit quaternion q = (w, x, y, z).
Vec3 rotate(const float q[4], const Vec3& v) {
  const double w = q[0], x = q[1], y = q[2], z = q[3];
  // v' = v + 2 w (u x v) + 2 u x (u x v), u = (x, y, z)
  const Vec3 u = {x, y, z};
  const Vec3 c = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
  const Vec3 cc = {u[1] * c[2] - u[2] * c[1], u[2] * c[0] - u[0] * c[2], u[0] * c[1] - u[1] * c[0]};
  return {v[0] + 2 * (w * c[0] + cc[0]), v[1] + 2 * (w * c[1] + cc[1]), v[2] + 2 * (w * c[2] + cc[2])};
}

// The world-frame corners of a box.
std::array<Vec3, 8> corners(const siglab_scene_shape& s) {
  std::array<Vec3, 8> out;
  for (int i = 0; i < 8; ++i) {
    const Vec3 local = {(i & 1 ? 0.5 : -0.5) * s.size[0], (i & 2 ? 0.5 : -0.5) * s.size[1], (i & 4 ? 0.5 : -0.5) * s.size[2]};
    const Vec3 r = rotate(s.quaternion, local);
    out[i] = {r[0] + s.position[0], r[1] + s.position[1], r[2] + s.position[2]};
  }
  return out;
}

// Convex hull (Andrew's monotone chain) of projected corners: the outline of a box in a view.
std::vector<Point> hull(std::vector<Point> p) {
  std::sort(p.begin(), p.end());
  if (p.size() < 3) return p;
  auto cross = [](const Point& o, const Point& a, const Point& b) {
    return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
  };
  std::vector<Point> h(2 * p.size());
  size_t k = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && cross(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  for (size_t i = p.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && cross(h[k - 2], h[k - 1], p[i - 1]) <= 0) --k;
    h[k++] = p[i - 1];
  }
  h.resize(k - 1);
  return h;
}

const char* colour(int32_t role) {
  switch (role) {
    case SIGLAB_SCENE_ROLE_ROBOT: return "#3b6fc4";
    case SIGLAB_SCENE_ROLE_OBJECT: return "#e3a33b";
    case SIGLAB_SCENE_ROLE_TARGET: return "#d62728";
    case SIGLAB_SCENE_ROLE_GOAL: return "#2ca02c";
    default: return "#b8b8b8";
  }
}

struct Box2 {
  double lo[2] = {std::numeric_limits<double>::max(), std::numeric_limits<double>::max()};
  double hi[2] = {std::numeric_limits<double>::lowest(), std::numeric_limits<double>::lowest()};
  void add(double a, double b) {
    lo[0] = std::min(lo[0], a), hi[0] = std::max(hi[0], a);
    lo[1] = std::min(lo[1], b), hi[1] = std::max(hi[1], b);
  }
};

// Widens a frame by a third of its larger side on every edge, so the scene around the moving
// parts (table edge, walls) shows.
void pad(Box2& b) {
  if (b.lo[0] > b.hi[0]) {
    b.lo[0] = b.lo[1] = -1;
    b.hi[0] = b.hi[1] = 1;
  }
  const double m = std::max(b.hi[0] - b.lo[0], b.hi[1] - b.lo[1]) / 3.0 + 1e-3;
  for (int i = 0; i < 2; ++i) b.lo[i] -= m, b.hi[i] += m;
}

// The two coordinates a view shows: (x, y) from above, (x, z) from the side.
Point project(const Vec3& v, bool top) { return {v[0], top ? v[1] : v[2]}; }

// One panel: every shape projected, painted far to near, scaled into a w x h pixel box.
std::string panel(const std::vector<siglab_scene_shape>& shapes, const std::vector<std::array<float, 3>>& trail, bool top, const Box2& bounds, double x0, double y0,
                  double w, double h) {
  const double sx = w / std::max(bounds.hi[0] - bounds.lo[0], 1e-9), sy = h / std::max(bounds.hi[1] - bounds.lo[1], 1e-9);
  const double scale = std::min(sx, sy);
  auto px = [&](const Point& p) {
    return Point{x0 + (p[0] - bounds.lo[0]) * scale, y0 + h - (p[1] - bounds.lo[1]) * scale};
  };
  std::vector<const siglab_scene_shape*> order;
  for (const auto& s : shapes) order.push_back(&s);
  // Fixtures (table, walls) are the background; of the rest, from above the highest shape is
  // seen, from the side (camera at -y) the nearest.
  std::stable_sort(order.begin(), order.end(), [&](auto* a, auto* b) {
    const bool fa = a->role == SIGLAB_SCENE_ROLE_FIXTURE, fb = b->role == SIGLAB_SCENE_ROLE_FIXTURE;
    if (fa != fb) return fa;
    return top ? a->position[2] < b->position[2] : a->position[1] > b->position[1];
  });
  std::string out;
  char buf[256];
  static int clip_id = 0;
  ++clip_id;
  std::snprintf(buf, sizeof buf,
                "<clipPath id='c%d'><rect x='%.1f' y='%.1f' width='%.1f' height='%.1f'/></clipPath>\n"
                "<rect x='%.1f' y='%.1f' width='%.1f' height='%.1f' fill='#fafafa' stroke='#ddd'/>\n<g clip-path='url(#c%d)'>\n",
                clip_id, x0, y0, w, h, x0, y0, w, h, clip_id);
  out += buf;
  for (const auto* s : order) {
    const char* fill = colour(s->role);
    const char* opacity = s->role == SIGLAB_SCENE_ROLE_GOAL ? "0.35" : "0.9";
    if (s->kind == SIGLAB_SCENE_SPHERE) {
      const Point c = px(project({s->position[0], s->position[1], s->position[2]}, top));
      std::snprintf(buf, sizeof buf, "<circle cx='%.1f' cy='%.1f' r='%.1f' fill='%s' fill-opacity='%s' stroke='#333' stroke-width='0.5'/>\n",
                    c[0], c[1], std::max(1.0, s->size[0] * scale), fill, opacity);
      out += buf;
      continue;
    }
    std::vector<Point> pts;
    for (const auto& c : corners(*s)) pts.push_back(px(project(c, top)));
    out += "<polygon points='";
    for (const auto& p : hull(pts)) {
      std::snprintf(buf, sizeof buf, "%.1f,%.1f ", p[0], p[1]);
      out += buf;
    }
    std::snprintf(buf, sizeof buf, "' fill='%s' fill-opacity='%s' stroke='#333' stroke-width='0.5'/>\n", fill, opacity);
    out += buf;
  }
  if (trail.size() > 1) {
    out += "<polyline fill='none' stroke='#3b6fc4' stroke-width='1' stroke-dasharray='3,2' points='";
    for (const auto& p : trail) {
      const Point q = px(project({p[0], p[1], p[2]}, top));
      std::snprintf(buf, sizeof buf, "%.1f,%.1f ", q[0], q[1]);
      out += buf;
    }
    out += "'/>\n";
  }
  return out + "</g>\n";
}

std::string escape(const std::string& s) {
  std::string o;
  for (char c : s) {
    if (c == '<') o += "&lt;";
    else if (c == '>') o += "&gt;";
    else if (c == '&') o += "&amp;";
    else o += c;
  }
  return o;
}

}  // namespace

std::array<float, 3> robot_centre(const std::vector<siglab_scene_shape>& shapes) {
  std::array<float, 3> c = {0, 0, 0};
  int n = 0;
  for (const auto& s : shapes)
    if (s.role == SIGLAB_SCENE_ROLE_ROBOT) {
      for (int i = 0; i < 3; ++i) c[i] += s.position[i];
      ++n;
    }
  if (n > 0)
    for (auto& v : c) v /= float(n);
  return c;
}

std::string scene_svg(const std::string& title, const std::vector<SceneSnapshot>& snapshots) {
  // One scale per view for all snapshots, so motion between them is visible. The view frames what
  // moves (robot, objects, goal) with a margin; fixtures such as a table are clipped to it.
  Box2 top, side;
  for (const auto& snap : snapshots)
    for (const auto& s : snap.shapes) {
      if (s.role == SIGLAB_SCENE_ROLE_FIXTURE) continue;
      if (s.kind == SIGLAB_SCENE_SPHERE) {
        const double r = s.size[0];
        top.add(s.position[0] - r, s.position[1] - r), top.add(s.position[0] + r, s.position[1] + r);
        side.add(s.position[0] - r, s.position[2] - r), side.add(s.position[0] + r, s.position[2] + r);
        continue;
      }
      for (const auto& c : corners(s)) top.add(c[0], c[1]), side.add(c[0], c[2]);
    }
  pad(top);
  pad(side);
  const double cell_w = 300, top_h = 240, side_h = 160, margin = 20, label_h = 34;
  const double width = margin + snapshots.size() * (cell_w + margin);
  const double height = 40 + label_h + top_h + margin + side_h + margin + 30;
  std::string out;
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "<svg xmlns='http://www.w3.org/2000/svg' width='%.0f' height='%.0f' viewBox='0 0 %.0f %.0f' "
                "font-family='sans-serif' font-size='12'>\n<rect width='100%%' height='100%%' fill='white'/>\n"
                "<text x='%.0f' y='24' font-size='15'>%s</text>\n",
                width, height, width, height, margin, escape(title).c_str());
  out += buf;
  for (size_t i = 0; i < snapshots.size(); ++i) {
    const double x = margin + i * (cell_w + margin), y = 40;
    std::snprintf(buf, sizeof buf, "<text x='%.0f' y='%.0f'>step %d, return %.1f%s</text>\n", x, y + 14, snapshots[i].step,
                  snapshots[i].return_so_far, snapshots[i].success ? ", success" : "");
    out += buf;
    std::snprintf(buf, sizeof buf, "<text x='%.0f' y='%.0f' fill='#666'>from above (x, y) / from the side (x, z)</text>\n", x,
                  y + 28);
    out += buf;
    out += panel(snapshots[i].shapes, snapshots[i].trail, true, top, x, y + label_h, cell_w, top_h);
    out += panel(snapshots[i].shapes, snapshots[i].trail, false, side, x, y + label_h + top_h + margin, cell_w, side_h);
  }
  double lx = margin;
  const double ly = height - 12;
  for (auto [role, name] : {std::pair{SIGLAB_SCENE_ROLE_FIXTURE, "fixture"}, {SIGLAB_SCENE_ROLE_ROBOT, "robot"},
                            {SIGLAB_SCENE_ROLE_OBJECT, "object"}, {SIGLAB_SCENE_ROLE_TARGET, "target"},
                            {SIGLAB_SCENE_ROLE_GOAL, "goal"}}) {
    std::snprintf(buf, sizeof buf, "<rect x='%.0f' y='%.0f' width='12' height='12' fill='%s'/><text x='%.0f' y='%.0f'>%s</text>\n", lx,
                  ly - 10, colour(role), lx + 16, ly, name);
    out += buf;
    lx += 90;
  }
  out += "</svg>\n";
  return out;
}

}  // namespace siglab::cli
