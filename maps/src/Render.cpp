#include "ompl_dqn/maps/Render.h"

#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>
#include <sstream>

#include "ompl_dqn/maps/AtomicFile.h"
#include "ompl_dqn/maps/Errors.h"

namespace ompl_dqn::maps {

bool PixelRect::intersects(const PixelRect& o) const {
  return x < o.right() && o.x < right() && y < o.bottom() && o.y < bottom();
}

bool PixelRect::contains(const PixelRect& o) const {
  return o.x >= x && o.y >= y && o.right() <= right() && o.bottom() <= bottom();
}

FigureText& FigureText::moveBoxTo(double left, double top) {
  const double dx = left - box.x, dy = top - box.y;
  x += dx, y += dy, box.x += dx, box.y += dy;
  return *this;
}

PixelRect PixelRect::united(const PixelRect& o) const {
  if (width <= 0 && height <= 0) return o;
  if (o.width <= 0 && o.height <= 0) return *this;
  const double l = std::min(x, o.x), t = std::min(y, o.y);
  return {l, t, std::max(right(), o.right()) - l, std::max(bottom(), o.bottom()) - t};
}

namespace {

using Surface = std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)>;
using Context = std::unique_ptr<cairo_t, decltype(&cairo_destroy)>;

constexpr double kMargin = 10;     // around everything
constexpr double kTick = 5;        // tick length
constexpr double kTickGap = 4;     // tick to its label
constexpr double kTickFont = 11;   // tick labels
constexpr double kTitleFont = 15;  // the title (bold)
constexpr double kTextFont = 12;   // axis titles and the legend
constexpr int kMaxSide = 32767;    // cairo's largest image surface

const Colour kStartColour{0.15, 0.35, 0.95};
const Colour kGoalColour{0.1, 0.75, 0.2};
constexpr std::uint32_t kFreePixel = 0xffffff, kOccupiedPixel = 0x202020, kUnknownPixel = 0x9a9a9a;

cairo_status_t toStream(void* closure, const unsigned char* data, unsigned int length) {
  auto* out = static_cast<std::ostream*>(closure);
  out->write(reinterpret_cast<const char*>(data), length);
  return *out ? CAIRO_STATUS_SUCCESS : CAIRO_STATUS_WRITE_ERROR;
}

void selectFont(cairo_t* cr, double size, bool bold) {
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL,
                         bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, size);
}

// A text with its baseline starting at (0, 0) and the box it covers on the page: the outlines of its glyphs
// and its logical extents (the advance by the font's ascent and descent), rotated, as cairo's path extents.
FigureText measure(cairo_t* cr, const std::string& s, double size, bool bold = false, double angle = 0.0) {
  selectFont(cr, size, bold);
  cairo_text_extents_t ink;
  cairo_text_extents(cr, s.c_str(), &ink);
  cairo_font_extents_t font;
  cairo_font_extents(cr, &font);
  cairo_new_path(cr);
  cairo_save(cr);
  cairo_rotate(cr, -angle);
  cairo_rectangle(cr, 0, -font.ascent, ink.x_advance, font.ascent + font.descent);
  cairo_move_to(cr, 0, 0);
  cairo_text_path(cr, s.c_str());
  cairo_restore(cr);
  double x0, y0, x1, y1;
  cairo_path_extents(cr, &x0, &y0, &x1, &y1);
  cairo_new_path(cr);
  return {s, 0.0, 0.0, size, bold, angle, {x0, y0, x1 - x0, y1 - y0}};
}

// 1, 2 or 5 times a power of ten: the candidates for tick steps and scale bars, from the decade of \p from.
double niceStep(double from, int k) {
  static const double mantissa[3] = {1, 2, 5};
  return std::pow(10.0, std::floor(std::log10(from)) + k / 3) * mantissa[k % 3];
}

// The ticks of one axis, pixels measured from the map's edge where the values start (left or bottom): metres
// from origin (cells of res metres) or cell indices (at cell centres). The step is the smallest 1, 2 or 5
// times a power of ten whose labels stay apart: by their widths plus 10 pixels along a horizontal axis, by
// their heights plus 6 along a vertical one.
std::vector<AxisTick> axisTicks(cairo_t* cr, bool metres, double origin, double res, int cells, int cp,
                                bool horizontal) {
  const double perUnit = metres ? cp / res : cp;
  const double lo = metres ? origin : 0.0, hi = metres ? origin + cells * res : cells - 1.0;
  std::vector<AxisTick> ticks;
  for (int k = 0; k < 60; ++k) {
    const double step = metres ? niceStep(res, k) : niceStep(1.0, k);
    ticks.clear();
    double need = 0.0;
    for (double i = std::ceil(lo / step - 1e-9); i <= std::floor(hi / step + 1e-9); ++i) {
      const double v = i * step;
      AxisTick t{v, metres ? (v - origin) / res * cp : (v + 0.5) * cp,
                 metres ? tickLabel(v, step) : std::to_string(static_cast<long long>(v))};
      const PixelRect box = measure(cr, t.label, kTickFont).box;
      need = std::max(need, horizontal ? box.width + 10 : box.height + 6);
      ticks.push_back(std::move(t));
    }
    if (step * perUnit >= need || step > hi - lo) break;
  }
  return ticks;
}

// The sideways shift and width of each path: drawn paths (those with points) share a band centred on the
// line, the first widest, so that paths on the same cells show side by side.
std::vector<PathStyle> pathStyles(const std::vector<PathOverlay>& paths, int cp) {
  std::size_t n = 0;
  for (const PathOverlay& p : paths) n += !p.points.empty();
  const double w = std::clamp(cp / 4.0, 2.0, 5.0);
  std::vector<PathStyle> out;
  std::size_t j = 0;
  for (const PathOverlay& p : paths) {
    const double rank = n > 1 ? static_cast<double>(n - 1 - j) / static_cast<double>(n - 1) : 0.0;
    const double offset = (static_cast<double>(j) - (static_cast<double>(n) - 1) / 2) * 0.9 * w;
    out.push_back({w * (1 + 0.6 * rank), offset});
    j += !p.points.empty();
  }
  return out;
}

// The polyline \p pts (pixels) shifted sideways by \p d to the left of its direction of travel (y down): each
// vertex moves along the bisector of its two segments' normals, by d / cos(half the turn), at most 2 d.
std::vector<WorldPoint> offsetPolyline(const std::vector<WorldPoint>& pts, double d) {
  std::vector<WorldPoint> p;
  for (const WorldPoint& q : pts)
    if (p.empty() || std::hypot(q.x - p.back().x, q.y - p.back().y) > 1e-9) p.push_back(q);
  if (p.size() < 2 || d == 0.0) return p;
  const auto normal = [&](std::size_t i) {  // of segment i -> i + 1, unit length, to the left
    const double dx = p[i + 1].x - p[i].x, dy = p[i + 1].y - p[i].y, l = std::hypot(dx, dy);
    return WorldPoint{dy / l, -dx / l};
  };
  std::vector<WorldPoint> out;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const WorldPoint a = normal(i == 0 ? 0 : i - 1), b = normal(i + 1 < p.size() ? i : i - 1);
    const double dot = a.x * b.x + a.y * b.y;
    const double scale = std::min(2.0, 1.0 / std::sqrt(std::max(1e-6, (1 + dot) / 2)));
    double mx = a.x + b.x, my = a.y + b.y;
    const double ml = std::hypot(mx, my);
    if (ml < 1e-9)
      mx = a.x, my = a.y;  // a reversal: along the first normal
    else
      mx /= ml, my /= ml;
    out.push_back({p[i].x + d * scale * mx, p[i].y + d * scale * my});
  }
  return out;
}

std::string cellText(const OccupancyGrid& grid, const CellFrame& frame, const Cell& c, bool metres) {
  std::ostringstream s;
  const Cell f = frame.toFile(c);
  s << "(" << f.x << ", " << f.y << ")";
  if (metres) {
    s << " = " << metreText(grid, grid.cellCenter(c));
  }
  return s.str();
}

}  // namespace

std::string tickLabel(double v, double step) {
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(std::max(0, -static_cast<int>(std::floor(std::log10(step) + 1e-9))));
  s << v + 0.0;  // + 0.0: no "-0"
  return s.str();
}

FigureText measureText(const std::string& text, double size, bool bold, double angle) {
  Surface scratch(cairo_image_surface_create(CAIRO_FORMAT_RGB24, 1, 1), &cairo_surface_destroy);
  Context ctx(cairo_create(scratch.get()), &cairo_destroy);
  return measure(ctx.get(), text, size, bold, angle);
}

MapFigureLayout layoutMapFigure(const OccupancyGrid& grid, const RenderOptions& options) {
  if (grid.size() == 0) throw InvalidArgument("cannot render an empty grid");
  MapFigureLayout L;
  int cp = options.cellPixels;
  if (cp <= 0) cp = std::clamp(1200 / std::max(grid.width(), grid.height()), 1, 40);
  L.cellPixels = cp;
  const double mapW = static_cast<double>(grid.width()) * cp, mapH = static_cast<double>(grid.height()) * cp;
  if (mapW * mapH > 100'000'000.0 || mapW > kMaxSide - 1000 || mapH > kMaxSide - 1000)
    throw InvalidArgument("picture would exceed 100 megapixels or " + std::to_string(kMaxSide - 1000) +
                          " pixels a side; lower cellPixels");
  L.metres = options.axes == MapAxes::Metres ||
             (options.axes == MapAxes::Automatic &&
              (grid.resolution() != 1.0 || grid.origin().x != 0.0 || grid.origin().y != 0.0));
  L.map = {0, 0, mapW, mapH};
  L.paths = pathStyles(options.paths, cp);

  Surface scratch(cairo_image_surface_create(CAIRO_FORMAT_RGB24, 1, 1), &cairo_surface_destroy);
  Context ctx(cairo_create(scratch.get()), &cairo_destroy);
  cairo_t* cr = ctx.get();
  PixelRect all = L.map;
  const auto add = [&](FigureText t) {
    all = all.united(t.box);
    L.texts.push_back(std::move(t));
    return L.texts.back().box;
  };

  // Axes: ticks, their labels, and each axis' title beyond its labels.
  const double res = grid.resolution();
  L.bottom = axisTicks(cr, L.metres, grid.origin().x, res, grid.width(), cp, true);
  L.left = axisTicks(cr, L.metres, grid.origin().y, res, grid.height(), cp, false);
  if (L.metres) {
    L.top = axisTicks(cr, false, 0.0, 1.0, grid.width(), cp, true);
    L.right = axisTicks(cr, false, 0.0, 1.0, grid.height(), cp, false);
  }
  // Vertical axes count up from the bottom; cell rows the file counts from the top stay as measured.
  const CellFrame frame{options.cells, grid.height()};
  const bool rowsFromTop = options.cells == CellConvention::RowsFromTop;
  for (AxisTick& t : L.left)
    if (L.metres || !rowsFromTop) t.pixel = mapH - t.pixel;
  for (AxisTick& t : L.right)
    if (!rowsFromTop) t.pixel = mapH - t.pixel;
  const std::string rowTitle = rowsFromTop ? "cell y (row, down from the top)" : "cell y (row, up)";
  const auto axis = [&](const std::vector<AxisTick>& ticks, int side, const std::string& title) {
    PixelRect labels{};
    for (const AxisTick& t : ticks) {
      FigureText f = measure(cr, t.label, kTickFont);
      const double w = f.box.width, h = f.box.height;
      if (side == 0) f.moveBoxTo(t.pixel - w / 2, mapH + kTick + kTickGap);  // bottom
      if (side == 1) f.moveBoxTo(-kTick - kTickGap - w, t.pixel - h / 2);    // left
      if (side == 2) f.moveBoxTo(t.pixel - w / 2, -kTick - kTickGap - h);    // top
      if (side == 3) f.moveBoxTo(mapW + kTick + kTickGap, t.pixel - h / 2);  // right
      labels = labels.united(add(std::move(f)));
    }
    FigureText f = measure(cr, title, kTextFont, false, side == 1 || side == 3 ? M_PI / 2 : 0.0);
    const double w = f.box.width, h = f.box.height;
    if (side == 0) f.moveBoxTo(mapW / 2 - w / 2, std::max(mapH, labels.bottom()) + 4);
    if (side == 1) f.moveBoxTo(std::min(0.0, labels.x) - 6 - w, mapH / 2 - h / 2);
    if (side == 2) f.moveBoxTo(mapW / 2 - w / 2, std::min(0.0, labels.y) - 4 - h);
    if (side == 3) f.moveBoxTo(std::max(mapW, labels.right()) + 6, mapH / 2 - h / 2);
    add(std::move(f));
  };
  if (L.metres) {
    axis(L.bottom, 0, "x (m)");
    axis(L.left, 1, "y (m)");
    axis(L.top, 2, "cell x (column)");
    axis(L.right, 3, rowTitle);
  } else {
    axis(L.bottom, 0, "cell x (column)");
    axis(L.left, 1, rowTitle);
  }

  // The legend: paths, start and goal, the cell states present, the scale bar.
  struct Item {
    LegendEntry entry;
    FigureText text;
    double sampleWidth;
  };
  std::vector<Item> items;
  const auto item = [&](LegendEntry::Kind kind, std::size_t path, const std::string& s, double sampleWidth) {
    items.push_back({{kind, path, {}}, measure(cr, s, kTextFont), sampleWidth});
  };
  for (std::size_t i = 0; i < options.paths.size(); ++i)
    if (!options.paths[i].label.empty()) item(LegendEntry::Kind::Path, i, options.paths[i].label, 30);
  if (options.start)
    item(LegendEntry::Kind::Start, 0, "start " + cellText(grid, frame, *options.start, L.metres), 30);
  if (options.goal) item(LegendEntry::Kind::Goal, 0, "goal " + cellText(grid, frame, *options.goal, L.metres), 30);
  item(LegendEntry::Kind::Free, 0, "free", 30);
  if (grid.count(CellState::Occupied) > 0) item(LegendEntry::Kind::Occupied, 0, "occupied", 30);
  if (grid.count(CellState::Unknown) > 0) item(LegendEntry::Kind::Unknown, 0, "unknown (never observed)", 30);
  if (L.metres) {
    // The longest 1, 2 or 5 times a power of ten metres that fits in a third of the map (at least 40 px).
    const double room = std::max(40.0, std::min(200.0, mapW / 3));
    for (int k = 0; niceStep(res, k) / res * cp <= room; ++k) L.scaleBarMetres = niceStep(res, k);
    if (L.scaleBarMetres > 0)
      item(LegendEntry::Kind::ScaleBar, 0, tickLabel(L.scaleBarMetres, L.scaleBarMetres) + " m",
           L.scaleBarMetres / res * cp);
  }
  double rowH = 18, colW = 0;
  for (const Item& it : items) {
    rowH = std::max(rowH, it.text.box.height + 4);
    colW = std::max(colW, it.sampleWidth + 8 + it.text.box.width);
  }
  L.legendBeside = mapW <= 1.25 * mapH;
  const double pad = 6, colGap = 24;
  std::size_t columns = 1;
  double x0 = all.right() + 16, y0 = 0;
  if (!L.legendBeside) {
    x0 = 0, y0 = all.bottom() + 12;
    const double room = std::max(mapW, 360.0) - 2 * pad;
    columns = std::max<std::size_t>(1, static_cast<std::size_t>((room + colGap) / (colW + colGap)));
  }
  PixelRect legend{x0, y0, 0, 0};
  for (std::size_t i = 0; i < items.size(); ++i) {
    Item& it = items[i];
    const double x = x0 + pad + static_cast<double>(i % columns) * (colW + colGap),
                 y = y0 + pad + static_cast<double>(i / columns) * rowH;
    it.entry.sample = {x, y + 2, it.sampleWidth, rowH - 4};
    it.text.moveBoxTo(x + it.sampleWidth + 8, y + (rowH - it.text.box.height) / 2);
    legend = legend.united(it.entry.sample).united(it.text.box);
  }
  legend = {x0, y0, legend.right() + pad - x0, legend.bottom() + pad - y0};
  L.legend = legend;
  all = all.united(legend);
  for (Item& it : items) {
    L.entries.push_back(it.entry);
    add(std::move(it.text));
  }

  if (!options.title.empty()) {
    FigureText f = measure(cr, options.title, kTitleFont, true);
    f.moveBoxTo(all.x, all.y - 10 - f.box.height);
    add(std::move(f));
  }

  // Everything moves so that the union of its boxes starts at the margin.
  const double dx = kMargin - all.x, dy = kMargin - all.y;
  const auto shift = [&](PixelRect& r) { r.x += dx, r.y += dy; };
  shift(L.map);
  shift(L.legend);
  for (AxisTick& t : L.bottom) t.pixel += dx;
  for (AxisTick& t : L.top) t.pixel += dx;
  for (AxisTick& t : L.left) t.pixel += dy;
  for (AxisTick& t : L.right) t.pixel += dy;
  for (LegendEntry& e : L.entries) shift(e.sample);
  for (FigureText& t : L.texts) t.x += dx, t.y += dy, shift(t.box);
  L.page = {0, 0, std::ceil(all.width + 2 * kMargin), std::ceil(all.height + 2 * kMargin)};
  if (L.page.width > kMaxSide || L.page.height > kMaxSide)
    throw InvalidArgument("picture would exceed " + std::to_string(kMaxSide) + " pixels a side");
  return L;
}

void renderPng(const OccupancyGrid& grid, const std::string& file, const RenderOptions& options) {
  MapFigureLayout L;
  try {
    L = layoutMapFigure(grid, options);
  } catch (const InvalidArgument& e) {
    throw InvalidArgument(file + ": " + e.what());
  }
  const int cp = L.cellPixels;

  // Cells go into an image of one pixel per cell (row 0 = top = highest y), scaled up without smoothing.
  Surface cells(cairo_image_surface_create(CAIRO_FORMAT_RGB24, grid.width(), grid.height()),
                &cairo_surface_destroy);
  const int stride = cairo_image_surface_get_stride(cells.get());
  unsigned char* data = cairo_image_surface_get_data(cells.get());
  for (int r = 0; r < grid.height(); ++r)
    for (int x = 0; x < grid.width(); ++x) {
      const CellState s = grid.cells()[grid.index(x, grid.height() - 1 - r)];
      const std::uint32_t v = s == CellState::Free       ? kFreePixel
                              : s == CellState::Occupied ? kOccupiedPixel
                                                         : kUnknownPixel;
      *reinterpret_cast<std::uint32_t*>(data + r * stride + 4 * x) = v;
    }
  cairo_surface_mark_dirty(cells.get());

  Surface page(cairo_image_surface_create(CAIRO_FORMAT_RGB24, static_cast<int>(L.page.width),
                                          static_cast<int>(L.page.height)),
               &cairo_surface_destroy);
  Context ctx(cairo_create(page.get()), &cairo_destroy);
  cairo_t* cr = ctx.get();
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);

  const PixelRect& m = L.map;
  cairo_save(cr);
  cairo_translate(cr, m.x, m.y);
  cairo_scale(cr, cp, cp);
  cairo_set_source_surface(cr, cells.get(), 0, 0);
  cairo_pattern_set_filter(cairo_get_source(cr), CAIRO_FILTER_NEAREST);
  cairo_paint(cr);
  cairo_restore(cr);

  if (options.gridLines && cp >= 8) {
    cairo_set_source_rgba(cr, 0.5, 0.5, 0.5, 0.5);
    cairo_set_line_width(cr, 1.0);
    for (int x = 0; x <= grid.width(); ++x) {
      cairo_move_to(cr, m.x + x * cp + 0.5, m.y);
      cairo_line_to(cr, m.x + x * cp + 0.5, m.bottom());
    }
    for (int y = 0; y <= grid.height(); ++y) {
      cairo_move_to(cr, m.x, m.y + y * cp + 0.5);
      cairo_line_to(cr, m.right(), m.y + y * cp + 0.5);
    }
    cairo_stroke(cr);
  }

  const auto marker = [&](double cx, double cy, double side, const Colour& c) {
    cairo_rectangle(cr, cx - side / 2, cy - side / 2, side, side);
    cairo_set_source_rgb(cr, c.r, c.g, c.b);
    cairo_fill_preserve(cr);
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_set_line_width(cr, 1);
    cairo_stroke(cr);
  };
  // Start and goal: the cell itself under the paths when cells are large (as in the paper's figures), an
  // 11-pixel square over the paths when they are small, so that the paths do not hide it.
  const bool markersOnTop = cp < 9;
  const auto markers = [&] {
    for (const auto& [cell, colour] :
         {std::pair{options.start, kStartColour}, std::pair{options.goal, kGoalColour}})
      if (cell)
        marker(m.x + (cell->x + 0.5) * cp, m.bottom() - (cell->y + 0.5) * cp, markersOnTop ? 11 : cp, colour);
  };
  if (!markersOnTop) markers();

  // Paths, clipped to the map.
  cairo_save(cr);
  cairo_rectangle(cr, m.x, m.y, m.width, m.height);
  cairo_clip(cr);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  for (std::size_t i = 0; i < options.paths.size(); ++i) {
    const PathOverlay& path = options.paths[i];
    std::vector<WorldPoint> px;
    for (const WorldPoint& w : path.points) {
      const WorldPoint g = grid.worldToGrid(w);
      px.push_back({m.x + g.x * cp, m.bottom() - g.y * cp});
    }
    px = offsetPolyline(px, L.paths[i].offset);
    if (px.empty()) continue;
    cairo_set_source_rgb(cr, path.colour.r, path.colour.g, path.colour.b);
    cairo_set_line_width(cr, L.paths[i].width);
    cairo_move_to(cr, px[0].x, px[0].y);
    for (const WorldPoint& p : px) cairo_line_to(cr, p.x, p.y);
    cairo_stroke(cr);
  }
  cairo_restore(cr);
  if (markersOnTop) markers();

  // The map's frame and the ticks outside it.
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_set_line_width(cr, 1);
  cairo_rectangle(cr, m.x - 0.5, m.y - 0.5, m.width + 1, m.height + 1);
  for (const AxisTick& t : L.bottom)
    cairo_move_to(cr, t.pixel, m.bottom() + 0.5), cairo_rel_line_to(cr, 0, kTick);
  for (const AxisTick& t : L.top) cairo_move_to(cr, t.pixel, m.y - 0.5), cairo_rel_line_to(cr, 0, -kTick);
  for (const AxisTick& t : L.left) cairo_move_to(cr, m.x - 0.5, t.pixel), cairo_rel_line_to(cr, -kTick, 0);
  for (const AxisTick& t : L.right)
    cairo_move_to(cr, m.right() + 0.5, t.pixel), cairo_rel_line_to(cr, kTick, 0);
  cairo_stroke(cr);

  // The legend: a frame, then each entry's sample (its text is among the texts).
  cairo_set_source_rgb(cr, 0.7, 0.7, 0.7);
  cairo_rectangle(cr, L.legend.x + 0.5, L.legend.y + 0.5, L.legend.width - 1, L.legend.height - 1);
  cairo_stroke(cr);
  for (const LegendEntry& e : L.entries) {
    const PixelRect& s = e.sample;
    const double cy = s.y + s.height / 2;
    const auto swatch = [&](std::uint32_t rgb) {
      cairo_rectangle(cr, s.x + 8.5, s.y + 1.5, 14, s.height - 3);
      cairo_set_source_rgb(cr, (rgb >> 16 & 0xff) / 255.0, (rgb >> 8 & 0xff) / 255.0, (rgb & 0xff) / 255.0);
      cairo_fill_preserve(cr);
      cairo_set_source_rgb(cr, 0.4, 0.4, 0.4);
      cairo_set_line_width(cr, 1);
      cairo_stroke(cr);
    };
    switch (e.kind) {
      case LegendEntry::Kind::Path: {
        const Colour& c = options.paths[e.path].colour;
        cairo_set_source_rgb(cr, c.r, c.g, c.b);
        cairo_set_line_width(cr, L.paths[e.path].width);
        cairo_set_line_cap(cr, CAIRO_LINE_CAP_BUTT);
        cairo_move_to(cr, s.x, cy);
        cairo_line_to(cr, s.right(), cy);
        cairo_stroke(cr);
        break;
      }
      case LegendEntry::Kind::Start:
        marker(s.x + s.width / 2, cy, 9, kStartColour);
        break;
      case LegendEntry::Kind::Goal:
        marker(s.x + s.width / 2, cy, 9, kGoalColour);
        break;
      case LegendEntry::Kind::Free:
        swatch(kFreePixel);
        break;
      case LegendEntry::Kind::Occupied:
        swatch(kOccupiedPixel);
        break;
      case LegendEntry::Kind::Unknown:
        swatch(kUnknownPixel);
        break;
      case LegendEntry::Kind::ScaleBar:
        cairo_set_source_rgb(cr, 0, 0, 0);
        cairo_set_line_width(cr, 2);
        cairo_set_line_cap(cr, CAIRO_LINE_CAP_BUTT);
        cairo_move_to(cr, s.x, cy - 4);
        cairo_line_to(cr, s.x, cy);
        cairo_line_to(cr, s.right(), cy);
        cairo_line_to(cr, s.right(), cy - 4);
        cairo_stroke(cr);
        break;
    }
  }

  cairo_set_source_rgb(cr, 0, 0, 0);
  for (const FigureText& t : L.texts) {
    selectFont(cr, t.size, t.bold);
    cairo_save(cr);
    cairo_translate(cr, t.x, t.y);
    cairo_rotate(cr, -t.angle);
    cairo_move_to(cr, 0, 0);
    cairo_show_text(cr, t.text.c_str());
    cairo_restore(cr);
  }

  cairo_surface_flush(page.get());
  writeFileAtomically(file, [&](std::ostream& out) {
    if (cairo_surface_write_to_png_stream(page.get(), &toStream, &out) != CAIRO_STATUS_SUCCESS)
      throw FileError(file, "cannot write PNG");
  });
}

}  // namespace ompl_dqn::maps
