#pragma once
// The nuScenes v1.0 vocabularies the simulator writes: the 23 categories, 8 attributes, 4 visibility
// bins and 12 sensors, plus the category -> detection class mapping of the devkit (formats.md section 6).
#include <array>
#include <cstdint>
#include <optional>
#include <string_view>

#include "scoretrack/core/classes.hpp"

namespace scoretrack::sim {

enum class Category : std::uint8_t {
  animal,
  pedestrian_adult,
  pedestrian_child,
  pedestrian_construction_worker,
  pedestrian_personal_mobility,
  pedestrian_police_officer,
  pedestrian_stroller,
  pedestrian_wheelchair,
  barrier,
  debris,
  pushable_pullable,
  trafficcone,
  bicycle_rack,
  bicycle,
  bus_bendy,
  bus_rigid,
  car,
  construction,
  emergency_ambulance,
  emergency_police,
  motorcycle,
  trailer,
  truck,
};
inline constexpr std::size_t kNumCategories = 23;

struct CategoryInfo {
  std::string_view name;
  std::string_view description;
  std::optional<ObjectClass> detection_class;  // devkit category_to_detection_name
};

inline constexpr std::array<CategoryInfo, kNumCategories> kCategories = {{
    {"animal", "All animals, e.g. cats, rats, dogs, deer, birds.", std::nullopt},
    {"human.pedestrian.adult", "Adult subcategory.", ObjectClass::pedestrian},
    {"human.pedestrian.child", "Child subcategory.", ObjectClass::pedestrian},
    {"human.pedestrian.construction_worker", "Construction worker.", ObjectClass::pedestrian},
    {"human.pedestrian.personal_mobility", "A small electric or self-propelled vehicle.", std::nullopt},
    {"human.pedestrian.police_officer", "Police officer.", ObjectClass::pedestrian},
    {"human.pedestrian.stroller", "Strollers.", std::nullopt},
    {"human.pedestrian.wheelchair", "Wheelchairs.", std::nullopt},
    {"movable_object.barrier", "Temporary road barrier placed in the scene.", ObjectClass::barrier},
    {"movable_object.debris", "Movable object that is left on the driveable surface.", std::nullopt},
    {"movable_object.pushable_pullable", "Objects that a pedestrian may push or pull.", std::nullopt},
    {"movable_object.trafficcone", "All types of traffic cone.", ObjectClass::traffic_cone},
    {"static_object.bicycle_rack", "Area or device intended to park or secure the bicycles.", std::nullopt},
    {"vehicle.bicycle", "Human or electric powered 2-wheeled vehicle.", ObjectClass::bicycle},
    {"vehicle.bus.bendy", "Bendy bus subcategory.", ObjectClass::bus},
    {"vehicle.bus.rigid", "Rigid bus subcategory.", ObjectClass::bus},
    {"vehicle.car", "Vehicle designed primarily for personal use.", ObjectClass::car},
    {"vehicle.construction", "Vehicles primarily designed for construction.",
     ObjectClass::construction_vehicle},
    {"vehicle.emergency.ambulance", "All types of ambulances.", std::nullopt},
    {"vehicle.emergency.police", "All types of police vehicles.", std::nullopt},
    {"vehicle.motorcycle", "Gasoline or electric powered 2-wheeled vehicle.", ObjectClass::motorcycle},
    {"vehicle.trailer", "Any vehicle trailer.", ObjectClass::trailer},
    {"vehicle.truck", "Vehicles primarily designed to haul cargo.", ObjectClass::truck},
}};

constexpr const CategoryInfo& category_info(Category c) {
  return kCategories[static_cast<std::size_t>(c)];
}

enum class Attribute : std::uint8_t {
  none,  // no attribute token (barriers, cones, racks, debris, animals)
  vehicle_moving,
  vehicle_stopped,
  vehicle_parked,
  cycle_with_rider,
  cycle_without_rider,
  pedestrian_sitting_lying_down,
  pedestrian_standing,
  pedestrian_moving,
};
inline constexpr std::size_t kNumAttributes = 8;  // without `none`

struct AttributeInfo {
  std::string_view name;
  std::string_view description;
};
// Indexed by Attribute - 1.
inline constexpr std::array<AttributeInfo, kNumAttributes> kAttributes = {{
    {"vehicle.moving", "Vehicle is moving."},
    {"vehicle.stopped", "Vehicle, with a driver, is stationary (e.g. at a light)."},
    {"vehicle.parked", "Vehicle is stationary, usually for a long time, with no immediate intent to move."},
    {"cycle.with_rider", "There is someone riding the bicycle or motorcycle."},
    {"cycle.without_rider", "There is nobody riding the bicycle or motorcycle."},
    {"pedestrian.sitting_lying_down", "The human is sitting or lying down."},
    {"pedestrian.standing", "The human is standing."},
    {"pedestrian.moving", "The human is moving."},
}};

constexpr std::string_view attribute_name(Attribute a) {
  return a == Attribute::none ? std::string_view{} : kAttributes[static_cast<std::size_t>(a) - 1].name;
}

// Visibility bins of the devkit: tokens "1".."4" (fraction of the object visible in the cameras).
struct VisibilityInfo {
  std::string_view token;
  std::string_view level;
  std::string_view description;
};
inline constexpr std::array<VisibilityInfo, 4> kVisibilities = {{
    {"1", "v0-40", "visibility of whole object is between 0 and 40%"},
    {"2", "v40-60", "visibility of whole object is between 40 and 60%"},
    {"3", "v60-80", "visibility of whole object is between 60 and 80%"},
    {"4", "v80-100", "visibility of whole object is between 80 and 100%"},
}};

struct SensorInfo {
  std::string_view channel;
  std::string_view modality;
};
inline constexpr std::array<SensorInfo, 12> kSensors = {{
    {"CAM_FRONT", "camera"},
    {"CAM_FRONT_RIGHT", "camera"},
    {"CAM_BACK_RIGHT", "camera"},
    {"CAM_BACK", "camera"},
    {"CAM_BACK_LEFT", "camera"},
    {"CAM_FRONT_LEFT", "camera"},
    {"LIDAR_TOP", "lidar"},
    {"RADAR_FRONT", "radar"},
    {"RADAR_FRONT_LEFT", "radar"},
    {"RADAR_FRONT_RIGHT", "radar"},
    {"RADAR_BACK_LEFT", "radar"},
    {"RADAR_BACK_RIGHT", "radar"},
}};
inline constexpr std::size_t kLidarTopSensor = 6;

// The four maps of nuScenes (semantic prior masks).
inline constexpr std::array<std::string_view, 4> kLocations = {
    "singapore-onenorth", "singapore-hollandvillage", "singapore-queenstown", "boston-seaport"};

}  // namespace scoretrack::sim
