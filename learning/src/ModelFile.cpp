#include "ompl_dqn/learning/ModelFile.h"

#include <cmath>
#include <fstream>
#include <iterator>

#include "BinaryIO.h"
#include "ompl_dqn/maps/AtomicFile.h"
#include "ompl_dqn/maps/Errors.h"
#include "ompl_dqn/maps/FileInput.h"

namespace ompl_dqn::learning {

namespace {
constexpr char kMagic[9] = "OMPLDQNm";
// The network head byte (version 5 on).
constexpr std::uint8_t kPlainHead = 0, kDuelingHead = 1;
}  // namespace

std::string detail::readWholeFile(const std::string& file) {
  try {
    return maps::readFileBytes(file);
  } catch (const maps::FileError& e) {
    throw ModelFileError(e.what());
  }
}

void saveModel(const Model& model, const std::string& file) {
  detail::Writer w;
  w.pod(static_cast<std::int32_t>(model.encoder.radius));
  w.pod(static_cast<std::uint8_t>(model.encoder.visitedChannel));
  w.pod(model.encoder.distanceScale);
  w.pod(static_cast<std::int32_t>(model.encoder.coarseRadius));
  w.pod(static_cast<std::int32_t>(model.encoder.coarseBlock));
  w.pod(static_cast<std::uint8_t>(model.encoder.canonicalFrame));
  w.pod(static_cast<std::uint8_t>(model.encoder.windowPrior));
  w.pod(static_cast<std::int32_t>(model.encoder.visitCap));
  w.pod(static_cast<std::uint8_t>(model.encoder.coarseVisited));
  w.pod(static_cast<std::int32_t>(model.encoder.priorRadius));
  w.pod(model.network.dueling() ? kDuelingHead : kPlainHead);
  w.network(model.network);
  w.pod(static_cast<std::uint32_t>(model.metadata.size()));
  for (const auto& [k, v] : model.metadata) {
    w.str(k);
    w.str(v);
  }
  const std::string& bytes = w.finish(kMagic, kModelVersion);
  maps::writeFileAtomically(
      file, [&](std::ostream& out) { out.write(bytes.data(), static_cast<std::streamsize>(bytes.size())); });
}

Model loadModel(const std::string& file) {
  // The magic is checked on the first bytes, before the whole file is read.
  std::string head;
  try {
    head = maps::readFileHead(file, 8);
  } catch (const maps::FileError& e) {
    throw ModelFileError(e.what());
  }
  if (head != std::string(kMagic, 8))
    throw ModelFileError(file + ": not an ompl_dqn model file (wrong magic)");
  const std::string bytes = detail::readWholeFile(file);
  std::uint32_t version = 0;
  detail::Reader r =
      detail::unframe(file, bytes, kMagic, kModelVersion, "model", kOldestModelVersion, &version);
  Model m;
  m.encoder.radius = r.pod<std::int32_t>("encoder");
  m.encoder.visitedChannel = r.pod<std::uint8_t>("encoder") != 0;
  m.encoder.distanceScale = r.pod<double>("encoder");
  if (!std::isfinite(m.encoder.distanceScale)) r.fail("the encoder's distance scale is not a finite number");
  m.encoder.coarseRadius = r.pod<std::int32_t>("encoder");
  m.encoder.coarseBlock = r.pod<std::int32_t>("encoder");
  if (version >= 3) m.encoder.canonicalFrame = r.pod<std::uint8_t>("encoder") != 0;
  if (version >= 4) m.encoder.windowPrior = r.pod<std::uint8_t>("encoder") != 0;
  if (version >= 6) m.encoder.visitCap = r.pod<std::int32_t>("encoder");
  if (version >= 7) m.encoder.coarseVisited = r.pod<std::uint8_t>("encoder") != 0;
  if (version >= 8) m.encoder.priorRadius = r.pod<std::int32_t>("encoder");
  try {
    m.encoder.validate();
  } catch (const std::invalid_argument& e) {
    r.fail(std::string("bad encoder configuration: ") + e.what());
  }
  const std::uint8_t networkHead = version >= 5 ? r.pod<std::uint8_t>("network head") : kPlainHead;
  if (networkHead != kPlainHead && networkHead != kDuelingHead)
    r.fail("unknown network head " + std::to_string(networkHead) + " (0: plain, 1: dueling)");
  m.network = r.network();
  if (m.network.inputSize() != m.encoder.size())
    r.fail("network input " + std::to_string(m.network.inputSize()) + " does not match the encoder's " +
           std::to_string(m.encoder.size()));
  const int lastRows = static_cast<int>(m.network.layers().back().w.rows());
  if (networkHead == kDuelingHead) {
    if (lastRows != kActions + 1)
      r.fail("a dueling network's last layer must have 9 rows (a value and 8 advantages), it has " +
             std::to_string(lastRows));
    m.network.setDueling(true);
  }
  if (m.network.outputSize() != kActions) r.fail("network must have 8 outputs");
  m.network.setInputSkip(m.encoder.priorOffset());
  for (std::size_t k = 0; k < m.network.layers().size(); ++k) {
    const auto& l = m.network.layers()[k];
    if (!l.w.allFinite() || !l.b.allFinite())
      r.fail("layer " + std::to_string(k) + " holds a weight that is not a finite number (NaN or infinity)");
  }
  const auto n = r.pod<std::uint32_t>("metadata count");
  for (std::uint32_t i = 0; i < n; ++i) {
    std::string k = r.str("metadata");
    m.metadata[k] = r.str("metadata");
  }
  const std::size_t payloadEnd = bytes.size() - 4;  // the CRC-32 follows the payload
  if (r.pos() != payloadEnd)
    r.fail(std::to_string(payloadEnd - r.pos()) + " bytes of trailing data after the metadata");
  return m;
}

}  // namespace ompl_dqn::learning
