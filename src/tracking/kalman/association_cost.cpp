#include "scoretrack/tracking/kalman/association_cost.hpp"

#include "scoretrack/core/error.hpp"
#include "scoretrack/core/excerpt.hpp"

namespace scoretrack::tracking::kalman {
namespace {

class CentreDistance final : public AssociationCost {
 public:
  double cost(const TrackView& t, const DetectionView& d) const override {
    return (t.box.centre - d.box.centre).norm();
  }
};

class Mahalanobis final : public AssociationCost {
 public:
  double cost(const TrackView& t, const DetectionView& d) const override {
    const Eigen::Vector2d y = d.box.centre - t.box.centre;
    return y.dot(t.innovation_information * y);
  }
};

class OneMinusIou final : public AssociationCost {
 public:
  double cost(const TrackView& t, const DetectionView& d) const override {
    return 1.0 - overlap(t.box, d.box).iou();
  }
};

class OneMinusGiou final : public AssociationCost {
 public:
  double cost(const TrackView& t, const DetectionView& d) const override {
    return 1.0 - overlap(t.box, d.box).giou();
  }
};

using CostFactory = std::unique_ptr<AssociationCost> (*)();
template <typename Cost>
std::unique_ptr<AssociationCost> make() {
  return std::make_unique<Cost>();
}

constexpr std::pair<std::string_view, CostFactory> kCosts[] = {
    {"centre", &make<CentreDistance>},
    {"mahalanobis", &make<Mahalanobis>},
    {"iou", &make<OneMinusIou>},
    {"giou", &make<OneMinusGiou>},
};

}  // namespace

std::unique_ptr<AssociationCost> make_cost(std::string_view name) {
  for (const auto& [n, factory] : kCosts) {
    if (n == name) return factory();
  }
  throw ConfigError(concat("unknown association cost \"", excerpt(name), "\""));
}

std::vector<std::string> cost_names() {
  std::vector<std::string> names;
  for (const auto& [n, unused] : kCosts) names.emplace_back(n);
  return names;
}

}  // namespace scoretrack::tracking::kalman
