#include "ompl_dqn/maps/OctoMapProjection.h"

#include <fcntl.h>
#include <octomap/ColorOcTree.h>
#include <octomap/OcTree.h>
#include <octomap/OcTreeStamped.h>
#include <unistd.h>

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

namespace ompl_dqn::maps {

void OctoMapProjection::validate() const {
  if (std::isnan(zmin) || std::isnan(zmax) || !(zmin < zmax))
    throw InvalidArgument("OctoMap projection: z band must have zmin < zmax, got [" + std::to_string(zmin) +
                          ", " + std::to_string(zmax) + ")");
  if (!(inflateRadius >= 0.0) || !std::isfinite(inflateRadius))
    throw InvalidArgument("OctoMap projection: inflation radius must be >= 0");
}

namespace {

// OctoMap reports progress and faults with fprintf(stderr) and std::cerr ("Writing 17 nodes ... done.").
// This silences both for the scope of one OctoMap call; what it said is kept for error messages.
// It redirects the process's stderr, so one process-wide lock serialises every quiet scope (training runs in
// threads of one process read their pools concurrently).
class QuietOctoMap {
 public:
  QuietOctoMap() : lock_(mutex()), saved_(std::cerr.rdbuf(said_.rdbuf())) {
    std::fflush(stderr);
    fd_ = ::dup(STDERR_FILENO);
    const int null = ::open("/dev/null", O_WRONLY);
    if (fd_ >= 0 && null >= 0) ::dup2(null, STDERR_FILENO);
    if (null >= 0) ::close(null);
  }
  ~QuietOctoMap() {
    std::fflush(stderr);
    if (fd_ >= 0) {
      ::dup2(fd_, STDERR_FILENO);
      ::close(fd_);
    }
    std::cerr.rdbuf(saved_);
  }
  std::string said() const { return said_.str().substr(0, 200); }

 private:
  static std::mutex& mutex() {
    static std::mutex m;
    return m;
  }
  std::lock_guard<std::mutex> lock_;  // first member: held before stderr is touched, released after
  std::ostringstream said_;
  std::streambuf* saved_;
  int fd_{-1};
};

constexpr std::size_t kMaxProjectedCells = 100'000'000;

// Projects the leaves of any occupancy tree. Cells align with the tree's voxels: the grid's origin is the
// lower corner of the tree's metric bounding box.
template <typename Tree>
OccupancyGrid project(const Tree& tree, const std::string& file, const OctoMapProjection& p) {
  if (tree.size() == 0) throw FormatError(file, "the tree is empty");
  const double res = tree.getResolution();
  if (!(res > 0.0) || !std::isfinite(res))
    throw FormatError(file, "the tree's resolution must be a positive number, got " + std::to_string(res));
  double minx, miny, minz, maxx, maxy, maxz;
  tree.getMetricMin(minx, miny, minz);
  tree.getMetricMax(maxx, maxy, maxz);
  const double w = (maxx - minx) / res, h = (maxy - miny) / res;
  // A grid is allocated before the leaves are read: refuse extents no map of this library's use needs
  // (a corrupt header or key can claim 2^16 voxels a side).
  if (!(w >= 0.5 && h >= 0.5)) throw FormatError(file, "the tree has an empty x/y extent");
  if (w * h > static_cast<double>(kMaxProjectedCells))
    throw FormatError(file, "the projection would be " + std::to_string(std::lround(w)) + " x " +
                                std::to_string(std::lround(h)) + " cells, more than the " +
                                std::to_string(kMaxProjectedCells / 1000000) + " million this reader allows");
  const int width = static_cast<int>(std::lround(w)), height = static_cast<int>(std::lround(h));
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
  for (std::size_t i = 0; i < grid.size(); ++i)
    grid.set(grid.cellOf(i), occupied[i] ? CellState::Occupied : seen[i] ? CellState::Free : unknown);
  inflate(grid, p.inflateRadius);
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
    if (ok && key == "size") ok = value.find_first_not_of("0123456789") == std::string::npos;
    if (ok && key == "res") {
      std::size_t used = 0;
      double r = 0.0;
      try {
        r = std::stod(value, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      ok = used == value.size() && r > 0.0 && std::isfinite(r);
    }
    if (!ok)
      throw FormatError(file, lineNo, true,
                        "unexpected header line '" + line.substr(0, 40) +
                            "' (expected '# comment', 'id NAME', 'size N', 'res R' or 'data')");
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

OccupancyGrid readOctoMap(const std::string& file, const OctoMapProjection& projection) {
  projection.validate();
  const std::string bytes = readFileBytes(file);
  const std::string ext = std::filesystem::path(file).extension().string();
  const std::string firstLine = bytes.substr(0, bytes.find('\n'));
  if (ext == ".bt") {
    if (firstLine.rfind("# Octomap OcTree binary file", 0) != 0)
      throw FormatError(file, 0, false,
                        "not an OctoMap binary tree (expected '# Octomap OcTree binary file')");
    const std::size_t data = readTreeHeader(file, bytes).dataStart;
    std::size_t end = data;
    if (data < bytes.size() && !walkBinaryTree(bytes, end, 0))
      throw FormatError(file, end, false, "truncated or corrupt binary tree data");
    std::istringstream tin(bytes);
    octomap::OcTree tree(0.1);
    // OctoMap's reader reports faults on stderr and returns false; a short read may also leave the
    // stream failed while returning true. Both become one FormatError here.
    bool ok;
    std::string said;
    {
      QuietOctoMap quiet;
      ok = tree.readBinary(tin);
      said = quiet.said();
    }
    if (!ok || tin.fail())
      throw FormatError(file, "corrupt or truncated OctoMap binary tree" +
                                  (said.empty() ? std::string() : " (" + said + ")"));
    return project(tree, file, projection);
  }
  if (ext == ".ot") {
    if (firstLine.rfind("# Octomap OcTree file", 0) != 0)
      throw FormatError(file, 0, false, "not an OctoMap tree file (expected '# Octomap OcTree file')");
    // The header names the tree type ("id ColorOcTree"); refuse non-occupancy trees before OctoMap reads.
    const TreeHeader header = readTreeHeader(file, bytes);
    const std::string& id = header.id;
    const std::size_t data = header.dataStart;
    if (id != "OcTree" && id != "ColorOcTree" && id != "OcTreeStamped")
      throw FormatError(file, id.empty() ? "no tree type ('id') in the header"
                                         : "holds a " + id + ", which is not an occupancy tree");
    // Node payloads: a float log-odds value, plus RGB (ColorOcTree) or a 32-bit time stamp (OcTreeStamped).
    const std::size_t payload = id == "OcTree" ? 4 : id == "ColorOcTree" ? 7 : 8;
    std::size_t end = data;
    if (data < bytes.size() && !walkFullTree(bytes, end, payload, 0))
      throw FormatError(file, end, false, "truncated or corrupt tree data");
    std::istringstream tin(bytes);
    std::unique_ptr<octomap::AbstractOcTree> tree;
    {
      QuietOctoMap quiet;
      tree.reset(octomap::AbstractOcTree::read(tin));
    }
    if (!tree || tin.fail()) throw FormatError(file, "corrupt or truncated OctoMap tree file");
    if (auto* t = dynamic_cast<octomap::OcTree*>(tree.get())) return project(*t, file, projection);
    if (auto* t = dynamic_cast<octomap::ColorOcTree*>(tree.get())) return project(*t, file, projection);
    if (auto* t = dynamic_cast<octomap::OcTreeStamped*>(tree.get())) return project(*t, file, projection);
    throw FormatError(file, "holds a " + tree->getTreeType() + ", which is not an occupancy tree");
  }
  throw InvalidArgument(file + ": OctoMap files end in .bt or .ot");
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
  writeFileAtomically(file, [&](std::ostream& out) {
    bool ok;
    {
      QuietOctoMap quiet;
      ok = tree.writeBinary(out);
    }
    if (!ok) throw FileError(file, "OctoMap could not serialise the tree");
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

}  // namespace ompl_dqn::maps
