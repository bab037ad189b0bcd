#include "scoretrack/sim/model_params.hpp"

#include <algorithm>

namespace scoretrack::sim {

std::optional<Difficulty> parse_difficulty(std::string_view name) {
  if (name == "easy") return Difficulty::easy;
  if (name == "nuscenes") return Difficulty::nuscenes;
  if (name == "hard") return Difficulty::hard;
  return std::nullopt;
}

SizeModel category_size(Category c) {
  switch (c) {
    case Category::car:
      return {{1.95, 4.62, 1.73}, {0.15, 0.45, 0.20}};
    case Category::truck:
      return {{2.52, 6.90, 2.85}, {0.30, 1.80, 0.50}};
    case Category::bus_rigid:
      return {{2.95, 11.20, 3.45}, {0.20, 1.20, 0.25}};
    case Category::bus_bendy:
      return {{2.95, 17.50, 3.30}, {0.10, 0.80, 0.20}};
    case Category::trailer:
      return {{2.90, 12.30, 3.90}, {0.30, 2.50, 0.40}};
    case Category::construction:
      return {{2.80, 6.40, 3.20}, {0.50, 1.50, 0.60}};
    case Category::emergency_ambulance:
      return {{2.30, 6.00, 2.60}, {0.15, 0.40, 0.20}};
    case Category::emergency_police:
      return {{2.00, 5.00, 1.80}, {0.10, 0.30, 0.15}};
    case Category::pedestrian_adult:
      return {{0.67, 0.73, 1.77}, {0.10, 0.15, 0.10}};
    case Category::pedestrian_child:
      return {{0.50, 0.50, 1.30}, {0.08, 0.08, 0.15}};
    case Category::pedestrian_construction_worker:
    case Category::pedestrian_police_officer:
      return {{0.70, 0.75, 1.80}, {0.10, 0.15, 0.10}};
    case Category::pedestrian_stroller:
      return {{0.60, 0.95, 1.10}, {0.08, 0.10, 0.10}};
    case Category::pedestrian_wheelchair:
      return {{0.70, 1.05, 1.30}, {0.08, 0.10, 0.10}};
    case Category::pedestrian_personal_mobility:
      return {{0.60, 1.20, 1.65}, {0.10, 0.15, 0.10}};
    case Category::motorcycle:
      return {{0.77, 2.11, 1.47}, {0.10, 0.20, 0.15}};
    case Category::bicycle:
      return {{0.60, 1.70, 1.28}, {0.10, 0.15, 0.15}};
    case Category::trafficcone:
      return {{0.41, 0.41, 1.07}, {0.08, 0.08, 0.20}};
    case Category::barrier:
      return {{2.50, 0.50, 0.98}, {0.30, 0.10, 0.10}};
    case Category::bicycle_rack:
      return {{1.80, 5.00, 1.20}, {0.30, 1.20, 0.15}};
    case Category::pushable_pullable:
      return {{0.60, 0.70, 1.10}, {0.15, 0.15, 0.15}};
    case Category::debris:
      return {{0.80, 0.80, 0.30}, {0.30, 0.30, 0.10}};
    case Category::animal:
      return {{0.40, 0.80, 0.60}, {0.10, 0.20, 0.15}};
  }
  return {{1, 1, 1}, {0, 0, 0}};
}

DetectorView detector_view(Category c) {
  if (const auto cls = category_info(c).detection_class) return {cls, 1.0};
  switch (c) {
    case Category::emergency_police:
      return {ObjectClass::car, 0.9};
    case Category::emergency_ambulance:
      return {ObjectClass::truck, 0.7};
    case Category::pedestrian_stroller:
    case Category::pedestrian_wheelchair:
    case Category::pedestrian_personal_mobility:
      return {ObjectClass::pedestrian, 0.6};
    case Category::pushable_pullable:
      return {ObjectClass::traffic_cone, 0.15};
    case Category::animal:
      return {ObjectClass::pedestrian, 0.1};
    default:
      return {std::nullopt, 0.0};
  }
}

std::size_t centerpoint_head(ObjectClass c) {
  switch (c) {
    case ObjectClass::car:
      return 0;
    case ObjectClass::truck:
    case ObjectClass::construction_vehicle:
      return 1;
    case ObjectClass::bus:
    case ObjectClass::trailer:
      return 2;
    case ObjectClass::barrier:
      return 3;
    case ObjectClass::motorcycle:
    case ObjectClass::bicycle:
      return 4;
    case ObjectClass::pedestrian:
    case ObjectClass::traffic_cone:
      return 5;
  }
  return 0;
}

namespace {

DetectorParams nuscenes_detector() {
  DetectorParams d;
  using C = ObjectClass;
  auto& p = d.per_class;
  // max_recall, range50, range_width, centre s0, s/m, yaw s0, s/m, flip, score offset, confusion, into, fp
  // weight
  p[class_index(C::car)] = {0.975, 70, 10, 0.055, 0.0033, 0.03, 0.002, 0.02, 0.4, 0.03, C::truck, 1.0};
  p[class_index(C::truck)] = {0.90, 65, 10, 0.12, 0.0048, 0.04, 0.002, 0.03, 0.0, 0.08, C::car, 0.7};
  p[class_index(C::construction_vehicle)] = {0.65,  55,   10,   0.25, 0.008,    0.06,
                                             0.003, 0.05, -0.5, 0.12, C::truck, 0.3};
  p[class_index(C::bus)] = {0.95, 70, 10, 0.125, 0.004, 0.03, 0.002, 0.02, 0.2, 0.05, C::truck, 0.5};
  p[class_index(C::trailer)] = {0.80, 55, 10, 0.21, 0.006, 0.06, 0.003, 0.05, -0.4, 0.08, C::truck, 0.5};
  p[class_index(C::barrier)] = {0.88, 50, 8, 0.06, 0.004, 0.08, 0.002, 0.15, 0.0, 0.0, std::nullopt, 1.0};
  p[class_index(C::motorcycle)] = {0.90, 55, 8, 0.056, 0.0035, 0.10, 0.003, 0.05, 0.0, 0.06, C::bicycle, 0.5};
  p[class_index(C::bicycle)] = {0.85,  50,   8,    0.044, 0.00275,       0.10,
                                0.003, 0.05, -0.2, 0.08,  C::motorcycle, 0.5};
  p[class_index(C::pedestrian)] = {0.96,  55,   8,   0.045, 0.0026,       0.35,
                                   0.005, 0.10, 0.2, 0.0,   std::nullopt, 0.6};
  p[class_index(C::traffic_cone)] = {0.88, 45, 8, 0.054, 0.0036, 1.50, 0.0, 0.0, 0.0, 0.0, std::nullopt, 0.4};
  return d;
}

}  // namespace

ModelParams model_params(Difficulty difficulty) {
  ModelParams m;
  m.detector = nuscenes_detector();
  auto& w = m.world;
  auto& d = m.detector;
  switch (difficulty) {
    case Difficulty::nuscenes:
      break;
    case Difficulty::easy:
      w.density = 0.8;
      w.structure_occlusion_probability *= 0.6;
      for (auto& c : d.per_class) {
        c.max_recall = c.max_recall + (1.0 - c.max_recall) * 0.5;
        c.range50 += 10.0;
        c.confusion_probability *= 0.5;
        c.flip_probability *= 0.5;
      }
      d.noise_scale = 0.6;
      d.burst_enter *= 0.5;
      d.duplicate_probability *= 0.5;
      d.double_label_probability *= 0.5;
      d.false_positives_per_head *= 0.3;
      d.confident_false_positives *= 0.4;
      d.phantoms_per_scene *= 0.5;
      break;
    case Difficulty::hard:
      w.density = 1.3;
      w.structure_occlusion_probability = std::min(1.0, w.structure_occlusion_probability * 1.4);
      for (auto& c : d.per_class) {
        c.max_recall *= 0.9;
        c.range50 -= 8.0;
        c.confusion_probability *= 2.0;
        c.flip_probability *= 2.0;
      }
      d.noise_scale = 1.5;
      d.burst_enter *= 2.0;
      d.duplicate_probability *= 2.0;
      d.double_label_probability *= 2.0;
      d.false_positives_per_head *= 1.5;
      d.confident_false_positives *= 2.0;
      d.phantoms_per_scene *= 2.0;
      break;
  }
  return m;
}

}  // namespace scoretrack::sim
