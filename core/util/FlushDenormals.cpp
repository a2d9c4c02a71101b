#include "util/FlushDenormals.h"

#if defined(__SSE2__)
#include <xmmintrin.h>

namespace catenary {

namespace {
constexpr unsigned int kFlushToZero = 0x8000u;      // MXCSR FTZ: subnormal results become 0
constexpr unsigned int kDenormalsAreZero = 0x0040u; // MXCSR DAZ: subnormal operands read as 0
} // namespace

FlushDenormals::FlushDenormals() : m_saved(_mm_getcsr()) { _mm_setcsr(m_saved | kFlushToZero | kDenormalsAreZero); }
FlushDenormals::~FlushDenormals() { _mm_setcsr(m_saved); }

unsigned int floatControlState() { return _mm_getcsr(); }
AdoptFloatState::AdoptFloatState(unsigned int state) : m_saved(_mm_getcsr()) { _mm_setcsr(state); }
AdoptFloatState::~AdoptFloatState() { _mm_setcsr(m_saved); }

} // namespace catenary

#else

namespace catenary {
FlushDenormals::FlushDenormals() = default;
FlushDenormals::~FlushDenormals() = default;
unsigned int floatControlState() { return 0; }
AdoptFloatState::AdoptFloatState(unsigned int) {}
AdoptFloatState::~AdoptFloatState() = default;
} // namespace catenary

#endif
