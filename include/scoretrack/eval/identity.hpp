#pragma once
// TrackEval's Identity metrics (trackeval/metrics/identity.py): IDF1, IDR, IDP from the one-to-one
// GT / tracker id assignment that maximises the number of detections matched with similarity >= the
// threshold (0.5) over a whole sequence.
#include <span>

#include "scoretrack/eval/trackeval_sequence.hpp"

namespace scoretrack::eval {

struct IdentityResult {
  double idtp = 0, idfn = 0, idfp = 0;  // counts (integral)
  double idf1 = 0, idr = 0, idp = 0;
};

// Identity.eval_sequence. TrackEval solves a (G+T) x (G+T) assignment with dummy rows and columns; its
// optimum always equals sum(gt dets) + sum(tracker dets) - 2 W, W the largest total of co-occurrence
// counts over one-to-one id pairings, and IDFN / IDFP / IDTP depend only on W. W is found here on the
// pairs with a positive count alone, which is the same number at a fraction of the size.
IdentityResult identity_sequence(const Sequence& seq, double threshold = 0.5);
// Identity.combine_sequences: counts summed, ratios recomputed.
IdentityResult identity_combine_sequences(std::span<const IdentityResult> sequences);
// Identity.combine_classes_class_averaged (ignore_empty_classes = False): counts summed, ratios averaged.
IdentityResult identity_class_average(std::span<const IdentityResult> classes);

}  // namespace scoretrack::eval
