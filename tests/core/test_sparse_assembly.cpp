// SparseAssembler sums triplets into a compressed matrix, duplicates added in the triplets' order,
// and keeps the pattern from call to call: a call with the last one's (row, column) sequence keeps
// it (patternKept) and only adds the values; any other — a position changed anywhere, even the
// last, an entry more or fewer, another size — makes a new pattern. Either way the matrix is the
// triplets' sum, checked against a dense sum made in the same order, bit for bit.

#include "fieldlab/sparse_assembly.h"

#include <QTest>

#include <cstring>
#include <random>

namespace fieldlab {

namespace {

/// count triplets on a rows × columns matrix, about a third of them duplicates of earlier ones.
Triplets randomTriplets(int rows, int columns, int count, unsigned seed)
{
    std::mt19937 random(seed);
    std::uniform_int_distribution<int> row(0, rows - 1), column(0, columns - 1);
    std::normal_distribution<double> value;
    Triplets t;
    for (int k = 0; k < count; ++k) {
        if (k > 0 && k % 3 == 0) {
            const Eigen::Triplet<double> &earlier = t[std::size_t(random() % t.size())];
            t.emplace_back(earlier.row(), earlier.col(), value(random));
        } else {
            t.emplace_back(row(random), column(random), value(random));
        }
    }
    return t;
}

/// The same positions, other values.
Triplets revalued(Triplets t, unsigned seed)
{
    std::mt19937 random(seed);
    std::normal_distribution<double> value;
    for (auto &e : t)
        e = Eigen::Triplet<double>(e.row(), e.col(), value(random));
    return t;
}

/// Whether S is the triplets' sum in their order (a dense sum, entry by entry).
bool isTheSum(const SparseMatrix &S, const Triplets &t, int rows, int columns)
{
    Matrix dense = Matrix::Zero(rows, columns);
    Eigen::Array<bool, Eigen::Dynamic, Eigen::Dynamic> present = Eigen::Array<bool, Eigen::Dynamic, Eigen::Dynamic>::Constant(rows, columns, false);
    for (const auto &e : t) {
        dense(e.row(), e.col()) += e.value();
        present(e.row(), e.col()) = true;
    }
    if (S.rows() != rows || S.cols() != columns || !S.isCompressed() || S.nonZeros() != present.count())
        return false;
    for (int c = 0; c < S.outerSize(); ++c)
        for (SparseMatrix::InnerIterator it(S, c); it; ++it) {
            const double expected = dense(it.row(), it.col());
            if (!present(it.row(), it.col()) || std::memcmp(&expected, &it.valueRef(), sizeof(double)) != 0)
                return false;
        }
    return true;
}

} // namespace

class TestSparseAssembly : public QObject {
    Q_OBJECT

private slots:
    void keepsOrMakesThePattern_data()
    {
        QTest::addColumn<QString>("change");
        QTest::addColumn<bool>("kept");
        QTest::newRow("the same positions, new values") << QStringLiteral("values") << true;
        QTest::newRow("the first position moved") << QStringLiteral("first") << false;
        QTest::newRow("the last position moved") << QStringLiteral("last") << false;
        QTest::newRow("two positions swapped") << QStringLiteral("swap") << false;
        QTest::newRow("an entry more") << QStringLiteral("more") << false;
        QTest::newRow("an entry fewer") << QStringLiteral("fewer") << false;
        QTest::newRow("another size") << QStringLiteral("size") << false;
    }
    void keepsOrMakesThePattern()
    {
        QFETCH(QString, change);
        QFETCH(bool, kept);
        const int rows = 40, columns = 30;
        const Triplets first = randomTriplets(rows, columns, 300, 1u);
        SparseAssembler assembler;
        SparseMatrix S;
        assembler.assemble(first, rows, columns, S);
        QVERIFY(!assembler.patternKept());
        QVERIFY(isTheSum(S, first, rows, columns));

        Triplets next = revalued(first, 2u);
        int nextRows = rows;
        if (change == QLatin1String("first"))
            next.front() = Eigen::Triplet<double>((next.front().row() + 1) % rows, next.front().col(), 1.5);
        else if (change == QLatin1String("last"))
            next.back() = Eigen::Triplet<double>(next.back().row(), (next.back().col() + 1) % columns, 2.5);
        else if (change == QLatin1String("swap"))
            std::swap(next[10], next[11]);
        else if (change == QLatin1String("more"))
            next.emplace_back(rows - 1, columns - 1, 0.25);
        else if (change == QLatin1String("fewer"))
            next.pop_back();
        else if (change == QLatin1String("size"))
            nextRows = rows + 5;
        QVERIFY(change != QLatin1String("swap") || next[10].row() != next[11].row() || next[10].col() != next[11].col());
        assembler.assemble(next, nextRows, columns, S);
        QCOMPARE(assembler.patternKept(), kept);
        QVERIFY(isTheSum(S, next, nextRows, columns));
        // And again with the same sequence: kept now, whatever came before.
        const Triplets again = revalued(next, 3u);
        assembler.assemble(again, nextRows, columns, S);
        QVERIFY(assembler.patternKept());
        QVERIFY(isTheSum(S, again, nextRows, columns));
    }

    /// A matrix that is not on the pattern (another one's, or changed by its owner) is put back on it.
    void anotherMatrixIsPutOnThePattern()
    {
        const Triplets t = randomTriplets(20, 20, 100, 4u);
        SparseAssembler assembler;
        SparseMatrix S, other;
        assembler.assemble(t, 20, 20, S);
        other = SparseMatrix(20, 20);
        other.insert(3, 4) = 7.0;
        other.makeCompressed();
        assembler.assemble(t, 20, 20, other);
        QVERIFY(assembler.patternKept());
        QVERIFY(isTheSum(other, t, 20, 20));
    }
};

} // namespace fieldlab

QTEST_APPLESS_MAIN(fieldlab::TestSparseAssembly)
#include "test_sparse_assembly.moc"
