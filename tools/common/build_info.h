// The version of lagr and the git commit it was built from ("-dirty" when the
// tracked files differed from that commit; "unknown" outside a git checkout).
// `lagr --version` prints them and results.json records them. Defined in a
// source generated at build time (tools/cmake/build_info.cmake), in the
// lagr_build_info library, so that only what links it relinks after a commit.
#pragma once

namespace lagr {

const char* BuildVersion();
const char* BuildCommit();

}  // namespace lagr
