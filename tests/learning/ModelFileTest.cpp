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

// Offsets in a model file: the header is 20 bytes, then the encoder's fields.
constexpr std::size_t kVisitCap = 20 + 23;                // after the header and the version 5 encoder fields
constexpr std::size_t kCoarseVisited = kVisitCap + 4;     // version 7 on
constexpr std::size_t kPriorRadius = kCoarseVisited + 1;  // version 8 on
constexpr std::size_t kHeadByte = kPriorRadius + 4;       // after the encoder

Model sample() {
  std::mt19937_64 rng(3);
  Model m;
  m.encoder.radius = 2;
  m.encoder.visitCap = 3;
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
  // The encoder, the network head (1 byte), then the layer count and the first layer's rows and columns.
  std::string payload = good.substr(20, good.size() - 24);
  const std::size_t rows = kHeadByte - 20 + 1 + 4;
  std::uint32_t count = 0, r = 0;
  std::memcpy(&count, &payload[rows - 4], 4);
  std::memcpy(&r, &payload[rows], 4);
  ASSERT_EQ(count, sample().network.layers().size());  // the offsets are right
  ASSERT_EQ(r, sample().network.layers()[0].w.rows());
  const std::uint32_t side = 65536;
  std::memcpy(&payload[rows], &side, 4);
  std::memcpy(&payload[rows + 4], &side, 4);
  expectRejected(dir.write("huge.model", framed(good, payload)), "truncated while reading weights");
}

namespace {

// A dueling model with the window prior (so the residual input is restored on load too).
Model duelingSample() {
  std::mt19937_64 rng(4);
  Model m;
  m.encoder.radius = 2;
  m.encoder.windowPrior = true;
  m.network = Mlp({m.encoder.size(), 16, 9}, rng);
  m.network.setDueling(true);
  m.network.setInputSkip(m.encoder.priorOffset());
  m.metadata["dueling"] = "1";
  return m;
}

}  // namespace

TEST(ModelFile, ADuelingModelRoundTripsWithIdenticalQValues) {
  TempDir dir;
  const Model m = duelingSample();
  saveModel(m, dir.file("d.model"));
  const Model back = loadModel(dir.file("d.model"));
  EXPECT_TRUE(back.network.dueling());
  EXPECT_EQ(back.network.outputSize(), 8);
  EXPECT_EQ(back.network.inputSkip(), m.encoder.priorOffset());
  EXPECT_EQ(back.network.sizes(), m.network.sizes());
  const Matrix x = Matrix::Random(m.encoder.size(), 16);
  EXPECT_TRUE((back.network.predict(x).array() == m.network.predict(x).array()).all());
  // A plain model stays plain.
  saveModel(sample(), dir.file("p.model"));
  EXPECT_FALSE(loadModel(dir.file("p.model")).network.dueling());
  EXPECT_EQ(bytesOf(dir.file("d.model"))[kHeadByte], 1);
  EXPECT_EQ(bytesOf(dir.file("p.model"))[kHeadByte], 0);
}

TEST(ModelFile, ADuelingClaimWithAWrongLastLayerOrAnUnknownHeadIsRefused) {
  TempDir dir;
  std::mt19937_64 rng(4);
  Model m = sample();
  m.network = Mlp({m.encoder.size(), 16, 8}, rng);
  m.network.setDueling(true);  // 7 actions from 8 rows
  saveModel(m, dir.file("short.model"));
  expectRejected(dir.file("short.model"), "dueling network's last layer must have 9 rows");
  expectRejected(dir.file("short.model"), "it has 8");
  saveModel(sample(), dir.file("m.model"));
  std::string payload = bytesOf(dir.file("m.model"));
  const std::string good = payload;
  payload = payload.substr(20, payload.size() - 24);
  payload[kHeadByte - 20] = 1;  // a plain network's 8 rows claimed dueling
  expectRejected(dir.write("claim.model", framed(good, payload)), "must have 9 rows");
  payload[kHeadByte - 20] = 2;
  expectRejected(dir.write("head.model", framed(good, payload)), "unknown network head 2");
}

TEST(ModelFile, AVersion4FileLoadsWithThePlainHead) {
  TempDir dir;
  const Model m = sample();
  saveModel(m, dir.file("m.model"));
  std::string good = bytesOf(dir.file("m.model"));
  std::string payload = good.substr(20, good.size() - 24);
  payload.erase(kVisitCap - 20, 10);  // version 4 had no visit cap, coarse visited, prior radius and head
  good[8] = 4;
  const Model back = loadModel(dir.write("v4.model", framed(good, payload)));
  EXPECT_FALSE(back.network.dueling());
  EXPECT_EQ(back.encoder.visitCap, 1);
  const Matrix x = Matrix::Random(m.encoder.size(), 4);
  EXPECT_TRUE((back.network.predict(x).array() == m.network.predict(x).array()).all());
}

TEST(ModelFile, AVersion5FileLoadsWithTheBinaryVisitedChannel) {
  TempDir dir;
  const Model m = sample();
  saveModel(m, dir.file("m.model"));
  std::string good = bytesOf(dir.file("m.model"));
  std::int32_t cap = 0;
  std::memcpy(&cap, good.data() + kVisitCap, 4);
  EXPECT_EQ(cap, 3);
  std::string payload = good.substr(20, good.size() - 24);
  payload.erase(kVisitCap - 20, 9);  // version 5 had no visit cap, coarse visited byte and prior radius
  good[8] = 5;
  const Model back = loadModel(dir.write("v5.model", framed(good, payload)));
  EXPECT_EQ(back.encoder.visitCap, 1);
  EXPECT_EQ(back.network.sizes(), m.network.sizes());
}

TEST(ModelFile, AVersion6FileLoadsWithoutTheCoarseVisitedChannel) {
  TempDir dir;
  std::mt19937_64 rng(5);
  Model m;
  m.encoder.radius = 2;
  m.encoder.coarseRadius = 1;
  m.encoder.coarseVisited = true;
  m.network = Mlp({m.encoder.size(), 8, kActions}, rng);
  saveModel(m, dir.file("cv.model"));
  const Model back = loadModel(dir.file("cv.model"));
  EXPECT_TRUE(back.encoder.coarseVisited);
  EXPECT_EQ(back.encoder, m.encoder);
  EXPECT_EQ(bytesOf(dir.file("cv.model"))[kCoarseVisited], 1);
  // The same network as a version 6 file reads without the second coarse channel: its input no longer
  // matches the encoder's, which the loader names.
  std::string good = bytesOf(dir.file("cv.model"));
  std::string payload = good.substr(20, good.size() - 24);
  payload.erase(kCoarseVisited - 20, 5);  // and no prior radius
  good[8] = 6;
  expectRejected(dir.write("v6.model", framed(good, payload)), "does not match the encoder's");
  // A version 6 file of a model without it loads as before.
  const Model plain = sample();
  saveModel(plain, dir.file("p.model"));
  good = bytesOf(dir.file("p.model"));
  payload = good.substr(20, good.size() - 24);
  payload.erase(kCoarseVisited - 20, 5);  // and no prior radius
  good[8] = 6;
  const Model old = loadModel(dir.write("v6p.model", framed(good, payload)));
  EXPECT_FALSE(old.encoder.coarseVisited);
  EXPECT_EQ(old.encoder, plain.encoder);
}

TEST(ModelFile, APriorRadiusRoundTripsAndAVersion7FileLoadsWithTheWindowsRadius) {
  TempDir dir;
  std::mt19937_64 rng(6);
  Model m;
  m.encoder.windowPrior = true;
  m.encoder.priorRadius = 2;
  m.network = Mlp({m.encoder.size(), 8, kActions}, rng);
  saveModel(m, dir.file("pr.model"));
  const Model back = loadModel(dir.file("pr.model"));
  EXPECT_EQ(back.encoder, m.encoder);
  std::int32_t radius = 0;
  const std::string good = bytesOf(dir.file("pr.model"));
  std::memcpy(&radius, good.data() + kPriorRadius, 4);
  EXPECT_EQ(radius, 2);
  // Without the field (version 7), the prior searches the window's radius.
  std::string v7 = good, payload = good.substr(20, good.size() - 24);
  payload.erase(kPriorRadius - 20, 4);
  v7[8] = 7;
  const Model old = loadModel(dir.write("v7.model", framed(v7, payload)));
  EXPECT_EQ(old.encoder.priorRadius, 0);
  EXPECT_EQ(old.encoder.priorSearchRadius(), old.encoder.radius);
  // A radius beyond the window's is named.
  payload = good.substr(20, good.size() - 24);
  const std::int32_t bad = m.encoder.radius + 1;
  std::memcpy(payload.data() + (kPriorRadius - 20), &bad, 4);
  expectRejected(dir.write("wide.model", framed(good, payload)), "prior radius must be in [0");
}

TEST(ModelFile, AVisitCapOutsideItsRangeIsRefused) {
  TempDir dir;
  saveModel(sample(), dir.file("m.model"));
  std::string good = bytesOf(dir.file("m.model"));
  std::string payload = good.substr(20, good.size() - 24);
  const std::int32_t bad = kMaxVisitCap + 1;
  std::memcpy(payload.data() + (kVisitCap - 20), &bad, 4);
  expectRejected(dir.write("cap.model", framed(good, payload)), "visit cap must be in [1, 64]");
}
