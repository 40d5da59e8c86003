#pragma once
// Little helpers for the project's binary files (model, checkpoint): append to a byte string, read with
// bounds checks, CRC-32 framing. Not installed.

#include <boost/crc.hpp>
#include <cstdint>
#include <cstring>
#include <istream>
#include <ostream>
#include <sstream>
#include <streambuf>
#include <string>
#include <vector>

#include "ompl_dqn/learning/Mlp.h"
#include "ompl_dqn/learning/ModelFile.h"

namespace ompl_dqn::learning::detail {

// A streambuf that appends to a string, so that stream writers add their bytes in place.
inline std::uint32_t crc32(const std::string& bytes, std::size_t n) {
  boost::crc_32_type crc;
  crc.process_bytes(bytes.data(), n);
  return crc.checksum();
}

class AppendBuf : public std::streambuf {
 public:
  explicit AppendBuf(std::string& s) : s_(s) {}

 protected:
  int_type overflow(int_type c) override {
    if (c != traits_type::eof()) s_.push_back(static_cast<char>(c));
    return c;
  }
  std::streamsize xsputn(const char* p, std::streamsize n) override {
    s_.append(p, static_cast<std::size_t>(n));
    return n;
  }

 private:
  std::string& s_;
};

// Builds a framed file in one buffer: magic (8 bytes), version (u32), total length (u64), payload, CRC-32 of
// everything before it. The header is reserved up front and filled by finish(), so the payload is never
// copied.
class Writer {
 public:
  Writer() : bytes_(20, '\0') {}
  template <typename T>
  void pod(const T& v) {
    bytes_.append(reinterpret_cast<const char*>(&v), sizeof v);
  }
  void raw(const void* p, std::size_t n) { bytes_.append(static_cast<const char*>(p), n); }
  void str(const std::string& s) {
    pod(static_cast<std::uint32_t>(s.size()));
    bytes_ += s;
  }
  void network(const Mlp& net) {
    pod(static_cast<std::uint32_t>(net.layers().size()));
    for (const auto& l : net.layers()) {
      pod(static_cast<std::uint32_t>(l.w.rows()));
      pod(static_cast<std::uint32_t>(l.w.cols()));
      raw(l.w.data(), sizeof(float) * static_cast<std::size_t>(l.w.size()));
      raw(l.b.data(), sizeof(float) * static_cast<std::size_t>(l.b.size()));
    }
  }
  void gradients(const Gradients& g) {
    for (const auto& l : g) {
      raw(l.w.data(), sizeof(float) * static_cast<std::size_t>(l.w.size()));
      raw(l.b.data(), sizeof(float) * static_cast<std::size_t>(l.b.size()));
    }
  }
  // Calls write(stream) with a stream that appends to the payload in place.
  template <typename F>
  void stream(F&& write) {
    AppendBuf buf(bytes_);
    std::ostream out(&buf);
    write(out);
  }
  // Fills the header and appends the checksum; returns the finished file.
  const std::string& finish(const char (&magic)[9], std::uint32_t version) {
    const auto length = static_cast<std::uint64_t>(bytes_.size() + 4);
    std::memcpy(&bytes_[0], magic, 8);
    std::memcpy(&bytes_[8], &version, 4);
    std::memcpy(&bytes_[12], &length, 8);
    pod(crc32(bytes_, bytes_.size()));
    return bytes_;
  }

 private:
  std::string bytes_;
};

class Reader {
 public:
  Reader(const std::string& file, const std::string& bytes, std::size_t begin, std::size_t end)
      : file_(file), bytes_(bytes), pos_(begin), end_(end) {}
  template <typename T>
  T pod(const char* what) {
    need(sizeof(T), what);
    T v;
    std::memcpy(&v, bytes_.data() + pos_, sizeof v);
    pos_ += sizeof v;
    return v;
  }
  void raw(void* p, std::size_t n, const char* what) {
    need(n, what);
    std::memcpy(p, bytes_.data() + pos_, n);
    pos_ += n;
  }
  std::string str(const char* what) {
    const auto n = pod<std::uint32_t>(what);
    need(n, what);
    std::string s = bytes_.substr(pos_, n);
    pos_ += n;
    return s;
  }
  Mlp network() {
    const auto count = pod<std::uint32_t>("layer count");
    if (count == 0 || count > kMaxLayers) fail("implausible layer count " + std::to_string(count));
    std::vector<DenseLayer> layers;
    for (std::uint32_t k = 0; k < count; ++k) {
      const auto rows = pod<std::uint32_t>("layer shape"), cols = pod<std::uint32_t>("layer shape");
      if (rows == 0 || cols == 0 || rows > kMaxLayerWidth || cols > kMaxLayerWidth)
        fail("implausible shape of layer " + std::to_string(k));
      need(sizeof(float) * (std::size_t{rows} * cols + rows), "weights");  // before the layer is allocated
      DenseLayer l{Matrix(rows, cols), Vector(rows)};
      raw(l.w.data(), sizeof(float) * rows * cols, "weights");
      raw(l.b.data(), sizeof(float) * rows, "biases");
      layers.push_back(std::move(l));
    }
    try {
      return Mlp(std::move(layers));
    } catch (const std::invalid_argument& e) {
      fail(std::string("inconsistent layers: ") + e.what());
    }
    return {};
  }
  void gradients(Gradients& g) {
    for (auto& l : g) {
      raw(l.w.data(), sizeof(float) * static_cast<std::size_t>(l.w.size()), "optimiser state");
      raw(l.b.data(), sizeof(float) * static_cast<std::size_t>(l.b.size()), "optimiser state");
    }
  }
  // Calls read(stream) on a stream over the rest of the payload and advances past what it consumed.
  template <typename F>
  void stream(F&& read) {
    std::istringstream in(bytes_.substr(pos_, end_ - pos_));
    read(in);
    const std::streamoff used = in.tellg();
    pos_ += used < 0 ? end_ - pos_ : static_cast<std::size_t>(used);
  }
  std::size_t pos() const { return pos_; }
  [[noreturn]] void fail(const std::string& what) const { throw ModelFileError(file_ + ": " + what); }

 private:
  void need(std::size_t n, const char* what) const {
    if (end_ - pos_ < n) fail(std::string("truncated while reading ") + what);
  }
  const std::string& file_;
  const std::string& bytes_;
  std::size_t pos_, end_;
};

// Checks magic, version (oldest..version; oldest 0: version only), length and checksum; returns a Reader
// over the payload and sets *read to the file's version.
inline Reader unframe(const std::string& file, const std::string& bytes, const char (&magic)[9],
                      std::uint32_t version, const char* kind, std::uint32_t oldest = 0,
                      std::uint32_t* read = nullptr) {
  if (bytes.size() < 8 || bytes.compare(0, 8, magic, 8) != 0)
    throw ModelFileError(file + ": not an ompl_dqn " + kind + " file (wrong magic)");
  Reader head(file, bytes, 8, bytes.size());
  const auto v = head.pod<std::uint32_t>("version");
  if (v > version || v < (oldest == 0 ? version : oldest))
    throw ModelFileError(
        file + ": " + kind + " format version " + std::to_string(v) + ", this build reads version " +
        (oldest == 0 || oldest == version ? "" : std::to_string(oldest) + " to ") + std::to_string(version));
  if (read != nullptr) *read = v;
  const auto length = head.pod<std::uint64_t>("length");
  if (length != bytes.size())
    throw ModelFileError(file + ": truncated or padded: header says " + std::to_string(length) +
                         " bytes, file has " + std::to_string(bytes.size()));
  std::uint32_t stored;
  std::memcpy(&stored, bytes.data() + bytes.size() - 4, 4);
  if (stored != crc32(bytes, bytes.size() - 4))
    throw ModelFileError(file + ": checksum mismatch (corrupt file)");
  return Reader(file, bytes, 20, bytes.size() - 4);
}

std::string readWholeFile(const std::string& file);

}  // namespace ompl_dqn::learning::detail
