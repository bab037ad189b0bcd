#include "scoretrack/eval/cbmot_ground_truth.hpp"

#include <array>
#include <optional>

#include "scoretrack/core/error.hpp"
#include "scoretrack/core/excerpt.hpp"
#include "scoretrack/eval/table_stream.hpp"

namespace scoretrack::eval {
namespace {

template <typename Fn>
void for_each_cbmot_record(const std::filesystem::path& path, Fn&& fn) {
  TableStream ts(path);
  ts.for_each([&](simdjson::ondemand::object& o, std::size_t i) {
    RecordReader r(o, ts.path(), i);
    fn(r);
  });
}

}  // namespace

std::optional<ObjectClass> cbmot_training_class(std::string_view category) {
  constexpr std::array<std::pair<std::string_view, ObjectClass>, 7> kNames{
      {{"bicycle", ObjectClass::bicycle},
       {"bus", ObjectClass::bus},
       {"car", ObjectClass::car},
       {"motorcycle", ObjectClass::motorcycle},
       {"pedestrian", ObjectClass::pedestrian},
       {"trailer", ObjectClass::trailer},
       {"truck", ObjectClass::truck}}};
  for (const auto& [name, cls] : kNames) {
    if (category.find(name) != std::string_view::npos) return cls;
  }
  return std::nullopt;
}

std::unordered_map<std::string, std::vector<CbmotGtBox>> load_cbmot_training_ground_truth(
    const std::filesystem::path& dataroot, const std::string& version,
    const std::vector<std::string>& sample_tokens) {
  const std::filesystem::path dir = dataroot / version;
  if (!std::filesystem::is_directory(dir))
    throw InputError(dir.string(), "", "database version folder does not exist");
  const auto table = [&](const char* name) { return dir / (std::string(name) + ".json"); };
  std::unordered_map<std::string, std::vector<CbmotGtBox>> out;
  for (const auto& t : sample_tokens) out[t];
  std::unordered_map<std::string, std::optional<ObjectClass>> category_class;
  for_each_cbmot_record(table("category"), [&](RecordReader& r) {
    const std::string token(r.string("token"));
    category_class[token] = cbmot_training_class(r.string("name"));
  });
  std::unordered_map<std::string, std::optional<ObjectClass>> instance_class;
  for_each_cbmot_record(table("instance"), [&](RecordReader& r) {
    const std::string token(r.string("token"));
    const std::string cat(r.string("category_token"));
    const auto it = category_class.find(cat);
    if (it == category_class.end()) r.fail("category_token", "unknown category " + excerpt(cat));
    instance_class[token] = it->second;
  });
  std::string sample;
  for_each_cbmot_record(table("sample_annotation"), [&](RecordReader& r) {
    sample.assign(r.string("sample_token"));
    const auto s = out.find(sample);
    if (s == out.end()) return;
    const std::string instance(r.string("instance_token"));
    const auto it = instance_class.find(instance);
    if (it == instance_class.end()) r.fail("instance_token", "unknown instance " + excerpt(instance));
    if (!it->second) return;
    const auto t = r.numbers<3>("translation");
    s->second.push_back({t[0], t[1], *it->second});
  });
  return out;
}

}  // namespace scoretrack::eval
