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
      // Each field is optional here, so one missing field does not end the run.
      const auto attempt = [](auto&& f) {
        try {
          f();
        } catch (const scoretrack::InputError&) {
        }
      };
      attempt([&] { r.string("token"); });
      attempt([&] { r.integer("timestamp"); });
      attempt([&] { r.boolean("is_key_frame"); });
      attempt([&] { r.numbers<3>("translation"); });
      attempt([&] { r.numbers<4>("rotation"); });
    });
  });
  return 0;
}
