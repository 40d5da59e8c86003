#include <gtest/gtest.h>

#include <fstream>
#include <iterator>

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
