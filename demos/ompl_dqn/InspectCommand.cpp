// ompl_dqn inspect MODEL: what a model file holds (observation, network, training options and results) and
// a CRC-32 of its weights, so that two models can be compared without their wall-time metadata.

#include <boost/crc.hpp>
#include <iomanip>
#include <iostream>

#include "Cli.h"
#include "ompl_dqn/learning/ModelFile.h"
#include "ompl_dqn/learning/ObservationEncoder.h"
#include "ompl_dqn/maps/Errors.h"

namespace ompl_dqn::cli {

int inspectCommand(const std::vector<std::string>& args) {
  po::options_description o("Options");
  o.add_options()("model", po::value<std::string>()->required(), "model file from ompl_dqn train");
  po::positional_options_description pos;
  pos.add("model", 1);
  po::variables_map vm;
  if (!parse("inspect", "MODEL", o, pos, args, vm)) return 0;
  const std::string file = vm["model"].as<std::string>();
  const learning::Model m = learning::loadModel(file);
  boost::crc_32_type crc;
  std::size_t weights = 0;
  for (const auto& layer : m.network.layers()) {
    crc.process_bytes(layer.w.data(), sizeof(float) * static_cast<std::size_t>(layer.w.size()));
    crc.process_bytes(layer.b.data(), sizeof(float) * static_cast<std::size_t>(layer.b.size()));
    weights += static_cast<std::size_t>(layer.w.size() + layer.b.size());
  }
  const learning::EncoderConfig& e = m.encoder;
  std::cout << maps::escapeExcerpt(file, 4096) << "\n  observation: window radius " << e.radius
            << ", visited channel "
            << (e.visitedChannel
                    ? (e.visitCap > 1 ? "on (saturates at " + std::to_string(e.visitCap) + " visits)"
                                      : std::string("on"))
                    : std::string("off"))
            << ", coarse radius " << e.coarseRadius << " (block " << e.coarseBlock
            << (e.coarseVisited ? ", with its visited channel" : "") << "), canonical frame "
            << (e.canonicalFrame ? "on" : "off") << ", window prior " << (e.windowPrior ? "on" : "off")
            << (e.windowPrior && e.priorRadius > 0 ? " (radius " + std::to_string(e.priorRadius) + ")" : "")
            << ", distance scale " << e.distanceScale << ": " << learning::ObservationEncoder(e).size()
            << " inputs\n  network:";
  for (int s : m.network.sizes()) std::cout << " " << s;
  std::cout << " (" << weights << " weights), head "
            << (m.network.dueling() ? "dueling (a value and 8 advantages)" : "plain")
            << "\n  weights_crc32: " << std::hex << std::setw(8) << std::setfill('0') << crc.checksum()
            << std::dec << "\n";
  // Metadata is text from the file: printed escaped (no terminal escape sequences, NULs or line breaks).
  for (const auto& [k, v] : m.metadata)
    std::cout << "  " << maps::escapeExcerpt(k, 80) << ": "
              << maps::escapeExcerpt(shortestNumberText(v), 2000) << "\n";
  return 0;
}

}  // namespace ompl_dqn::cli
