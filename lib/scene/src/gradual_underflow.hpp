// raykit::scene internals — IEEE gradual underflow for the duration of a query.
//
// raykit's routines assume the default floating-point environment: round to nearest and
// subnormal numbers kept (the exact predicates' filters and the expansion arithmetic are proven
// for it). Embree sets the SSE control register's flush-to-zero and denormals-are-zero bits in the
// threads of its BVH build (TBB workers), for speed, and leaves them set; a query that later runs
// on such a thread (a RayBatch call, or a caller's own parallel loop) would read a subnormal
// coordinate as 0 and could answer differently from the same query on another thread. So every
// single-ray query, and every range of rays a batch gives one thread, clears both bits on entry
// and restores the caller's register on exit: two register accesses each.
#pragma once

#if defined(__SSE2__) || defined(_M_X64)
#include <xmmintrin.h>
#endif

namespace raykit::scene_detail {

class GradualUnderflow {
 public:
#if defined(__SSE2__) || defined(_M_X64)
  GradualUnderflow() noexcept : saved_(_mm_getcsr()) {
    if ((saved_ & (flush_to_zero | denormals_are_zero)) != 0) _mm_setcsr(saved_ & ~(flush_to_zero | denormals_are_zero));
  }
  ~GradualUnderflow() {
    if ((saved_ & (flush_to_zero | denormals_are_zero)) != 0) _mm_setcsr(saved_);
  }
  GradualUnderflow(const GradualUnderflow&) = delete;
  GradualUnderflow& operator=(const GradualUnderflow&) = delete;

 private:
  static constexpr unsigned flush_to_zero = 0x8000;       // MXCSR.FTZ
  static constexpr unsigned denormals_are_zero = 0x0040;  // MXCSR.DAZ
  unsigned saved_;
#endif
};

}  // namespace raykit::scene_detail
