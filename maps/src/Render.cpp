#include "ompl_dqn/maps/Render.h"

#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include "ompl_dqn/maps/AtomicFile.h"
#include "ompl_dqn/maps/Errors.h"

namespace ompl_dqn::maps {

namespace {

using Surface = std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)>;
using Context = std::unique_ptr<cairo_t, decltype(&cairo_destroy)>;

cairo_status_t toStream(void* closure, const unsigned char* data, unsigned int length) {
  auto* out = static_cast<std::ostream*>(closure);
  out->write(reinterpret_cast<const char*>(data), length);
  return *out ? CAIRO_STATUS_SUCCESS : CAIRO_STATUS_WRITE_ERROR;
}

}  // namespace

void renderPng(const OccupancyGrid& grid, const std::string& file, const RenderOptions& options) {
  if (grid.size() == 0) throw InvalidArgument(file + ": cannot render an empty grid");
  int cp = options.cellPixels;
  if (cp <= 0) cp = std::clamp(1200 / std::max(grid.width(), grid.height()), 1, 40);
  const int mapW = grid.width() * cp, mapH = grid.height() * cp;
  if (static_cast<long>(mapW) * mapH > 100'000'000L)
    throw InvalidArgument(file + ": picture would exceed 100 megapixels; lower cellPixels");
  const int top = options.title.empty() ? 0 : 28;
  const int margin = 4;

  // Cells go into an image of one pixel per cell (row 0 = top = highest y), scaled up without smoothing.
  Surface cells(cairo_image_surface_create(CAIRO_FORMAT_RGB24, grid.width(), grid.height()),
                &cairo_surface_destroy);
  const int stride = cairo_image_surface_get_stride(cells.get());
  unsigned char* data = cairo_image_surface_get_data(cells.get());
  for (int r = 0; r < grid.height(); ++r)
    for (int x = 0; x < grid.width(); ++x) {
      const CellState s = grid.cells()[grid.index(x, grid.height() - 1 - r)];
      const std::uint32_t v = s == CellState::Free       ? 0xffffff
                              : s == CellState::Occupied ? 0x202020
                                                         : 0x9a9a9a;
      *reinterpret_cast<std::uint32_t*>(data + r * stride + 4 * x) = v;
    }
  cairo_surface_mark_dirty(cells.get());

  Surface page(cairo_image_surface_create(CAIRO_FORMAT_RGB24, mapW + 2 * margin, mapH + top + 2 * margin),
               &cairo_surface_destroy);
  Context cr(cairo_create(page.get()), &cairo_destroy);
  cairo_set_source_rgb(cr.get(), 1, 1, 1);
  cairo_paint(cr.get());
  if (!options.title.empty()) {
    cairo_set_source_rgb(cr.get(), 0, 0, 0);
    cairo_select_font_face(cr.get(), "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_BOLD);
    cairo_set_font_size(cr.get(), 15);
    cairo_move_to(cr.get(), margin, 20);
    cairo_show_text(cr.get(), options.title.c_str());
  }
  cairo_translate(cr.get(), margin, margin + top);
  cairo_save(cr.get());
  cairo_scale(cr.get(), cp, cp);
  cairo_set_source_surface(cr.get(), cells.get(), 0, 0);
  cairo_pattern_set_filter(cairo_get_source(cr.get()), CAIRO_FILTER_NEAREST);
  cairo_paint(cr.get());
  cairo_restore(cr.get());

  if (options.gridLines && cp >= 8) {
    cairo_set_source_rgba(cr.get(), 0.5, 0.5, 0.5, 0.5);
    cairo_set_line_width(cr.get(), 1.0);
    for (int x = 0; x <= grid.width(); ++x) {
      cairo_move_to(cr.get(), x * cp + 0.5, 0);
      cairo_line_to(cr.get(), x * cp + 0.5, mapH);
    }
    for (int y = 0; y <= grid.height(); ++y) {
      cairo_move_to(cr.get(), 0, y * cp + 0.5);
      cairo_line_to(cr.get(), mapW, y * cp + 0.5);
    }
    cairo_stroke(cr.get());
  }
  const auto fillCell = [&](Cell c, double r, double g, double b) {
    cairo_set_source_rgb(cr.get(), r, g, b);
    const double s = std::max(cp, 5);
    cairo_rectangle(cr.get(), (c.x + 0.5) * cp - s / 2, (grid.height() - c.y - 0.5) * cp - s / 2, s, s);
    cairo_fill(cr.get());
  };
  if (options.start) fillCell(*options.start, 0.15, 0.35, 0.95);
  if (options.goal) fillCell(*options.goal, 0.1, 0.75, 0.2);

  const double lineWidth = std::max(1.5, cp / 5.0);
  cairo_set_line_join(cr.get(), CAIRO_LINE_JOIN_ROUND);
  cairo_set_line_cap(cr.get(), CAIRO_LINE_CAP_ROUND);
  for (const PathOverlay& path : options.paths) {
    if (path.points.empty()) continue;
    cairo_set_source_rgb(cr.get(), path.colour.r, path.colour.g, path.colour.b);
    cairo_set_line_width(cr.get(), lineWidth);
    for (std::size_t i = 0; i < path.points.size(); ++i) {
      const WorldPoint g = grid.worldToGrid(path.points[i]);
      const double px = g.x * cp, py = (grid.height() - g.y) * cp;
      if (i == 0)
        cairo_move_to(cr.get(), px, py);
      else
        cairo_line_to(cr.get(), px, py);
    }
    cairo_stroke(cr.get());
  }

  // Legend in the top-right corner of the map.
  int row = 0;
  cairo_select_font_face(cr.get(), "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr.get(), 12);
  for (const PathOverlay& path : options.paths) {
    if (path.label.empty()) continue;
    cairo_text_extents_t ext;
    cairo_text_extents(cr.get(), path.label.c_str(), &ext);
    const double x = mapW - ext.x_advance - 34, y = 8 + 16 * row++;
    cairo_set_source_rgba(cr.get(), 1, 1, 1, 0.85);
    cairo_rectangle(cr.get(), x - 4, y - 2, ext.x_advance + 36, 16);
    cairo_fill(cr.get());
    cairo_set_source_rgb(cr.get(), path.colour.r, path.colour.g, path.colour.b);
    cairo_set_line_width(cr.get(), 3);
    cairo_move_to(cr.get(), x, y + 7);
    cairo_line_to(cr.get(), x + 22, y + 7);
    cairo_stroke(cr.get());
    cairo_set_source_rgb(cr.get(), 0, 0, 0);
    cairo_move_to(cr.get(), x + 28, y + 11);
    cairo_show_text(cr.get(), path.label.c_str());
  }

  cairo_surface_flush(page.get());
  writeFileAtomically(file, [&](std::ostream& out) {
    if (cairo_surface_write_to_png_stream(page.get(), &toStream, &out) != CAIRO_STATUS_SUCCESS)
      throw FileError(file, "cannot write PNG");
  });
}

}  // namespace ompl_dqn::maps
