#pragma once
// A uniform hash grid over 3-D points for k-nearest-neighbour queries: cells are searched in growing
// shells around the query until no unsearched cell can hold a closer point than the k-th found.
#include <Eigen/Core>
#include <cstdint>
#include <unordered_map>
#include <vector>

namespace scoretrack::persist {

class SpatialHashGrid {
 public:
  explicit SpatialHashGrid(double cell_size);

  // Ids must be unique; moving an id to a new position is update().
  void insert(std::uint32_t id, const Eigen::Vector3d& position);
  void update(std::uint32_t id, const Eigen::Vector3d& position);
  void erase(std::uint32_t id);
  std::size_t size() const { return positions_.size(); }

  // The up to k ids nearest to query, nearest first; ties in distance are broken by the smaller id.
  std::vector<std::uint32_t> k_nearest(const Eigen::Vector3d& query, std::size_t k) const;

  // Every id within radius of query (distance <= radius), nearest first, ties by the smaller id.
  std::vector<std::uint32_t> within(const Eigen::Vector3d& query, double radius) const;

 private:
  struct CellKey {
    std::int64_t x, y, z;
    bool operator==(const CellKey&) const = default;
  };
  struct CellHash {
    std::size_t operator()(const CellKey& c) const;
  };
  CellKey cell_of(const Eigen::Vector3d& p) const;
  void remove_from_cell(std::uint32_t id, const CellKey& key);

  struct Entry {
    std::uint32_t id;
    Eigen::Vector3d position;
  };

  double cell_size_;
  std::unordered_map<CellKey, std::vector<Entry>, CellHash> cells_;
  std::unordered_map<std::uint32_t, Eigen::Vector3d> positions_;
};

// The same query by a linear scan over (id, position) pairs: the reference for tests and the benchmark.
std::vector<std::uint32_t> brute_force_k_nearest(
    const std::vector<std::pair<std::uint32_t, Eigen::Vector3d>>& points, const Eigen::Vector3d& query,
    std::size_t k);
std::vector<std::uint32_t> brute_force_within(
    const std::vector<std::pair<std::uint32_t, Eigen::Vector3d>>& points, const Eigen::Vector3d& query,
    double radius);

}  // namespace scoretrack::persist
