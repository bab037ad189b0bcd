#include "scoretrack/eval/tracking_results.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <limits>
#include <optional>
#include <span>
#include <thread>

#include "parallel_for.hpp"
#include "scoretrack/core/bounded_queue.hpp"
#include "scoretrack/core/error.hpp"
#include "scoretrack/core/excerpt.hpp"
#include "scoretrack/core/threads.hpp"
#include "scoretrack/io/submission_reader.hpp"

namespace scoretrack::eval {
namespace {

template <std::size_t N>
bool all_finite(const std::array<double, N>& a) {
  for (const double v : a)
    if (!std::isfinite(v)) return false;
  return true;
}

void check_box(const TrackBox& b, const std::string& source, const std::string& token, std::size_t index) {
  const auto place = [&] { return sample_place(token) + ", box " + std::to_string(index); };
  if (!is_tracking_class(b.name)) {
    throw InputError(source, place(),
                     "tracking_name '" + std::string(class_name(b.name)) + "' is not a tracking class");
  }
  // (Sizes and rotations, not kept, were checked finite by the readers.)
  if (!all_finite(b.translation)) throw InputError(source, place(), "translation must be 3 finite numbers");
  if (!std::isfinite(b.score)) throw InputError(source, place(), "tracking_score must be a finite number");
}

}  // namespace

void validate_tracking_results(const TrackingResults& results, const GroundTruth& gt, const EvalConfig& cfg,
                               const std::string& source) {
  std::size_t total = 0;
  for (const auto& [token, boxes] : results.samples) {
    const bool in_split = gt.find(token).has_value();
    if (!in_split && !gt.custom_split) {
      throw InputError(source, sample_place(token),
                       "sample token is not in split '" + excerpt(gt.split) + "'");
    }
    if (!in_split) continue;  // custom splits: samples outside the split are not read
    if (boxes.size() > cfg.max_boxes_per_sample) {
      throw InputError(source, sample_place(token),
                       std::to_string(boxes.size()) + " boxes; at most " +
                           std::to_string(cfg.max_boxes_per_sample) + " per sample are allowed");
    }
    for (std::size_t i = 0; i < boxes.size(); ++i) check_box(boxes[i], source, token, i);
    total += boxes.size();
  }
  for (const auto& scene : gt.scenes) {
    for (const auto& s : scene.samples) {
      if (!results.samples.count(s.token)) {
        throw InputError(source, sample_place(s.token),
                         "sample of split '" + excerpt(gt.split) + "' (scene " + excerpt(scene.name) +
                             ") is missing from the results");
      }
    }
  }
  if (total == 0) throw InputError(source, "results", "the results contain no box at all");
}

namespace {

io::SubmissionReaderOptions tracking_reader_options() {
  io::SubmissionReaderOptions opts;
  opts.kind = io::SubmissionKind::tracking;
  // What the devkit accepts: it never looks at sizes or rotations, and allows a non-finite velocity.
  opts.rotation_norm_tolerance = -1;
  opts.reject_negative_sizes = false;
  opts.reject_beyond_float32 = false;
  opts.allow_non_finite_velocity = true;
  return opts;
}

// Consecutive samples' texts back to back (then the parser's padding), cut during the scan.
struct TextBatch {
  std::size_t index = 0;  // position in the file
  std::vector<char> text;
  std::vector<io::SampleSlice> samples;
  std::vector<std::size_t> starts;  // of each sample's text in `text`
};

struct SampleBoxes {
  std::string token;
  std::vector<TrackBox> boxes;
  std::vector<BoxShape> shapes;
};

struct ParsedBatch {
  std::size_t index = 0;
  std::vector<SampleBoxes> samples;
  std::exception_ptr error;  // the first bad sample of the batch; later ones are not parsed
};

std::vector<TrackBox> to_track_boxes(std::span<const io::SubmissionBox> boxes) {
  // Each box is written once, by its construction: value-initialising the vector first would touch
  // hundreds of MB of fresh memory twice.
  std::vector<TrackBox> out;
  out.reserve(boxes.size());
  for (const auto& b : boxes) {
    out.push_back(TrackBox{.translation = b.translation,
                           .tracking_id = std::string(b.tracking_id),
                           .score = b.score,
                           .num_pts = b.num_pts,
                           .name = b.name});
  }
  return out;
}

std::vector<BoxShape> to_shapes(std::span<const io::SubmissionBox> boxes) {
  std::vector<BoxShape> out;
  out.reserve(boxes.size());
  for (const auto& b : boxes) out.push_back(BoxShape{.size = b.size, .rotation = b.rotation});
  return out;
}

constexpr std::size_t kBatchBytes = 1u << 20;  // small enough to stay in cache while it is parsed

}  // namespace

TrackingResults read_tracking_submission(const std::filesystem::path& path, unsigned threads,
                                         bool with_shapes) {
  // The scan (this thread) cuts the file into batches of whole samples in one sequential read; workers
  // parse them with their own parsers. Errors come out as from a serial read: a structural error of the
  // scan first, then a missing "meta", then the first bad sample in file order.
  const std::string source = path.string();
  const io::SubmissionReaderOptions opts = tracking_reader_options();
  const unsigned workers = std::min(8u, resolve_threads(threads));
  BoundedQueue<TextBatch> batches(2 * workers);
  BoundedQueue<std::vector<char>> free_text(4 * workers);
  std::atomic<std::size_t> first_error{std::numeric_limits<std::size_t>::max()};
  std::vector<std::vector<ParsedBatch>> parsed(workers);
  std::vector<std::exception_ptr> worker_errors(workers);
  // A failing scan (or a worker that could not be started) stops the workers before its error propagates.
  ThreadGroup pool("reading " + source, [&] { batches.abort(); });
  pool.reserve(workers);
  for (unsigned w = 0; w < workers; ++w) {
    pool.start([&, w] {
      try {
        io::SampleParser parser(source, opts);
        while (auto batch = batches.pop()) {
          if (batch->index > first_error.load()) continue;  // an earlier batch failed: its error wins
          ParsedBatch out;
          out.index = batch->index;
          out.samples.reserve(batch->samples.size());
          try {
            for (std::size_t i = 0; i < batch->samples.size(); ++i) {
              const auto& slice = batch->samples[i];
              const auto boxes = parser.parse(batch->text.data() + batch->starts[i],
                                              static_cast<std::size_t>(slice.length), slice);
              out.samples.push_back({slice.token, to_track_boxes(boxes),
                                     with_shapes ? to_shapes(boxes) : std::vector<BoxShape>{}});
            }
          } catch (const InputError&) {
            out.error = std::current_exception();
            for (std::size_t seen = first_error.load(); out.index < seen;)
              if (first_error.compare_exchange_weak(seen, out.index)) break;
          }
          free_text.try_push(std::move(batch->text));
          parsed[w].push_back(std::move(out));
        }
      } catch (...) {  // out of memory: the scan goes on without workers, the error is rethrown after it
        worker_errors[w] = std::current_exception();
        batches.abort();
      }
    });
  }
  std::optional<io::SubmissionReader> reader;
  {
    TextBatch batch;
    std::size_t next_index = 0;
    const auto push = [&] {
      batch.text.insert(batch.text.end(), io::SampleParser::padding(), '\0');
      batch.index = next_index++;
      batches.push(std::move(batch));
      batch = TextBatch{};
      batch.text = free_text.try_pop().value_or(std::vector<char>{});
      batch.text.clear();
    };
    io::ScanVisitor visitor;
    visitor.parse_now = [](std::string_view) { return true; };
    visitor.on_text = [&](const io::SampleSlice& slice, std::string_view text) {
      batch.starts.push_back(batch.text.size());
      batch.text.insert(batch.text.end(), text.begin(), text.end());
      batch.samples.push_back(slice);
      if (batch.text.size() >= kBatchBytes) push();
    };
    reader.emplace(path, opts, visitor);
    if (!batch.samples.empty()) push();
  }
  batches.close();
  pool.join();
  for (const auto& e : worker_errors)
    if (e) std::rethrow_exception(e);

  if (!reader->meta_json()) throw InputError(source, "meta", "missing \"meta\" object");
  std::vector<ParsedBatch> ordered;
  for (auto& list : parsed)
    for (auto& b : list) ordered.push_back(std::move(b));
  std::sort(ordered.begin(), ordered.end(),
            [](const ParsedBatch& a, const ParsedBatch& b) { return a.index < b.index; });
  for (const auto& b : ordered)
    if (b.error) std::rethrow_exception(b.error);

  TrackingResults results;
  results.meta_json = *reader->meta_json();
  results.samples.reserve(reader->samples().size());
  if (with_shapes) results.shapes.reserve(reader->samples().size());
  for (auto& b : ordered) {
    for (auto& s : b.samples) {
      if (with_shapes) results.shapes[s.token] = std::move(s.shapes);
      results.samples[std::move(s.token)] = std::move(s.boxes);
    }
  }
  return results;
}

TrackingResults load_tracking_results(const std::filesystem::path& path, const GroundTruth& gt,
                                      const EvalConfig& cfg, bool with_shapes) {
  TrackingResults results = read_tracking_submission(path, 0, with_shapes);
  validate_tracking_results(results, gt, cfg, path.string());
  return results;
}

}  // namespace scoretrack::eval
