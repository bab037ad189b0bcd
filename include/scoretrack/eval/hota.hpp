#pragma once
// TrackEval's HOTA metric family (trackeval/metrics/hota.py): per sequence, the global alignment score
// of every GT / tracker id pair, a per-timestep assignment maximising alignment x similarity, and
// detection / association / localisation accuracy at each alpha of 0.05, 0.10, ..., 0.95; plus its rules
// for combining sequences and averaging classes.
#include <array>
#include <span>

#include "scoretrack/eval/trackeval_sequence.hpp"

namespace scoretrack::eval {

inline constexpr std::size_t kNumHotaAlphas = 19;
using HotaArray = std::array<double, kNumHotaAlphas>;

// numpy.arange(0.05, 0.99, 0.05): 0.05 + i * 0.05.
const HotaArray& hota_alphas();

struct HotaResult {
  HotaArray tp{}, fn{}, fp{};  // HOTA_TP, HOTA_FN, HOTA_FP
  HotaArray hota{}, det_a{}, ass_a{}, det_re{}, det_pr{}, ass_re{}, ass_pr{}, loc_a{}, owta{};
};

// The fields TrackEval reports as one number: HOTA(0), LocA(0) and HOTALocA(0) aside, the mean over alpha.
double alpha_mean(const HotaArray& a);

// HOTA.eval_sequence.
HotaResult hota_sequence(const Sequence& seq);
// HOTA.combine_sequences: counts summed, AssA/AssRe/AssPr and LocA weighted by HOTA_TP.
HotaResult hota_combine_sequences(std::span<const HotaResult> sequences);
// HOTA.combine_classes_class_averaged (ignore_empty_classes = False): counts summed, every other field
// the plain mean over the given classes.
HotaResult hota_class_average(std::span<const HotaResult> classes);

}  // namespace scoretrack::eval
