#pragma once
// A small feed-forward network that maps (the tracklet's decayed score, the detection's score) to the
// tracklet's new score: CBMOT's learned score update (Gherri et al. 2021). Evaluated in float32 in the
// order torch evaluates nn.Linear on one input row (each output the sum over the inputs in order, then the
// bias added), so that the weights of a torch model give its scores.
//
// The file format (JSON, written by scripts/convert_torch_score_model.py and `scoretrack learn-update`):
//   {"format": "scoretrack-score-model", "version": 1,
//    "layers": [{"in": 2, "out": 100, "weight": [[...2 numbers...] x 100], "bias": [...100...],
//                "activation": "leaky_relu", "negative_slope": 0.01}, ...,
//               {"in": 100, "out": 1, ..., "activation": "sigmoid"}]}
// "weight" is out rows of in numbers (torch's layout); activations: identity, relu, leaky_relu (with
// "negative_slope"), tanh, sigmoid. The first layer takes 2 inputs, the last gives 1 output.
// Or a table (`learn-update --method isotonic`): {"format": ..., "version": 1, "table": {"bins": B,
// "values": [[...B+1 numbers...] x (B+1)]}}: the score at the knots (track i/B, detection j/B), row i for
// the track score, interpolated bilinearly (inputs clamped to [0, 1]).
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

namespace scoretrack::tracking {

enum class Activation { identity, relu, leaky_relu, tanh, sigmoid };

struct DenseLayer {
  int in = 0, out = 0;
  std::vector<float> weight;  // out x in, row-major
  std::vector<float> bias;    // out
  Activation activation = Activation::identity;
  float negative_slope = 0.01f;  // leaky_relu only
};

struct ScoreTable {
  int bins = 0;
  std::vector<float> values;  // (bins + 1) x (bins + 1), row-major, row = track knot
};

class ScoreModel {
 public:
  explicit ScoreModel(std::vector<DenseLayer> layers);  // checks the shapes and values (ConfigError)
  explicit ScoreModel(ScoreTable table);

  // Reads a model file; a missing, malformed or inconsistent file is a ConfigError naming it.
  static ScoreModel load(const std::string& path);
  // `source` names the document in error messages.
  static ScoreModel from_json(const nlohmann::json& j, const std::string& source);
  nlohmann::json to_json() const;

  // The new score of a tracklet whose decayed score is `track_score`, matched to a detection of
  // `detection_score` (CBMOT's input order). Both are rounded to float32 first, as torch.Tensor does.
  float score(double track_score, double detection_score) const;

  const std::vector<DenseLayer>& layers() const { return layers_; }  // empty for a table
  const ScoreTable& table() const { return table_; }

 private:
  std::vector<DenseLayer> layers_;
  ScoreTable table_;
};

}  // namespace scoretrack::tracking
