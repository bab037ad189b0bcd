// The floor `track` is measured against (scripts/bench_track_vs_cbmot.sh): simdjson's own parse of a
// detection file (the whole file into one DOM, every number read) plus writing a given number of bytes
// to a file as `track` writes its output (1 MB blocks, fsync). Prints the seconds of each part.
//   bench_parse_write_floor INPUT.json OUTPUT_BYTES OUTPUT_FILE
#include <fcntl.h>
#include <simdjson.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// Every number of the document, summed so that the compiler cannot drop the reads.
double sum_numbers(simdjson::dom::element e) {
  switch (e.type()) {
    case simdjson::dom::element_type::ARRAY: {
      double s = 0;
      for (auto child : e.get_array()) s += sum_numbers(child);
      return s;
    }
    case simdjson::dom::element_type::OBJECT: {
      double s = 0;
      for (auto field : e.get_object()) s += sum_numbers(field.value);
      return s;
    }
    case simdjson::dom::element_type::DOUBLE:
    case simdjson::dom::element_type::INT64:
    case simdjson::dom::element_type::UINT64:
      return double(e);
    default:
      return 0;
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 4) {
    std::fprintf(stderr, "usage: %s INPUT.json OUTPUT_BYTES OUTPUT_FILE\n", argv[0]);
    return 2;
  }
  const auto t0 = std::chrono::steady_clock::now();
  simdjson::padded_string text;
  if (simdjson::padded_string::load(argv[1]).get(text)) {
    std::fprintf(stderr, "%s: cannot read\n", argv[1]);
    return 1;
  }
  simdjson::dom::parser parser;
  simdjson::dom::element doc;
  if (parser.parse(text).get(doc)) {
    std::fprintf(stderr, "%s: not JSON\n", argv[1]);
    return 1;
  }
  const double sum = sum_numbers(doc);
  const double parse_s = seconds_since(t0);

  const auto t1 = std::chrono::steady_clock::now();
  const std::size_t total = std::strtoull(argv[2], nullptr, 10);
  const int fd = ::open(argv[3], O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd < 0) {
    std::fprintf(stderr, "%s: cannot write\n", argv[3]);
    return 1;
  }
  const std::size_t block = 1u << 20;
  for (std::size_t done = 0; done < total;) {
    const std::size_t n = std::min({block, total - done, text.size()});
    if (::write(fd, text.data(), n) != static_cast<ssize_t>(n)) return 1;
    done += n;
  }
  ::fsync(fd);
  ::close(fd);
  const double write_s = seconds_since(t1);
  std::printf("parse %.3f s, write %.3f s, total %.3f s (checksum %g)\n", parse_s, write_s, parse_s + write_s,
              sum);
  return 0;
}
