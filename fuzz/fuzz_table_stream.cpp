// TableStream alone: record cutting across batches and typed field access on one table.
#include <cstdint>

#include "fuzz_support.hpp"
#include "scoretrack/eval/table_stream.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static scoretrack::fuzz::MemFile file;
  const auto path = file.hold({reinterpret_cast<const char*>(data), size});
  scoretrack::fuzz::expect_only_library_errors([&] {
    // Tiny batches: every record boundary is a batch boundary somewhere.
    scoretrack::eval::TableStream stream(path, 1 + size % 97);
    stream.for_each([&](simdjson::ondemand::object& obj, std::size_t index) {
      scoretrack::eval::RecordReader r(obj, path, index);
      // Each field is optional here. A lookup that fails for any other reason than a missing key leaves
      // simdjson's iterator unusable, so the record stops there, as the library's loaders stop (they
      // throw on the first failed field).
      const auto present = [&](std::string_view key) {
        const auto error = obj.find_field_unordered(key).error();
        if (error == simdjson::NO_SUCH_FIELD) return false;
        if (error) throw scoretrack::InputError(path.string(), "record", simdjson::error_message(error));
        return true;
      };
      if (present("token")) r.string("token");
      if (present("timestamp")) r.integer("timestamp");
      if (present("is_key_frame")) r.boolean("is_key_frame");
      if (present("translation")) r.numbers<3>("translation");
      if (present("rotation")) r.numbers<4>("rotation");
    });
  });
  return 0;
}
