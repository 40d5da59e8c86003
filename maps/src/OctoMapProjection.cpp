#include "ompl_dqn/maps/OctoMapProjection.h"

#include <octomap/ColorOcTree.h>
#include <octomap/OcTree.h>
#include <octomap/OcTreeStamped.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <memory>
#include <mutex>
#include <sstream>

#include "ompl_dqn/maps/AtomicFile.h"
#include "ompl_dqn/maps/Errors.h"
#include "ompl_dqn/maps/FileInput.h"
#include "ompl_dqn/maps/GridLimits.h"

namespace ompl_dqn::maps {

void OctoMapProjection::validate() const {
  if (std::isnan(zmin) || std::isnan(zmax) || !(zmin < zmax))
    throw InvalidArgument("OctoMap projection: z band must have zmin < zmax, got [" + std::to_string(zmin) +
                          ", " + std::to_string(zmax) + ")");
  if (!(inflateRadius >= 0.0 && inflateRadius <= kMaxInflateRadius)) {
    std::ostringstream m;
    m << "inflation radius must be in [0, " << kMaxInflateRadius << "] m, got " << inflateRadius;
    throw InvalidArgument(m.str());
  }
  if (!(robotHeight > 0.0 && robotHeight <= kMaxInflateRadius)) {
    std::ostringstream m;
    m << "robot height must be in (0, " << kMaxInflateRadius << "] m, got " << robotHeight;
    throw InvalidArgument(m.str());
  }
}

double detectFloorTop(const std::vector<LeafSlab>& leaves, double resolution, double minz, double maxz,
                      double footprint) {
  if (!(resolution > 0.0) || !(maxz > minz)) return std::numeric_limits<double>::quiet_NaN();
  // A tree is at most 2^16 voxels high: the layer count is bounded before the histograms are allocated.
  const double layersReal = std::ceil((maxz - minz) / resolution - 1e-6);
  if (!(layersReal >= 1.0 && layersReal <= 65536.0)) return std::numeric_limits<double>::quiet_NaN();
  const auto layers = static_cast<std::size_t>(layersReal);
  std::vector<double> occupiedArea(layers, 0.0), knownArea(layers, 0.0);
  for (const LeafSlab& l : leaves) {
    const double n = l.size / resolution;
    const long k0 = std::lround((l.zBottom - minz) / resolution);
    const long k1 = k0 + std::lround(n);
    for (long k = std::max(0L, k0); k < std::min(static_cast<long>(layers), k1); ++k) {
      knownArea[static_cast<std::size_t>(k)] += n * n;
      if (l.occupied) occupiedArea[static_cast<std::size_t>(k)] += n * n;
    }
  }
  const auto floorLike = [&](std::size_t k) {
    return occupiedArea[k] >= 0.5 * knownArea[k] && occupiedArea[k] >= 0.05 * footprint;
  };
  for (std::size_t k = 0; k < layers; ++k) {
    if (!floorLike(k)) continue;
    const std::size_t thickest = k + static_cast<std::size_t>(std::floor(0.3 / resolution + 1e-9));
    std::size_t top = k;
    while (top + 1 < layers && top + 1 <= thickest && floorLike(top + 1)) ++top;
    return minz + static_cast<double>(top + 1) * resolution;
  }
  return std::numeric_limits<double>::quiet_NaN();
}

namespace {

// OctoMap's stream readers (readBinaryData, readData) report faults on std::cerr (OCTOMAP_ERROR_STR). This
// captures std::cerr's output for the scope of one OctoMap call without touching the process's stderr; what
// OctoMap said is kept, as one escaped line, for the error message. The header parsing that would print
// through fprintf(stderr) (OctoMap's readHeader) is not called: readTreeHeader() below reads the header.
// One lock serialises the scopes (training threads read their pools concurrently).
class CaptureOctoMapMessages {
 public:
  CaptureOctoMapMessages() : lock_(mutex()), saved_(std::cerr.rdbuf(said_.rdbuf())) {}
  ~CaptureOctoMapMessages() { std::cerr.rdbuf(saved_); }
  CaptureOctoMapMessages(const CaptureOctoMapMessages&) = delete;
  CaptureOctoMapMessages& operator=(const CaptureOctoMapMessages&) = delete;
  /// What OctoMap printed, one line, escaped and cut short ("" when it printed nothing).
  std::string said() const {
    std::string text = said_.str();
    std::replace(text.begin(), text.end(), '\n', ' ');
    while (!text.empty() && text.back() == ' ') text.pop_back();
    return text.empty() ? text : " (OctoMap: " + quoteExcerpt(text, 120) + ")";
  }

 private:
  static std::mutex& mutex() {
    static std::mutex m;
    return m;
  }
  std::lock_guard<std::mutex> lock_;  // first member: held before std::cerr is redirected, released after
  std::ostringstream said_;
  std::streambuf* saved_;
};

// Projects the leaves of any occupancy tree. Cells align with the tree's voxels: the grid's origin is the
// lower corner of the tree's metric bounding box.
template <typename Tree>
OccupancyGrid project(const Tree& tree, const std::string& file, OctoMapProjection p, ZBandUsed* used) {
  if (tree.size() == 0) throw FormatError(file, "the tree is empty");
  const double res = tree.getResolution();
  double minx, miny, minz, maxx, maxy, maxz;
  tree.getMetricMin(minx, miny, minz);
  tree.getMetricMax(maxx, maxy, maxz);
  const double w = (maxx - minx) / res, h = (maxy - miny) / res;
  // A grid is allocated before the leaves are read: a corrupt header or key can claim 2^16 voxels a side.
  // The grid and two marks a cell, then inflation's distance transform: 12 bytes a cell at the peak.
  if (!(w >= 0.5 && h >= 0.5)) throw FormatError(file, "the tree has an empty x/y extent");
  checkGridSize(file, std::round(w), std::round(h), 12);
  checkPhysicalRange(file, res, {minx, miny}, std::round(w), std::round(h));
  const int width = static_cast<int>(std::lround(w)), height = static_cast<int>(std::lround(h));
  ZBandUsed band;
  if (p.detectFloor && std::isinf(p.zmin) && std::isinf(p.zmax)) {
    std::vector<LeafSlab> leaves;
    for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it)
      leaves.push_back({it.getZ() - it.getSize() / 2.0, it.getSize(), tree.isNodeOccupied(*it)});
    const double top = detectFloorTop(leaves, res, minz, maxz, static_cast<double>(width) * height);
    if (std::isfinite(top)) {
      p.zmin = top;
      p.zmax = top + p.robotHeight;
      band.floorDetected = true;
      band.floorTop = top;
    }
  }
  band.zmin = p.zmin;
  band.zmax = p.zmax;
  OccupancyGrid grid(width, height, res, {minx, miny}, CellState::Unknown);
  std::vector<std::uint8_t> occupied(grid.size(), 0), seen(grid.size(), 0);
  const double eps = 1e-6 * res;
  for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it) {
    const double half = it.getSize() / 2.0;
    const double z = it.getZ();
    if (!(z + half > p.zmin + eps && z - half < p.zmax - eps)) continue;
    const bool occ = tree.isNodeOccupied(*it);
    const int x0 = static_cast<int>(std::lround((it.getX() - half - minx) / res));
    const int y0 = static_cast<int>(std::lround((it.getY() - half - miny) / res));
    const int n = static_cast<int>(std::lround(it.getSize() / res));
    for (int y = std::max(0, y0); y < std::min(height, y0 + n); ++y)
      for (int x = std::max(0, x0); x < std::min(width, x0 + n); ++x) {
        const std::size_t i = grid.index(x, y);
        seen[i] = 1;
        occupied[i] |= static_cast<std::uint8_t>(occ);
      }
  }
  const CellState unknown = p.unknownAsFree ? CellState::Free : CellState::Unknown;
  for (std::size_t i = 0; i < grid.size(); ++i) {
    grid.set(grid.cellOf(i), occupied[i] ? CellState::Occupied : seen[i] ? CellState::Free : unknown);
    band.known += seen[i];
    band.free += seen[i] && !occupied[i];
  }
  inflate(grid, p.inflateRadius);
  if (used) *used = band;
  return grid;
}

// OctoMap's readers do not check for the end of the stream inside the tree data: a truncated or corrupt file
// makes them read stale bytes and build trees of any size (a fuzzer found a 234-byte .bt that takes minutes).
// These walk the tree layout first, so OctoMap only ever reads data that is whole.
constexpr int kOctreeDepth = 16;

// The header after the first line, read strictly: '#' comments, "id NAME", "size N", "res R" and a last
// line "data", one item a line. OctoMap reads it token by token, so a looser header ("res 12data") could make
// it start the tree data elsewhere than the check below walks; such headers are refused instead.
struct TreeHeader {
  std::string id;
  double resolution{0.0};    // 0 when the header has no "res" line
  bool hasSize{false};       // whether the header has a "size" line
  std::size_t nodes{0};      // what it says
  std::size_t dataStart{0};  // offset of the first byte after the "data" line
};

TreeHeader readTreeHeader(const std::string& file, const std::string& bytes) {
  TreeHeader h;
  std::size_t pos = bytes.find('\n');
  for (std::size_t lineNo = 2; pos != std::string::npos && pos + 1 <= bytes.size(); ++lineNo) {
    const std::size_t begin = pos + 1, eol = bytes.find('\n', begin);
    if (eol == std::string::npos) break;
    std::string line = bytes.substr(begin, eol - begin);
    if (!line.empty() && line.back() == '\r') line.pop_back();
    pos = eol;
    if (line == "data") {
      if (h.id.empty()) throw FormatError(file, lineNo, true, "no tree type ('id NAME') before 'data'");
      if (h.resolution == 0.0) throw FormatError(file, lineNo, true, "no resolution ('res R') before 'data'");
      checkPhysicalRange(file, h.resolution, {0.0, 0.0});
      h.dataStart = eol + 1;
      return h;
    }
    if (!line.empty() && line[0] == '#') continue;
    std::istringstream words(line);
    std::string key, value, extra;
    words >> key >> value;
    const bool one = !value.empty() && !(words >> extra);
    bool ok = one && (key == "id" || key == "size" || key == "res");
    if (ok && key == "id") h.id = value;
    if (ok && key == "size") {
      ok = value.size() <= 18 && value.find_first_not_of("0123456789") == std::string::npos;
      if (ok) h.nodes = std::stoull(value), h.hasSize = true;
    }
    if (ok && key == "res") {
      std::size_t used = 0;
      double r = 0.0;
      try {
        r = std::stod(value, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      ok = used == value.size() && std::isfinite(r);
      if (ok) checkPhysicalRange(file, r, {0.0, 0.0});
      h.resolution = r;
    }
    if (!ok)
      throw FormatError(file, lineNo, true,
                        "unexpected header line " + quoteExcerpt(line) +
                            " (expected '# comment', 'id NAME', 'size N', 'res R' or 'data')");
  }
  throw FormatError(file, "no 'data' line ends the header");
}

// .bt: each inner node is two bytes of 2-bit child codes (11: an inner child follows, depth first).
bool walkBinaryTree(const std::string& b, std::size_t& pos, int depth) {
  if (depth >= kOctreeDepth || b.size() - pos < 2) return false;
  const auto lo = static_cast<unsigned char>(b[pos]), hi = static_cast<unsigned char>(b[pos + 1]);
  pos += 2;
  for (int i = 0; i < 8; ++i) {
    const unsigned code = ((i < 4 ? lo : hi) >> (2 * (i % 4))) & 3u;
    if (code == 3u && !walkBinaryTree(b, pos, depth + 1)) return false;
  }
  return true;
}

// .ot: each node is its payload, then one byte whose set bits are the children that follow, depth first.
bool walkFullTree(const std::string& b, std::size_t& pos, std::size_t payload, int depth) {
  if (depth > kOctreeDepth || b.size() - pos < payload + 1) return false;
  pos += payload;
  const auto children = static_cast<unsigned char>(b[pos++]);
  for (int i = 0; i < 8; ++i)
    if (((children >> i) & 1u) && !walkFullTree(b, pos, payload, depth + 1)) return false;
  return true;
}

}  // namespace

namespace {

// Reads the tree data of \p tree (of the header's resolution) with OctoMap's stream API, from \p dataStart
// on. \p readData is the tree's reader (readBinaryData for .bt, readData for .ot); the data was walked
// already.
template <typename Tree, typename ReadData>
void readTreeData(const std::string& file, const std::string& bytes, const TreeHeader& header, Tree& tree,
                  ReadData readData) {
  if (header.dataStart >= bytes.size())
    throw FormatError(file, bytes.size(), false, "no tree data after 'data'");
  std::istringstream tin(bytes);
  tin.seekg(static_cast<std::streamoff>(header.dataStart));
  std::string said;
  {
    CaptureOctoMapMessages capture;
    readData(tree, tin);
    said = capture.said();
  }
  if (tin.fail()) throw FormatError(file, "corrupt or truncated OctoMap tree data" + said);
  if (header.hasSize && header.nodes != tree.size())
    throw FormatError(file, "the header says " + std::to_string(header.nodes) + " nodes, the tree data has " +
                                std::to_string(tree.size()) + said);
}

template <typename Tree>
OccupancyGrid readBinaryTree(const std::string& file, const std::string& bytes, const TreeHeader& header,
                             const OctoMapProjection& projection, ZBandUsed* used) {
  Tree tree(header.resolution);
  readTreeData(file, bytes, header, tree, [](Tree& t, std::istream& in) { t.readBinaryData(in); });
  return project(tree, file, projection, used);
}

template <typename Tree>
OccupancyGrid readFullTree(const std::string& file, const std::string& bytes, const TreeHeader& header,
                           const OctoMapProjection& projection, ZBandUsed* used) {
  Tree tree(header.resolution);
  readTreeData(file, bytes, header, tree, [](Tree& t, std::istream& in) { t.readData(in); });
  return project(tree, file, projection, used);
}

}  // namespace

OccupancyGrid readOctoMap(const std::string& file, const OctoMapProjection& projection, ZBandUsed* used) {
  projection.validate();
  const std::string ext = fileExtension(file);
  if (ext != ".bt" && ext != ".ot") throw InvalidArgument(file + ": OctoMap files end in .bt or .ot");
  // The first line is checked before the file is read whole.
  const std::string magic = ext == ".bt" ? "# Octomap OcTree binary file" : "# Octomap OcTree file";
  if (readFileHead(file, magic.size()) != magic)
    throw FormatError(file, 0, false,
                      std::string(ext == ".bt" ? "not an OctoMap binary tree" : "not an OctoMap tree file") +
                          " (expected '" + magic + "')");
  const std::string bytes = readFileBytes(file);
  const TreeHeader header = readTreeHeader(file, bytes);
  std::size_t end = header.dataStart;
  if (ext == ".bt") {
    if (header.id != "OcTree")
      throw FormatError(file,
                        "holds a " + quoteExcerpt(header.id) + " binary tree; binary trees are OcTrees");
    if (header.dataStart < bytes.size() && !walkBinaryTree(bytes, end, 0))
      throw FormatError(file, end, false, "truncated or corrupt binary tree data");
    return readBinaryTree<octomap::OcTree>(file, bytes, header, projection, used);
  }
  // The header names the tree type ("id ColorOcTree"); refuse non-occupancy trees before OctoMap reads.
  const std::string& id = header.id;
  if (id != "OcTree" && id != "ColorOcTree" && id != "OcTreeStamped")
    throw FormatError(file, "holds a " + quoteExcerpt(id) + ", which is not an occupancy tree");
  // Node payloads: a float log-odds value, plus RGB (ColorOcTree) or a 32-bit time stamp (OcTreeStamped).
  const std::size_t payload = id == "OcTree" ? 4 : id == "ColorOcTree" ? 7 : 8;
  if (header.dataStart < bytes.size() && !walkFullTree(bytes, end, payload, 0))
    throw FormatError(file, end, false, "truncated or corrupt tree data");
  if (id == "OcTree") return readFullTree<octomap::OcTree>(file, bytes, header, projection, used);
  if (id == "ColorOcTree") return readFullTree<octomap::ColorOcTree>(file, bytes, header, projection, used);
  return readFullTree<octomap::OcTreeStamped>(file, bytes, header, projection, used);
}

void writeOctoMap(const OccupancyGrid& grid, const std::string& file, const OctoMapExport& options) {
  if (!(options.columnHeight > 0.0)) throw InvalidArgument("OctoMap export: column height must be positive");
  const double res = grid.resolution();
  octomap::OcTree tree(res);
  const int layers = std::max(1, static_cast<int>(std::lround(options.columnHeight / res)));
  for (int y = 0; y < grid.height(); ++y)
    for (int x = 0; x < grid.width(); ++x) {
      const CellState s = grid.cells()[grid.index(x, y)];
      if (s == CellState::Unknown) continue;
      const WorldPoint c = grid.cellCenter({x, y});
      for (int k = 0; k < layers; ++k) {
        const octomap::point3d pt(static_cast<float>(c.x), static_cast<float>(c.y),
                                  static_cast<float>(options.floorZ + (k + 0.5) * res));
        octomap::OcTreeKey key;
        if (!tree.coordToKeyChecked(pt, key))
          throw InvalidArgument(file + ": the grid does not fit in an OctoMap tree of resolution " +
                                std::to_string(res));
        tree.updateNode(key, s == CellState::Occupied, true);
      }
    }
  tree.updateInnerOccupancy();
  tree.toMaxLikelihood();
  tree.prune();
  // The header of OctoMap's writeBinary, then its data writer (which, unlike writeBinary, prints no progress
  // on stderr in a release build).
  writeFileAtomically(file, [&](std::ostream& out) {
    out << "# Octomap OcTree binary file\n# (feel free to add / change comments, but leave the first line as "
           "it "
           "is!)\n#\nid "
        << tree.getTreeType() << "\nsize " << tree.size() << "\nres " << tree.getResolution() << "\ndata\n";
    std::string said;
    {
      CaptureOctoMapMessages capture;
      tree.writeBinaryData(out);
      said = capture.said();
    }
    if (!out) throw FileError(file, "OctoMap could not serialise the tree" + said);
  });
}

std::string findGeb079() {
  std::vector<std::string> places;
  if (const char* env = std::getenv("OMPL_DQN_OCTOMAP_DATA"))
    places.push_back(std::string(env) + "/geb079.bt");
  places.push_back("/usr/share/doc/liboctomap-dev/examples/data/geb079.bt");
  for (const auto& p : places)
    if (std::filesystem::exists(p)) return p;
  std::string looked;
  for (const auto& p : places) looked += (looked.empty() ? "" : ", ") + p;
  throw FileError("geb079.bt",
                  "OctoMap's example scan was not found (looked in " + looked +
                      "). It comes with Debian's liboctomap-dev: run scripts/install_deps.sh, or set "
                      "OMPL_DQN_OCTOMAP_DATA to the folder that holds it.");
}

std::string describeProjection(const OctoMapProjection& projection, const ZBandUsed* used) {
  std::ostringstream s;
  s.precision(6);
  if (!used)
    s << "a 2D map (no z band)";
  else if (std::isinf(used->zmin) && std::isinf(used->zmax))
    s << "the whole height (no floor found)";
  else
    s << "z band [" << used->zmin << ", " << used->zmax << ") m"
      << (used->floorDetected ? " above the floor found at z = " : "");
  if (used && used->floorDetected) s << used->floorTop << " m";
  s << "; unknown cells: " << (projection.unknownAsFree ? "free" : "obstacles") << "; inflation "
    << projection.inflateRadius << " m";
  return s.str();
}

}  // namespace ompl_dqn::maps
