// See DenseKernels.hpp. The loops run over blocks of four rows, so that the compiler can turn
// each block into one AVX2 or two SSE2 operations; the sums of matTVec keep four partial sums
// (one per lane) because a single running sum cannot be vectorized without reordering it.
#include "numerics/DenseKernels.hpp"
#include "numerics/HwClones.hpp"

namespace isolab {

ISOLAB_HW_CLONES void matVec(const double* __restrict A, int rows, int cols,
                             const double* __restrict x, double* __restrict y) {
    for (int i = 0; i < rows; ++i)
        y[i] = 0;
    const int body = rows - rows % 4;
    for (int c = 0; c < cols; ++c) {
        const double* col = A + static_cast<long>(c) * rows;
        const double xc = x[c];
        for (int i = 0; i < body; i += 4)
            for (int l = 0; l < 4; ++l)
                y[i + l] += col[i + l] * xc;
        for (int i = body; i < rows; ++i)
            y[i] += col[i] * xc;
    }
}

ISOLAB_HW_CLONES void matTVec(const double* __restrict A, int rows, int cols,
                              const double* __restrict x, double* __restrict y) {
    const int body = rows - rows % 4;
    for (int c = 0; c < cols; ++c) {
        const double* col = A + static_cast<long>(c) * rows;
        double s[4] = {0, 0, 0, 0};
        for (int i = 0; i < body; i += 4)
            for (int l = 0; l < 4; ++l)
                s[l] += col[i + l] * x[i + l];
        double t = (s[0] + s[2]) + (s[1] + s[3]);
        for (int i = body; i < rows; ++i)
            t += col[i] * x[i];
        y[c] = t;
    }
}

} // namespace isolab
