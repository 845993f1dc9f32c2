#include "fieldlab/sparse_assembly.h"

#include <algorithm>

namespace fieldlab {

namespace {

bool samePattern(const SparseMatrix &a, const SparseMatrix &b)
{
    return a.rows() == b.rows() && a.cols() == b.cols() && a.isCompressed() && b.isCompressed() &&
           a.nonZeros() == b.nonZeros() &&
           std::equal(a.outerIndexPtr(), a.outerIndexPtr() + a.outerSize() + 1, b.outerIndexPtr()) &&
           std::equal(a.innerIndexPtr(), a.innerIndexPtr() + a.nonZeros(), b.innerIndexPtr());
}

} // namespace

bool SparseAssembler::sameSequence(const Triplets &triplets) const
{
    return triplets.size() == m_positions.size() &&
           std::equal(triplets.begin(), triplets.end(), m_positions.begin(),
                      [](const Eigen::Triplet<double> &t, const std::pair<int, int> &p) {
                          return t.row() == p.first && t.col() == p.second;
                      });
}

void SparseAssembler::rebuild(const Triplets &triplets, int rows, int columns)
{
    // Eigen sorts and merges the positions once; a triplet's slot is then the place of its
    // (row, column) among the compressed values (column-major: a column's rows are sorted).
    m_pattern.resize(rows, columns);
    m_pattern.setFromTriplets(triplets.begin(), triplets.end());
    m_pattern.makeCompressed();
    m_positions.resize(triplets.size());
    m_slot.resize(triplets.size());
    const int *outer = m_pattern.outerIndexPtr();
    const int *inner = m_pattern.innerIndexPtr();
    for (std::size_t k = 0; k < triplets.size(); ++k) {
        const int r = triplets[k].row(), c = triplets[k].col();
        m_positions[k] = {r, c};
        m_slot[k] = int(std::lower_bound(inner + outer[c], inner + outer[c + 1], r) - inner);
    }
}

void SparseAssembler::assemble(const Triplets &triplets, int rows, int columns, SparseMatrix &out)
{
    m_patternKept = m_pattern.rows() == rows && m_pattern.cols() == columns && sameSequence(triplets);
    if (!m_patternKept)
        rebuild(triplets, rows, columns);
    if (!samePattern(out, m_pattern))
        out = m_pattern;
    double *values = out.valuePtr();
    std::fill(values, values + out.nonZeros(), 0.0);
    for (std::size_t k = 0; k < triplets.size(); ++k)
        values[m_slot[k]] += triplets[k].value();
}

} // namespace fieldlab
