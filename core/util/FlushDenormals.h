#pragma once
// While an object of this type lives, the calling thread computes with subnormal numbers
// (|x| < 2.2e-308) flushed to zero, on x86 (SSE flags FTZ and DAZ of MXCSR); elsewhere it does
// nothing. The state before is restored on destruction.
//
// Why: ahead of and behind the pantographs most of a long line is at rest, and the solves'
// decaying tails there underflow into subnormals, which the FPU handles at a hundred times the
// cost of normal numbers (a 100-span line ran 6x slower for it). No physical quantity of the
// model is anywhere near 1e-308 in SI units, so flushing changes no result that matters.
namespace catenary {

class FlushDenormals {
public:
    FlushDenormals();
    ~FlushDenormals();
    FlushDenormals(const FlushDenormals&) = delete;
    FlushDenormals& operator=(const FlushDenormals&) = delete;

private:
    unsigned int m_saved = 0;
};

// The calling thread's floating-point control state (MXCSR on x86, else 0).
unsigned int floatControlState();

// While it lives, the calling thread computes under `state` (from floatControlState() of another
// thread): a worker thread then rounds and flushes exactly as the thread that handed it work.
class AdoptFloatState {
public:
    explicit AdoptFloatState(unsigned int state);
    ~AdoptFloatState();
    AdoptFloatState(const AdoptFloatState&) = delete;
    AdoptFloatState& operator=(const AdoptFloatState&) = delete;

private:
    unsigned int m_saved = 0;
};

} // namespace catenary
