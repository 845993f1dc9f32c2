#include "fieldlab/butcher_tableau.h"

namespace fieldlab {

bool ButcherTableau::isExplicit() const
{
    for (int i = 0; i < stages(); ++i)
        for (int j = i; j < stages(); ++j)
            if (a(i, j) != 0)
                return false;
    return true;
}

ButcherTableau butcherTableau(std::initializer_list<std::initializer_list<double>> a, std::initializer_list<double> b)
{
    ButcherTableau t;
    const int s = int(b.size());
    t.a = Matrix::Zero(s, s);
    t.b.resize(s);
    int i = 0;
    for (const auto &row : a) {
        int j = 0;
        for (double v : row)
            t.a(i, j++) = v;
        ++i;
    }
    i = 0;
    for (double v : b)
        t.b[i++] = v;
    t.c = t.a.rowwise().sum();
    return t;
}

} // namespace fieldlab
