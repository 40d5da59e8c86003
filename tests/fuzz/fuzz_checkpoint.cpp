// libFuzzer target: the checkpoint reader (every field of a resumable run: counts, networks, optimiser
// state, engine, replay buffer, log rows). The input's length field and CRC-32 are set before it is read, so
// that mutations reach the field checks rather than stopping at the checksum. The corpus is a checkpoint of
// `ompl_dqn train` with the options below.

#include <boost/crc.hpp>
#include <cstring>

#include "FuzzInput.h"
#include "ompl_dqn/learning/Checkpoint.h"
#include "ompl_dqn/learning/ModelFile.h"
#include "ompl_dqn/learning/ObservationEncoder.h"
#include "ompl_dqn/learning/TrainingOptions.h"

namespace {

using namespace ompl_dqn::learning;

// --map-set paper --episodes 3 --hidden 8 --buffer 64 --batch 8 --warmup 8 --radius 1 --eval-every 0
// --size 5 --max-obstacles 3
const TrainerConfig& config() {
  static const TrainerConfig c = [] {
    const std::pair<const char*, const char*> options[] = {
        {"episodes", "3"},      {"hidden", "8"},      {"buffer", "64"},        {"batch", "8"},
        {"warmup", "8"},        {"radius", "1"},      {"eval-every", "0"},     {"size", "5"},
        {"max-obstacles", "3"}, {"map-set", "paper"}, {"output", "fuzz.model"}};
    TrainerConfig t;
    for (const auto& [name, value] : options)
      for (const TrainingOption& o : trainingOptions())
        if (o.name == name) o.set(t, value);
    return t;
  }();
  return c;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string bytes(reinterpret_cast<const char*>(data), size);
  if (bytes.size() >= 24) {
    const std::uint64_t length = bytes.size();
    std::memcpy(&bytes[12], &length, 8);
    boost::crc_32_type crc;
    crc.process_bytes(bytes.data(), bytes.size() - 4);
    const std::uint32_t sum = crc.checksum();
    std::memcpy(&bytes[bytes.size() - 4], &sum, 4);
  }
  const std::string file = ompl_dqn::fuzz::writeInput(
      "run.ckpt", reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
  const TrainerConfig& c = config();
  const ObservationEncoder encoder(c.encoder);
  ompl_dqn::maps::Rng rng(c.seed);
  DqnAgent agent(encoder.size(), c.agent, rng);
  TransitionStore store(c.bufferCapacity, encoder.size());
  RunProgress progress;
  try {
    loadCheckpoint(file, checkpointFingerprint(c), agent, rng, store, progress);
  } catch (const ModelFileError&) {
  }
  return 0;
}
