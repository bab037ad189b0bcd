#pragma once
// The pair loop that CBMOT's fusion and the union baseline share (fusion.py 205-294): every tracklet of
// the first source in its order, a matched one with its partner's score and both ids through the common
// id log, then the second source's unmatched tracklets with their own class. Scores decides the scores
// and what is kept:
//   matched(first box, second box), first(first box), second(second box): the written score;
//   keep(score): false drops the box before the id log sees it (a dropped pair drops both boxes).
#include <cstddef>
#include <vector>

#include "scoretrack/fusion/common_id_log.hpp"
#include "scoretrack/fusion/fusion_frame.hpp"

namespace scoretrack::fusion {

template <class Scores>
void fuse_union_of_sources(const FusionFrame& f, const std::vector<int>& match, const Scores& scores,
                           CommonIdLog& log, std::vector<unsigned char>& matched_second,
                           std::vector<FusedBox>& out) {
  matched_second.assign(f.second.size(), 0);
  for (std::size_t i = 0; i < f.first.size(); ++i) {
    const FirstTracklet& t1 = f.first[i];
    // fusion.py 205: the output is a copy of the first source's tracklet (its box, class, activity).
    FusedBox o{t1.box, 0, t1.writable};
    if (const int j = match[i]; j >= 0) {
      const SecondTracklet& t2 = f.second[static_cast<std::size_t>(j)];
      matched_second[static_cast<std::size_t>(j)] = 1;
      o.box.score = scores.matched(t1.box, t2.box);
      if (!scores.keep(o.box.score)) continue;
      o.id = log.matched(t1.id, t2.id);
    } else {
      o.box.score = scores.first(t1.box);
      if (!scores.keep(o.box.score)) continue;
      o.id = log.unmatched(Source::first, t1.id);
    }
    out.push_back(o);
  }
  for (std::size_t j = 0; j < f.second.size(); ++j) {
    if (matched_second[j]) continue;
    const SecondTracklet& t2 = f.second[j];
    // fusion.py 294: the camera tracklet as it is; main.py 249-263 writes its detection_name.
    FusedBox o{t2.box, 0, t2.writable};
    o.box.name = t2.written_class;
    o.box.score = scores.second(t2.box);
    if (!scores.keep(o.box.score)) continue;
    o.id = log.unmatched(Source::second, t2.id);
    out.push_back(o);
  }
}

}  // namespace scoretrack::fusion
