#include "ompl_dqn/maps/Image.h"

#include <cairo.h>

#include <algorithm>
#include <cctype>
#include <fstream>
#include <iterator>
#include <memory>

#include "ompl_dqn/maps/Errors.h"
#include "ompl_dqn/maps/FileInput.h"
#include "ompl_dqn/maps/GridLimits.h"

namespace ompl_dqn::maps {

namespace {

// Netpbm header and ASCII-raster tokenizer: whitespace and '#' comments between tokens.
class PnmCursor {
 public:
  PnmCursor(const std::string& file, const std::string& data) : file_(file), data_(data) {}
  void skipSpace() {
    while (pos_ < data_.size()) {
      const char c = data_[pos_];
      if (c == '#') {
        while (pos_ < data_.size() && data_[pos_] != '\n') ++pos_;
      } else if (std::isspace(static_cast<unsigned char>(c))) {
        ++pos_;
      } else {
        break;
      }
    }
  }
  long number(const char* what, long lo, long hi) {
    skipSpace();
    const std::size_t at = pos_;
    long v = 0;
    std::size_t digits = 0;
    while (pos_ < data_.size() && std::isdigit(static_cast<unsigned char>(data_[pos_]))) {
      if (v > hi) break;
      v = v * 10 + (data_[pos_++] - '0');
      ++digits;
    }
    if (at >= data_.size()) throw FormatError(file_, at, false, std::string("truncated: expected ") + what);
    if (digits == 0) throw FormatError(file_, at, false, std::string("expected a number for ") + what);
    if (v < lo || v > hi)
      throw FormatError(
          file_, at, false,
          std::string(what) + " must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
    return v;
  }
  std::size_t pos() const { return pos_; }
  void advance(std::size_t n) { pos_ += n; }

 private:
  const std::string& file_;
  const std::string& data_;
  std::size_t pos_{0};
};

Image readPnm(const std::string& file, const std::string& data) {
  if (data.size() < 2) throw FormatError(file, data.size(), false, "truncated Netpbm header");
  const char kind = data[1];
  Image img;
  img.channels = (kind == '3' || kind == '6') ? 3 : 1;
  PnmCursor cur(file, data);
  cur.advance(2);
  img.width = static_cast<int>(cur.number("width", 1, 1 << 16));
  img.height = static_cast<int>(cur.number("height", 1, 1 << 16));
  checkGridSize(file, img.width, img.height, 2 * img.channels + 1);
  const long maxval = cur.number("maxval", 1, 65535);
  const std::size_t count = static_cast<std::size_t>(img.width) * img.height * img.channels;
  const auto scale = [maxval](long v) { return static_cast<std::uint8_t>((v * 255 + maxval / 2) / maxval); };
  if (kind == '2' || kind == '3') {
    // Every ASCII sample takes at least one byte: a header claiming more samples than bytes is refused before
    // the raster is allocated (a fuzzer's 20-byte P3 asked for 1.3 GB).
    if (count > data.size() - std::min(cur.pos(), data.size()))
      throw FormatError(file, data.size(), false,
                        "truncated: the header claims " + std::to_string(count) + " samples, the file has " +
                            std::to_string(data.size() - cur.pos()) + " bytes left");
    img.pixels.resize(count);
    for (std::size_t i = 0; i < count; ++i) img.pixels[i] = scale(cur.number("pixel value", 0, maxval));
    return img;
  }
  // Binary raster: exactly one whitespace byte after maxval, then the samples.
  if (cur.pos() >= data.size() || !std::isspace(static_cast<unsigned char>(data[cur.pos()])))
    throw FormatError(file, cur.pos(), false, "expected one whitespace byte after maxval");
  cur.advance(1);
  const std::size_t bytesPer = maxval > 255 ? 2 : 1;
  const std::size_t need = count * bytesPer;
  if (data.size() - cur.pos() < need)
    throw FormatError(file, data.size(), false,
                      "truncated: pixel data needs " + std::to_string(need) + " bytes, file has " +
                          std::to_string(data.size() - cur.pos()));
  img.pixels.resize(count);
  const auto* p = reinterpret_cast<const unsigned char*>(data.data() + cur.pos());
  for (std::size_t i = 0; i < count; ++i) {
    const long v = bytesPer == 2 ? (p[2 * i] << 8) | p[2 * i + 1] : p[i];
    if (v > maxval) throw FormatError(file, cur.pos() + i * bytesPer, false, "sample exceeds maxval");
    img.pixels[i] = scale(v);
  }
  return img;
}

// The PNG signature is followed by the IHDR chunk: length 13, "IHDR", width, height (big-endian), bit depth,
// colour type. It is checked here, on the file's first bytes, so that a corrupt or huge image gets the true
// reason before cairo decodes it (cairo reports every decoding fault as "out of memory").
constexpr std::size_t kPngHeadBytes = 8 + 8 + 13;

void checkPngHeader(const std::string& file, const std::string& head) {
  const auto u32 = [&](std::size_t at) {
    std::uint32_t v = 0;
    for (std::size_t i = 0; i < 4; ++i) v = (v << 8) | static_cast<unsigned char>(head[at + i]);
    return v;
  };
  if (head.size() < kPngHeadBytes) throw FormatError(file, head.size(), false, "truncated PNG header");
  if (u32(8) != 13 || head.compare(12, 4, "IHDR") != 0)
    throw FormatError(file, 8, false, "corrupt PNG: the first chunk is not a 13-byte IHDR");
  const std::uint32_t width = u32(16), height = u32(20);
  if (width == 0 || height == 0 || width > (1u << 31) - 1 || height > (1u << 31) - 1)
    throw FormatError(file, 16, false,
                      "corrupt PNG: size " + std::to_string(width) + " x " + std::to_string(height));
  const int depth = static_cast<unsigned char>(head[24]), colour = static_cast<unsigned char>(head[25]);
  const bool valid = (colour == 0 && (depth == 1 || depth == 2 || depth == 4 || depth == 8 || depth == 16)) ||
                     (colour == 3 && (depth == 1 || depth == 2 || depth == 4 || depth == 8)) ||
                     ((colour == 2 || colour == 4 || colour == 6) && (depth == 8 || depth == 16));
  if (!valid)
    throw FormatError(file, 24, false,
                      "corrupt PNG: bit depth " + std::to_string(depth) + " with colour type " +
                          std::to_string(colour) + " is not a PNG pixel format");
  // cairo's 4-byte surface, the decoded RGB pixels and the grid: 8 bytes a cell.
  checkGridSize(file, width, height, 8);
}

Image readPng(const std::string& file) {
  checkPngHeader(file, readFileHead(file, kPngHeadBytes));
  std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)> s(
      cairo_image_surface_create_from_png(file.c_str()), &cairo_surface_destroy);
  const cairo_status_t status = cairo_surface_status(s.get());
  if (status == CAIRO_STATUS_NO_MEMORY || status == CAIRO_STATUS_READ_ERROR)
    throw FormatError(file, "corrupt or truncated PNG image data (the decoder stopped)");
  if (status != CAIRO_STATUS_SUCCESS)
    throw FormatError(file, std::string("not a readable PNG: ") + cairo_status_to_string(status));
  cairo_surface_flush(s.get());
  Image img;
  img.width = cairo_image_surface_get_width(s.get());
  img.height = cairo_image_surface_get_height(s.get());
  img.channels = 3;
  img.pixels.resize(static_cast<std::size_t>(img.width) * img.height * 3);
  const cairo_format_t fmt = cairo_image_surface_get_format(s.get());
  const int stride = cairo_image_surface_get_stride(s.get());
  const unsigned char* base = cairo_image_surface_get_data(s.get());
  for (int r = 0; r < img.height; ++r)
    for (int c = 0; c < img.width; ++c) {
      std::uint8_t rgb[3] = {0, 0, 0};
      if (fmt == CAIRO_FORMAT_ARGB32 || fmt == CAIRO_FORMAT_RGB24) {
        const auto px = *reinterpret_cast<const std::uint32_t*>(base + r * stride + 4 * c);
        const unsigned a = fmt == CAIRO_FORMAT_ARGB32 ? (px >> 24) & 0xff : 255;
        for (int k = 0; k < 3; ++k) {
          const unsigned v = (px >> (16 - 8 * k)) & 0xff;  // premultiplied by alpha
          rgb[k] = static_cast<std::uint8_t>(a == 0 ? 0 : (v * 255 + a / 2) / a);
        }
      } else if (fmt == CAIRO_FORMAT_A8) {
        rgb[0] = rgb[1] = rgb[2] = base[r * stride + c];
      } else {
        throw FormatError(file, "unsupported PNG pixel format");
      }
      for (int k = 0; k < 3; ++k) img.pixels[(static_cast<std::size_t>(r) * img.width + c) * 3 + k] = rgb[k];
    }
  return img;
}

}  // namespace

Image readImage(const std::string& file) {
  const std::string head = readFileHead(file, 8);
  if (head.size() >= 8 && head.compare(0, 8, "\x89PNG\r\n\x1a\n") == 0) return readPng(file);
  if (head.size() >= 2 && head[0] == 'P' &&
      (head[1] == '2' || head[1] == '3' || head[1] == '5' || head[1] == '6'))
    return readPnm(file, readFileBytes(file));
  throw FormatError(file, 0, false, "not a PGM (P2/P5), PPM (P3/P6) or PNG image (wrong magic)");
}

OccupancyGrid readImageMap(const std::string& file) {
  const Image img = readImage(file);
  OccupancyGrid grid(img.width, img.height);
  for (int r = 0; r < img.height; ++r)
    for (int c = 0; c < img.width; ++c) {
      bool free = true;
      for (int k = 0; k < img.channels; ++k)
        free = free && img.pixels[(static_cast<std::size_t>(r) * img.width + c) * img.channels + k] > 127;
      grid.set(c, img.height - 1 - r, free ? CellState::Free : CellState::Occupied);
    }
  return grid;
}

}  // namespace ompl_dqn::maps
