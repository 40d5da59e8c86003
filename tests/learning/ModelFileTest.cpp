#include <gtest/gtest.h>

#include <boost/crc.hpp>
#include <cstring>
#include <fstream>
#include <iterator>
#include <limits>

#include "../ExpectError.h"
#include "../maps/TempDir.h"
#include "ompl_dqn/learning/ModelFile.h"

using namespace ompl_dqn::learning;

namespace {

Model sample() {
  std::mt19937_64 rng(3);
  Model m;
  m.encoder.radius = 2;
  m.network = Mlp({m.encoder.size(), 16, 8}, rng);
  m.metadata["replay"] = "screened";
  m.metadata["seed"] = "3";
  return m;
}

std::string bytesOf(const std::string& f) {
  std::ifstream in(f, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

void expectRejected(const std::string& file, const std::string& part) {
  expectErrorNaming<ModelFileError>([&] { loadModel(file); }, {file, part});
}

}  // namespace

TEST(ModelFile, RoundTrip) {
  TempDir dir;
  const Model m = sample();
  saveModel(m, dir.file("m.model"));
  const Model back = loadModel(dir.file("m.model"));
  EXPECT_EQ(back.encoder, m.encoder);
  EXPECT_EQ(back.metadata, m.metadata);
  ASSERT_EQ(back.network.sizes(), m.network.sizes());
  for (std::size_t k = 0; k < m.network.layers().size(); ++k) {
    EXPECT_TRUE((back.network.layers()[k].w.array() == m.network.layers()[k].w.array()).all());
    EXPECT_TRUE((back.network.layers()[k].b.array() == m.network.layers()[k].b.array()).all());
  }
}

TEST(ModelFile, EveryCorruptionIsRejected) {
  TempDir dir;
  saveModel(sample(), dir.file("m.model"));
  const std::string good = bytesOf(dir.file("m.model"));
  std::string flipped = good;
  flipped[good.size() / 2] ^= 0x10;
  expectRejected(dir.write("flip.model", flipped), "checksum");
  expectRejected(dir.write("cut.model", good.substr(0, good.size() - 7)), "truncated");
  std::string version = good;
  version[8] = 99;
  expectRejected(dir.write("v.model", version), "version 99");
  expectRejected(dir.write("magic.model", "PNG and other things"), "wrong magic");
  expectRejected(dir.file("missing.model"), "cannot open");
  expectRejected(dir.write("empty.model", ""), "wrong magic");
}

namespace {

// \p payload (everything after the 20-byte header, before the CRC) framed as a model file with a valid length
// and CRC-32, so that the loader's checks behind the checksum are reached.
std::string framed(const std::string& good, const std::string& payload) {
  std::string bytes = good.substr(0, 20) + payload;
  const auto length = static_cast<std::uint64_t>(bytes.size() + 4);
  std::memcpy(&bytes[12], &length, 8);
  boost::crc_32_type crc;
  crc.process_bytes(bytes.data(), bytes.size());
  const std::uint32_t sum = crc.checksum();
  bytes.append(reinterpret_cast<const char*>(&sum), 4);
  return bytes;
}

}  // namespace

TEST(ModelFile, NonFiniteWeightsAreRejected) {
  TempDir dir;
  Model m = sample();
  m.network.layers()[1].w(3, 4) = std::numeric_limits<float>::quiet_NaN();
  saveModel(m, dir.file("nan.model"));
  expectRejected(dir.file("nan.model"), "layer 1 holds a weight that is not a finite number");
  m = sample();
  m.network.layers()[0].b(0) = std::numeric_limits<float>::infinity();
  saveModel(m, dir.file("inf.model"));
  expectRejected(dir.file("inf.model"), "layer 0 holds a weight that is not a finite number");
}

TEST(ModelFile, InfiniteDistanceScaleIsRejected) {
  TempDir dir;
  Model m = sample();
  m.encoder.distanceScale = std::numeric_limits<double>::infinity();
  saveModel(m, dir.file("scale.model"));
  expectRejected(dir.file("scale.model"), "distance scale is not a finite number");
}

TEST(ModelFile, TrailingDataIsRejected) {
  TempDir dir;
  saveModel(sample(), dir.file("m.model"));
  const std::string good = bytesOf(dir.file("m.model"));
  const std::string payload = good.substr(20, good.size() - 24);
  expectRejected(dir.write("trail.model", framed(good, payload + "xyz")), "3 bytes of trailing data");
  EXPECT_NO_THROW(loadModel(dir.write("same.model", framed(good, payload))));
}

TEST(ModelFile, AHugeLayerClaimIsRefusedBeforeItIsAllocated) {
  TempDir dir;
  saveModel(sample(), dir.file("m.model"));
  const std::string good = bytesOf(dir.file("m.model"));
  // Encoder (23 bytes), then the layer count and the first layer's rows and columns.
  std::string payload = good.substr(20, good.size() - 24);
  const std::uint32_t side = 65536;
  std::memcpy(&payload[27], &side, 4);
  std::memcpy(&payload[31], &side, 4);
  expectRejected(dir.write("huge.model", framed(good, payload)), "truncated while reading weights");
}
