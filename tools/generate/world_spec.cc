#include "tools/generate/world_spec.h"

namespace lagr::generate {

Polygon Rect(double x0, double y0, double x1, double y1) { return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}; }

}  // namespace lagr::generate
