#pragma once
/// @file HwClones.hpp
/// `ISOLAB_HW_CLONES` before a function compiles it twice, for baseline x86-64 (SSE2) and for
/// x86-64-v3 (AVX2 + FMA: every x86-64 processor since about 2015), and the dynamic loader
/// picks the one the processor runs when the program starts (GCC and Clang `target_clones`);
/// elsewhere, or with ISOLAB_NO_HW_CLONES defined, it is empty. For small dense kernels written
/// as plain loops in a file compiled with `-fvect-cost-model=dynamic` (core/CMakeLists.txt), so
/// that the compiler vectorizes both versions. The two may differ in the last bit of a result:
/// a fused multiply-add rounds once where a multiply and an add round twice.

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__)) && !defined(ISOLAB_NO_HW_CLONES)
#define ISOLAB_HW_CLONES __attribute__((target_clones("arch=x86-64-v3", "default")))
#else
#define ISOLAB_HW_CLONES
#endif
