#include "scoretrack/tracking/track_file.hpp"

#include <algorithm>
#include <condition_variable>
#include <exception>
#include <limits>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <utility>

#include "scoretrack/core/bounded_queue.hpp"
#include "scoretrack/core/threads.hpp"
#include "scoretrack/io/json_writer.hpp"
#include "scoretrack/io/tracking_writer.hpp"

namespace scoretrack::tracking {
namespace {

constexpr std::size_t kNone = std::numeric_limits<std::size_t>::max();
constexpr std::size_t kSceneTextBlock = 16u << 20;

struct FrameText {
  std::size_t start = 0;  // in SceneJob::text
  std::size_t length = 0;
  std::optional<io::SampleSlice> sample;  // nullopt: no detections for this frame
};

// One scene's frames as the scan read them.
struct SceneJob {
  std::size_t index = 0;  // the write order
  std::size_t first_frame = 0;
  std::vector<FrameText> frames;
  std::vector<char> text;
  bool parse_only = false;  // the scan failed in this scene: only parse what it read (see first_error)
};

// A worker found that an earlier scene failed: this scene's work is void.
struct Abandoned {};

// What the threads share: the ids each scene issued, the formatted scenes waiting for their turn, the
// bytes in flight and the errors by scene.
class SceneBoard {
 public:
  SceneBoard(io::TrackingWriter& writer, std::size_t max_scenes, std::size_t max_bytes)
      : writer_(writer), max_scenes_(max_scenes), max_bytes_(max_bytes) {}

  // The scan waits while too much is read ahead of the writer; false once a scene failed.
  bool admit(std::size_t bytes) {
    std::unique_lock lock(mutex_);
    changed_.wait(lock, [&] {
      return failed_ != kNone || (submitted_ - written_ < max_scenes_ &&
                                  (bytes_ + bytes <= max_bytes_ || submitted_ == written_));
    });
    if (failed_ != kNone) return false;
    ++submitted_;
    bytes_ += bytes;
    return true;
  }

  std::string spare_buffer() { return writer_.spare_buffer(); }

  std::size_t failed_scene() const {
    std::lock_guard lock(mutex_);
    return failed_;
  }

  // The ids scene k's trackers issued; returns what the trackers had issued before scene k, once known.
  std::vector<std::uint64_t> publish_ids(std::size_t k, std::vector<std::uint64_t> issued) {
    std::unique_lock lock(mutex_);
    if (issued_.size() <= k) issued_.resize(k + 1);
    issued_[k] = std::move(issued);
    while (known_ < issued_.size() && issued_[known_]) {  // extend the prefix of known offsets
      const std::vector<std::uint64_t>& scene = *issued_[known_];
      if (offsets_.empty()) offsets_.emplace_back(scene.size(), 0);  // none before the first scene
      std::vector<std::uint64_t> next = offsets_.back();
      for (std::size_t t = 0; t < next.size(); ++t) next[t] += scene[t];
      offsets_.push_back(std::move(next));
      ++known_;
    }
    changed_.notify_all();
    changed_.wait(lock, [&] { return known_ >= k || failed_ < k; });
    if (failed_ < k) throw Abandoned{};
    return offsets_[k];
  }

  // Scene k's formatted text; writes every scene whose turn has come.
  void finish(std::size_t k, std::string text, const TrackRunStats& stats, std::size_t bytes) {
    {
      std::lock_guard lock(mutex_);
      done_.emplace(k, Done{std::move(text), bytes});
      if (stats_.size() <= k) stats_.resize(k + 1);
      stats_[k] = stats;
    }
    std::lock_guard emitting(emit_mutex_);  // one writer at a time keeps the order
    for (;;) {
      Done d;
      {
        std::lock_guard lock(mutex_);
        const auto it = done_.find(written_);
        if (it == done_.end() || failed_ <= written_) return;
        d = std::move(it->second);
        done_.erase(it);
      }
      writer_.write_formatted(std::move(d.text));
      std::lock_guard lock(mutex_);
      ++written_;
      bytes_ -= d.bytes;
      changed_.notify_all();
    }
  }

  // A parse-only scene that passed: its bytes leave the budget.
  void release(std::size_t bytes) {
    std::lock_guard lock(mutex_);
    bytes_ -= bytes;
    changed_.notify_all();
  }

  void fail(std::size_t k, std::exception_ptr error) {
    std::lock_guard lock(mutex_);
    errors_.emplace(k, std::move(error));
    failed_ = std::min(failed_, k);
    changed_.notify_all();
  }

  // The first error in frame order: a scene's own error before the scan's error in the same scene (its
  // frames were read before the scan failed).
  std::exception_ptr first_error(std::size_t scan_scene, std::exception_ptr scan_error) const {
    std::lock_guard lock(mutex_);
    if (!errors_.empty() && errors_.begin()->first <= scan_scene) return errors_.begin()->second;
    return scan_error ? scan_error : errors_.empty() ? nullptr : errors_.begin()->second;
  }

  TrackRunStats total() const {
    TrackRunStats s;
    for (const auto& t : stats_) {
      s.frames += t.frames;
      s.scenes += t.scenes;
      s.frames_without_detections += t.frames_without_detections;
      s.detections_read += t.detections_read;
      s.boxes_written += t.boxes_written;
      s.boxes_dropped_over_limit += t.boxes_dropped_over_limit;
      s.samples_over_limit += t.samples_over_limit;
      s.tracks += t.tracks;  // a scene's ids are its own: its tracklets are all new
    }
    return s;
  }

 private:
  struct Done {
    std::string text;
    std::size_t bytes = 0;
  };
  io::TrackingWriter& writer_;
  const std::size_t max_scenes_;
  const std::size_t max_bytes_;
  mutable std::mutex mutex_;
  std::mutex emit_mutex_;
  std::condition_variable changed_;
  std::size_t submitted_ = 0;
  std::size_t written_ = 0;
  std::size_t bytes_ = 0;
  std::size_t failed_ = kNone;
  std::vector<std::optional<std::vector<std::uint64_t>>> issued_;
  std::size_t known_ = 0;                            // offsets_ holds scenes 0..known_
  std::vector<std::vector<std::uint64_t>> offsets_;  // ids issued before scene k
  std::map<std::size_t, Done> done_;
  std::vector<TrackRunStats> stats_;
  std::map<std::size_t, std::exception_ptr> errors_;
};

// Parses, tracks and formats one scene.
class SceneWorker {
 public:
  SceneWorker(const TrackerConfig& config, const std::vector<io::Frame>& frames, const std::string& source,
              const io::SubmissionReaderOptions& reader, SceneBoard& board)
      : config_(config), frames_(frames), parser_(source, reader), board_(board) {}

  void run(const SceneJob& job) {
    const std::size_t bytes = job.text.size();
    // The boxes of the scene's frames, tracked with ids from 1.
    std::vector<TrackOutput> boxes;
    std::vector<std::size_t> ends;
    FrameLoop loop(config_, [&](const io::Frame&, std::span<const TrackOutput> written) {
      boxes.insert(boxes.end(), written.begin(), written.end());
      ends.push_back(boxes.size());
    });
    for (std::size_t i = 0; i < job.frames.size(); ++i) {
      const FrameText& f = job.frames[i];
      dets_.clear();
      if (f.sample) {
        const auto parsed = parser_.parse(job.text.data() + f.start, f.length, *f.sample);
        dets_.assign(parsed.begin(), parsed.end());
      }
      if (!job.parse_only) loop.process(frames_[job.first_frame + i], dets_, f.sample.has_value());
    }
    if (job.parse_only) {
      board_.release(bytes);
      return;
    }
    const std::vector<std::uint64_t> offsets = board_.publish_ids(job.index, loop.tracker().ids_issued());
    shift_ids(boxes, offsets);
    // One block for the whole scene, normally: the text is the writer's buffer itself.
    std::string text;
    io::JsonWriter json(
        [&](std::string& block) {
          if (text.empty())
            text.swap(block);
          else
            text.append(block);
        },
        kSceneTextBlock, board_.spare_buffer());
    std::size_t begin = 0;
    for (std::size_t i = 0; i < ends.size(); ++i) {
      io::TrackingWriter::append_sample(json, frames_[job.first_frame + i].token,
                                        std::span(boxes).subspan(begin, ends[i] - begin),
                                        job.first_frame + i == 0);
      begin = ends[i];
    }
    json.flush();
    board_.finish(job.index, std::move(text), loop.stats(), bytes);
  }

 private:
  const TrackerConfig& config_;
  const std::vector<io::Frame>& frames_;
  io::SampleParser parser_;
  SceneBoard& board_;
  std::vector<Box> dets_;
};

// Thrown into the scan when a scene failed, to stop reading.
struct ScanStopped {};

std::size_t count_scenes(const std::vector<io::Frame>& frames) {
  std::size_t scenes = 0;
  for (std::size_t i = 0; i < frames.size(); ++i) scenes += i == 0 || frames[i].first ? 1 : 0;
  return scenes;
}

}  // namespace

TrackRunStats track_file(const TrackerConfig& config, const std::filesystem::path& detections,
                         const std::vector<io::Frame>& frames, const std::filesystem::path& output,
                         const TrackRunOptions& options) {
  // No more workers than scenes: a thread without a scene would only cost its start.
  const unsigned workers = static_cast<unsigned>(std::min<std::size_t>(
      options.threads ? options.threads : std::max(1u, std::thread::hardware_concurrency()),
      count_scenes(frames)));
  if (workers > 1 && !options.on_matches && splits_into_scenes(frames))
    return track_file_by_scenes(config, detections, frames, output, options, workers);
  io::TrackingWriter writer(output);
  auto sink = [&](const io::Frame& frame, std::span<const TrackOutput> written) {
    writer.write_sample(frame.token, written);
  };
  std::string meta;
  const TrackRunStats stats = track_detections(config, detections, frames, sink, options, meta);
  writer.finish(meta);
  return stats;
}

bool splits_into_scenes(const std::vector<io::Frame>& frames, const ScenePipelineLimits& limits) {
  std::size_t scenes = 0;
  std::size_t length = 0;
  for (std::size_t i = 0; i < frames.size(); ++i) {
    if (i == 0 || frames[i].first) {
      ++scenes;
      length = 0;
    }
    if (++length > limits.max_scene_frames) return false;
  }
  return scenes >= 2;
}

TrackRunStats track_file_by_scenes(const TrackerConfig& config, const std::filesystem::path& detections,
                                   const std::vector<io::Frame>& frames, const std::filesystem::path& output,
                                   const TrackRunOptions& options, unsigned workers,
                                   const ScenePipelineLimits& limits) {
  workers = std::max(1u, workers);
  const std::string source = detections.string();
  const io::SubmissionReaderOptions reader{.kind = io::SubmissionKind::detection};
  io::TrackingWriter writer(output, 2);
  SceneBoard board(writer, 2 * workers + 2, limits.max_bytes_in_flight);
  BoundedQueue<SceneJob> jobs(workers + 1);
  BoundedQueue<std::vector<char>> free_text(2 * workers + 4);  // scene buffers, reused
  ThreadGroup pool("tracking scenes", [&] { jobs.close(); });
  pool.reserve(workers);
  for (unsigned w = 0; w < workers; ++w) {
    pool.start([&] {
      std::optional<SceneWorker> worker;
      while (auto job = jobs.pop()) {
        if (job->index > board.failed_scene()) {  // an earlier scene failed: its error wins
          board.release(job->text.size());
          continue;
        }
        try {
          if (!worker) worker.emplace(config, frames, source, reader, board);
          worker->run(*job);
        } catch (const Abandoned&) {
        } catch (...) {
          board.fail(job->index, std::current_exception());
        }
        free_text.try_push(std::move(job->text));
      }
    });
  }
  SceneJob job;
  std::size_t scenes = 0;
  auto submit = [&] {
    job.text.insert(job.text.end(), io::SampleParser::padding(), '\0');
    job.index = scenes++;
    if (!board.admit(job.text.size()) || !jobs.push(std::move(job))) throw ScanStopped{};
    job = SceneJob{};
    job.text = free_text.try_pop().value_or(std::vector<char>{});
    job.text.clear();
  };
  std::exception_ptr scan_error;
  std::size_t scan_scene = kNone;
  FrameReadResult read;
  try {
    read = scan_frames_in_order(
        detections, frames, {.ignore_extra_samples = options.ignore_extra_samples, .reader = reader},
        [&](std::size_t index, const io::SampleSlice* slice, std::string_view text) {
          if (frames[index].first && !job.frames.empty()) submit();
          if (job.frames.empty()) job.first_frame = index;
          FrameText f{.start = job.text.size(), .length = text.size(), .sample = std::nullopt};
          if (slice) f.sample = *slice;
          job.text.insert(job.text.end(), text.begin(), text.end());
          job.frames.push_back(std::move(f));
          if (options.progress) options.progress(index + 1, frames.size());
        });
    if (!job.frames.empty()) submit();
  } catch (const ScanStopped&) {
  } catch (...) {
    scan_error = std::current_exception();
    scan_scene = scenes;
    if (!job.frames.empty()) {  // frames read before the failure may hold an earlier error
      job.parse_only = true;
      try {
        submit();
      } catch (const ScanStopped&) {
      }
    }
  }
  jobs.close();
  pool.join();
  if (const auto error = board.first_error(scan_scene, scan_error)) std::rethrow_exception(error);

  TrackRunStats stats = board.total();
  stats.extra_samples = read.extra_samples;
  writer.finish(output_meta_json(read.meta_json, options.meta_overrides, source));
  return stats;
}

}  // namespace scoretrack::tracking
