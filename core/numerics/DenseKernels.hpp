#pragma once
/// @file DenseKernels.hpp
/// Matrix–vector products of the small column-major tables of the harmonic balance (the
/// synthesis of an orbit from its harmonics and the Fourier sums of its samples), in plain
/// loops vectorized for the machine the program runs on (numerics/HwClones.hpp). At these sizes
/// (32 × 15, 32 × 32) they cost about half of Eigen's general product, whose blocking and
/// dispatch are made for large matrices. Not for aliasing arguments.

namespace isolab {

/// y = A x; A column-major, rows × cols, leading dimension rows.
void matVec(const double* A, int rows, int cols, const double* x, double* y);
/// y = Aᵀ x; A column-major, rows × cols (y has cols entries).
void matTVec(const double* A, int rows, int cols, const double* x, double* y);

} // namespace isolab
