// ompl_dqn convert INPUT OUTPUT: any supported map to PGM+YAML (.yaml) or a picture (.png).

#include <filesystem>
#include <iostream>

#include "Cli.h"
#include "ompl_dqn/maps/MapFile.h"
#include "ompl_dqn/maps/Render.h"
#include "ompl_dqn/maps/RosMap.h"

namespace ompl_dqn::cli {

int convertCommand(const std::vector<std::string>& args) {
  po::options_description o("Options");
  o.add_options()("input", po::value<std::string>()->required(),
                  (std::string("map file (") + maps::supportedMapExtensions() + ")").c_str())(
      "output", po::value<std::string>()->required(),
      "OUTPUT.yaml writes ROS PGM+YAML; OUTPUT.png a picture");
  addRanged<long long>(o, "cell-pixels", 0, 64, 0, "pixels per cell in a PNG (0: automatic)");
  o.add(projectionOptions());
  po::positional_options_description pos;
  pos.add("input", 1).add("output", 1);
  po::variables_map vm;
  if (!parse("convert", "INPUT OUTPUT [--zmin Z --zmax Z --unknown-free --inflate R]", o, pos, args, vm))
    return 0;
  const std::string input = vm["input"].as<std::string>(), output = vm["output"].as<std::string>();
  const std::string ext = std::filesystem::path(output).extension().string();
  if (ext != ".yaml" && ext != ".yml" && ext != ".png")
    throw UsageError("OUTPUT must end in .yaml (PGM+YAML) or .png, got '" + output + "'");
  checkOutputFile("OUTPUT", output);
  const maps::LoadedMap m = maps::loadMap(input, projectionFrom(vm));
  reportProjection(input, m);
  if (ext == ".png") {
    maps::RenderOptions r;
    r.cellPixels = static_cast<int>(vm["cell-pixels"].as<long long>());
    r.start = m.start;
    r.cells = m.cells.convention;
    r.goal = m.goal;
    r.title = std::filesystem::path(input).filename().string();
    maps::renderPng(m.grid, output, r);
  } else {
    maps::writeRosMap(m.grid, output);
  }
  const auto& g = m.grid;
  std::cout << input << ": " << g.width() << " x " << g.height() << " cells at "
            << maps::metreText(g, g.resolution()) << " m, " << g.count(maps::CellState::Free) << " free, "
            << g.count(maps::CellState::Occupied) << " occupied, " << g.count(maps::CellState::Unknown)
            << " unknown -> " << output << "\n";
  return 0;
}

}  // namespace ompl_dqn::cli
