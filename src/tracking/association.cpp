// The associators by name (association.hpp): a new one is a class there and one line here.
#include "scoretrack/tracking/association.hpp"

namespace scoretrack::tracking {

std::unique_ptr<Associator> make_associator(AssociationMethod method) {
  if (method == AssociationMethod::hungarian) return std::make_unique<HungarianAssociator>();
  return std::make_unique<GreedyAssociator>();
}

}  // namespace scoretrack::tracking
