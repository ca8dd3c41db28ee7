#include "report/field_map.hpp"

#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "report/atomic_file.hpp"
#include "solver/vtu_writer.hpp"

namespace zg::report {
namespace {

// A perceptually ordered colour map (dark blue -> cyan -> yellow -> red), piecewise linear.
void colour(double t, double& R, double& G, double& B) {
  static const double stops[6][3] = {{0.05, 0.03, 0.25}, {0.10, 0.30, 0.75}, {0.10, 0.75, 0.85},
                                     {0.55, 0.90, 0.30}, {0.98, 0.85, 0.15}, {0.85, 0.10, 0.08}};
  t = std::clamp(t, 0.0, 1.0) * 5;
  const int i = std::min(static_cast<int>(t), 4);
  const double f = t - i;
  R = stops[i][0] + f * (stops[i + 1][0] - stops[i][0]);
  G = stops[i][1] + f * (stops[i + 1][1] - stops[i][1]);
  B = stops[i][2] + f * (stops[i + 1][2] - stops[i][2]);
}

// Local node ln of element e: a corner, or the middle of an edge between two corners.
mesh::Point local_position(const solver::FeSpace& s, size_t e, int ln) {
  static const int loc[3][2] = {{0, 1}, {1, 2}, {2, 0}};
  if (ln < 3) return s.corners[e][ln];
  const auto& a = s.corners[e][loc[ln - 3][0]];
  const auto& b = s.corners[e][loc[ln - 3][1]];
  return {0.5 * (a.r + b.r), 0.5 * (a.z + b.z)};
}

}  // namespace

void write_field_map_png(const std::string& path, const solver::MagnetostaticSystem& sys,
                         const Eigen::VectorXd& x, const FieldMapView& v, const std::vector<Outline>& outlines) {
  const auto& s = sys.space();
  const std::vector<double> Af = sys.field_values(x);  // elements apply their local signs
  // Plot area: z horizontal, r vertical; keep the aspect ratio, cap the size.
  const double wz = v.z1 - v.z0, wr = v.r1 - v.r0;
  const double px_per_m = std::min(1400 / wz, 700 / wr);
  const int W = static_cast<int>(wz * px_per_m), H = static_cast<int>(wr * px_per_m);
  const int ml = 70, mr = 110, mt = 40, mb = 55;
  cairo_surface_t* surf = cairo_image_surface_create(CAIRO_FORMAT_RGB24, W + ml + mr, H + mt + mb);
  cairo_t* cr = cairo_create(surf);
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  auto X = [&](double z) { return ml + (z - v.z0) * px_per_m; };
  auto Y = [&](double r) { return mt + H - (r - v.r0) * px_per_m; };

  // Sub-triangles (4 per quadratic element) with |B| at their centroids, psi at corners.
  struct Sub { double r[3], z[3], psi[3], b; };
  std::vector<Sub> subs;
  double bmax = 0, psimin = 1e300, psimax = -1e300;
  const double bary[6][2] = {{0, 0}, {1, 0}, {0, 1}, {0.5, 0}, {0.5, 0.5}, {0, 0.5}};
  const int split1[1][3] = {{0, 1, 2}};
  const int split2[4][3] = {{0, 3, 5}, {3, 1, 4}, {5, 4, 2}, {3, 4, 5}};
  for (size_t e = 0; e < s.elements.size(); ++e) {
    const auto& el = s.elements[e];
    double lo_r = 1e300, hi_r = -1e300, lo_z = 1e300, hi_z = -1e300;
    for (int k = 0; k < 3; ++k) {
      const auto& p = s.corners[e][k];
      lo_r = std::min(lo_r, p.r), hi_r = std::max(hi_r, p.r), lo_z = std::min(lo_z, p.z), hi_z = std::max(hi_z, p.z);
    }
    if (hi_r < v.r0 || lo_r > v.r1 || hi_z < v.z0 || lo_z > v.z1) continue;  // bounding boxes apart
    const int nsub = s.order == 1 ? 1 : 4;
    for (int k = 0; k < nsub; ++k) {
      Sub sb;
      double xi = 0, eta = 0;
      for (int c = 0; c < 3; ++c) {
        const int ln = s.order == 1 ? split1[k][c] : split2[k][c];
        // Positions and values as this element sees them (an element at a periodic end sees
        // shared nodes at its own end, with its own sign).
        const mesh::Point p = local_position(s, e, ln);
        sb.r[c] = p.r, sb.z[c] = p.z, sb.psi[c] = 2 * M_PI * p.r * s.local_sign[e][ln] * Af[el[ln]];
        xi += bary[ln][0] / 3, eta += bary[ln][1] / 3;
        if (p.r >= v.r0 && p.r <= v.r1 && p.z >= v.z0 && p.z <= v.z1)
          psimin = std::min(psimin, sb.psi[c]), psimax = std::max(psimax, sb.psi[c]);
      }
      double Br, Bz, rr, zz;
      sys.flux_density(static_cast<int>(e), Af, xi, eta, Br, Bz, rr, zz);
      sb.b = std::hypot(Br, Bz);
      bmax = std::max(bmax, sb.b);
      subs.push_back(sb);
    }
  }
  const double btop = v.b_max > 0 ? v.b_max : std::min(std::max(bmax, 1e-9), 2.5);
  cairo_save(cr);
  cairo_rectangle(cr, ml, mt, W, H);
  cairo_clip(cr);
  cairo_set_antialias(cr, CAIRO_ANTIALIAS_NONE);
  for (const auto& sb : subs) {
    double R, G, B;
    colour(sb.b / btop, R, G, B);
    cairo_set_source_rgb(cr, R, G, B);
    cairo_move_to(cr, X(sb.z[0]), Y(sb.r[0]));
    cairo_line_to(cr, X(sb.z[1]), Y(sb.r[1]));
    cairo_line_to(cr, X(sb.z[2]), Y(sb.r[2]));
    cairo_close_path(cr);
    cairo_fill_preserve(cr);
    cairo_set_line_width(cr, 0.6);
    cairo_stroke(cr);
  }
  cairo_set_antialias(cr, CAIRO_ANTIALIAS_DEFAULT);
  // Flux lines: linear contours of psi on each sub-triangle.
  cairo_set_source_rgba(cr, 0, 0, 0, 0.75);
  cairo_set_line_width(cr, 0.9);
  const int nl = v.flux_lines;
  for (const auto& sb : subs)
    for (int l = 1; l < nl; ++l) {
      const double level = psimin + (psimax - psimin) * l / nl;
      double pts[2][2];
      int np = 0;
      for (int k = 0; k < 3 && np < 2; ++k) {
        const int a = k, b = (k + 1) % 3;
        const double fa = sb.psi[a] - level, fb = sb.psi[b] - level;
        if ((fa < 0) != (fb < 0)) {
          const double t = fa / (fa - fb);
          pts[np][0] = sb.z[a] + t * (sb.z[b] - sb.z[a]);
          pts[np][1] = sb.r[a] + t * (sb.r[b] - sb.r[a]);
          ++np;
        }
      }
      if (np == 2) {
        cairo_move_to(cr, X(pts[0][0]), Y(pts[0][1]));
        cairo_line_to(cr, X(pts[1][0]), Y(pts[1][1]));
        cairo_stroke(cr);
      }
    }
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_set_line_width(cr, 1.2);
  for (const auto& o : outlines) {
    cairo_rectangle(cr, X(o.z0), Y(o.r1), (o.z1 - o.z0) * px_per_m, (o.r1 - o.r0) * px_per_m);
    cairo_stroke(cr);
  }
  cairo_restore(cr);
  // Frame, ticks in mm, title, colour bar.
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_set_line_width(cr, 1);
  cairo_rectangle(cr, ml, mt, W, H);
  cairo_stroke(cr);
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, 12);
  auto tick_step = [](double span_mm) {
    const double raw = span_mm / 8, p = std::pow(10, std::floor(std::log10(raw)));
    return raw / p < 2 ? 2 * p : raw / p < 5 ? 5 * p : 10 * p;
  };
  char buf[64];
  const double sz = tick_step(wz * 1e3), sr = tick_step(wr * 1e3);
  for (double t = std::ceil(v.z0 * 1e3 / sz) * sz; t <= v.z1 * 1e3 + 1e-9; t += sz) {
    std::snprintf(buf, sizeof buf, "%g", t);
    cairo_move_to(cr, X(t * 1e-3) - 8, mt + H + 16);
    cairo_show_text(cr, buf);
  }
  for (double t = std::ceil(v.r0 * 1e3 / sr) * sr; t <= v.r1 * 1e3 + 1e-9; t += sr) {
    std::snprintf(buf, sizeof buf, "%g", t);
    cairo_move_to(cr, ml - 40, Y(t * 1e-3) + 4);
    cairo_show_text(cr, buf);
  }
  cairo_move_to(cr, ml + W / 2.0 - 20, mt + H + 40);
  cairo_show_text(cr, "z (mm)");
  cairo_move_to(cr, 8, mt + H / 2.0);
  cairo_show_text(cr, "r (mm)");
  cairo_set_font_size(cr, 14);
  cairo_move_to(cr, ml, 24);
  cairo_show_text(cr, (v.title + "  |B| and flux lines").c_str());
  const int bx = ml + W + 30, bh = H;
  for (int k = 0; k < bh; ++k) {
    double R, G, B;
    colour(1.0 - static_cast<double>(k) / bh, R, G, B);
    cairo_set_source_rgb(cr, R, G, B);
    cairo_rectangle(cr, bx, mt + k, 20, 1);
    cairo_fill(cr);
  }
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_set_font_size(cr, 11);
  for (int k = 0; k <= 4; ++k) {
    std::snprintf(buf, sizeof buf, "%.2f T", btop * k / 4);
    cairo_move_to(cr, bx + 24, mt + bh - bh * k / 4.0 + 4);
    cairo_show_text(cr, buf);
  }
  cairo_destroy(cr);
  cairo_surface_flush(surf);
  write_atomically_by_name(path, [&](const std::string& tmp) {
    if (cairo_surface_write_to_png(surf, tmp.c_str()) != CAIRO_STATUS_SUCCESS)
      throw std::runtime_error("cannot write PNG " + path);
  });
  cairo_surface_destroy(surf);
}

}  // namespace zg::report
