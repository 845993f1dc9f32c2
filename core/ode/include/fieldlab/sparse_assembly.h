#pragma once
// Sparse matrices summed from triplets on a pattern kept from call to call.

#include "fieldlab/types.h"

#include <Eigen/SparseCore>

#include <vector>

namespace fieldlab {

using Triplets = std::vector<Eigen::Triplet<double>>;

/// Sums (row, column, value) triplets into a compressed matrix, duplicates added, as Eigen's
/// setFromTriplets does — but keeps the pattern: the first call, and any call whose sequence of
/// (row, column) differs from the last one's, sorts the triplets and records where each lands;
/// every other call only scatters the values (O(triplets), no sort, no allocation). A force
/// Jacobian's triplets come in the same order at every step (the same effects, the same
/// particles), so after the first step its assembly is a scatter.
class SparseAssembler {
public:
    /// out = the rows × columns sum of the triplets; out keeps its storage when it has the pattern.
    void assemble(const Triplets &triplets, int rows, int columns, SparseMatrix &out);

    /// Whether the last assemble() kept the pattern of the one before (so a factorisation's
    /// symbolic analysis of that pattern still holds).
    bool patternKept() const { return m_patternKept; }
    /// Where each triplet of the last assemble() landed: its index in out's values.
    const std::vector<int> &valueIndices() const { return m_slot; }
    /// Whether out has the pattern of the last assemble() (compressed, the same positions).
    bool hasPattern(const SparseMatrix &out) const;

private:
    void rebuild(const Triplets &triplets, int rows, int columns);
    /// out on the pattern, its values zero.
    void zeroOnPattern(SparseMatrix &out) const;

    std::vector<std::pair<int, int>> m_positions; ///< the (row, column) sequence of the pattern
    std::vector<int> m_slot;                      ///< for each triplet, its index in the values
    SparseMatrix m_pattern;                       ///< the compressed pattern (values unused)
    bool m_patternKept = false;
};

} // namespace fieldlab
