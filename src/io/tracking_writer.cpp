#include "scoretrack/io/tracking_writer.hpp"

namespace scoretrack::io {

TrackingWriter::TrackingWriter(const std::filesystem::path& target)
    : file_(target), json_([this](std::string& block) { file_.submit(block); }) {
  json_.raw("{\"results\": {");
}

void TrackingWriter::begin_sample(std::string_view token) {
  if (!first_sample_) json_.raw(", ");
  first_sample_ = false;
  first_box_ = true;
  token_ = token;
  json_.string(token).raw(": [");
}

void TrackingWriter::box(const Box& b, std::string_view tracking_id) {
  if (!first_box_) json_.raw(", ");
  first_box_ = false;
  // Field order and separators as CBMOT's json.dump, so files diff cleanly against the reference.
  json_.raw("{\"sample_token\": ").string(token_);
  json_.raw(", \"translation\": [").number(b.translation[0]).raw(", ").number(b.translation[1]).raw(", ")
      .number(b.translation[2]);
  json_.raw("], \"size\": [").number(b.size[0]).raw(", ").number(b.size[1]).raw(", ").number(b.size[2]);
  json_.raw("], \"rotation\": [").number(b.rotation[0]).raw(", ").number(b.rotation[1]).raw(", ")
      .number(b.rotation[2]).raw(", ").number(b.rotation[3]);
  json_.raw("], \"velocity\": [").number(b.velocity[0]).raw(", ").number(b.velocity[1]);
  json_.raw("], \"tracking_id\": ").string(tracking_id);
  json_.raw(", \"tracking_name\": \"").raw(class_name(b.name)).raw("\", \"tracking_score\": ").number(b.score);
  json_.raw('}');
}

void TrackingWriter::end_sample() { json_.raw(']'); }

void TrackingWriter::finish(std::string_view meta_json) {
  json_.raw("}, \"meta\": ").raw(meta_json).raw("}\n");
  json_.flush();
  file_.finish();
}

}  // namespace scoretrack::io
