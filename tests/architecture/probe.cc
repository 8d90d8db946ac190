// The architecture probe: a source file built only by the architecture tests
// (tests/CMakeLists.txt). It includes a header of the library it links, and
// in a "refused" variant either a header that library must not reach (which
// must fail to compile) or a call into OSMesa, whose header is on the system
// include path (which must fail to link: the library does not link OSMesa).
#include LAGR_PROBE_OWN_HEADER
#ifdef LAGR_PROBE_FORBIDDEN_HEADER
#include LAGR_PROBE_FORBIDDEN_HEADER
#endif
#ifdef LAGR_PROBE_CALL_OSMESA
#include <GL/osmesa.h>
#endif

int main() {
#ifdef LAGR_PROBE_CALL_OSMESA
  return OSMesaGetCurrentContext() == nullptr ? 0 : 1;
#else
  return 0;
#endif
}
