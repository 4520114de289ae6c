#include "drpack/physics/hertz_mindlin.hpp"

#include <algorithm>

namespace drpack {

void HertzMindlin::evaluate(ContactBatch& b, double dt, double overlap_limit) const {
  for (int c = 0; c < b.size; ++c) {
    const double overlap = evaluate_in_batch(*this, b, c, {b.sx[c], b.sy[c], b.sz[c]}, dt);
    b.worst_excess = std::max(b.worst_excess, overlap - overlap_limit * std::min(b.ri[c], b.rj[c]));
  }
}

}  // namespace drpack
