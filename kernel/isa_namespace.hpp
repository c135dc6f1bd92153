#pragma once
// The namespace of code compiled once per instruction-set level (kernel_loops.cpp, compiled for
// the baseline and for x86-64-v4, see kernel_path.hpp).
//
// Why: the inline functions and templates of the hot headers (the pair loop, the contact laws,
// the integrator) are emitted as weak symbols by every object that does not inline them, and
// the linker keeps one copy of each. Compiled twice with different -march under the same
// names, it could keep the AVX-512 copy for baseline callers, which would then crash on a CPU
// without AVX-512. In the object of level ISA (-DOROWAN_KERNEL_ISA=ISA) they live in the inline
// namespace orowan::kernel::ISA instead, so every symbol of that object is its own
// (tests/kernel/kernel_loop_symbols_test.sh checks it). Elsewhere the macros expand to nothing.
//
// Only functions and templates go inside; the plain structs that cross from one level to the
// other (Particles, NeighborList, PairScratch, ...) stay outside, one type for all levels.

#ifdef OROWAN_KERNEL_ISA
#define OROWAN_KERNEL_ISA_BEGIN inline namespace OROWAN_KERNEL_ISA {
#define OROWAN_KERNEL_ISA_END }
#else
#define OROWAN_KERNEL_ISA_BEGIN
#define OROWAN_KERNEL_ISA_END
#endif
