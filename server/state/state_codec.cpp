#include "server/state/state_codec.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <limits>

#include <zlib.h>

namespace richmap::server {
namespace {

static_assert(std::endian::native == std::endian::little, "the state format is written little-endian as in memory");

constexpr char kMagic[8] = {'R', 'I', 'C', 'H', 'M', 'A', 'P', 'S'};
// Tile coordinates beyond this are beyond max_map_radius_meters at any sane cell size.
constexpr std::int32_t kMaxTileCoordinate = 1 << 20;
constexpr std::uint32_t kMaxTrajectoryNodes = 50'000'000;

class Writer {
 public:
  template <typename T>
  void Put(T value) {
    static_assert(std::is_trivially_copyable_v<T>);
    const std::size_t at = bytes_.size();
    if (bytes_.capacity() < at + sizeof(T)) bytes_.reserve(2 * (at + sizeof(T)));
    bytes_.resize(at + sizeof(T));
    std::memcpy(bytes_.data() + at, &value, sizeof(T));
  }
  void PutPose(const Rigid2& p) {
    Put(p.x_meters);
    Put(p.y_meters);
    Put(p.theta_radians);
  }
  void PutText(const std::string& text) {
    Put(static_cast<std::uint32_t>(text.size()));
    bytes_.insert(bytes_.end(), text.begin(), text.end());
  }
  std::vector<std::uint8_t>& bytes() { return bytes_; }

 private:
  std::vector<std::uint8_t> bytes_;
};

// Reads the body; the first failure sticks and names what was being read.
class Reader {
 public:
  explicit Reader(const std::vector<std::uint8_t>& bytes) : bytes_(bytes) {}

  template <typename T>
  T Get(const char* what) {
    T value{};
    if (!Need(sizeof(T), what)) return value;
    std::memcpy(&value, bytes_.data() + at_, sizeof(T));
    at_ += sizeof(T);
    return value;
  }
  double GetFinite(const char* what, double bound) {
    const double v = Get<double>(what);
    if (ok() && !(std::isfinite(v) && std::abs(v) <= bound)) Fail(std::string(what) + " is not a finite number within " + Number(bound));
    return v;
  }
  float GetFiniteFloat(const char* what) {
    const float v = Get<float>(what);
    if (ok() && !std::isfinite(v)) Fail(std::string(what) + " is not finite");
    return v;
  }
  Rigid2 GetPose(const char* what) {
    Rigid2 p;
    p.x_meters = GetFinite(what, 1e7);
    p.y_meters = GetFinite(what, 1e7);
    p.theta_radians = GetFinite(what, 1e3);
    return p;
  }
  // A count of records of at least `record_bytes` each: never more than the bytes left hold.
  std::uint32_t GetCount(const char* what, std::size_t record_bytes) {
    const auto n = Get<std::uint32_t>(what);
    if (ok() && static_cast<std::uint64_t>(n) * record_bytes > bytes_.size() - at_) {
      Fail(std::string(what) + ": " + std::to_string(n) + " records do not fit in the " +
           std::to_string(bytes_.size() - at_) + " bytes left");
    }
    return ok() ? n : 0;
  }
  std::string GetText(const char* what) {
    const std::uint32_t n = GetCount(what, 1);
    if (!ok()) return {};
    std::string text(reinterpret_cast<const char*>(bytes_.data() + at_), n);
    at_ += n;
    return text;
  }
  void Fail(const std::string& message) {
    if (error_.empty()) error_ = message + " (at body byte " + std::to_string(at_) + ")";
  }
  bool ok() const { return error_.empty(); }
  bool at_end() const { return at_ == bytes_.size(); }
  const std::string& error() const { return error_; }

 private:
  static std::string Number(double v) {
    char buffer[32];
    std::snprintf(buffer, sizeof(buffer), "%g", v);
    return buffer;
  }
  bool Need(std::size_t n, const char* what) {
    if (!ok()) return false;
    if (bytes_.size() - at_ < n) {
      Fail(std::string("the body ends inside ") + what);
      return false;
    }
    return true;
  }
  const std::vector<std::uint8_t>& bytes_;
  std::size_t at_ = 0;
  std::string error_;
};

// Each grid: resolution, then its allocated tiles (tile x, tile y, every cell).
template <typename Cell, typename PutCell>
void PutGrid(const TiledGrid<Cell>& grid, Writer* w, PutCell put_cell) {
  w->Put(grid.resolution_meters());
  const Eigen::Vector2i min = grid.min_tile(), count = grid.tile_count();
  std::uint32_t tiles = 0;
  for (int ty = min.y(); ty < min.y() + count.y(); ++ty) {
    for (int tx = min.x(); tx < min.x() + count.x(); ++tx) tiles += grid.FindTile(tx, ty) != nullptr;
  }
  w->Put(tiles);
  for (int ty = min.y(); ty < min.y() + count.y(); ++ty) {
    for (int tx = min.x(); tx < min.x() + count.x(); ++tx) {
      const auto* tile = grid.FindTile(tx, ty);
      if (tile == nullptr) continue;
      w->Put(static_cast<std::int32_t>(tx));
      w->Put(static_cast<std::int32_t>(ty));
      for (const Cell& cell : *tile) put_cell(cell);
    }
  }
}

template <typename Cell, typename GetCell>
void GetGrid(Reader* r, const char* what, std::size_t cell_bytes, TiledGrid<Cell>* grid, GetCell get_cell) {
  const double resolution = r->Get<double>(what);
  if (r->ok() && !(std::isfinite(resolution) && resolution >= 0.005 && resolution <= 10.0)) {
    r->Fail(std::string(what) + ": cell size " + std::to_string(resolution) + " m is not within 0.005-10 m");
  }
  if (!r->ok()) return;
  *grid = TiledGrid<Cell>(resolution);
  constexpr int kCells = TiledGrid<Cell>::kTileSize * TiledGrid<Cell>::kTileSize;
  const std::uint32_t tiles = r->GetCount(what, 8 + kCells * cell_bytes);
  for (std::uint32_t i = 0; i < tiles && r->ok(); ++i) {
    const auto tx = r->Get<std::int32_t>(what), ty = r->Get<std::int32_t>(what);
    if (!r->ok()) return;
    if (std::abs(tx) > kMaxTileCoordinate || std::abs(ty) > kMaxTileCoordinate) {
      r->Fail(std::string(what) + ": tile (" + std::to_string(tx) + ", " + std::to_string(ty) + ") is beyond any map");
      return;
    }
    if (grid->FindTile(tx, ty) != nullptr) {
      r->Fail(std::string(what) + ": tile (" + std::to_string(tx) + ", " + std::to_string(ty) + ") comes twice");
      return;
    }
    auto& tile = grid->MutableTile(tx, ty);
    for (Cell& cell : tile) cell = get_cell(r);
  }
}

void PutInstance(const ObjectInstance& o, Writer* w) {
  w->Put(static_cast<std::uint8_t>(o.object_class));
  w->Put(o.position_meters.x());
  w->Put(o.position_meters.y());
  w->Put(o.extent_meters);
  w->Put(o.confidence);
  w->Put(static_cast<std::int32_t>(o.cells));
  w->Put(static_cast<std::int32_t>(o.id));
  w->Put(o.first_seen_seconds);
  w->Put(o.last_seen_seconds);
}
constexpr std::size_t kInstanceBytes = 1 + 8 * 4 + 4 + 4 + 8 * 2;

ObjectInstance GetInstance(Reader* r) {
  ObjectInstance o;
  const auto object_class = r->Get<std::uint8_t>("an object's class");
  if (r->ok() && object_class != static_cast<std::uint8_t>(ObjectClass::kGasCylinder) &&
      object_class != static_cast<std::uint8_t>(ObjectClass::kFireExtinguisher)) {
    r->Fail("an object's class " + std::to_string(object_class) + " is none of ours");
  }
  o.object_class = static_cast<ObjectClass>(object_class);
  o.position_meters.x() = r->GetFinite("an object's position", 1e7);
  o.position_meters.y() = r->GetFinite("an object's position", 1e7);
  o.extent_meters = r->GetFinite("an object's extent", 1e4);
  o.confidence = r->GetFinite("an object's confidence", 1.0);
  o.cells = r->Get<std::int32_t>("an object's cells");
  o.id = r->Get<std::int32_t>("an object's id");
  if (r->ok() && (o.id <= 0 || o.id == std::numeric_limits<std::int32_t>::max())) r->Fail("an object's id " + std::to_string(o.id) + " is not a positive id");
  o.first_seen_seconds = r->GetFinite("an object's first sighting", 1e12);
  o.last_seen_seconds = r->GetFinite("an object's last sighting", 1e12);
  return o;
}

std::uint32_t Crc(const std::uint8_t* data, std::size_t n) {
  uLong crc = crc32(0L, Z_NULL, 0);
  // zlib takes uInt lengths: feed a large payload in pieces.
  while (n > 0) {
    const uInt piece = static_cast<uInt>(std::min<std::size_t>(n, 1u << 30));
    crc = crc32(crc, data, piece);
    data += piece;
    n -= piece;
  }
  return static_cast<std::uint32_t>(crc);
}

}  // namespace

std::vector<std::uint8_t> EncodeState(const SavedState& state) {
  const SavedMap& m = state.map;
  Writer body;
  body.Put(m.version);
  body.Put(m.stamp_seconds);
  body.Put(static_cast<std::int32_t>(m.scans));
  body.PutPose(m.map_from_robot);
  body.Put(static_cast<std::uint32_t>(m.trajectory.size()));
  for (const RbpfSlam::SavedNode& node : m.trajectory) {
    body.Put(node.stamp_seconds);
    body.PutPose(node.pose);
  }
  PutGrid(m.occupancy, &body, [&](const OccupancyCell& c) {
    body.Put(c.hits);
    body.Put(c.visits);
    body.Put(c.hit_sum_x);
    body.Put(c.hit_sum_y);
  });
  PutGrid(m.temperature, &body, [&](const TemperatureCell& c) {
    body.Put(c.celsius);
    body.Put(c.count);
    body.Put(c.ring_head);
    body.Put(c.last_stamp_seconds);
    for (float v : c.recent) body.Put(v);
  });
  PutGrid(m.objects, &body, [&](const ObjectCell& c) {
    body.Put(c.observations);
    body.Put(c.hits);
    body.Put(c.object_class);
  });
  body.Put(static_cast<std::uint32_t>(m.instances.size()));
  for (const ObjectInstance& o : m.instances) PutInstance(o, &body);
  body.Put(static_cast<std::uint32_t>(m.removed.size()));
  for (const RemovedInstance& r : m.removed) {
    PutInstance(r.instance, &body);
    body.Put(r.removed_seconds);
  }
  body.PutText(state.sources.dump());

  const std::vector<std::uint8_t>& plain = body.bytes();
  uLongf packed_size = compressBound(plain.size());
  std::vector<std::uint8_t> out(kStateHeaderBytes + packed_size);
  // Level 1: a map's cells are mostly alike, and the snapshot must be quick.
  compress2(out.data() + kStateHeaderBytes, &packed_size, plain.data(), plain.size(), 1);
  out.resize(kStateHeaderBytes + packed_size);
  Writer header;
  header.bytes().insert(header.bytes().end(), kMagic, kMagic + 8);
  header.Put(kStateFormatVersion);
  header.Put(std::uint32_t{0});
  header.Put(static_cast<std::uint64_t>(packed_size));
  header.Put(static_cast<std::uint64_t>(plain.size()));
  header.Put(Crc(out.data() + kStateHeaderBytes, packed_size));
  header.Put(Crc(header.bytes().data(), header.bytes().size()));
  std::memcpy(out.data(), header.bytes().data(), kStateHeaderBytes);
  return out;
}

StatusOr<SavedState> DecodeState(const std::vector<std::uint8_t>& bytes, const std::string& name) {
  auto error = [&](const std::string& message) { return Status::Error(name + ": " + message); };
  if (bytes.size() < kStateHeaderBytes) {
    return error("not a richmap state file: " + std::to_string(bytes.size()) + " bytes, shorter than its header");
  }
  if (std::memcmp(bytes.data(), kMagic, 8) != 0) return error("not a richmap state file (no RICHMAPS magic)");
  auto at = [&](std::size_t offset, auto value) {
    std::memcpy(&value, bytes.data() + offset, sizeof(value));
    return value;
  };
  const auto header_crc = at(36, std::uint32_t{});
  if (Crc(bytes.data(), 36) != header_crc) return error("its header fails its checksum (the file is corrupt)");
  const auto format = at(8, std::uint32_t{});
  if (format != kStateFormatVersion) {
    return error("state format " + std::to_string(format) + "; this richmap reads format " +
                 std::to_string(kStateFormatVersion) + (format > kStateFormatVersion ? " (written by a newer richmap)" : ""));
  }
  const auto packed = at(16, std::uint64_t{}), plain_size = at(24, std::uint64_t{});
  const auto payload_crc = at(32, std::uint32_t{});
  if (packed != bytes.size() - kStateHeaderBytes) {
    return error("truncated or overlong: its header announces " + std::to_string(packed) + " payload bytes, the file holds " +
                 std::to_string(bytes.size() - kStateHeaderBytes));
  }
  if (Crc(bytes.data() + kStateHeaderBytes, packed) != payload_crc) {
    return error("its payload fails its checksum (the file is corrupt)");
  }
  if (plain_size > kMaxStateBodyBytes) return error("its body claims " + std::to_string(plain_size) + " bytes, beyond any map");
  std::vector<std::uint8_t> plain(plain_size);
  uLongf unpacked = plain_size;
  if (uncompress(plain.data(), &unpacked, bytes.data() + kStateHeaderBytes, packed) != Z_OK || unpacked != plain_size) {
    return error("its payload does not inflate to the " + std::to_string(plain_size) + " bytes its header announces");
  }

  Reader r(plain);
  SavedState state;
  SavedMap& m = state.map;
  m.version = r.Get<std::uint64_t>("the map version");
  m.stamp_seconds = r.GetFinite("the map's stamp", 1e12);
  m.scans = r.Get<std::int32_t>("the scan count");
  if (r.ok() && m.scans < 0) r.Fail("the scan count is negative");
  m.map_from_robot = r.GetPose("the latest pose");
  const std::uint32_t nodes = r.GetCount("the trajectory", 32);
  if (r.ok() && (nodes == 0 || nodes > kMaxTrajectoryNodes)) r.Fail("the trajectory holds " + std::to_string(nodes) + " nodes");
  m.trajectory.reserve(r.ok() ? nodes : 0);
  for (std::uint32_t i = 0; i < nodes && r.ok(); ++i) {
    RbpfSlam::SavedNode node;
    node.stamp_seconds = r.GetFinite("a trajectory node's stamp", 1e12);
    node.pose = r.GetPose("a trajectory node's pose");
    m.trajectory.push_back(node);
  }
  GetGrid(&r, "the occupancy grid", 12, &m.occupancy, [](Reader* r) {
    OccupancyCell c;
    c.hits = r->Get<std::uint16_t>("an occupancy cell");
    c.visits = r->Get<std::uint16_t>("an occupancy cell");
    c.hit_sum_x = r->GetFiniteFloat("an occupancy cell's hit sum");
    c.hit_sum_y = r->GetFiniteFloat("an occupancy cell's hit sum");
    if (r->ok() && c.hits > c.visits) r->Fail("an occupancy cell has more hits than visits");
    return c;
  });
  GetGrid(&r, "the temperature layer", 4 + 2 + 1 + 8 + 4 * TemperatureCell::kMaxLastN, &m.temperature, [](Reader* r) {
    TemperatureCell c;
    c.celsius = r->GetFiniteFloat("a temperature cell");
    c.count = r->Get<std::uint16_t>("a temperature cell");
    c.ring_head = r->Get<std::uint8_t>("a temperature cell");
    c.last_stamp_seconds = r->GetFinite("a temperature cell's stamp", 1e12);
    for (float& v : c.recent) v = r->GetFiniteFloat("a temperature cell's recent value");
    if (r->ok() && c.ring_head >= TemperatureCell::kMaxLastN) r->Fail("a temperature cell's ring position is out of its ring");
    return c;
  });
  GetGrid(&r, "the object layer", 9, &m.objects, [](Reader* r) {
    ObjectCell c;
    c.observations = r->GetFiniteFloat("an object cell");
    c.hits = r->GetFiniteFloat("an object cell");
    c.object_class = r->Get<std::uint8_t>("an object cell");
    if (r->ok() && !(c.hits >= 0.0f && c.observations >= c.hits && c.object_class <= 2)) {
      r->Fail("an object cell is not a probability of one of our classes");
    }
    return c;
  });
  if (r.ok() && (m.temperature.resolution_meters() != m.occupancy.resolution_meters() ||
                 m.objects.resolution_meters() != m.occupancy.resolution_meters())) {
    r.Fail("the layers' cells differ in size from the occupancy grid's");
  }
  const std::uint32_t instances = r.GetCount("the objects", kInstanceBytes);
  for (std::uint32_t i = 0; i < instances && r.ok(); ++i) m.instances.push_back(GetInstance(&r));
  const std::uint32_t removed = r.GetCount("the removed objects", kInstanceBytes + 8);
  for (std::uint32_t i = 0; i < removed && r.ok(); ++i) {
    RemovedInstance gone;
    gone.instance = GetInstance(&r);
    gone.removed_seconds = r.GetFinite("an object's removal time", 1e12);
    m.removed.push_back(gone);
  }
  const std::string sources = r.GetText("the sources' state");
  if (r.ok()) {
    state.sources = nlohmann::json::parse(sources, nullptr, /*allow_exceptions=*/false);
    if (!state.sources.is_object()) r.Fail("the sources' state is not a JSON object");
  }
  if (r.ok() && !r.at_end()) r.Fail("bytes follow the end of the state");
  if (!r.ok()) return error(r.error());
  return state;
}

}  // namespace richmap::server
