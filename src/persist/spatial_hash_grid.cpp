#include "scoretrack/persist/spatial_hash_grid.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <queue>
#include <stdexcept>
#include <utility>

namespace scoretrack::persist {
namespace {

using Candidate = std::pair<double, std::uint32_t>;  // squared distance, id: compared lexicographically

// Keeps the k best candidates; top() is the worst of them.
class BestK {
 public:
  explicit BestK(std::size_t k) : k_(k) {}
  void offer(double d2, std::uint32_t id) {
    const Candidate c{d2, id};
    if (heap_.size() < k_) {
      heap_.push(c);
    } else if (c < heap_.top()) {
      heap_.pop();
      heap_.push(c);
    }
  }
  bool full() const { return heap_.size() == k_; }
  double worst_d2() const { return heap_.top().first; }
  std::vector<std::uint32_t> sorted_ids() {
    std::vector<std::uint32_t> ids(heap_.size());
    for (std::size_t i = ids.size(); i-- > 0;) {
      ids[i] = heap_.top().second;
      heap_.pop();
    }
    return ids;
  }

 private:
  std::size_t k_;
  std::priority_queue<Candidate> heap_;
};

}  // namespace

SpatialHashGrid::SpatialHashGrid(double cell_size) : cell_size_(cell_size) {
  if (!(cell_size > 0.0) || !std::isfinite(cell_size))
    throw std::invalid_argument("grid cell size must be > 0");
}

std::size_t SpatialHashGrid::CellHash::operator()(const CellKey& c) const {
  const auto ux = static_cast<std::uint64_t>(c.x), uy = static_cast<std::uint64_t>(c.y),
             uz = static_cast<std::uint64_t>(c.z);
  std::uint64_t h = ux * 0x9E3779B97F4A7C15ull;
  h ^= uy * 0xC2B2AE3D27D4EB4Full + (h << 6) + (h >> 2);
  h ^= uz * 0x165667B19E3779F9ull + (h << 6) + (h >> 2);
  return static_cast<std::size_t>(h);
}

SpatialHashGrid::CellKey SpatialHashGrid::cell_of(const Eigen::Vector3d& p) const {
  // Clamped so that absurd coordinates cannot overflow the integer cast.
  const auto axis = [&](double v) {
    return static_cast<std::int64_t>(std::clamp(std::floor(v / cell_size_), -1e15, 1e15));
  };
  return {axis(p.x()), axis(p.y()), axis(p.z())};
}

void SpatialHashGrid::insert(std::uint32_t id, const Eigen::Vector3d& position) {
  if (!positions_.emplace(id, position).second) throw std::invalid_argument("grid id inserted twice");
  cells_[cell_of(position)].push_back({id, position});
}

void SpatialHashGrid::remove_from_cell(std::uint32_t id, const CellKey& key) {
  const auto it = cells_.find(key);
  if (it == cells_.end()) return;
  auto& entries = it->second;
  entries.erase(std::remove_if(entries.begin(), entries.end(), [&](const Entry& e) { return e.id == id; }),
                entries.end());
  if (entries.empty()) cells_.erase(it);
}

void SpatialHashGrid::update(std::uint32_t id, const Eigen::Vector3d& position) {
  const auto it = positions_.find(id);
  if (it == positions_.end()) throw std::invalid_argument("grid id not present");
  remove_from_cell(id, cell_of(it->second));
  it->second = position;
  cells_[cell_of(position)].push_back({id, position});
}

void SpatialHashGrid::erase(std::uint32_t id) {
  const auto it = positions_.find(id);
  if (it == positions_.end()) throw std::invalid_argument("grid id not present");
  remove_from_cell(id, cell_of(it->second));
  positions_.erase(it);
}

std::vector<std::uint32_t> SpatialHashGrid::within(const Eigen::Vector3d& query, double radius) const {
  std::vector<Candidate> found;
  const double r2 = radius * radius;
  const auto visit = [&](const std::vector<Entry>& entries) {
    for (const auto& e : entries) {
      const double d2 = (e.position - query).squaredNorm();
      if (d2 <= r2) found.emplace_back(d2, e.id);
    }
  };
  // The cells the ball touches (with a margin for rounding); when they outnumber the occupied cells, the
  // occupied cells are scanned instead.
  const double reach = radius * (1.0 + 1e-9) + 1e-9;
  const CellKey lo = cell_of(query - Eigen::Vector3d::Constant(reach));
  const CellKey hi = cell_of(query + Eigen::Vector3d::Constant(reach));
  const double span = static_cast<double>(hi.x - lo.x + 1) * static_cast<double>(hi.y - lo.y + 1) *
                      static_cast<double>(hi.z - lo.z + 1);
  if (span > static_cast<double>(cells_.size())) {
    for (const auto& [key, entries] : cells_) visit(entries);
  } else {
    for (std::int64_t x = lo.x; x <= hi.x; ++x)
      for (std::int64_t y = lo.y; y <= hi.y; ++y)
        for (std::int64_t z = lo.z; z <= hi.z; ++z)
          if (const auto it = cells_.find({x, y, z}); it != cells_.end()) visit(it->second);
  }
  std::sort(found.begin(), found.end());
  std::vector<std::uint32_t> ids(found.size());
  for (std::size_t i = 0; i < found.size(); ++i) ids[i] = found[i].second;
  return ids;
}

std::vector<std::uint32_t> SpatialHashGrid::k_nearest(const Eigen::Vector3d& query, std::size_t k) const {
  if (k == 0 || positions_.empty()) return {};
  BestK best(std::min(k, positions_.size()));
  std::size_t visited = 0;
  const auto visit = [&](const std::vector<Entry>& entries) {
    for (const auto& e : entries) best.offer((e.position - query).squaredNorm(), e.id);
    visited += entries.size();
  };
  const CellKey q = cell_of(query);
  for (std::int64_t r = 0;; ++r) {
    // Once a shell has more cells than the grid has occupied ones, scanning the occupied cells is cheaper.
    const std::int64_t side = 2 * r + 1;
    const std::int64_t shell_cells = r == 0 ? 1 : side * side * side - (side - 2) * (side - 2) * (side - 2);
    if (shell_cells > static_cast<std::int64_t>(cells_.size())) {
      for (const auto& [key, entries] : cells_) {
        const std::int64_t cheb =
            std::max({std::abs(key.x - q.x), std::abs(key.y - q.y), std::abs(key.z - q.z)});
        if (cheb >= r) visit(entries);
      }
      break;
    }
    for (std::int64_t dx = -r; dx <= r; ++dx) {
      for (std::int64_t dy = -r; dy <= r; ++dy) {
        const bool edge_xy = std::abs(dx) == r || std::abs(dy) == r;
        for (std::int64_t dz = -r; dz <= r; dz += (edge_xy ? 1 : 2 * r)) {
          const auto it = cells_.find({q.x + dx, q.y + dy, q.z + dz});
          if (it != cells_.end()) visit(it->second);
          if (r == 0) break;
        }
      }
    }
    if (visited == positions_.size()) break;
    if (best.full()) {
      // Distance from the query to the outside of the searched cube of cells.
      const auto gap = [&](double v, std::int64_t c) {
        const double lo = v - static_cast<double>(c - r) * cell_size_;
        const double hi = static_cast<double>(c + r + 1) * cell_size_ - v;
        return std::min(lo, hi);
      };
      const double bound = std::min({gap(query.x(), q.x), gap(query.y(), q.y), gap(query.z(), q.z)});
      if (bound > 0.0 && best.worst_d2() < bound * bound) break;
    }
  }
  return best.sorted_ids();
}

std::vector<std::uint32_t> brute_force_k_nearest(
    const std::vector<std::pair<std::uint32_t, Eigen::Vector3d>>& points, const Eigen::Vector3d& query,
    std::size_t k) {
  std::vector<Candidate> all;
  all.reserve(points.size());
  for (const auto& [id, p] : points) all.emplace_back((p - query).squaredNorm(), id);
  const std::size_t n = std::min(k, all.size());
  std::partial_sort(all.begin(), all.begin() + static_cast<std::ptrdiff_t>(n), all.end());
  std::vector<std::uint32_t> ids(n);
  for (std::size_t i = 0; i < n; ++i) ids[i] = all[i].second;
  return ids;
}

std::vector<std::uint32_t> brute_force_within(
    const std::vector<std::pair<std::uint32_t, Eigen::Vector3d>>& points, const Eigen::Vector3d& query,
    double radius) {
  std::vector<Candidate> found;
  for (const auto& [id, p] : points)
    if ((p - query).squaredNorm() <= radius * radius) found.emplace_back((p - query).squaredNorm(), id);
  std::sort(found.begin(), found.end());
  std::vector<std::uint32_t> ids(found.size());
  for (std::size_t i = 0; i < found.size(); ++i) ids[i] = found[i].second;
  return ids;
}

}  // namespace scoretrack::persist
