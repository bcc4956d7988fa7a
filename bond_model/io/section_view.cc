// Section views as SVG (section_view.h).
#include "bond_model/io/section_view.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "bond_model/geometry/wall.h"
#include "bond_model/step/simulation.h"
#include "util/error.h"
#include "util/xml_escape.h"

namespace bpm {
namespace {

Vec2d Project(const Vec3& x, int h, int v) { return {x[h], x[v]}; }

bool Axis(int a) { return a >= 0 && a <= 2; }

const char* kPalette[] = {"#e41a1c", "#377eb8", "#4daf4a", "#984ea3", "#ff7f00",
                          "#a65628", "#f781bf", "#1b9e77", "#66a61e", "#e6ab02"};
constexpr const char* kFreed = "#555555";
constexpr const char* kAxisNames = "xyz";

// The cut of one triangle (vertices already in world coordinates).
bool SliceTriangle(const std::array<Vec3, 3>& p, int axis, double cut, int h, int v,
                   Segment2* out) {
  const double d[3] = {p[0][axis] - cut, p[1][axis] - cut, p[2][axis] - cut};
  if (d[0] == 0.0 && d[1] == 0.0 && d[2] == 0.0) return false;  // in the plane
  Vec2d pts[3];
  int n = 0;
  for (int k = 0; k < 3; ++k) {
    const int l = (k + 1) % 3;
    if (d[k] == 0.0) pts[n++] = Project(p[k], h, v);
    if ((d[k] < 0.0 && d[l] > 0.0) || (d[k] > 0.0 && d[l] < 0.0)) {
      const Vec3 x = p[k] + (p[l] - p[k]) * (d[k] / (d[k] - d[l]));
      if (n < 3) pts[n++] = Project(x, h, v);
    }
  }
  if (n != 2) return false;  // one touching vertex, or no crossing
  *out = {pts[0], pts[1]};
  return true;
}

}  // namespace

std::vector<Segment2> SliceMesh(const TriMesh& mesh, int normal_axis, double cut,
                                int horizontal_axis, int vertical_axis) {
  std::vector<Segment2> s;
  Segment2 seg;
  for (std::size_t t = 0; t < mesh.size(); ++t) {
    const std::array<Vec3, 3> p = {mesh.Vertex(t, 0), mesh.Vertex(t, 1), mesh.Vertex(t, 2)};
    if (SliceTriangle(p, normal_axis, cut, horizontal_axis, vertical_axis, &seg)) s.push_back(seg);
  }
  return s;
}

std::vector<Segment2> SliceWall(const Wall& wall, double t, int normal_axis, double cut,
                                int horizontal_axis, int vertical_axis, const Vec2d& h_range,
                                const Vec2d& v_range) {
  std::vector<Segment2> s;
  if (wall.type == WallType::kMesh) {
    if (!wall.mesh) return s;
    const TriMesh& m = *wall.mesh;
    std::vector<Vec3> world(m.vertices.size());
    const Mat3 r = wall.Rotation(t);
    const Vec3 p = wall.motion.rotation_point, off = wall.Translation(t);
    for (std::size_t k = 0; k < world.size(); ++k) world[k] = r * (m.vertices[k] - p) + p + off;
    Segment2 seg;
    for (const auto& tri : m.triangles) {
      const std::array<Vec3, 3> q = {world[tri[0]], world[tri[1]], world[tri[2]]};
      if (SliceTriangle(q, normal_axis, cut, horizontal_axis, vertical_axis, &seg)) s.push_back(seg);
    }
    return s;
  }
  // Plane n . (x - P) = 0 with x[a] = cut: n_h h + n_v v = n . P - n_a cut.
  const Vec3 n = wall.PlaneNormal(t), P = wall.PlanePoint(t);
  const double nh = n[horizontal_axis], nv = n[vertical_axis];
  const double rhs = n.dot(P) - n[normal_axis] * cut;
  if (std::abs(nh) < 1e-12 && std::abs(nv) < 1e-12) return s;  // parallel to the cut plane
  if (std::abs(nv) >= std::abs(nh)) {
    const double h0 = h_range[0], h1 = h_range[1];
    s.push_back({{h0, (rhs - nh * h0) / nv}, {h1, (rhs - nh * h1) / nv}});
  } else {
    const double v0 = v_range[0], v1 = v_range[1];
    s.push_back({{(rhs - nv * v0) / nh, v0}, {(rhs - nv * v1) / nh, v1}});
  }
  return s;
}

bool SectionView::IsValid(std::string* error) const {
  auto fail = [&](const char* m) {
    if (error) *error = m;
    return false;
  };
  if (!Axis(normal_axis) || !Axis(horizontal_axis) || !Axis(vertical_axis) ||
      normal_axis == horizontal_axis || normal_axis == vertical_axis ||
      horizontal_axis == vertical_axis) {
    return fail("section view: the three axes must be 0, 1, 2 (x, y, z), all different");
  }
  if (!(std::isfinite(cut) && horizontal[1] > horizontal[0] && vertical[1] > vertical[0] &&
        std::isfinite(horizontal[0] + horizontal[1] + vertical[0] + vertical[1]))) {
    return fail("section view: the window needs finite ranges with min < max");
  }
  if (!(pixels_per_metre > 0.0 && std::isfinite(pixels_per_metre)) ||
      (horizontal[1] - horizontal[0]) * pixels_per_metre > 20000.0 ||
      (vertical[1] - vertical[0]) * pixels_per_metre > 20000.0) {
    return fail("section view: pixels_per_metre must be > 0 and the panel at most 20000 px");
  }
  return true;
}

std::string SectionSnapshotSvg(const Simulation& sim, const std::vector<SectionView>& views,
                               const std::string& caption, const SectionOverlay& overlay) {
  for (const SectionView& v : views) {
    std::string why;
    if (!v.IsValid(&why)) ThrowInput(why);
  }
  const Particles& p = sim.particles();
  // Intact bonds per sphere: a sphere with none is drawn as a freed granule.
  std::vector<int> intact(p.size(), 0);
  for (const BondState& b : sim.bonds()) {
    if (b.broken) continue;
    ++intact[b.i];
    ++intact[b.j];
  }
  constexpr double kGap = 24.0, kTop = 44.0, kTitle = 18.0, kBottom = 48.0;
  double width = kGap, height = 0.0;
  for (const SectionView& v : views) {
    width += (v.horizontal[1] - v.horizontal[0]) * v.pixels_per_metre + kGap;
    height = std::max(height, (v.vertical[1] - v.vertical[0]) * v.pixels_per_metre);
  }
  height += kTop + kTitle + kBottom + 16.0 * static_cast<double>(overlay.legend.size());
  std::ostringstream s;
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%.0f\" height=\"%.0f\" "
                "viewBox=\"0 0 %.0f %.0f\" font-family=\"sans-serif\" font-size=\"13\">\n",
                width, height, width, height);
  s << buf << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  s << "<text x=\"" << kGap << "\" y=\"24\" font-size=\"15\">";
  s << EscapeXml(caption) << "</text>\n";
  double left = kGap;
  int k = 0;
  for (const SectionView& v : views) {
    const double ppm = v.pixels_per_metre;
    const double w = (v.horizontal[1] - v.horizontal[0]) * ppm;
    const double h = (v.vertical[1] - v.vertical[0]) * ppm;
    const double top = kTop + kTitle;
    auto X = [&](double a) {
      return left + (v.flip_horizontal ? v.horizontal[1] - a : a - v.horizontal[0]) * ppm;
    };
    auto Y = [&](double b) { return top + (v.vertical[1] - b) * ppm; };
    s << "<text x=\"" << left << "\" y=\"" << kTop + 12 << "\">";
    s << (v.title.empty() ? std::string("section") : v.title) << " (" << kAxisNames[v.normal_axis]
      << " = " << 1e3 * v.cut << " mm; " << kAxisNames[v.horizontal_axis]
      << (v.flip_horizontal ? " to the left" : " to the right") << ", "
      << kAxisNames[v.vertical_axis] << " up)</text>\n";
    std::snprintf(buf, sizeof buf,
                  "<clipPath id=\"c%d\"><rect x=\"%.1f\" y=\"%.1f\" width=\"%.1f\" "
                  "height=\"%.1f\"/></clipPath>\n<g clip-path=\"url(#c%d)\">\n"
                  "<rect x=\"%.1f\" y=\"%.1f\" width=\"%.1f\" height=\"%.1f\" fill=\"none\" "
                  "stroke=\"#bbbbbb\"/>\n",
                  k, left, top, w, h, k, left, top, w, h);
    s << buf;
    for (const Wall& wall : sim.walls()) {
      const auto segs = SliceWall(wall, sim.time(), v.normal_axis, v.cut, v.horizontal_axis,
                                  v.vertical_axis, v.horizontal, v.vertical);
      if (segs.empty()) continue;
      s << "<path fill=\"none\" stroke=\"black\" stroke-width=\"1.2\" d=\"";
      for (const Segment2& g : segs) {
        std::snprintf(buf, sizeof buf, "M%.1f %.1fL%.1f %.1f", X(g.a[0]), Y(g.a[1]), X(g.b[0]),
                      Y(g.b[1]));
        s << buf;
      }
      s << "\"/>\n";
    }
    // The freed granules first and the bonded ones over them, so that blocks buried in a loose
    // fill stay in sight.
    for (int pass = 0; pass < 2; ++pass) {
      for (int i = 0; i < p.size(); ++i) {
        if (!p.active[i] || (intact[i] != 0) != (pass == 1)) continue;
        const char* color =
            intact[i] == 0 ? kFreed : kPalette[(p.group[i] < 0 ? 0 : p.group[i]) % 10];
        std::snprintf(buf, sizeof buf,
                      "<circle cx=\"%.1f\" cy=\"%.1f\" r=\"%.1f\" fill=\"%s\" "
                      "fill-opacity=\"%s\"/>",
                      X(p.x[i][v.horizontal_axis]), Y(p.x[i][v.vertical_axis]),
                      p.radius[i] * ppm, color, pass == 0 ? "0.45" : "0.8");
        s << buf;
      }
    }
    for (const SectionMarker& m : overlay.markers) {
      std::snprintf(buf, sizeof buf, "<circle cx=\"%.1f\" cy=\"%.1f\" r=\"2.5\" fill=\"%s\"/>",
                    X(m.position[v.horizontal_axis]), Y(m.position[v.vertical_axis]),
                    EscapeXml(m.color).c_str());
      s << buf;
    }
    s << "\n</g>\n";
    // A 10 mm scale bar under the panel.
    const double bar = 0.010 * ppm, yb = top + h + 16;
    std::snprintf(buf, sizeof buf,
                  "<path d=\"M%.1f %.1fh%.1f\" stroke=\"black\" stroke-width=\"2\"/><text x=\"%.1f\" "
                  "y=\"%.1f\">10 mm</text>\n",
                  left, yb, bar, left + bar + 6, yb + 4);
    s << buf;
    left += w + kGap;
    ++k;
  }
  double legend_y = height - 4 - 16.0 * static_cast<double>(overlay.legend.size());
  for (const auto& [color, text] : overlay.legend) {
    s << "<circle cx=\"" << kGap + 4 << "\" cy=\"" << legend_y - 4 << "\" r=\"4\" fill=\""
      << EscapeXml(color) << "\"/><text x=\"" << kGap + 14 << "\" y=\"" << legend_y
      << "\" font-size=\"12\">" << EscapeXml(text) << "</text>\n";
    legend_y += 16.0;
  }
  s << "<text x=\"" << kGap << "\" y=\"" << height - 4
    << "\" font-size=\"11\" fill=\"#555555\">spheres coloured by block; grey: no intact bond "
       "(freed granule); black: walls cut by the section plane</text>\n</svg>\n";
  return s.str();
}

}  // namespace bpm
