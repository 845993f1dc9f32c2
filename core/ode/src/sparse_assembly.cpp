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
    // The usual call has the last one's sequence: its values are scattered while the sequence is
    // compared, one pass over the triplets. A difference found on the way restarts on a new pattern.
    if (m_pattern.rows() == rows && m_pattern.cols() == columns && triplets.size() == m_positions.size()) {
        zeroOnPattern(out);
        double *values = out.valuePtr();
        std::size_t k = 0;
        for (const std::size_t size = triplets.size(); k < size; ++k) {
            const Eigen::Triplet<double> &t = triplets[k];
            if (t.row() != m_positions[k].first || t.col() != m_positions[k].second)
                break;
            values[m_slot[k]] += t.value();
        }
        m_patternKept = k == triplets.size();
        if (m_patternKept)
            return;
    }
    m_patternKept = false;
    rebuild(triplets, rows, columns);
    zeroOnPattern(out);
    double *values = out.valuePtr();
    for (std::size_t k = 0; k < triplets.size(); ++k)
        values[m_slot[k]] += triplets[k].value();
}

bool SparseAssembler::hasPattern(const SparseMatrix &out) const { return samePattern(out, m_pattern); }

void SparseAssembler::zeroOnPattern(SparseMatrix &out) const
{
    if (!hasPattern(out))
        out = m_pattern;
    std::fill(out.valuePtr(), out.valuePtr() + out.nonZeros(), 0.0);
}

} // namespace fieldlab
