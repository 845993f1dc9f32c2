#pragma once
// The coefficients of the Dormand–Prince 5(4) pair, as in Hairer's DOPRI5: one table that the
// method registry builds its tableau from and the compiled steps (step_kernel.h) are unrolled on.

#include <array>

namespace fieldlab {

/// Dormand–Prince 5(4): 7 stages, the last f(t + h, X1) (FSAL: its row of A is b); e = b − b̂ his
/// E1…E7; d his D1…D7 of the order-4 continuous extension.
struct DormandPrince54 {
    static constexpr int stages = 7;
    using Row = std::array<double, 7>;
    static constexpr std::array<Row, 7> a = {{
        {},
        {1.0 / 5},
        {3.0 / 40, 9.0 / 40},
        {44.0 / 45, -56.0 / 15, 32.0 / 9},
        {19372.0 / 6561, -25360.0 / 2187, 64448.0 / 6561, -212.0 / 729},
        {9017.0 / 3168, -355.0 / 33, 46732.0 / 5247, 49.0 / 176, -5103.0 / 18656},
        {35.0 / 384, 0, 500.0 / 1113, 125.0 / 192, -2187.0 / 6784, 11.0 / 84},
    }};
    static constexpr Row c = {0, 1.0 / 5, 3.0 / 10, 4.0 / 5, 8.0 / 9, 1, 1};
    static constexpr Row e = {71.0 / 57600, 0, -71.0 / 16695, 71.0 / 1920, -17253.0 / 339200, 22.0 / 525, -1.0 / 40};
    static constexpr Row d = {-12715105075.0 / 11282082432, 0, 87487479700.0 / 32700410799,
                              -10690763975.0 / 1880347072, 701980252875.0 / 199316789632,
                              -1453857185.0 / 822651844, 69997945.0 / 29380423};
};

} // namespace fieldlab
