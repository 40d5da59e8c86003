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

constexpr double kMargin = 12;    // around everything
constexpr double kPanelGap = 30;  // between one panel's texts and the next one's
constexpr int kMaxSide = 32767;   // cairo's largest image surface

double quantile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  const double pos = q * (v.size() - 1);
  const std::size_t i = static_cast<std::size_t>(pos);
  const double f = pos - i;
  return i + 1 < v.size() ? v[i] * (1 - f) + v[i + 1] * f : v[i];
}

// 1, 2 or 5 times a power of ten, the k-th from 0.001 up.
double niceStep(int k) {
  static const double mantissa[3] = {1, 2, 5};
  return std::pow(10.0, k / 3 - 3) * mantissa[k % 3];
}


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

cairo_status_t toStream(void* closure, const unsigned char* data, unsigned int length) {
  auto* out = static_cast<std::ostream*>(closure);
  out->write(reinterpret_cast<const char*>(data), length);
  return *out ? CAIRO_STATUS_SUCCESS : CAIRO_STATUS_WRITE_ERROR;
}

// A white page of a layout's size; draws measured texts; saved as PNG.
class Canvas {
 public:
  explicit Canvas(const maps::PixelRect& page)
      : surface_(cairo_image_surface_create(CAIRO_FORMAT_RGB24, static_cast<int>(page.width),
                                            static_cast<int>(page.height)),
                 &cairo_surface_destroy),
        ctx_(cairo_create(surface_.get()), &cairo_destroy) {
    cairo_set_source_rgb(cr(), 1, 1, 1);
    cairo_paint(cr());
  }
  cairo_t* cr() { return ctx_.get(); }
  void draw(const std::vector<maps::FigureText>& texts) {
    cairo_set_source_rgb(cr(), 0, 0, 0);
    for (const maps::FigureText& t : texts) {
      cairo_select_font_face(cr(), "sans-serif", CAIRO_FONT_SLANT_NORMAL,
                             t.bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
      cairo_set_font_size(cr(), t.size);
      cairo_save(cr());
      cairo_translate(cr(), t.x, t.y);
      cairo_rotate(cr(), -t.angle);
      cairo_move_to(cr(), 0, 0);
      cairo_show_text(cr(), t.text.c_str());
      cairo_restore(cr());
    }
  }
  void save(const std::string& file) {
    cairo_surface_flush(surface_.get());
    maps::writeFileAtomically(file, [&](std::ostream& out) {
      if (cairo_surface_write_to_png_stream(surface_.get(), &toStream, &out) != CAIRO_STATUS_SUCCESS)
        throw maps::FileError(file, "cannot write PNG");
    });
  }

 private:
  Surface surface_;
  Context ctx_;
};

// Moves texts[first..] and \p plot right (or left) as far as needed for each of their boxes to clear by
// kPanelGap every earlier box (texts[0..first) and \p earlier plots) that shares some of its height. Two
// texts at the same non-zero angle are parallel strips that start a slot apart, and are not compared.
void besideThePrevious(std::vector<maps::FigureText>& texts, std::size_t first, maps::PixelRect& plot,
                       const std::vector<maps::PixelRect>& earlier) {
  double dx = -INFINITY;
  const auto clear = [&](const maps::PixelRect& before, const maps::PixelRect& mine) {
    if (before.y < mine.bottom() && mine.y < before.bottom())
      dx = std::max(dx, before.right() + kPanelGap - mine.x);
  };
  for (const maps::PixelRect& e : earlier) {
    clear(e, plot);
    for (std::size_t k = first; k < texts.size(); ++k) clear(e, texts[k].box);
  }
  for (std::size_t j = 0; j < first; ++j) {
    clear(texts[j].box, plot);
    for (std::size_t k = first; k < texts.size(); ++k)
      if (texts[j].angle == 0.0 || texts[j].angle != texts[k].angle) clear(texts[j].box, texts[k].box);
  }
  if (!std::isfinite(dx)) return;
  plot.x += dx;
  for (std::size_t k = first; k < texts.size(); ++k) texts[k].x += dx, texts[k].box.x += dx;
}

// The title centred above everything so far and the notes below it, one a line; then everything (texts and
// \p rects) moves so that the union of their boxes starts at the margin. Returns the page.
maps::PixelRect titleAndPage(const std::string& title, std::vector<maps::FigureText>& texts,
                             std::vector<maps::PixelRect*> rects, const std::vector<std::string>& notes) {
  const auto extent = [&] {
    maps::PixelRect all{};
    for (const maps::PixelRect* r : rects) all = all.united(*r);
    for (const maps::FigureText& t : texts) all = all.united(t.box);
    return all;
  };
  maps::PixelRect all = extent();
  if (!title.empty()) {
    maps::FigureText head = maps::measureText(title, 15);
    texts.push_back(head.moveBoxTo(all.x + all.width / 2 - head.box.width / 2, all.y - 14 - head.box.height));
  }
  double top = all.bottom() + 10;
  for (const std::string& note : notes) {
    maps::FigureText t = maps::measureText(note, 10);
    texts.push_back(t.moveBoxTo(all.x, top));
    top = t.box.bottom() + 3;
  }
  all = extent();
  const double dx = kMargin - all.x, dy = kMargin - all.y;
  for (maps::PixelRect* r : rects) r->x += dx, r->y += dy;
  for (maps::FigureText& t : texts) t.x += dx, t.y += dy, t.box.x += dx, t.box.y += dy;
  const maps::PixelRect page{0, 0, std::ceil(all.width + 2 * kMargin), std::ceil(all.height + 2 * kMargin)};
  if (page.width > kMaxSide || page.height > kMaxSide)
    throw maps::InvalidArgument("figure would exceed " + std::to_string(kMaxSide) +
                                " pixels a side (a title or name too long?)");
  return page;
}

// What the benchmark figure shows of each planner.
struct PlannerRuns {
  std::vector<double> times, solveTimes;  // ms, every run
  std::vector<double> ratios;             // length / optimum, successful runs of queries with an optimum > 0
  double success{0.0};                    // fraction of runs
};

std::vector<PlannerRuns> plannerRuns(const std::vector<plugin::RunRecord>& runs,
                                     const std::vector<std::string>& planners) {
  std::vector<PlannerRuns> out(planners.size());
  std::vector<std::size_t> count(planners.size(), 0);
  for (const auto& r : runs)
    for (std::size_t i = 0; i < planners.size(); ++i)
      if (r.planner == planners[i]) {
        out[i].times.push_back(std::max(r.time, 1e-6) * 1e3);
        out[i].solveTimes.push_back(std::max(r.solveTime, 1e-6) * 1e3);
        out[i].success += r.success;
        if (r.success && r.optimal > 0 && std::isfinite(r.optimal))
          out[i].ratios.push_back(r.length / r.optimal);
        ++count[i];
      }
  for (std::size_t i = 0; i < planners.size(); ++i)
    if (count[i] > 0) out[i].success /= static_cast<double>(count[i]);
  return out;
}

constexpr double kBenchPanelH = 280, kSlot = 60;
constexpr double kLabelAngle = -M_PI / 5;  // planner names: 36 degrees clockwise from the horizontal

}  // namespace

std::vector<double> niceTicks(double lo, double hi) {
  if (!(lo < hi) || !std::isfinite(lo) || !std::isfinite(hi)) return {lo};
  const double raw = (hi - lo) / 4, decade = std::pow(10.0, std::floor(std::log10(raw)));
  double step = 10 * decade;
  for (double m : {1.0, 2.0, 5.0})
    if (m * decade >= raw * (1 - 1e-12)) {
      step = m * decade;
      break;
    }
  std::vector<double> out;
  for (double k = std::ceil(lo / step - 1e-9); k * step <= hi + 1e-9 * step; ++k) out.push_back(k * step);
  return out;
}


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

LineChartLayout layoutLineChart(const std::string& title, const std::vector<Panel>& panels) {
  constexpr double panelW = 420, panelH = 280;
  LineChartLayout L;
  std::vector<maps::FigureText>& texts = L.texts;
  for (std::size_t p = 0; p < panels.size(); ++p) {
    const Panel& panel = panels[p];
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
    if (!(ylo < yhi)) ylo = panel.logY ? 1e-3 : 0, yhi = 1;
    if (panel.logY)
      ylo = std::pow(10, std::floor(std::log10(ylo))), yhi = std::pow(10, std::ceil(std::log10(yhi)));
    L.ranges.push_back({xlo, xhi, ylo, yhi});
    L.plots.push_back({0, 0, panelW, panelH});
    const auto fx = [&](double x) { return panelW * (x - xlo) / (xhi - xlo); };
    const auto fy = [&](double y) {
      const double t = panel.logY ? (std::log10(y) - std::log10(ylo)) / (std::log10(yhi) - std::log10(ylo))
                                  : (y - ylo) / (yhi - ylo);
      return panelH * (1 - t);
    };

    const std::size_t first = texts.size();
    maps::PixelRect ylabels{}, xlabels{};
    for (int k = 0; k <= 4; ++k) {
      const double yv = panel.logY
                            ? std::pow(10, std::log10(ylo) + k * (std::log10(yhi) - std::log10(ylo)) / 4)
                            : ylo + k * (yhi - ylo) / 4;
      maps::FigureText t = maps::measureText(tick(yv), 10);
      texts.push_back(t.moveBoxTo(-6 - t.box.width, fy(yv) - t.box.height / 2));
      ylabels = ylabels.united(t.box);
    }
    for (const double xv : niceTicks(xlo, xhi)) {
      maps::FigureText u = maps::measureText(tick(xv), 10);
      texts.push_back(u.moveBoxTo(fx(xv) - u.box.width / 2, panelH + 6));
      xlabels = xlabels.united(u.box);
    }
    maps::FigureText xt = maps::measureText(panel.xlabel, 12);
    texts.push_back(xt.moveBoxTo(panelW / 2 - xt.box.width / 2, xlabels.bottom() + 6));
    maps::FigureText yt = maps::measureText(panel.ylabel, 12, false, M_PI / 2);
    texts.push_back(yt.moveBoxTo(ylabels.x - 8 - yt.box.width, panelH / 2 - yt.box.height / 2));
    // The legend below the axis title, one named series a row.
    double rowTop = xt.box.bottom() + 10;
    L.samples.emplace_back();
    for (const Series& s : panel.series) {
      if (s.name.empty()) continue;
      maps::FigureText t = maps::measureText(s.name, 10);
      const double rowH = std::max(14.0, t.box.height);
      L.samples.back().push_back({0, rowTop + rowH / 2 - 2, 16, 4});
      texts.push_back(t.moveBoxTo(22, rowTop + (rowH - t.box.height) / 2));
      rowTop += rowH + 3;
    }
    const double before = L.plots[p].x;
    besideThePrevious(texts, first, L.plots[p], {L.plots.begin(), L.plots.end() - 1});
    for (maps::PixelRect& r : L.samples.back()) r.x += L.plots[p].x - before;
  }
  std::vector<maps::PixelRect*> rects;
  for (maps::PixelRect& r : L.plots) rects.push_back(&r);
  for (auto& panelSamples : L.samples)
    for (maps::PixelRect& r : panelSamples) rects.push_back(&r);
  L.page = titleAndPage(title, texts, rects, {});
  return L;
}

void writeLineChart(const std::string& file, const std::string& title, const std::vector<Panel>& panels) {
  const LineChartLayout L = layoutLineChart(title, panels);
  Canvas canvas(L.page);
  cairo_t* cr = canvas.cr();
  for (std::size_t p = 0; p < panels.size(); ++p) {
    const Panel& panel = panels[p];
    const maps::PixelRect& r = L.plots[p];
    const auto [xlo, xhi, ylo, yhi] = L.ranges[p];
    const auto fx = [&](double x) { return r.x + r.width * (x - xlo) / (xhi - xlo); };
    const auto fy = [&](double y) {
      const double t = panel.logY ? (std::log10(y) - std::log10(ylo)) / (std::log10(yhi) - std::log10(ylo))
                                  : (y - ylo) / (yhi - ylo);
      return r.y + r.height * (1 - t);
    };
    cairo_set_line_width(cr, 1);
    cairo_set_source_rgb(cr, 0.88, 0.88, 0.88);
    for (int k = 0; k <= 4; ++k) {
      cairo_move_to(cr, r.x, r.y + r.height * k / 4);
      cairo_line_to(cr, r.right(), r.y + r.height * k / 4);
    }
    cairo_stroke(cr);
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_move_to(cr, r.x, r.y);
    cairo_line_to(cr, r.x, r.bottom());
    cairo_line_to(cr, r.right(), r.bottom());
    cairo_stroke(cr);
    cairo_save(cr);
    cairo_rectangle(cr, r.x, r.y, r.width, r.height);
    cairo_clip(cr);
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
    for (const Series& s : panel.series) {
      cairo_set_source_rgb(cr, s.colour.r, s.colour.g, s.colour.b);
      cairo_set_line_width(cr, 1.6);
      bool pen = false;
      for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
        if (!std::isfinite(s.y[i]) || (panel.logY && s.y[i] <= 0)) {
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
    }
    cairo_restore(cr);
    std::size_t k = 0;
    for (const Series& s : panel.series) {
      if (s.name.empty()) continue;
      const maps::PixelRect& sample = L.samples[p][k++];
      cairo_set_source_rgb(cr, s.colour.r, s.colour.g, s.colour.b);
      if (s.points)
        cairo_arc(cr, sample.x + sample.width / 2, sample.y + sample.height / 2, 2.5, 0, 2 * M_PI);
      else
        cairo_rectangle(cr, sample.x, sample.y, sample.width, sample.height);
      cairo_fill(cr);
    }
  }
  canvas.draw(L.texts);
  canvas.save(file);
}

double BenchmarkFigureLayout::y(std::size_t panel, double value) const {
  const maps::PixelRect& p = panels[panel];
  double t = 0.0;
  if (panel == 0) t = value / 100.0;
  if (panel == 1) t = (value - lengthLow) / (lengthHigh - lengthLow);
  if (panel == 2) t = (std::log10(value) - timeLowDecade) / (timeHighDecade - timeLowDecade);
  return p.bottom() - p.height * t;
}

double BenchmarkFigureLayout::x(std::size_t panel, std::size_t i) const {
  const maps::PixelRect& p = panels[panel];
  return p.x +
         p.width / static_cast<double>(std::max<std::size_t>(1, planners)) * (static_cast<double>(i) + 0.5);
}

BenchmarkFigureLayout layoutBenchmarkFigure(const std::string& title,
                                            const std::vector<plugin::RunRecord>& runs,
                                            const std::vector<std::string>& planners) {
  BenchmarkFigureLayout L;
  L.planners = planners.size();
  const std::vector<PlannerRuns> data = plannerRuns(runs, planners);
  const double panelW = std::max(220.0, kSlot * static_cast<double>(planners.size()));

  // The y ranges: success 0-100 %; length from min(1, the shortest) to the longest ratio, ticks at the
  // smallest step of 1, 2 or 5 times a power of ten that takes at most 6 steps, the ends on a tenth of it;
  // time in whole decades of ms.
  double lo = 1.0, hi = 1.0, tlo = INFINITY, thi = -INFINITY;
  for (const PlannerRuns& d : data) {
    for (double r : d.ratios) lo = std::min(lo, r), hi = std::max(hi, r);
    for (const auto* t : {&d.times, &d.solveTimes})
      for (double v : *t) tlo = std::min(tlo, v), thi = std::max(thi, v);
  }
  int k = 3;
  while (std::max(hi - lo, 0.05) / niceStep(k) > 6) ++k;
  const double step = niceStep(k), fine = niceStep(k - 3);
  L.lengthLow = (std::ceil(lo / fine - 1e-9) - 1) * fine;  // below the shortest: the optimum's line shows
  L.lengthHigh = std::max(L.lengthLow + step, std::ceil(hi / fine - 1e-9) * fine);
  if (!(tlo <= thi)) tlo = 1e-3, thi = 1.0;
  L.timeLowDecade = static_cast<int>(std::floor(std::log10(tlo)));
  L.timeHighDecade = std::max(L.timeLowDecade + 1, static_cast<int>(std::ceil(std::log10(thi))));
  for (int v = 0; v <= 100; v += 25) L.ticks[0].push_back(v);
  for (double i = std::ceil(L.lengthLow / step - 1e-9); i * step <= L.lengthHigh + 1e-9 * step; ++i)
    L.ticks[1].push_back(i * step);
  for (int d = L.timeLowDecade; d <= L.timeHighDecade; ++d) L.ticks[2].push_back(std::pow(10.0, d));

  // Each panel in its own frame (its plot area at the origin), then beside the previous one.
  std::vector<maps::FigureText>& texts = L.texts;
  const char* ylabels[3] = {"success (% of runs)", "length / grid optimum (successes)",
                            "time per run (ms, log)"};
  for (std::size_t p = 0; p < 3; ++p) {
    L.panels[p] = {0, 0, panelW, kBenchPanelH};
    const std::size_t first = texts.size();
    maps::PixelRect labels{};
    for (double v : L.ticks[p]) {
      maps::FigureText t = maps::measureText(p == 1 ? maps::tickLabel(v, step) : tick(v), 10);
      labels = labels.united(t.moveBoxTo(-6 - t.box.width, L.y(p, v) - t.box.height / 2).box);
      texts.push_back(t);
    }
    maps::FigureText yl = maps::measureText(ylabels[p], 12, false, M_PI / 2);
    texts.push_back(yl.moveBoxTo(labels.x - 8 - yl.box.width, kBenchPanelH / 2 - yl.box.height / 2));
    for (std::size_t i = 0; i < planners.size(); ++i) {
      maps::FigureText t = maps::measureText(planners[i], 11, false, kLabelAngle);
      texts.push_back(t.moveBoxTo(L.x(p, i) - 4, kBenchPanelH + 8));
      if (p == 0) {
        std::ostringstream s;
        s.precision(3);
        s << 100 * data[i].success;
        maps::FigureText v = maps::measureText(s.str(), 10);
        texts.push_back(
            v.moveBoxTo(L.x(p, i) - v.box.width / 2, L.y(p, 100 * data[i].success) - 3 - v.box.height));
      }
      if (p == 1 && data[i].ratios.empty()) {
        maps::FigureText v = maps::measureText("no success", 10, false, M_PI / 2);
        texts.push_back(v.moveBoxTo(L.x(p, i) - v.box.width / 2, kBenchPanelH - 6 - v.box.height));
      }
    }
    besideThePrevious(texts, first, L.panels[p], {L.panels.begin(), L.panels.begin() + p});
  }
  L.page = titleAndPage(
      title, texts, {&L.panels[0], &L.panels[1], &L.panels[2]},
      {"success: an exact, strictly correct solution of a solvable query; length: successful runs of queries "
       "with a positive optimum, over the 8-connected grid optimum (dashed: 1)",
       "time: pale box (left) OMPL's clock around the run, dark box (right) the planner's own solve(); "
       "boxes: quartiles, line: median, whiskers: min-max"});
  return L;
}

void writeBenchmarkFigure(const std::string& file, const std::string& title,
                          const std::vector<plugin::RunRecord>& runs,
                          const std::vector<std::string>& planners) {
  const BenchmarkFigureLayout L = layoutBenchmarkFigure(title, runs, planners);
  const std::vector<PlannerRuns> data = plannerRuns(runs, planners);
  Canvas canvas(L.page);
  cairo_t* cr = canvas.cr();
  const double slot = L.panels[0].width / static_cast<double>(std::max<std::size_t>(1, planners.size()));

  for (std::size_t p = 0; p < 3; ++p) {
    const maps::PixelRect& r = L.panels[p];
    cairo_set_line_width(cr, 1);
    cairo_set_source_rgb(cr, 0.85, 0.85, 0.85);
    for (double v : L.ticks[p]) {
      cairo_move_to(cr, r.x, L.y(p, v));
      cairo_line_to(cr, r.right(), L.y(p, v));
    }
    cairo_stroke(cr);
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_move_to(cr, r.x, r.y);
    cairo_line_to(cr, r.x, r.bottom());
    cairo_line_to(cr, r.right(), r.bottom());
    for (double v : L.ticks[p]) cairo_move_to(cr, r.x, L.y(p, v)), cairo_rel_line_to(cr, -4, 0);
    cairo_stroke(cr);
  }
  // The grid optimum on the length panel.
  if (L.lengthLow <= 1.0 && 1.0 <= L.lengthHigh) {
    const double dash[] = {5, 3};
    cairo_set_dash(cr, dash, 2, 0);
    cairo_set_source_rgb(cr, 0.3, 0.3, 0.3);
    cairo_move_to(cr, L.panels[1].x, L.y(1, 1.0));
    cairo_line_to(cr, L.panels[1].right(), L.y(1, 1.0));
    cairo_stroke(cr);
    cairo_set_dash(cr, nullptr, 0, 0);
  }

  const auto box = [&](std::size_t p, const std::vector<double>& t, double cx, double bw,
                       const maps::Colour& c, double pale) {
    if (t.empty()) return;
    const auto ymap = [&](double v) { return L.y(p, v); };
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
  for (std::size_t i = 0; i < planners.size(); ++i) {
    const maps::Colour c = seriesColour(i);
    cairo_set_source_rgb(cr, c.r, c.g, c.b);
    const double top = L.y(0, 100 * data[i].success);
    cairo_rectangle(cr, L.x(0, i) - slot * 0.3, top, slot * 0.6, L.panels[0].bottom() - top);
    cairo_fill(cr);
    box(1, data[i].ratios, L.x(1, i), slot * 0.4, c, 0.0);
    const double bw = slot * 0.3;
    box(2, data[i].times, L.x(2, i) - bw * 0.55, bw, c, 0.6);
    box(2, data[i].solveTimes, L.x(2, i) + bw * 0.55, bw, c, 0.0);
  }
  canvas.draw(L.texts);
  canvas.save(file);
}

}  // namespace ompl_dqn::cli
