#include "Figures.h"

#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <sstream>

#include "ompl_dqn/maps/AtomicFile.h"
#include "ompl_dqn/maps/Errors.h"

namespace ompl_dqn::cli {

maps::Colour seriesColour(std::size_t i) {
  static const maps::Colour palette[] = {{0.12, 0.47, 0.71}, {1.0, 0.5, 0.05},   {0.17, 0.63, 0.17},
                                         {0.84, 0.15, 0.16}, {0.58, 0.40, 0.74}, {0.55, 0.34, 0.29},
                                         {0.89, 0.47, 0.76}, {0.5, 0.5, 0.5},    {0.74, 0.74, 0.13}};
  return palette[i % (sizeof palette / sizeof palette[0])];
}

namespace {

using Surface = std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)>;
using Context = std::unique_ptr<cairo_t, decltype(&cairo_destroy)>;

double quantile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  const double pos = q * (v.size() - 1);
  const std::size_t i = static_cast<std::size_t>(pos);
  const double f = pos - i;
  return i + 1 < v.size() ? v[i] * (1 - f) + v[i + 1] * f : v[i];
}

void text(cairo_t* cr, double x, double y, const std::string& s, double align = 0.0, double size = 12) {
  cairo_set_font_size(cr, size);
  cairo_text_extents_t e;
  cairo_text_extents(cr, s.c_str(), &e);
  cairo_move_to(cr, x - align * e.x_advance, y);
  cairo_show_text(cr, s.c_str());
}

void rotatedText(cairo_t* cr, double x, double y, const std::string& s) {
  cairo_save(cr);
  cairo_translate(cr, x, y);
  cairo_rotate(cr, -M_PI / 2);
  text(cr, 0, 0, s, 0.5);
  cairo_restore(cr);
}

cairo_status_t toStream(void* closure, const unsigned char* data, unsigned int length) {
  auto* out = static_cast<std::ostream*>(closure);
  out->write(reinterpret_cast<const char*>(data), length);
  return *out ? CAIRO_STATUS_SUCCESS : CAIRO_STATUS_WRITE_ERROR;
}

void writePng(cairo_surface_t* surface, const std::string& file) {
  cairo_surface_flush(surface);
  maps::writeFileAtomically(file, [&](std::ostream& out) {
    if (cairo_surface_write_to_png_stream(surface, &toStream, &out) != CAIRO_STATUS_SUCCESS)
      throw maps::FileError(file, "cannot write PNG");
  });
}

// A white page with a title, saved as PNG.
class Canvas {
 public:
  Canvas(int w, int h, const std::string& title)
      : surface_(cairo_image_surface_create(CAIRO_FORMAT_RGB24, w, h), &cairo_surface_destroy),
        ctx_(cairo_create(surface_.get()), &cairo_destroy) {
    cairo_set_source_rgb(cr(), 1, 1, 1);
    cairo_paint(cr());
    cairo_select_font_face(cr(), "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
    cairo_set_source_rgb(cr(), 0, 0, 0);
    text(cr(), w / 2.0, 24, title, 0.5, 15);
  }
  cairo_t* cr() { return ctx_.get(); }
  void save(const std::string& file) { writePng(surface_.get(), file); }

 private:
  Surface surface_;
  Context ctx_;
};

std::string tick(double v) {
  std::ostringstream s;
  if (std::abs(v) >= 1000 && std::abs(v) < 1e9) {
    s << static_cast<long>(std::lround(v));
  } else {
    s.precision(3);
    s << v;
  }
  return s.str();
}

}  // namespace

std::vector<double> movingAverage(const std::vector<double>& v, std::size_t w) {
  std::vector<double> out(v.size(), NAN);
  double sum = 0.0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (std::isfinite(v[i])) sum += v[i], ++n;
    if (i >= w && std::isfinite(v[i - w])) sum -= v[i - w], --n;
    if (n > 0) out[i] = sum / static_cast<double>(n);
  }
  return out;
}

void writeLineChart(const std::string& file, const std::string& title, const std::vector<Panel>& panels) {
  const double panelW = 420, panelH = 280, left = 80, top = 50, bottom = 60, gap = 90;
  const int np = static_cast<int>(panels.size());
  const int W = static_cast<int>(left + np * panelW + (np - 1) * gap + 30),
            H = static_cast<int>(top + panelH + bottom);
  Canvas canvas(W, H, title);
  cairo_t* cr = canvas.cr();
  for (int p = 0; p < np; ++p) {
    const Panel& panel = panels[p];
    const double x0 = left + p * (panelW + gap);
    double xlo = INFINITY, xhi = -INFINITY, ylo = INFINITY, yhi = -INFINITY;
    const auto include = [&](double x, double y) {
      if (!std::isfinite(y) || (panel.logY && y <= 0)) return;
      xlo = std::min(xlo, x), xhi = std::max(xhi, x);
      ylo = std::min(ylo, y), yhi = std::max(yhi, y);
    };
    for (const Series& s : panel.series)
      for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
        include(s.x[i], s.y[i]);
        if (i < s.low.size() && i < s.high.size()) include(s.x[i], s.low[i]), include(s.x[i], s.high[i]);
      }
    if (!(xlo < xhi)) xlo = 0, xhi = std::max(1.0, xhi);
    if (std::isfinite(panel.ymin)) ylo = panel.ymin;
    if (std::isfinite(panel.ymax)) yhi = panel.ymax;
    if (!(ylo < yhi)) ylo = panel.logY ? 1e-3 : 0, yhi = panel.logY ? 1 : 1;
    if (panel.logY)
      ylo = std::pow(10, std::floor(std::log10(ylo))), yhi = std::pow(10, std::ceil(std::log10(yhi)));
    const auto fx = [&](double x) { return x0 + panelW * (x - xlo) / (xhi - xlo); };
    const auto fy = [&](double y) {
      const double t = panel.logY ? (std::log10(y) - std::log10(ylo)) / (std::log10(yhi) - std::log10(ylo))
                                  : (y - ylo) / (yhi - ylo);
      return top + panelH * (1 - t);
    };
    cairo_set_line_width(cr, 1);
    for (int k = 0; k <= 4; ++k) {
      const double yv = panel.logY
                            ? std::pow(10, std::log10(ylo) + k * (std::log10(yhi) - std::log10(ylo)) / 4)
                            : ylo + k * (yhi - ylo) / 4;
      cairo_set_source_rgb(cr, 0.88, 0.88, 0.88);
      cairo_move_to(cr, x0, fy(yv));
      cairo_line_to(cr, x0 + panelW, fy(yv));
      cairo_stroke(cr);
      cairo_set_source_rgb(cr, 0, 0, 0);
      text(cr, x0 - 6, fy(yv) + 4, tick(yv), 1.0, 10);
      const double xv = xlo + k * (xhi - xlo) / 4;
      text(cr, fx(xv), top + panelH + 16, tick(xv), 0.5, 10);
    }
    cairo_move_to(cr, x0, top);
    cairo_line_to(cr, x0, top + panelH);
    cairo_line_to(cr, x0 + panelW, top + panelH);
    cairo_stroke(cr);
    text(cr, x0 + panelW / 2, top + panelH + 40, panel.xlabel, 0.5);
    rotatedText(cr, x0 - 56, top + panelH / 2, panel.ylabel);
    // Bands first, under every line: each run of finite points is one translucent polygon.
    for (const Series& s : panel.series) {
      const std::size_t n = std::min({s.x.size(), s.low.size(), s.high.size()});
      const auto ok = [&](std::size_t i) {
        return std::isfinite(s.low[i]) && std::isfinite(s.high[i]) && !(panel.logY && s.low[i] <= 0);
      };
      cairo_set_source_rgba(cr, s.colour.r, s.colour.g, s.colour.b, 0.22);
      for (std::size_t i = 0; i < n;) {
        if (!ok(i)) {
          ++i;
          continue;
        }
        std::size_t j = i;
        while (j < n && ok(j)) ++j;
        cairo_move_to(cr, fx(s.x[i]), fy(std::clamp(s.high[i], ylo, yhi)));
        for (std::size_t k = i + 1; k < j; ++k)
          cairo_line_to(cr, fx(s.x[k]), fy(std::clamp(s.high[k], ylo, yhi)));
        for (std::size_t k = j; k-- > i;) cairo_line_to(cr, fx(s.x[k]), fy(std::clamp(s.low[k], ylo, yhi)));
        cairo_close_path(cr);
        cairo_fill(cr);
        i = j;
      }
    }
    int legend = 0;
    for (const Series& s : panel.series) {
      cairo_set_source_rgb(cr, s.colour.r, s.colour.g, s.colour.b);
      cairo_set_line_width(cr, 1.6);
      bool pen = false;
      for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
        const bool ok = std::isfinite(s.y[i]) && !(panel.logY && s.y[i] <= 0);
        if (!ok) {
          pen = false;
          continue;
        }
        const double px = fx(s.x[i]), py = fy(std::clamp(s.y[i], ylo, yhi));
        if (s.points) {
          cairo_arc(cr, px, py, 2.5, 0, 2 * M_PI);
          cairo_fill(cr);
        } else if (pen) {
          cairo_line_to(cr, px, py);
        } else {
          cairo_move_to(cr, px, py);
          pen = true;
        }
      }
      if (!s.points) cairo_stroke(cr);
      if (!s.name.empty()) {
        const double ly = top + 12 + 15 * legend++;
        cairo_rectangle(cr, x0 + panelW - 150, ly - 8, 14, 4);
        cairo_fill(cr);
        cairo_set_source_rgb(cr, 0, 0, 0);
        text(cr, x0 + panelW - 130, ly - 2, s.name, 0.0, 10);
      }
    }
  }
  canvas.save(file);
}

void writeBenchmarkFigure(const std::string& file, const std::string& title,
                          const std::vector<plugin::RunRecord>& runs,
                          const std::vector<std::string>& planners) {
  const int n = static_cast<int>(planners.size());
  const double panelW = std::max(320, 70 * n), panelH = 300, left = 70, top = 66, bottom = 90, gap = 90;
  const int W = static_cast<int>(left + 2 * panelW + gap + 20), H = static_cast<int>(top + panelH + bottom);
  Canvas canvas(W, H, title);
  cairo_t* cr = canvas.cr();

  std::vector<std::vector<double>> times(n), solveTimes(n);
  std::vector<double> success(n, 0.0);
  std::vector<int> count(n, 0);
  for (const auto& r : runs)
    for (int i = 0; i < n; ++i)
      if (r.planner == planners[i]) {
        times[i].push_back(std::max(r.time, 1e-6) * 1e3);
        solveTimes[i].push_back(std::max(r.solveTime, 1e-6) * 1e3);
        success[i] += r.success;
        ++count[i];
      }

  const auto axes = [&](double x0, const std::string& ylabel) {
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_set_line_width(cr, 1);
    cairo_move_to(cr, x0, top);
    cairo_line_to(cr, x0, top + panelH);
    cairo_line_to(cr, x0 + panelW, top + panelH);
    cairo_stroke(cr);
    rotatedText(cr, x0 - 48, top + panelH / 2, ylabel);
    const double slot = panelW / n;
    for (int i = 0; i < n; ++i) {
      cairo_save(cr);
      cairo_translate(cr, x0 + slot * (i + 0.5) + 4, top + panelH + 8);
      cairo_rotate(cr, M_PI / 5);
      text(cr, 0, 0, planners[i], 0.0, 11);
      cairo_restore(cr);
    }
    return slot;
  };

  // Panel 1: success rate.
  double x0 = left;
  double slot = axes(x0, "success (%)");
  for (int v = 0; v <= 100; v += 25) {
    const double y = top + panelH * (1 - v / 100.0);
    cairo_set_source_rgb(cr, 0.85, 0.85, 0.85);
    cairo_move_to(cr, x0, y);
    cairo_line_to(cr, x0 + panelW, y);
    cairo_stroke(cr);
    cairo_set_source_rgb(cr, 0, 0, 0);
    text(cr, x0 - 6, y + 4, std::to_string(v), 1.0, 10);
  }
  for (int i = 0; i < n; ++i) {
    const double rate = count[i] ? success[i] / count[i] : 0.0;
    const maps::Colour c = seriesColour(i);
    cairo_set_source_rgb(cr, c.r, c.g, c.b);
    cairo_rectangle(cr, x0 + slot * (i + 0.2), top + panelH * (1 - rate), slot * 0.6, panelH * rate);
    cairo_fill(cr);
    cairo_set_source_rgb(cr, 0, 0, 0);
    std::ostringstream s;
    s.precision(3);
    s << 100 * rate;
    text(cr, x0 + slot * (i + 0.5), top + panelH * (1 - rate) - 4, s.str(), 0.5, 10);
  }

  // Panel 2: time box plots on a log axis, OMPL's clock (pale, left) beside the planner's solve (right).
  x0 = left + panelW + gap;
  slot = axes(x0, "time per run (ms, log)");
  double lo = 1e9, hi = 1e-9;
  for (const auto* series : {&times, &solveTimes})
    for (const auto& t : *series)
      for (double v : t) lo = std::min(lo, v), hi = std::max(hi, v);
  if (lo > hi) lo = 1e-3, hi = 1.0;
  const double dlo = std::floor(std::log10(lo)), dhi = std::max(dlo + 1, std::ceil(std::log10(hi)));
  const auto ymap = [&](double v) { return top + panelH * (1 - (std::log10(v) - dlo) / (dhi - dlo)); };
  for (double d = dlo; d <= dhi; d += 1) {
    const double y = ymap(std::pow(10.0, d));
    cairo_set_source_rgb(cr, 0.85, 0.85, 0.85);
    cairo_move_to(cr, x0, y);
    cairo_line_to(cr, x0 + panelW, y);
    cairo_stroke(cr);
    cairo_set_source_rgb(cr, 0, 0, 0);
    std::ostringstream s;
    s << std::pow(10.0, d);
    text(cr, x0 - 6, y + 4, s.str(), 1.0, 10);
  }
  const auto box = [&](const std::vector<double>& t, double cx, double bw, const maps::Colour& c, double pale) {
    if (t.empty()) return;
    const double q1 = quantile(t, 0.25), q2 = quantile(t, 0.5), q3 = quantile(t, 0.75);
    const double w0 = quantile(t, 0.0), w1 = quantile(t, 1.0);
    cairo_set_source_rgb(cr, c.r + (1 - c.r) * pale, c.g + (1 - c.g) * pale, c.b + (1 - c.b) * pale);
    cairo_rectangle(cr, cx - bw / 2, ymap(q3), bw, std::max(1.0, ymap(q1) - ymap(q3)));
    cairo_fill(cr);
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_set_line_width(cr, 1);
    cairo_move_to(cr, cx, ymap(w0));
    cairo_line_to(cr, cx, ymap(q1));
    cairo_move_to(cr, cx, ymap(q3));
    cairo_line_to(cr, cx, ymap(w1));
    cairo_stroke(cr);
    cairo_set_line_width(cr, 2);
    cairo_move_to(cr, cx - bw / 2, ymap(q2));
    cairo_line_to(cr, cx + bw / 2, ymap(q2));
    cairo_stroke(cr);
  };
  for (int i = 0; i < n; ++i) {
    const double cx = x0 + slot * (i + 0.5), bw = slot * 0.3;
    box(times[i], cx - bw * 0.55, bw, seriesColour(i), 0.6);
    box(solveTimes[i], cx + bw * 0.55, bw, seriesColour(i), 0.0);
  }
  text(cr, x0 + panelW, top - 22, "pale, left: OMPL's time; right: the planner's own solve", 1.0, 10);
  text(cr, x0 + panelW, top - 8, "box: quartiles, line: median, whiskers: min-max", 1.0, 10);

  canvas.save(file);
}

}  // namespace ompl_dqn::cli
