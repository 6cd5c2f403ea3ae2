// habitat-sim's .navmesh files (PathFinder::saveNavMesh / loadNavMesh):
//   NavMeshSetHeader  int32 magic 'MSET', int32 version (1 or 2),
//                     int32 numTiles, dtNavMeshParams (28 bytes)
//   NavMeshSettings   56 bytes, version 2 only: 13 float32 in the order of
//                     NavMeshSettings' fields, 3 bools, one byte
//                     (includeStaticObjects in habitat-sim >= 0.2.5)
//   numTiles times    uint32 tileRef, int32 dataSize, then dataSize bytes of
//                     Detour tile data (dtMeshHeader 'DNAV', version 7)
// little-endian as written on x86. A tile's data is checked against its
// header's counts before Detour sees it, so a corrupt file is an error, not
// a read out of bounds.
#include <DetourAlloc.h>
#include <DetourCommon.h>
#include <DetourNavMesh.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "navmesh_detour.hpp"
#include "stegnav/core/atomic_file.hpp"
#include "stegnav/core/error.hpp"
#include "stegnav/sim/navmesh.hpp"

namespace stegnav::sim {
namespace {

constexpr int kSetMagic = 'M' << 24 | 'S' << 16 | 'E' << 8 | 'T';
constexpr int kSetVersion = 2;
constexpr size_t kSettingsBytes = 56;
constexpr int kMaxTiles = 1 << 16;
constexpr float kMaxCoordinate_m = 1e5f;

// Bits of n's next power of two (Detour's dtIlog2(dtNextPow2(n))).
int id_bits(unsigned int n) {
  int bits = 0;
  while ((1u << bits) < n && bits < 31) ++bits;
  return bits;
}

static_assert(sizeof(dtNavMeshParams) == 28, "dtNavMeshParams as habitat-sim writes it");
static_assert(sizeof(dtTileRef) == 4, "habitat-sim's Detour uses 32-bit references (no DT_POLYREF64)");

struct SetHeader {
  int magic = 0;
  int version = 0;
  int tiles = 0;
  dtNavMeshParams params{};
};
static_assert(sizeof(SetHeader) == 40, "NavMeshSetHeader is 40 bytes");

struct TileHeader {
  std::uint32_t ref = 0;
  int data_size = 0;
};
static_assert(sizeof(TileHeader) == 8, "NavMeshTileHeader is 8 bytes");

// Reads from the file's bytes; every read says what it reads, for errors.
class Reader {
 public:
  Reader(const std::string& bytes, const std::string& path) : bytes_(bytes), path_(path) {}
  template <typename T>
  T read(const char* what) {
    T value;
    need(sizeof(T), what);
    std::memcpy(&value, bytes_.data() + at_, sizeof(T));
    at_ += sizeof(T);
    return value;
  }
  const char* take(size_t size, const char* what) {
    need(size, what);
    const char* p = bytes_.data() + at_;
    at_ += size;
    return p;
  }
  size_t offset() const { return at_; }

 private:
  void need(size_t size, const char* what) const {
    if (bytes_.size() - at_ < size) {
      throw Error(cat(path_, ": truncated navmesh: ", what, " needs ", size, " bytes at offset ", at_, ", the file has ",
                      bytes_.size() - at_, " left"));
    }
  }
  const std::string& bytes_;
  const std::string& path_;
  size_t at_ = 0;
};

NavMeshSettings settings_from_bytes(const char* bytes) {
  float f[13];
  std::memcpy(f, bytes, sizeof(f));
  NavMeshSettings s;
  double* fields[13] = {&s.cell_size_m,     &s.cell_height_m,      &s.agent_height_m,         &s.agent_radius_m,
                        &s.agent_max_climb_m, &s.agent_max_slope_deg, &s.region_min_size,      &s.region_merge_size,
                        &s.edge_max_len_m,  &s.edge_max_error,     &s.verts_per_poly,         &s.detail_sample_dist,
                        &s.detail_sample_max_error};
  for (int k = 0; k < 13; ++k) *fields[k] = f[k];
  s.filter_low_hanging_obstacles = bytes[52] != 0;
  s.filter_ledge_spans = bytes[53] != 0;
  s.filter_walkable_low_height_spans = bytes[54] != 0;
  return s;
}

std::string settings_to_bytes(const NavMeshSettings& s) {
  const double fields[13] = {s.cell_size_m,     s.cell_height_m,      s.agent_height_m,     s.agent_radius_m,
                             s.agent_max_climb_m, s.agent_max_slope_deg, s.region_min_size, s.region_merge_size,
                             s.edge_max_len_m,  s.edge_max_error,     s.verts_per_poly,     s.detail_sample_dist,
                             s.detail_sample_max_error};
  std::string bytes(kSettingsBytes, '\0');
  for (int k = 0; k < 13; ++k) {
    const float f = static_cast<float>(fields[k]);
    std::memcpy(&bytes[4 * k], &f, 4);
  }
  bytes[52] = s.filter_low_hanging_obstacles ? 1 : 0;
  bytes[53] = s.filter_ledge_spans ? 1 : 0;
  bytes[54] = s.filter_walkable_low_height_spans ? 1 : 0;
  bytes[55] = 0;  // includeStaticObjects: false
  return bytes;
}

// The tile's sections as dtCreateNavMeshData lays them out; throws when the
// header's counts do not fit `size` bytes or an index points outside its
// section. A polygon whose detail mesh Detour's queries cannot use (fewer
// triangles than its corners need, none flagging a boundary edge: Recast
// leaves such a polygon when it cannot triangulate it) is disabled in
// `data`, as habitat-sim disables zero-area polygons: the queries' filter
// never reaches it.
void check_tile(unsigned char* data, int size, int tile, const std::string& path) {
  const std::string where = cat(path, ": tile ", tile, ": ");
  if (size < static_cast<int>(sizeof(dtMeshHeader))) throw Error(cat(where, "shorter than a Detour tile header"));
  dtMeshHeader h;
  std::memcpy(&h, data, sizeof(h));
  if (h.magic != DT_NAVMESH_MAGIC) throw Error(cat(where, "not Detour tile data (no 'DNAV' magic)"));
  if (h.version != DT_NAVMESH_VERSION) {
    throw Error(cat(where, "Detour tile version ", h.version, ", this Detour reads ", DT_NAVMESH_VERSION));
  }
  const int counts[] = {h.polyCount, h.vertCount, h.maxLinkCount, h.detailMeshCount, h.detailVertCount,
                        h.detailTriCount, h.bvNodeCount, h.offMeshConCount};
  for (int c : counts) {
    if (c < 0 || c > (1 << 24)) throw Error(cat(where, "a count in its header is out of range (", c, ")"));
  }
  const long long need = static_cast<long long>(dtAlign4(sizeof(dtMeshHeader))) + dtAlign4(12 * h.vertCount) +
                         dtAlign4(static_cast<int>(sizeof(dtPoly)) * h.polyCount) +
                         dtAlign4(static_cast<int>(sizeof(dtLink)) * h.maxLinkCount) +
                         dtAlign4(static_cast<int>(sizeof(dtPolyDetail)) * h.detailMeshCount) +
                         dtAlign4(12 * h.detailVertCount) + dtAlign4(4 * h.detailTriCount) +
                         dtAlign4(static_cast<int>(sizeof(dtBVNode)) * h.bvNodeCount) +
                         dtAlign4(static_cast<int>(sizeof(dtOffMeshConnection)) * h.offMeshConCount);
  if (need > size) throw Error(cat(where, "its header's counts need ", need, " bytes, the tile has ", size));
  // addTile writes links[maxLinkCount - 1] and hands links out until none is left
  if (h.polyCount > 0 && h.maxLinkCount < 1) throw Error(cat(where, "no links for ", h.polyCount, " polygons"));
  // dtCreateNavMeshData writes one detail mesh a ground polygon (the
  // off-mesh connections' polygons come after them), and the queries read them
  if (h.offMeshConCount > h.polyCount || h.detailMeshCount != h.polyCount - h.offMeshConCount) {
    throw Error(cat(where, h.detailMeshCount, " detail meshes for ", h.polyCount - h.offMeshConCount,
                    " ground polygons"));
  }
  // coordinates finite and within the tile's bounds (Detour's funnel loops
  // forever on NaN corners)
  const float header_floats[] = {h.walkableHeight, h.walkableRadius, h.walkableClimb, h.bmin[0], h.bmin[1], h.bmin[2],
                                 h.bmax[0],        h.bmax[1],        h.bmax[2],       h.bvQuantFactor};
  // (and no coordinate beyond 100 km, where Detour's squared distances overflow)
  for (float f : header_floats) {
    if (!std::isfinite(f) || std::abs(f) > kMaxCoordinate_m) {
      throw Error(cat(where, "its header holds a value that is not a finite number within 100 km"));
    }
  }
  if (h.bmin[0] > h.bmax[0] || h.bmin[1] > h.bmax[1] || h.bmin[2] > h.bmax[2]) {
    throw Error(cat(where, "its bounds are inverted"));
  }
  const auto check_points = [&](const unsigned char* at, int count, const char* what) {
    for (int i = 0; i < count; ++i) {
      float v[3];
      std::memcpy(v, at + 12 * i, sizeof(v));
      for (int k = 0; k < 3; ++k) {
        if (!std::isfinite(v[k]) || v[k] < h.bmin[k] - 1.0f || v[k] > h.bmax[k] + 1.0f) {
          throw Error(cat(where, what, " ", i, " lies outside the tile's bounds or is not a finite number"));
        }
      }
    }
  };
  check_points(data + dtAlign4(sizeof(dtMeshHeader)), h.vertCount, "vertex");
  unsigned char* p = data + dtAlign4(sizeof(dtMeshHeader)) + dtAlign4(12 * h.vertCount);
  for (int i = 0; i < h.polyCount; ++i) {
    dtPoly poly;
    std::memcpy(&poly, p + i * sizeof(dtPoly), sizeof(dtPoly));
    const bool off_mesh = poly.getType() == DT_POLYTYPE_OFFMESH_CONNECTION;
    if (off_mesh != (i >= h.polyCount - h.offMeshConCount)) {
      throw Error(cat(where, "polygon ", i, off_mesh ? " is an off-mesh connection among the ground polygons"
                                                     : " is a ground polygon among the off-mesh connections"));
    }
    if (poly.vertCount > DT_VERTS_PER_POLYGON || poly.vertCount < (off_mesh ? 2 : 3) ||
        (off_mesh && poly.vertCount != 2)) {
      throw Error(cat(where, "polygon ", i, " has ", int(poly.vertCount), " corners"));
    }
    for (int j = 0; j < poly.vertCount; ++j) {
      if (poly.verts[j] >= h.vertCount) throw Error(cat(where, "polygon ", i, " names vertex ", poly.verts[j], " of ", h.vertCount));
      const unsigned short nei = poly.neis[j];
      if ((nei & DT_EXT_LINK) == 0 && nei != 0 && nei - 1 >= h.polyCount) {
        throw Error(cat(where, "polygon ", i, " names neighbour ", nei - 1, " of ", h.polyCount));
      }
    }
  }
  const unsigned char* d = p + dtAlign4(static_cast<int>(sizeof(dtPoly)) * h.polyCount) +
                           dtAlign4(static_cast<int>(sizeof(dtLink)) * h.maxLinkCount);
  const unsigned char* detail_tris = d + dtAlign4(static_cast<int>(sizeof(dtPolyDetail)) * h.detailMeshCount) +
                                     dtAlign4(12 * h.detailVertCount);
  check_points(d + dtAlign4(static_cast<int>(sizeof(dtPolyDetail)) * h.detailMeshCount), h.detailVertCount,
               "detail vertex");
  for (int i = 0; i < h.detailMeshCount; ++i) {
    dtPolyDetail pd;
    std::memcpy(&pd, d + i * sizeof(dtPolyDetail), sizeof(dtPolyDetail));
    if (static_cast<long long>(pd.vertBase) + pd.vertCount > h.detailVertCount ||
        static_cast<long long>(pd.triBase) + pd.triCount > h.detailTriCount) {
      throw Error(cat(where, "detail mesh ", i, " reaches past the detail vertices or triangles"));
    }
    dtPoly poly;
    std::memcpy(&poly, p + i * sizeof(dtPoly), sizeof(dtPoly));
    // a polygon of n corners has at least n - 2 detail triangles, and
    // Detour's nearest point outside it walks the edges they flag as its
    // boundary (a null read when none is): else the polygon is disabled
    bool boundary = false;
    for (int t = 0; t < pd.triCount; ++t) boundary = boundary || (detail_tris[4 * (pd.triBase + t) + 3] & 0x15) != 0;
    if (pd.triCount < poly.vertCount - 2 || !boundary) {
      poly.flags = navmesh_detail::kPolyFlagDisabled;
      std::memcpy(p + i * sizeof(dtPoly), &poly, sizeof(dtPoly));
    }
    for (int t = 0; t < pd.triCount; ++t) {
      for (int k = 0; k < 3; ++k) {
        if (detail_tris[4 * (pd.triBase + t) + k] >= poly.vertCount + pd.vertCount) {
          throw Error(cat(where, "detail triangle ", t, " of polygon ", i, " names a vertex it does not have"));
        }
      }
    }
  }
  // the BV tree: a leaf names a polygon, an escape index stays in the tree
  const unsigned char* bv = detail_tris + dtAlign4(4 * h.detailTriCount);
  for (int i = 0; i < h.bvNodeCount; ++i) {
    dtBVNode node;
    std::memcpy(&node, bv + i * sizeof(dtBVNode), sizeof(dtBVNode));
    if (node.i >= h.polyCount || (node.i < 0 && static_cast<long long>(i) - node.i > h.bvNodeCount)) {
      throw Error(cat(where, "BV-tree node ", i, " points outside the tree or the polygons (", node.i, ")"));
    }
  }
  // off-mesh connections: their polygons follow the ground ones
  if (h.offMeshConCount > 0 && (h.offMeshBase < 0 || h.offMeshBase + h.offMeshConCount != h.polyCount)) {
    throw Error(cat(where, h.offMeshConCount, " off-mesh connections from polygon ", h.offMeshBase, " of ", h.polyCount));
  }
  const unsigned char* off = bv + dtAlign4(static_cast<int>(sizeof(dtBVNode)) * h.bvNodeCount);
  for (int i = 0; i < h.offMeshConCount; ++i) {
    dtOffMeshConnection con;
    std::memcpy(&con, off + i * sizeof(dtOffMeshConnection), sizeof(dtOffMeshConnection));
    if (con.poly != h.offMeshBase + i) throw Error(cat(where, "off-mesh connection ", i, " names polygon ", con.poly));
    for (float f : con.pos) {
      if (!std::isfinite(f) || std::abs(f) > kMaxCoordinate_m) {
        throw Error(cat(where, "off-mesh connection ", i, " has an end that is not a finite number within 100 km"));
      }
    }
    if (!std::isfinite(con.rad) || con.rad < 0.0f) throw Error(cat(where, "off-mesh connection ", i, " has a bad radius"));
  }
}

}  // namespace

std::shared_ptr<const NavMesh> NavMesh::load(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(cat(path, ": cannot open the navmesh file"));
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return from_bytes(bytes, path);
}

std::shared_ptr<const NavMesh> NavMesh::from_bytes(const std::string& bytes, const std::string& path) {
  Reader reader(bytes, path);
  const SetHeader header = reader.read<SetHeader>("the header");
  if (header.magic != kSetMagic) throw Error(cat(path, ": not a habitat-sim navmesh (no 'MSET' magic)"));
  if (header.version < 1 || header.version > kSetVersion) {
    throw Error(cat(path, ": navmesh version ", header.version, ", this reader reads versions 1 and 2"));
  }
  if (header.tiles < 1 || header.tiles > kMaxTiles) throw Error(cat(path, ": navmesh with ", header.tiles, " tiles"));
  const float* origin = header.params.orig;
  if (!std::isfinite(origin[0]) || !std::isfinite(origin[1]) || !std::isfinite(origin[2]) ||
      !std::isfinite(header.params.tileWidth) || !std::isfinite(header.params.tileHeight) ||
      !(header.params.tileWidth > 0.0f) || !(header.params.tileHeight > 0.0f)) {
    throw Error(cat(path, ": navmesh parameters out of range (origin or tile size not a finite number, or a tile size <= 0)"));
  }
  // a polygon reference packs salt, tile and polygon into 32 bits; Detour
  // wants 10 salt bits and does not notice when the other two leave fewer
  if (header.params.maxTiles < header.tiles || header.params.maxTiles > kMaxTiles || header.params.maxPolys < 1 ||
      id_bits(static_cast<unsigned int>(header.params.maxTiles)) +
              id_bits(static_cast<unsigned int>(header.params.maxPolys)) > 22) {
    throw Error(cat(path, ": navmesh parameters out of range (max tiles ", header.params.maxTiles, ", max polygons ",
                    header.params.maxPolys, ")"));
  }
  std::shared_ptr<NavMesh> navmesh(new NavMesh());
  if (header.version >= 2) navmesh->settings_ = settings_from_bytes(reader.take(kSettingsBytes, "the settings"));
  navmesh->mesh_ = dtAllocNavMesh();
  if (navmesh->mesh_ == nullptr || dtStatusFailed(navmesh->mesh_->init(&header.params))) {
    throw Error(cat(path, ": Detour refused the navmesh parameters"));
  }
  for (int t = 0; t < header.tiles; ++t) {
    const TileHeader tile = reader.read<TileHeader>("a tile header");
    if (tile.ref == 0 || tile.data_size == 0) break;  // as habitat-sim's loader stops
    if (tile.data_size < 0) throw Error(cat(path, ": tile ", t, " has size ", tile.data_size));
    const char* source = reader.take(static_cast<size_t>(tile.data_size), "a tile's data");
    auto* data = static_cast<unsigned char*>(dtAlloc(tile.data_size, DT_ALLOC_PERM));
    if (data == nullptr) throw Error(cat(path, ": out of memory for tile ", t));
    std::memcpy(data, source, static_cast<size_t>(tile.data_size));
    try {
      check_tile(data, tile.data_size, t, path);
    } catch (...) {
      dtFree(data);
      throw;
    }
    const dtStatus added = navmesh->mesh_->addTile(data, tile.data_size, DT_TILE_FREE_DATA, tile.ref, nullptr);
    if (dtStatusFailed(added)) {
      dtFree(data);
      throw Error(cat(path, ": Detour refused tile ", t, (added & DT_OUT_OF_MEMORY) != 0 ? " (no slot or memory)" : ""));
    }
  }
  navmesh->index_polygons();
  if (navmesh->polygon_count() == 0) throw Error(cat(path, ": the navmesh has no polygons"));
  return navmesh;
}

void NavMesh::save(const std::string& path) const {
  std::string bytes;
  const auto append = [&](const void* p, size_t size) { bytes.append(static_cast<const char*>(p), size); };
  const dtNavMesh& mesh = *mesh_;
  SetHeader header;
  header.magic = kSetMagic;
  header.version = kSetVersion;
  for (int t = 0; t < mesh.getMaxTiles(); ++t) {
    const dtMeshTile* tile = mesh.getTile(t);
    if (tile != nullptr && tile->header != nullptr && tile->dataSize > 0) ++header.tiles;
  }
  std::memcpy(&header.params, mesh.getParams(), sizeof(dtNavMeshParams));
  append(&header, sizeof(header));
  bytes += settings_to_bytes(settings_);
  for (int t = 0; t < mesh.getMaxTiles(); ++t) {
    const dtMeshTile* tile = mesh.getTile(t);
    if (tile == nullptr || tile->header == nullptr || tile->dataSize <= 0) continue;
    TileHeader tile_header;
    tile_header.ref = mesh.getTileRef(tile);
    tile_header.data_size = tile->dataSize;
    append(&tile_header, sizeof(tile_header));
    append(tile->data, static_cast<size_t>(tile->dataSize));
  }
  write_file_atomically(path, bytes, "navmesh");
}

}  // namespace stegnav::sim
