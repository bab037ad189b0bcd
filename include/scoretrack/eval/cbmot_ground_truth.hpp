#pragma once
// The ground truth CBMOT's main.py builds for its training pairs (save_first_frame, --Lidar_traindata):
// each sample's annotations in sample_annotation table order, named by main.py's name_extraction (the
// first of bicycle, bus, car, motorcycle, pedestrian, trailer, truck contained in the category name, so
// static_object.bicycle_rack counts as a bicycle and human.pedestrian.stroller as a pedestrian; the devkit's
// evaluation classes differ), the others dropped.
#include <filesystem>
#include <string>
#include <unordered_map>
#include <vector>

#include "scoretrack/core/classes.hpp"

namespace scoretrack::eval {

struct CbmotGtBox {
  double x = 0, y = 0;  // translation[:2]
  ObjectClass cls = ObjectClass::car;
};

// CBMOT's class of a category name, or nullopt when main.py drops the annotation.
std::optional<ObjectClass> cbmot_training_class(std::string_view category);

// DATAROOT/VERSION/{category,instance,sample_annotation}.json, for the samples in `sample_tokens` only
// (each gets an entry, empty when it has no annotation). InputError naming the table and record.
std::unordered_map<std::string, std::vector<CbmotGtBox>> load_cbmot_training_ground_truth(
    const std::filesystem::path& dataroot, const std::string& version,
    const std::vector<std::string>& sample_tokens);

}  // namespace scoretrack::eval
