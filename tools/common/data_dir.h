// DataDir: where lagr's data files are (worlds/, assets/, vehicle/lagr.yaml,
// planner/planner.yaml). One rule for the build tree and an install:
//   1. $LAGR_DATA_DIR, when set and not empty;
//   2. else share/lagr beside the program's bin/ folder (<prefix>/share/lagr
//      after `cmake --install`; in a build tree, build/share/lagr, whose
//      entries link to the source tree's files).
// No path of the source tree is compiled in, so an installed lagr runs with the
// source tree moved away.
#pragma once

#include <string>
#include <string_view>

namespace lagr {

// The data folder; throws ConfigError when neither place holds one.
std::string DataDir();
// DataDir() / relative, e.g. DataPath("vehicle/lagr.yaml").
std::string DataPath(std::string_view relative);

}  // namespace lagr
