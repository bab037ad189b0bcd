#include "convert.hpp"

#include <cmath>
#include <limits>

#include "scoretrack/core/error.hpp"
#include "scoretrack/core/excerpt.hpp"
#include "scoretrack/io/submission_reader.hpp"

namespace scoretrack::python {
namespace {

// A Python number (not a bool) as a double; nullopt for anything else.
std::optional<double> number(py::handle v) {
  if (PyBool_Check(v.ptr()) || !PyNumber_Check(v.ptr()) || PyUnicode_Check(v.ptr())) return std::nullopt;
  const double x = PyFloat_AsDouble(v.ptr());
  if (x == -1.0 && PyErr_Occurred()) {
    PyErr_Clear();
    return std::nullopt;
  }
  return x;
}

bool is_sequence(py::handle v) {
  return PySequence_Check(v.ptr()) && !PyUnicode_Check(v.ptr()) && !PyBytes_Check(v.ptr()) &&
         !PyDict_Check(v.ptr());
}

template <typename Fail>
py::handle field(py::handle box, const char* key, const Fail&) {
  return PyDict_GetItemString(box.ptr(), key);  // borrowed; null if absent
}

// The messages of the file reader's read_numbers, for a Python sequence.
template <std::size_t N, typename Fail>
void read_numbers(py::handle v, std::array<double, N>& out, const char* name, const Fail& fail,
                  bool allow_non_finite = false) {
  if (!is_sequence(v)) {
    fail(concat("\"", name, "\" must be an array of ", std::to_string(N), " numbers"));
  }
  const Py_ssize_t size = PySequence_Size(v.ptr());
  if (size != static_cast<Py_ssize_t>(N)) {
    if (size < 0) PyErr_Clear();
    fail(concat("\"", name, "\" must have ", std::to_string(N), " elements, has ",
                std::to_string(size < 0 ? 0 : size)));
  }
  for (std::size_t i = 0; i < N; ++i) {
    const auto item =
        py::reinterpret_steal<py::object>(PySequence_GetItem(v.ptr(), static_cast<Py_ssize_t>(i)));
    if (!item) {
      PyErr_Clear();
      fail(concat("\"", name, "\" must hold finite numbers"));
    }
    double x = std::numeric_limits<double>::quiet_NaN();
    if (!(allow_non_finite && item.is_none())) {
      const auto n = number(item);
      if (!n) fail(concat("\"", name, "\" must hold finite numbers"));
      x = *n;
    }
    if (!allow_non_finite && !std::isfinite(x)) fail(concat("\"", name, "\" holds a non-finite number"));
    out[i] = x;
  }
}

template <typename Fail>
ObjectClass read_class(py::handle v, const char* key, bool tracking, const Fail& fail) {
  if (!PyUnicode_Check(v.ptr())) fail(concat("\"", key, "\" must be a string"));
  const std::string name = py::str(v);
  const auto cls = parse_class(name);
  if (!cls || (tracking && !is_tracking_class(*cls))) fail(concat("unknown class name \"", name, "\""));
  return *cls;
}

py::dict as_dict(py::handle v, const std::string& source, const std::string& place, const char* what) {
  if (!PyDict_Check(v.ptr())) throw InputError(source, place, std::string(what) + " must be a dict");
  return py::reinterpret_borrow<py::dict>(v);
}

py::list floats(const double* v, std::size_t n) {
  py::list l(n);
  for (std::size_t i = 0; i < n; ++i)
    PyList_SET_ITEM(l.ptr(), static_cast<Py_ssize_t>(i), PyFloat_FromDouble(v[i]));
  return l;
}

}  // namespace

std::optional<std::string> as_path(py::handle value) {
  if (PyUnicode_Check(value.ptr())) return value.cast<std::string>();
  if (py::hasattr(value, "__fspath__")) {
    const py::object p = value.attr("__fspath__")();
    if (PyUnicode_Check(p.ptr())) return p.cast<std::string>();
  }
  return std::nullopt;
}

nlohmann::ordered_json to_json(py::handle v, const std::string& what) {
  if (v.is_none()) return nullptr;
  if (PyBool_Check(v.ptr())) return v.ptr() == Py_True;
  if (PyLong_Check(v.ptr())) {
    int overflow = 0;
    const long long i = PyLong_AsLongLongAndOverflow(v.ptr(), &overflow);
    if (overflow) throw ConfigError(what + ": integer out of range");
    return i;
  }
  if (PyFloat_Check(v.ptr())) return PyFloat_AsDouble(v.ptr());
  if (PyUnicode_Check(v.ptr())) return v.cast<std::string>();
  if (PyDict_Check(v.ptr())) {
    nlohmann::ordered_json j = nlohmann::ordered_json::object();
    for (auto [key, value] : py::reinterpret_borrow<py::dict>(v)) {
      if (!PyUnicode_Check(key.ptr())) throw ConfigError(what + ": keys must be strings");
      const std::string k = key.cast<std::string>();
      j[k] = to_json(value, what + "." + excerpt(k));
    }
    return j;
  }
  if (PyList_Check(v.ptr()) || PyTuple_Check(v.ptr())) {
    nlohmann::ordered_json j = nlohmann::ordered_json::array();
    std::size_t i = 0;
    for (auto item : v) j.push_back(to_json(item, what + "[" + std::to_string(i++) + "]"));
    return j;
  }
  // numpy scalars and other numbers
  if (const auto n = number(v)) return *n;
  throw ConfigError(what + ": a " + std::string(py::str(v.get_type().attr("__name__"))) +
                    " is not a JSON value");
}

py::object json_loads(const std::string& text) {
  return py::module_::import("json").attr("loads")(text);
}

py::dict results_of(py::handle submission, const std::string& source) {
  const py::dict d = as_dict(submission, source, "", "a submission");
  if (d.contains("results")) return as_dict(d["results"], source, "results", "\"results\"");
  return d;
}

std::vector<Box> detection_boxes(py::handle boxes, const std::string& source, const std::string& place) {
  static const io::SubmissionReaderOptions options{};  // detection checks, as for a file
  if (!PyList_Check(boxes.ptr()) && !PyTuple_Check(boxes.ptr()))
    throw InputError(source, place.empty() ? std::string("detections") : place.substr(0, place.size() - 2),
                     "expected a list of boxes");
  std::vector<Box> out;
  out.reserve(static_cast<std::size_t>(PySequence_Size(boxes.ptr())));
  std::size_t index = 0;
  auto fail = [&](const std::string& what) {
    throw InputError(source, place + "box " + std::to_string(index), what);
  };
  for (auto item : boxes) {
    if (!PyDict_Check(item.ptr())) fail("a box must be a dict (JSON object)");
    io::SubmissionBox box;
    const auto get = [&](const char* key) { return field(item, key, fail); };
    const char* order[] = {"translation", "size",           "rotation",
                           "velocity",    "detection_name", "detection_score"};
    for (const char* key : order) {
      if (!get(key)) fail(concat("missing field \"", key, "\""));
    }
    read_numbers(get("translation"), box.translation, "translation", fail);
    read_numbers(get("size"), box.size, "size", fail);
    read_numbers(get("rotation"), box.rotation, "rotation", fail);
    read_numbers(get("velocity"), box.velocity, "velocity", fail);
    box.name = read_class(get("detection_name"), "detection_name", false, fail);
    const auto score = number(get("detection_score"));
    if (!score || !std::isfinite(*score)) fail("\"detection_score\" must be a finite number");
    box.score = *score;
    if (const py::handle t = get("sample_token"); t && !PyUnicode_Check(t.ptr()))
      fail("\"sample_token\" must be a string");
    if (const std::string error = io::check_box_values(box, options); !error.empty()) fail(error);
    out.push_back(box);
    ++index;
  }
  return out;
}

tracking::DetectionSamples detection_samples(py::handle submission, const std::string& source) {
  tracking::DetectionSamples out;
  const py::dict results = results_of(submission, source);
  out.samples.reserve(results.size());
  for (auto [key, value] : results) {
    if (!PyUnicode_Check(key.ptr())) throw InputError(source, "results", "sample tokens must be strings");
    std::string token = key.cast<std::string>();
    auto boxes = detection_boxes(value, source, "sample " + excerpt(token) + ", ");
    out.samples.emplace_back(std::move(token), std::move(boxes));
  }
  const py::dict d = py::reinterpret_borrow<py::dict>(submission);
  if (d.contains("results") && d.contains("meta")) out.meta_json = to_json(d["meta"], "meta").dump();
  return out;
}

eval::TrackingResults tracking_results(py::handle submission, const std::string& source) {
  const py::dict d = as_dict(submission, source, "", "a submission");
  if (!d.contains("results")) throw InputError(source, "", "no \"results\" object");
  const py::dict results = as_dict(d["results"], source, "results", "\"results\"");
  if (!d.contains("meta")) throw InputError(source, "meta", "missing \"meta\" object");
  eval::TrackingResults out;
  out.meta_json = to_json(d["meta"], "meta").dump();
  out.samples.reserve(results.size());
  for (auto [key, value] : results) {
    if (!PyUnicode_Check(key.ptr())) throw InputError(source, "results", "sample tokens must be strings");
    const std::string token = key.cast<std::string>();
    if (!PyList_Check(value.ptr()) && !PyTuple_Check(value.ptr()))
      throw InputError(source, "sample " + excerpt(token), "expected a list of boxes");
    auto& boxes = out.samples[token];
    std::size_t index = 0;
    auto fail = [&](const std::string& what) {
      throw InputError(source, "sample " + excerpt(token) + ", box " + std::to_string(index), what);
    };
    for (auto item : value) {
      if (!PyDict_Check(item.ptr())) fail("a box must be a dict (JSON object)");
      const auto get = [&](const char* k) { return field(item, k, fail); };
      const char* order[] = {"translation",   "size",        "rotation",    "velocity",
                             "tracking_name", "tracking_id", "sample_token"};
      for (const char* k : order) {
        if (!get(k)) fail(concat("missing field \"", k, "\""));
      }
      eval::TrackBox& b = boxes.emplace_back();
      read_numbers(get("translation"), b.translation, "translation", fail);
      Vec3 size;  // checked, not kept (eval::TrackBox)
      Quat rotation;
      Vec2 velocity;
      read_numbers(get("size"), size, "size", fail);
      read_numbers(get("rotation"), rotation, "rotation", fail);
      read_numbers(get("velocity"), velocity, "velocity", fail, true);  // the devkit allows NaN there
      b.name = read_class(get("tracking_name"), "tracking_name", true, fail);
      if (const py::handle s = get("tracking_score")) {
        const auto score = number(s);
        if (!score || !std::isfinite(*score)) fail("\"tracking_score\" must be a finite number");
        b.score = *score;
      }
      const py::handle id = get("tracking_id");
      if (PyUnicode_Check(id.ptr())) {
        b.tracking_id = id.cast<std::string>();
      } else if (PyLong_Check(id.ptr()) && !PyBool_Check(id.ptr())) {
        b.tracking_id = io::numeric_tracking_id(py::str(id), true, 0.0);
      } else if (PyFloat_Check(id.ptr())) {
        b.tracking_id = io::numeric_tracking_id(py::repr(id), false, PyFloat_AsDouble(id.ptr()));
      } else {
        fail("\"tracking_id\" must be a string or a number");
      }
      if (const py::handle n = get("num_pts")) {
        const auto pts = number(n);
        if (!pts || !std::isfinite(*pts) || std::abs(*pts) > 2e9) fail("\"num_pts\" must be a finite number");
        b.num_pts = static_cast<int>(*pts);
      }
      if (!PyUnicode_Check(get("sample_token").ptr())) fail("\"sample_token\" must be a string");
      ++index;
    }
  }
  return out;
}

std::vector<io::Frame> frames_from(py::handle frames, const std::string& source) {
  py::handle list = frames;
  if (PyDict_Check(frames.ptr())) {
    const auto d = py::reinterpret_borrow<py::dict>(frames);
    if (!d.contains("frames")) throw InputError(source, "", "no \"frames\" list");
    list = d["frames"];
  }
  if (!PyList_Check(list.ptr()) && !PyTuple_Check(list.ptr()))
    throw InputError(source, "frames", "expected a list of frames");
  std::vector<io::Frame> out;
  std::size_t i = 0;
  for (auto item : list) {
    const std::string place = "frame " + std::to_string(i);
    const py::dict f = as_dict(item, source, place, "a frame");
    io::Frame frame;
    if (!f.contains("token") || !PyUnicode_Check(py::handle(f["token"]).ptr()))
      throw InputError(source, place, "\"token\" must be a string");
    frame.token = py::handle(f["token"]).cast<std::string>();
    const auto t = f.contains("timestamp") ? number(f["timestamp"]) : std::nullopt;
    if (!t || !std::isfinite(*t)) throw InputError(source, place, "\"timestamp\" must be a finite number");
    frame.timestamp = *t;
    if (!f.contains("first") || !PyBool_Check(py::handle(f["first"]).ptr()))
      throw InputError(source, place, "\"first\" must be true or false");
    frame.first = py::handle(f["first"]).ptr() == Py_True;
    out.push_back(std::move(frame));
    ++i;
  }
  io::validate_frames(out, source);
  return out;
}

tracking::TrackerConfig tracker_config(py::handle config) {
  tracking::TrackerConfig c;
  if (config.is_none()) {
    // the defaults
  } else if (const auto path = as_path(config)) {
    c = tracking::load_config(*path);
  } else if (PyDict_Check(config.ptr())) {
    const nlohmann::ordered_json j = to_json(config, "config");
    c = tracking::apply_config_json(c, nlohmann::json::parse(j.dump()), "config");
  } else {
    throw ConfigError("config: expected None, a preset name, a config file path or a dict");
  }
  tracking::validate(c);
  return c;
}

eval::EvalConfig eval_config(py::handle config) {
  static constexpr const char* kKeys[] = {
      "tracking_names", "pretty_tracking_names", "tracking_colors", "class_range",   "dist_fcn", "dist_th_tp",
      "min_recall",     "max_boxes_per_sample",  "metric_worst",    "num_thresholds"};
  if (config.is_none()) return eval::default_eval_config();
  if (const auto path = as_path(config)) {
    if (*path == "tracking_nips_2019") return eval::default_eval_config();
    return eval::load_eval_config(*path);
  }
  py::object dict;
  if (PyDict_Check(config.ptr())) {
    dict = py::reinterpret_borrow<py::object>(config);
  } else if (py::hasattr(config, "serialize")) {
    dict = config.attr("serialize")();
  } else if (py::hasattr(config, "class_range")) {
    py::dict d;
    for (const char* k : kKeys) {
      if (!py::hasattr(config, k)) throw ConfigError(std::string("config: the object has no attribute ") + k);
      d[k] = config.attr(k);
    }
    dict = d;
  } else {
    throw ConfigError(
        "config: expected None, 'tracking_nips_2019', a file path, a dict or a TrackingConfig object");
  }
  return eval::eval_config_from_json(to_json(dict, "config"), "config");
}

py::dict submission_box(const std::string& token, const TrackedBox& t) {
  const Box& b = t.box;
  py::dict d;
  d["sample_token"] = token;
  d["translation"] = floats(b.translation.data(), 3);
  d["size"] = floats(b.size.data(), 3);
  d["rotation"] = floats(b.rotation.data(), 4);
  d["velocity"] = floats(b.velocity.data(), 2);
  d["tracking_id"] = std::to_string(t.id);
  d["tracking_name"] = std::string(class_name(b.name));
  d["tracking_score"] = b.score;
  return d;
}

py::dict step_box(const TrackedBox& t) {
  const Box& b = t.box;
  py::dict d;
  d["translation"] = floats(b.translation.data(), 3);
  d["size"] = floats(b.size.data(), 3);
  d["rotation"] = floats(b.rotation.data(), 4);
  d["velocity"] = floats(b.velocity.data(), 2);
  d["detection_name"] = std::string(class_name(b.name));
  d["detection_score"] = b.score;
  d["label_preds"] = static_cast<int>(class_index(b.name));
  d["tracking_id"] = t.id;
  d["age"] = t.age;
  d["active"] = t.active;
  return d;
}

}  // namespace scoretrack::python
